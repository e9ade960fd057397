#!/usr/bin/env python3
"""Build results/<profile>/report.html: one self-contained page (figures base64-embedded) with
every figure, a table of every number the paper states beside ours (error, verdict), the W_l table,
the cost of each run (benchmark files), the scene parameters and the provenance of each file.

    report.py --profile ci --root results/ci --runs A B C D E F G --claims workflow/claims.yaml --out report.html
"""

import argparse
import ast
import base64
import csv
import datetime
import hashlib
import html
import json
import math
import os
import platform
import sys

import numpy as np
import yaml

sys.path.insert(0, os.path.dirname(__file__))
import h5run  # noqa: E402
import fidelity_report  # noqa: E402
from figure_list import FIGURES  # noqa: E402
import tradeoff_report  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
FIG_ORDER = list(FIGURES)
NAN = float("nan")
REDUCED_NOTE = ("<p><b>Reduced profile</b>: 1074 grains, 10 t*; the paper windows are clipped or mapped onto "
                "these short runs, so the comparison with the paper is a smoke test, not a result.</p>")


def esc(x):
    return html.escape(str(x))


def fmt(v, digits=3):
    if v is None:
        return "-"
    if isinstance(v, str):
        return v
    if not np.isfinite(v):
        return "n/a"
    if v != 0 and (abs(v) < 1e-3 or abs(v) >= 1e4):
        return f"{v:.{digits}e}"
    return f"{v:.{digits}g}"


class Data:
    """Lazy access to results/<profile>/<run><suffix>/<stage>.h5 (suffix: another seed's runs, "~s2")."""

    def __init__(self, root, suffix=""):
        self.root = root
        self.suffix = suffix
        self.files = {}

    def path(self, run, stage):
        return os.path.join(self.root, run + self.suffix, f"{stage}.h5")

    def get(self, run, stage):
        key = (run, stage)
        if key not in self.files:
            p = self.path(run, stage)
            self.files[key] = h5run.open_h5(p) if os.path.exists(p) else None
        return self.files[key]

    def need(self, run, stage):
        f = self.get(run, stage)
        if f is None:
            raise LookupError(f"no {run}/{stage}.h5")
        return f


# ---------------------------------------------------------------- measures
# Each returns (value, standard error or NaN, note).

def window_series(d, run):
    """P* of the wall and window the spectra stage used (the scene's analysis.spectra.window)."""
    s = d.need(run, "spectra")
    pa = h5run.attrs(s["/pdf"])
    t, p = h5run.stress(d.need(run, "run"), pa.get("wall", "top"))
    w = pa.get("window_t_star", [t[0], t[-1]])
    m = (t >= w[0]) & (t <= w[1])
    return p[m], f"{w[0]:g} < t* < {w[1]:g}"


def m_mean_free_time(d, run):
    f = d.need(run, "run")
    mft = h5run.mean_free_time(f)
    e, c = h5run.free_times(f)
    mid = np.sqrt(e[:-1] * e[1:]) if e[0] > 0 else 0.5 * (e[:-1] + e[1:])
    n = c.sum()
    sd = math.sqrt(max(np.sum(c * (mid - mft) ** 2) / n, 0)) if n else NAN
    return mft, sd / math.sqrt(n) if n else NAN, f"{int(n)} free times"


def m_fraction_free_below_1ms(d, run):
    f = d.need(run, "run")
    _, c = h5run.free_times(f)
    v = h5run.fraction_free_below(f, 1e-3)
    return v, math.sqrt(v * (1 - v) / c.sum()), "interpolated on the log bins"


def m_mean_pstar(d, run):
    p, w = window_series(d, run)
    return float(p.mean()), h5run.block_error(p), w + ", block-averaged error"


def m_skewness(d, run):
    p, w = window_series(d, run)
    return h5run.skewness(p), h5run.block_skewness_error(p), w


def _largest_fall(p):
    return float(np.max(-np.diff(p)) / np.std(p)) if len(p) > 2 else NAN


def m_drop_ratio_D_C(d, run):
    pd, _ = window_series(d, "D")
    pc, w = window_series(d, "C")
    dd, dc = _largest_fall(pd), _largest_fall(pc)
    return dd / dc, NAN, f"D {dd:.2f} std, C {dc:.2f} std"


def _g_at(d, run, r0):
    f = d.need(run, "gr")
    r, g = f["/rdf/r_star"][()], f["/rdf/g"][()]
    m = np.abs(r - r0) <= 0.05
    return float(g[m].mean())


def _g_ratio(r0):
    def m(d, run):
        e, c = _g_at(d, "E", r0), _g_at(d, "C", r0)
        return e / c, NAN, f"g_E {e:.3g}, g_C {c:.3g} (mean over r* +- 0.05)"
    return m


def _slope(key):
    def m(d, run):
        a = h5run.attrs(d.need(run, "spectra")["/fit"])
        band = a.get(f"{key}_band_hz")
        return float(a[f"{key}_slope"]), float(a[f"{key}_slope_error"]), \
            f"periodogram fit {band[0]:g}-{band[1]:g} Hz, {a.get(f'{key}_points')} points"
    return m


def m_peak_ratio(d, run, band):
    s = d.need(run, "spectra")
    if "/psd/welch/frequency_hz" in s:
        fr, P = s["/psd/welch/frequency_hz"][()], s["/psd/welch/power"][()]
    else:
        fr, P = s["/psd/frequency_hz"][()], s["/psd/power"][()]
    lo, hi = band
    m = (fr > lo) & (fr < hi)
    if m.sum() < 3:
        return NAN, NAN, f"too few frequencies in {lo:g}-{hi:g} Hz"
    k = np.argmax(P[m])
    return float(P[m][k] / np.median(P[m])), NAN, f"highest at {fr[m][k]:.3g} Hz"


def m_stft_persistence(d, run):
    g = d.need(run, "spectra")["/stft"]
    M, fr = g["magnitude"][()], g["frequency_hz"][()]
    if M.shape[0] != len(g["time_star"]):
        M = M.T
    k = np.argmax(M, axis=1)
    vals, counts = np.unique(k, return_counts=True)
    top = vals[np.argmax(counts)]
    return float(counts.max() / len(k)), NAN, f"strongest frequency {fr[top]:.3g} Hz"


def _frames_stat(name):
    def m(d, run):
        v = d.need(run, "order")[f"/order/frames/{name}"][()]
        v = v[np.isfinite(v)]
        if not len(v):
            return NAN, NAN, "no crystal found"
        err = float(np.std(v, ddof=1) / math.sqrt(len(v))) if len(v) > 1 else NAN
        return float(v.mean()), err, f"mean over {len(v)} frames"
    return m


def _W(l):
    def m(d, run):
        f = d.need(run, "order")
        ls = list(f["/order/l"][()])
        k = ls.index(l)
        per = f["/order/frames/crystal/W_hat"][()][:, k]
        per = per[np.isfinite(per)]
        err = float(np.std(per, ddof=1) / math.sqrt(len(per))) if len(per) > 1 else NAN
        return float(f["/order/W_hat"][()][k]), err, f"{h5run.attrs(f['/order']).get('bonds')} bonds; error over frames"
    return m


def m_msd_ratio(d, run):
    g = d.need(run, "order")["/msd"]
    c, fl = g["crystal"][()], g["fluid"][()]
    ok = np.isfinite(c) & np.isfinite(fl) & (fl > 0)
    if not ok.any():
        return NAN, NAN, "no MSD"
    i = np.where(ok)[0][-1]
    return float(c[i] / fl[i]), NAN, f"at tau* = {g['tau_star'][()][i]:.3g}"


def m_fluct_ratio_G_E(d, run):
    pg, _ = window_series(d, "G")
    pe, _ = window_series(d, "E")
    rg, re_ = pg.std() / pg.mean(), pe.std() / pe.mean()
    return float(rg / re_), NAN, f"G {rg:.3f}, E {re_:.3f}"


MEASURES = {
    "mean_free_time": m_mean_free_time,
    "fraction_free_below_1ms": m_fraction_free_below_1ms,
    "mean_pstar": m_mean_pstar,
    "skewness": m_skewness,
    "drop_ratio_D_C": m_drop_ratio_D_C,
    "g_ratio_2.8": _g_ratio(2.8),
    "g_ratio_3.5": _g_ratio(3.5),
    "slope_low": _slope("low"),
    "slope_high": _slope("high"),
    "peak_ratio": m_peak_ratio,
    "stft_persistence": m_stft_persistence,
    "crystal_z_max": _frames_stat("z_max"),
    "crystal_z_min": _frames_stat("z_min"),
    "W_4": _W(4), "W_6": _W(6), "W_8": _W(8), "W_10": _W(10),
    "msd_ratio": m_msd_ratio,
    "fluct_ratio_G_E": m_fluct_ratio_G_E,
}


def verdict(c, v, err):
    kind, paper = c["kind"], c.get("paper")
    if not np.isfinite(v):
        return "n/a", "not measured"
    if kind == "qualitative":
        return "qualitative", "judge on the figure"
    if kind in ("below", "above"):
        ok = v < paper if kind == "below" else v > paper
        return ("agrees" if ok else "differs"), f"{'<' if kind == 'below' else '>'} {paper:g} expected"
    if kind == "factor":
        tol = c.get("tol", 2.0)
        ratio = v / paper
        ok = 1 / tol <= ratio <= tol
        return ("agrees" if ok else "differs"), f"x{ratio:.3g} of the paper (within x{tol:g} agrees)"
    diff = v - paper
    nsig = abs(diff) / err if np.isfinite(err) and err > 0 else NAN
    sig = f", {nsig:.1f} sigma" if np.isfinite(nsig) else ""
    # Within the tolerance: agrees. Outside it but within 2 standard errors:
    # the run is too short to tell (inconclusive), never "agrees".
    if kind == "abs":
        tol = c["tol"]
        word = "agrees" if abs(diff) <= tol else ("inconclusive" if np.isfinite(nsig) and nsig <= 2 else "differs")
        return word, f"{diff:+.3g} (tolerance {tol:g}{sig})"
    tol = c.get("tol", 0.10)
    rel = diff / paper
    word = "agrees" if abs(rel) <= tol else ("inconclusive" if np.isfinite(nsig) and nsig <= 2 else "differs")
    return word, f"{100 * rel:+.0f} % (tolerance {100 * tol:.0f} %{sig})"


def claims_table(d, claims):
    rows = []
    for c in claims:
        try:
            # A claim's band (Hz) goes to its measure with the run.
            extra = {"band": c["band"]} if "band" in c else {}
            v, err, note = MEASURES[c["measure"]](d, c["run"], **extra)
        except (LookupError, KeyError, ValueError, IndexError) as e:
            v, err, note = NAN, NAN, f"not available: {e}"
        word, how = verdict(c, v, err)
        rows.append(dict(c, ours=v, error=err, note=note, verdict=word, how=how))
    return rows


SEED_DEPENDENT = "seed-dependent"


def across_seeds(per_seed):
    """One row per claim from its rows of every seed (the first: the run's own seed).

    The verdict stands only where every measured seed gives it; otherwise the claim is
    seed-dependent. `ours` is the first seed's value, `spread` the seeds' min and max, `seeds` how
    many seeds measured it."""
    out = []
    for rows in zip(*per_seed):
        measured = [r for r in rows if np.isfinite(r["ours"])]
        row = dict(rows[0])
        row["seeds"] = len(measured)
        if len(measured) > 1:
            values = [r["ours"] for r in measured]
            row["spread"] = (min(values), max(values))
            words = {r["verdict"] for r in measured}
            if len(words) > 1:
                row["verdict"] = SEED_DEPENDENT
                row["how"] = "seeds disagree: " + ", ".join(f"{fmt(r['ours'])} ({r['verdict']})" for r in measured)
        else:
            row["spread"] = None
        out.append(row)
    return out


# ---------------------------------------------------------------- sections

def caption(fig):
    p = os.path.join(HERE, f"{fig}.py")
    try:
        doc = ast.get_docstring(ast.parse(open(p).read())) or fig
    except OSError:
        return fig
    return doc.split("\nInputs:")[0].strip()


def figures_html(root):
    out = []
    for fig in FIG_ORDER:
        p = os.path.join(root, "figures", f"{fig}.png")
        if not os.path.exists(p):
            continue
        b64 = base64.b64encode(open(p, "rb").read()).decode()
        out.append(f'<figure id="{fig}"><img alt="{fig}" src="data:image/png;base64,{b64}">'
                   f"<figcaption><b>{esc(fig)}</b>: {esc(caption(fig))}</figcaption></figure>")
    return "\n".join(out)


def wl_html(root):
    p = os.path.join(root, "figures", "wl_table.csv")
    if not os.path.exists(p):
        return "<p>No W_l table (run E has no order.h5).</p>"
    rows = list(csv.reader(open(p)))
    head = "".join(f"<th>{esc(h)}</th>" for h in rows[0])
    body = "".join("<tr>" + "".join(f"<td>{esc(x)}</td>" for x in r) + "</tr>" for r in rows[1:])
    return f"<table><tr>{head}</tr>{body}</table>"


def read_benchmark(p):
    if not os.path.exists(p):
        return None
    rows = list(csv.DictReader(open(p), delimiter="\t"))
    return rows[-1] if rows else None


def costs_html(d, runs):
    head = ("<tr><th>run</th><th>stage</th><th>wall s</th><th>CPU s</th><th>max RSS MB</th>"
            "<th>collisions</th><th>collisions / CPU s</th></tr>")
    rows, total = [], 0.0
    for run in runs:
        for stage in ("initialise", "shear", "gr", "order", "spectra"):
            b = read_benchmark(os.path.join(d.root, run, "benchmarks", f"{stage}.tsv"))
            if b is None:
                continue
            wall = float(b.get("s", "nan"))
            cpu = float(b.get("cpu_time", "nan") or "nan")
            total += wall
            coll, rate = "", ""
            if stage == "shear" and d.get(run, "run") is not None:
                a = h5run.collisions(d.get(run, "run"))
                n = int(a["total"])
                cs = float(h5run.parameters(d.get(run, "run")).get("cpu_seconds", cpu))
                coll, rate = f"{n:.4g}", fmt(n / cs if cs > 0 else NAN)
            rows.append(f"<tr><td>{run}</td><td>{stage}</td><td>{fmt(wall)}</td><td>{fmt(cpu)}</td>"
                        f"<td>{fmt(float(b.get('max_rss', 'nan') or 'nan'))}</td><td>{coll}</td><td>{rate}</td></tr>")
    return f"<table>{head}{''.join(rows)}</table><p>Sum of stage wall times: {total:.1f} s.</p>"


def scenes_html(d, runs, scene_dir):
    head = ("<tr><th>run</th><th>grains</th><th>phi</th><th>box</th><th>e</th><th>mu</th><th>beta0</th>"
            "<th>V0</th><th>tc</th><th>U</th><th>end</th><th>sample</th><th>seed</th></tr>")
    rows = []
    for run in runs:
        f = d.get(run, "run")
        if f is None:
            continue
        s = h5run.scene(f)
        c, g = s.get("collision", {}), s["grains"]
        U = s["geometry"].get("walls", {}).get("speed")
        rows.append(
            f"<tr><td>{run}</td><td>{g['count']}</td><td>{g['solid_fraction']}</td>"
            f"<td>{esc(s['geometry']['box'])}</td><td>{c.get('restitution')}</td><td>{c.get('friction')}</td>"
            f"<td>{c.get('beta0')}</td><td>{c.get('V0')}</td><td>{c.get('tc')}</td><td>{U}</td>"
            f"<td>{esc(json.dumps(s['run'].get('end')))}</td><td>{esc(json.dumps(s['run'].get('sample')))}</td>"
            f"<td>{s.get('seed')}</td></tr>")
    return f"<table>{head}{''.join(rows)}</table>"


def sha256(p):
    h = hashlib.sha256()
    with open(p, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def provenance_html(d, runs, scene_dir):
    head = "<tr><th>file</th><th>stage</th><th>version</th><th>input sha256</th><th>file sha256</th></tr>"
    rows = []
    for run in runs:
        sp = os.path.join(scene_dir, f"{run}.json") if scene_dir else None
        if sp and os.path.exists(sp):
            rows.append(f"<tr><td>{esc(sp)}</td><td>scene</td><td></td><td></td>"
                        f"<td><code>{sha256(sp)[:16]}</code></td></tr>")
        for stage in ("init", "run", "gr", "order", "spectra"):
            p = d.path(run, stage)
            if not os.path.exists(p):
                continue
            pa = h5run.parameters(d.get(run, stage))
            rows.append(f"<tr><td>{esc(os.path.relpath(p, os.path.dirname(d.root)))}</td>"
                        f"<td>{esc(pa.get('stage'))}</td><td>{esc(pa.get('version'))}</td>"
                        f"<td><code>{esc(str(pa.get('input_sha256', ''))[:16])}</code></td>"
                        f"<td><code>{sha256(p)[:16]}</code></td></tr>")
    return f"<table>{head}{''.join(rows)}</table>"


CSS = """
body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}
table{border-collapse:collapse;margin:1em 0;font-size:0.85em}
td,th{border:1px solid #bbb;padding:3px 6px;text-align:left;vertical-align:top}
th{background:#eee} figure{margin:1.5em 0} img{max-width:100%}
figcaption{font-size:0.9em;color:#333} .agrees{background:#dfd} .differs{background:#fdd}
.na{background:#eee} .qualitative{background:#ffd} .inconclusive{background:#fec} code{font-size:0.9em}
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--profile", required=True)
    ap.add_argument("--root", required=True, help="results/<profile>")
    ap.add_argument("--runs", nargs="+", required=True)
    ap.add_argument("--claims", required=True)
    ap.add_argument("--scenes", default=None, help="folder of the profile's scene files (for their sha256)")
    ap.add_argument("--tradeoff", default=None, help="tradeoff.h5: add the speed-against-accuracy section")
    ap.add_argument("--fidelity", default=None, help="the fidelity study's folder: add why our numbers differ")
    ap.add_argument("--seeds", nargs="*", type=int, default=[],
                    help="extra seeds: results/<profile>/<run>~s<seed>/ (runs without them keep one seed)")
    ap.add_argument("--ci-scenes", default=os.path.join(HERE, "..", "..", "config", "scenes", "ci"))
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    d = Data(a.root)
    claims = yaml.safe_load(open(a.claims))
    rows = across_seeds([claims_table(d, claims)] + [claims_table(Data(a.root, f"~s{k}"), claims) for k in a.seeds])
    counts = {w: sum(r["verdict"] == w for r in rows)
              for w in ("agrees", "differs", "inconclusive", SEED_DEPENDENT, "qualitative", "n/a")}
    trs = []
    for r in rows:
        cls = {"agrees": "agrees", "differs": "differs", "qualitative": "qualitative",
               "inconclusive": "inconclusive", SEED_DEPENDENT: "inconclusive"}.get(r["verdict"], "na")
        seeds = ("one seed" if r["seeds"] <= 1 else
                 f"{r['seeds']} seeds: {fmt(r['spread'][0])} to {fmt(r['spread'][1])}")
        trs.append(
            f'<tr class="{cls}" data-claim="{esc(r["id"])}"><td>{esc(r["figure"])}</td><td>{esc(r["run"])}</td>'
            f"<td>{esc(r['claim'])}</td><td>{fmt(r.get('paper'))}</td><td>{fmt(r['ours'])}</td>"
            f"<td>{fmt(r['error'], 2)}</td><td>{esc(seeds)}</td><td><b>{esc(r['verdict'])}</b>: {esc(r['how'])}</td>"
            f"<td>{esc(r['note'])}</td></tr>")
    claims_html = ("<table id=\"claims\"><tr><th>figure</th><th>run</th><th>paper's claim</th><th>paper</th>"
                   "<th>ours (first seed)</th><th>std. error</th><th>seeds</th><th>verdict</th>"
                   "<th>how measured</th></tr>"
                   + "".join(trs) + "</table>")
    now = datetime.datetime.now().astimezone().isoformat(timespec="seconds")
    fidelity_section = (fidelity_report.section(os.path.join(a.fidelity, "fidelity.json"),
                                                os.path.join(a.root, "figures"),
                                                os.path.join(a.fidelity, "fidelity.md")) if a.fidelity else "")
    page = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>granular-shear report: {esc(a.profile)}</title>
<style>{CSS}</style></head><body>
<h1>Stress fluctuations in continuously sheared dense granular materials: reproduction ({esc(a.profile)} profile)</h1>
<p>Zamankhan et al., Phys. Rev. E 60, 7149 (1999). Generated {esc(now)} on {esc(platform.node())}
by <code>workflow/scripts/report.py</code>. Runs: {esc(' '.join(a.runs))}.
Claims: {counts['agrees']} agree, {counts['differs']} differ, {counts['inconclusive']} inconclusive
(outside the tolerance but within 2 standard errors), {counts[SEED_DEPENDENT]} seed-dependent (the seeds'
verdicts differ: no verdict), {counts['qualitative']} qualitative, {counts['n/a']} not measured.
A verdict stands only where every seed of the run gives it.</p>
{REDUCED_NOTE if a.profile != 'paper' else ''}
{fidelity_report.summary_html(os.path.join(a.fidelity, "fidelity.json")) if a.fidelity else ""}
<h2>The paper's numbers beside ours</h2>
<p>Errors: block averages (10 blocks) for time series, standard errors over frames for structure, fit
errors for slopes. Verdict rules are in <code>workflow/claims.yaml</code>.</p>
{claims_html}
{fidelity_section}
<h2>W_l-hat of the crystal region (run E)</h2>
{wl_html(a.root)}
<h2>Figures</h2>
{figures_html(a.root)}
<h2>Cost of each run</h2>
{costs_html(d, a.runs)}
{tradeoff_report.section(a.tradeoff, os.path.join(a.root, "figures"), a.profile, a.ci_scenes) if a.tradeoff else ""}
<h2>Scene parameters</h2>
{scenes_html(d, a.runs, a.scenes)}
<h2>Provenance</h2>
{provenance_html(d, a.runs, a.scenes)}
</body></html>
"""
    with open(a.out, "w") as f:
        f.write(page)
    print(f"report: {len(rows)} claims ({counts}) -> {a.out}", file=sys.stderr)


if __name__ == "__main__":
    main()

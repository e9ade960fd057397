#!/usr/bin/env python3
"""The report's speed-against-accuracy section (issue 6), from tradeoff.h5.

Used by report.py (a section of report.html) and alone:

    tradeoff_report.py --in results/<profile>/tradeoff.h5 --figures results/<profile>/figures \
        --profile ci [--ci-scenes config/scenes/ci] --out results/<profile>/tradeoff.html
"""

import argparse
import json
import math
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from page import Figure, embed, esc, fmt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
TARGETS = (1, 2, 5, 10, 20, 50)  # percent, for the mean P* table


def read(path):
    out = {}
    with h5py.File(path, "r") as f:
        for run in f:
            g = f[run]
            pts = {k: g["points"][k][()] for k in g["points"]}
            pts["axis"] = np.array([x.decode() if isinstance(x, bytes) else x for x in pts["axis"]])
            out[run] = {"points": pts, "reference": dict(g["reference"].attrs),
                        "finite_size": dict(g["finite_size"].attrs)}
    return out


def knobs(p, i):
    tc = p["tc"][i]
    return (f"N = {int(p['grains'][i])} (Lx = Ly = {p['size'][i]:g}), t* = {p['t_star'][i]:g}, "
            f"transient {p['transient'][i]:g}, sample {p['sample'][i]:g}"
            + ("" if not np.isfinite(tc) else f", tc {tc:g} s"))


def mean_p_table(d):
    """The cheapest point of the sweep that gets the mean P* within X % (rms over seeds)."""
    p, ref = d["points"], d["reference"]
    floor = 100 * ref["mean_P_error"] / abs(ref["mean_P"])
    rows, missed = [], []
    cand = np.where((p["is_reference"] == 0) & np.isfinite(p["err_mean_P"]))[0]
    for x in TARGETS:
        ok = [i for i in cand if 100 * p["err_mean_P"][i] <= x]
        if not ok:
            missed.append(x)
            continue
        i = min(ok, key=lambda k: p["cpu"][k])
        note = " (not resolved: under twice the reference's error)" if x < 2 * floor else ""
        rows.append(f"<tr><td>{x} %{esc(note)}</td><td>N = {int(p['grains'][i])}</td><td>t* = {p['t_star'][i]:g} "
                    f"(transient {p['transient'][i]:g}, sample {p['sample'][i]:g})</td>"
                    f"<td>{fmt(p['cpu'][i])} CPU s</td>"
                    f"<td>{100 * p['err_mean_P'][i]:.2g} % (over {int(p['seeds'][i])} seeds; "
                    f"block error claims {100 * p['block_se'][i]:.2g} %)</td></tr>")
    if missed and len(cand):
        best = min(cand, key=lambda i: p["err_mean_P"][i])
        rows.insert(0, f"<tr><td>{', '.join(map(str, missed))} %</td><td colspan=4>no point of the sweep: the best is "
                       f"{100 * p['err_mean_P'][best]:.2g} % at {esc(knobs(p, best))}</td></tr>")
    head = ("<tr><th>mean P* within</th><th>grains</th><th>run length</th><th>cost of one run</th>"
            "<th>measured error</th></tr>")
    return (f"<p>Reference mean P* = {fmt(ref['mean_P'])} &plusmn; {fmt(ref['mean_P_error'])} "
            f"({floor:.2g} %): errors below about twice that are not resolved by this sweep.</p>"
            f"<table class=\"tradeoff-table\">{head}{''.join(rows)}</table>")


def points_table(d):
    p = d["points"]
    cols = [("axis", None), ("grains", 0), ("t_star", None), ("transient", None), ("sample", None), ("tc", None),
            ("seeds", 0), ("cpu", None), ("collisions", None), ("mean_P", None), ("err_mean_P", 100),
            ("block_se", 100), ("ks", None), ("ks_shape", None), ("err_skewness", None), ("err_slope_low", None),
            ("err_slope_high", None), ("mft", None), ("err_mft", 100), ("crystal", None)]
    names = {"t_star": "t*", "cpu": "CPU s", "err_mean_P": "mean P* err %", "block_se": "block s.e. %",
             "ks": "KS", "ks_shape": "KS shape", "err_skewness": "skew err", "err_slope_low": "low slope err",
             "err_slope_high": "high slope err", "mft": "mean free time s", "err_mft": "mft err %",
             "mean_P": "mean P*", "crystal": "crystal fraction", "tc": "tc s"}
    head = "".join(f"<th>{esc(names.get(c, c))}</th>" for c, _ in cols)
    body = []
    for i in range(len(p["axis"])):
        cells = []
        for c, scale in cols:
            v = p[c][i]
            if c == "axis":
                cells.append(esc(v))
            elif scale == 0:
                cells.append(str(int(v)))
            else:
                cells.append(fmt(v * scale) if scale else fmt(v))
        body.append("<tr>" + "".join(f"<td>{x}</td>" for x in cells) + "</tr>")
    return f"<table class=\"tradeoff-points\"><tr>{head}</tr>{''.join(body)}</table>"


def finite_size_html(run, fs):
    if not fs.get("available"):
        return f"<p>Run {run}: no point at the reference's length below its size: no finite-size comparison.</p>"
    ns, nl = int(fs["small_grains"]), int(fs["large_grains"])
    dm = fs["large_mean_P"] - fs["small_mean_P"]
    se = math.hypot(fs["small_mean_P_error"], fs["large_mean_P_error"])
    nsig = abs(dm) / se if se > 0 else float("nan")
    shape = fs["ks_shape"]
    floor = fs["ks_shape_between_seeds"]
    if np.isfinite(floor):
        shape_word = ("differs beyond the seed-to-seed noise" if shape > 2 * floor
                      else "is within the seed-to-seed noise")
        shape_txt = (f"KS distance of the standardised PDFs {shape:.3g} against {floor:.3g} between seeds "
                     f"at N = {ns}: the shape {shape_word}")
    else:
        shape_txt = f"KS distance of the standardised PDFs {shape:.3g} (one seed: no noise floor)"
    crys = ""
    if np.isfinite(fs.get("large_crystal", np.nan)):
        crys = (f" Crystalline fraction {fs['small_crystal']:.3g} at N = {ns}, {fs['large_crystal']:.3g} at "
                f"N = {nl}.")
    return (f"<p><b>Finite size, run {run}</b> (N = {ns}, {int(fs['small_seeds'])} seeds, against N = {nl}, "
            f"{int(fs['large_seeds'])} seed, same t*, transient and sampling): mean P* {fmt(fs['small_mean_P'])} "
            f"&plusmn; {fmt(fs['small_mean_P_error'])} against {fmt(fs['large_mean_P'])} &plusmn; "
            f"{fmt(fs['large_mean_P_error'])} "
            f"(the larger by {100 * dm / fs['small_mean_P']:+.2g} %, {nsig:.1f} sigma). "
            f"The standard deviation of P* at N = {ns} is {fs['std_ratio']:.3g} times that at N = {nl} "
            f"(independent wall patches would give {fs['std_ratio_independent_patches']:.3g}, the ratio of the "
            f"sides): the width of a PDF of P* depends on the wall's area, so compare shapes. "
            f"Skewness {fmt(fs['small_skewness'])} "
            f"against {fmt(fs['large_skewness'])}; {esc(shape_txt)}.{crys}</p>")


def ci_point(run, ci_scenes):
    """(size, t*) of the ci profile's run, to find it among the sweep's points."""
    if not ci_scenes:
        return None
    path = os.path.join(ci_scenes, f"{run}.json")
    if not os.path.exists(path):
        return None
    s = json.load(open(path))
    return s["geometry"]["box"][0], s["run"]["end"].get("t_star")


def ci_html(data, ci_scenes, profile):
    out = []
    for run, d in data.items():
        p = d["points"]
        cp = ci_point(run, ci_scenes)
        hit = [] if cp is None else [
            i for i in range(len(p["axis"]))
            if abs(p["size"][i] - cp[0]) < 1e-9 and abs(p["t_star"][i] - cp[1]) < 1e-9 and p["is_reference"][i] == 0]
        if hit:
            i = hit[0]
            out.append(f"<li>Run {run}: the ci run ({knobs(p, i)}) misses the mean P* of this sweep's reference "
                       f"by {100 * p['err_mean_P'][i]:.2g} %, the skewness by {fmt(p['err_skewness'][i])}, the PDF "
                       f"by a KS distance of {fmt(p['ks'][i])}, the spectral slopes by "
                       f"{fmt(p['err_slope_low'][i])} (low) and {fmt(p['err_slope_high'][i])} (high), "
                       f"the mean free time by {100 * p['err_mft'][i]:.2g} %.</li>")
        else:
            lo = np.isfinite(p["err_slope_low"]).sum()
            out.append(f"<li>Run {run}: the ci run itself is not a point of the {esc(profile)} sweep; "
                       f"{lo} of {len(p['axis'])} points have a low-frequency slope at all "
                       f"(a window shorter than 1/0.5 Hz has no frequencies in the fit band).</li>")
    return "<ul>" + "".join(out) + "</ul>"


CI_TEXT = """<p><b>What the ci profile's reduced runs are good for.</b> They run every stage, every rule and
every figure in a couple of minutes, on the paper's solid fractions, gap, walls and collision laws, and they catch
any change of the bits (same seed, same result) and of the contract between stages. They are not results: their
runs are a few t* (B) or a few hundredths of a t* (E) long, mostly start-up transient (at phi 0.565 most of the
collisions of the first t* are spent relaxing the packing; at phi 0.6 the grains are still heating up), so the
mean P*, the PDF and the free times are those of the start-up, and their windows are too short for the
low-frequency slope (no frequency below 2 Hz in a window under 0.5 s) or for any STFT band. Numbers from them
should be read as smoke tests; the sweep below says by how much they differ from a larger, longer run.</p>"""


def figures_html(figdir, runs):
    figs = [Figure(f"tradeoff_{run}", f"accuracy against cost of run {run}'s sweep; the line is the Pareto front.",
                   os.path.join(figdir, f"tradeoff_{run}.png")) for run in runs]
    return "\n".join(x for x in map(embed, figs) if x)


def section(path, figdir, profile, ci_scenes=None):
    data = read(path)
    parts = ["<h2 id=\"tradeoff\">Speed against accuracy</h2>",
             "<p>Each point of the sweep (<code>config/config.yaml: tradeoff</code>) turns one knob of the "
             f"{esc(profile)} profile's scene (size and run length as a grid; transient, stress sample interval, "
             "tc one at a time) and runs with several seeds; its error is the root mean square over seeds of its "
             "difference from the reference, the largest and longest run, so it is what one run of that point "
             "can be expected to miss by. Cost: CPU seconds of one run, its packing (bash's <code>time</code> "
             "around initialise) and its shear (shear's own clock, <code>/parameters@cpu_seconds</code>); the "
             "Snakemake benchmark files' <code>cpu_time</code> is kept beside it in tradeoff.h5, but it samples the "
             "process every 0.5 s, then every 30 s, and misses the tail of each job.</p>",
             CI_TEXT, ci_html(data, ci_scenes, profile)]
    for run, d in data.items():
        parts.append(f"<h3>Run {run}: to get the mean P* within X %</h3>")
        parts.append(mean_p_table(d))
        parts.append(finite_size_html(run, d["finite_size"]))
        parts.append(f"<details><summary>Every point of run {run}</summary>{points_table(d)}</details>")
    parts.append(figures_html(figdir, data.keys()))
    return "\n".join(parts)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--in", dest="inp", required=True)
    ap.add_argument("--figures", required=True)
    ap.add_argument("--profile", required=True)
    ap.add_argument("--ci-scenes", default=os.path.join(ROOT, "config", "scenes", "ci"))
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    if not os.path.exists(a.inp):
        print(f"tradeoff_report: {a.inp}: no such file", file=sys.stderr)
        sys.exit(2)
    body = section(a.inp, a.figures, a.profile, a.ci_scenes)
    page = (f"<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>granular-shear: speed against "
            f"accuracy ({esc(a.profile)})</title><style>body{{font-family:sans-serif;max-width:1100px;margin:2em auto}}"
            f"table{{border-collapse:collapse;font-size:0.8em}}td,th{{border:1px solid #bbb;padding:2px 5px}}"
            f"img{{max-width:100%}}</style></head><body>{body}</body></html>\n")
    tmp = a.out + ".tmp"
    with open(tmp, "w") as f:
        f.write(page)
    os.replace(tmp, a.out)


if __name__ == "__main__":
    main()

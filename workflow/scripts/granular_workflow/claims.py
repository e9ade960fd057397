"""The paper's claims (workflow/claims.yaml, the one home of the paper's numbers) against our runs:
the paper's value of a claim (`value("meanP_B")` is 0.81, which figures draw beside ours), one
measure per claim kind (claims.yaml `measure`), the verdict rules, the agreement over seeds, the
verdicts counted, and which of the paper's phenomena hold where (as stated, calibrated). Data, no
HTML: the templates (workflow/report/) render the rows.

    rows = across_seeds([claims_table(Data(root), claims)] + [claims_table(Data(root, "~s2"), claims)])
"""

import functools
import math
import os
from dataclasses import dataclass

import numpy as np
import yaml

from . import stage_files
from .formatting import fmt

CLAIMS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "claims.yaml")


@functools.lru_cache(maxsize=None)
def _claims():
    with open(CLAIMS) as f:
        return {c["id"]: c for c in yaml.safe_load(f)}


def all_claims():
    """Every claim, in claims.yaml's order."""
    return list(_claims().values())


def claim(claim_id):
    """The claim `claim_id` as claims.yaml states it (KeyError naming it if there is none)."""
    return _claims()[claim_id]


def value(claim_id):
    """The paper's number of the claim `claim_id` (KeyError naming it if there is none)."""
    claim = _claims()[claim_id]
    if claim.get("paper") is None:
        raise KeyError(f"{CLAIMS}: claim {claim_id} states no number")
    return claim["paper"]


NAN = float("nan")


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
            self.files[key] = stage_files.open_h5(p) if os.path.exists(p) else None
        return self.files[key]

    def need(self, run, stage):
        f = self.get(run, stage)
        if f is None:
            raise LookupError(f"no {run}/{stage}.h5")
        return f


# ---------------------------------------------------------------- measures
# Each returns (value, standard error or NaN, note).

class PointData(Data):
    """Study points as the runs' data: run -> (the point's folder, its run.h5, which may be another
    study's point's, the same run); a run with no point here has no files."""

    def __init__(self, by_run):
        super().__init__("")
        self.by_run = by_run

    def path(self, run, stage):
        folder, run_h5 = self.by_run[run]
        return run_h5 if stage == "run" else os.path.join(folder, f"{stage}.h5")

    def get(self, run, stage):
        return super().get(run, stage) if run in self.by_run else None


def window_series(d, run):
    """P* of the wall and window the spectra stage used (the scene's analysis.spectra.window)."""
    s = d.need(run, "spectra")
    pa = stage_files.attrs(s["/pdf"])
    t, p = stage_files.stress(d.need(run, "run"), pa.get("wall", "top"))
    w = pa.get("window_t_star", [t[0], t[-1]])
    m = (t >= w[0]) & (t <= w[1])
    return p[m], f"{w[0]:g} < t* < {w[1]:g}"


def m_mean_free_time(d, run):
    f = d.need(run, "run")
    mft = stage_files.mean_free_time(f)
    e, c = stage_files.free_times(f)
    mid = np.sqrt(e[:-1] * e[1:]) if e[0] > 0 else 0.5 * (e[:-1] + e[1:])
    n = c.sum()
    sd = math.sqrt(max(np.sum(c * (mid - mft) ** 2) / n, 0)) if n else NAN
    return mft, sd / math.sqrt(n) if n else NAN, f"{int(n)} free times"


def m_fraction_free_below_1ms(d, run):
    f = d.need(run, "run")
    _, c = stage_files.free_times(f)
    v = stage_files.fraction_free_below(f, 1e-3)
    return v, math.sqrt(v * (1 - v) / c.sum()), "interpolated on the log bins"


def m_mean_pstar(d, run):
    p, w = window_series(d, run)
    return float(p.mean()), stage_files.block_error(p), w + ", block-averaged error"


def m_skewness(d, run):
    p, w = window_series(d, run)
    return stage_files.skewness(p), stage_files.block_skewness_error(p), w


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
        a = stage_files.attrs(d.need(run, "spectra")["/fit"])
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
        bonds = stage_files.attrs(f["/order"]).get("bonds")
        return float(f["/order/W_hat"][()][k]), err, f"{bonds} bonds; error over frames"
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


# ---------------------------------------------------------------- the verdicts counted, the phenomena

VERDICTS = ("agrees", "differs", "inconclusive", SEED_DEPENDENT, "qualitative", "n/a")
FITTED = "fitted"  # a calibrated claim's verdict where the calibration was fitted to it


def counts(rows):
    """{verdict: how many rows have it} for every verdict of VERDICTS."""
    return {w: sum(r["verdict"] == w for r in rows) for w in VERDICTS}


def judged(rows, fitted=()):
    """The rows that count as evidence: a claim the calibration was fitted to does not."""
    return [r for r in rows if r["id"] not in fitted]


def short_name(row):
    """A claim's name in the lists: its figure and its `short` (claims.yaml)."""
    return f"{row['figure']}: {row.get('short', row['claim'])}"


@dataclass
class Calibrated:
    rows: list  # across_seeds rows of the calibrated twin
    calibration: dict  # calibration.json
    fitted: list  # claim ids the calibration was fitted to: no evidence there

    def pairs(self, rows):
        """(as stated, calibrated, fitted) for each claim: its rows on both sides, and whether the
        calibration was fitted to it."""
        return [(r, c, r["id"] in self.fitted) for r, c in zip(rows, self.rows)]

    def verdict(self, row):
        """A calibrated row's verdict: FITTED where the calibration was fitted to the claim."""
        return FITTED if row["id"] in self.fitted else row["verdict"]

    def judged(self):
        """The calibrated rows that are evidence (fitted ones left out)."""
        return judged(self.rows, self.fitted)

    def counts(self):
        """The calibrated verdicts counted over the claims that are evidence."""
        return counts(self.judged())


PHENOMENA = ("at the calibrated states and as stated", "only at the calibrated states", "only as stated",
             "at neither", "not judged (qualitative, not measured or seed-dependent)")


def phenomena(rows, cal):
    """{group of PHENOMENA: [short names]}: which of the paper's phenomena the model shows where (a claim
    agrees as stated, calibrated, both; at neither where either side differs or is inconclusive); the
    claims the calibration was fitted to are left out."""
    groups = {k: [] for k in PHENOMENA}
    for r, c, fitted in cal.pairs(rows):
        if fitted:
            continue
        a, b = r["verdict"] == "agrees", c["verdict"] == "agrees"
        if a or b:
            key = PHENOMENA[0] if a and b else PHENOMENA[1] if b else PHENOMENA[2]
        elif {r["verdict"], c["verdict"]} & {"differs", "inconclusive"}:
            key = PHENOMENA[3]
        else:
            key = PHENOMENA[4]
        groups[key].append(short_name(r))
    return groups

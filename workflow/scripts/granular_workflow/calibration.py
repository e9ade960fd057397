"""The calibration's runs (docs/FIDELITY.md, "The paper where its numbers hold"): each run whose paper
number pins a state, between its own walls at the profile's size, over the solid fractions of
config.yaml `calibration.<profile>.fit.<run>`, with every seed of `seeds`.

    points(spec, bases) -> {point name: scene}; point names "calib-<run>-phi<phi>-s<seed>"

A run's calibration runs last `t_star` with the first `transient` left out of every average, except a
run fitted `length: own` (run A, whose paper number belongs to its first 5e7 collisions): that one keeps
its own end and averages over the whole run.
"""

import copy
import math
from collections import defaultdict

import numpy as np

from .formatting import short
from . import study_file

PREFIX = "calib"


class CalibrationError(ValueError):
    pass


def name(run, phi, seed):
    return f"{PREFIX}-{run}-phi{short(phi)}-s{seed}"


def run_of(point):
    """The paper run a point belongs to."""
    return point.split("-")[1]


def scene(base, phi, spec, fit, seed):
    """A point of the scan: a study-file point (study_file.point_scene) of the run at phi, over the
    calibration's length, measuring the crystal where the run's fit checks it; a run fitted
    `length: own` keeps its own run and averages from its start."""
    if fit.get("length") == "own":
        s = copy.deepcopy(base)
        s["grains"]["solid_fraction"] = phi
        s["seed"] = seed
        s["run"].pop("free_times", None)  # free times from the start, as the run's own
        s["run"].pop("trajectory", None)  # the calibration needs the stresses and free times only
        s.pop("analysis", None)
        s["name"] = name(base["name"], phi, seed)
        return s
    study = {"length": {"t_star": spec["t_star"], "transient": spec["transient"]},
             "measure": ["order"] if fit.get("order") else []}
    return study_file.point_scene(base, {"/grains/solid_fraction": phi}, study, seed, name(base["name"], phi, seed))


def needs_order(spec, run):
    """Whether a run's calibration points measure the crystal (measure-order) for the check."""
    return bool(spec["fit"][run].get("order"))


def points(spec, bases):
    """{name: scene} of every calibration run of one profile; bases: {run: scene} of the profile."""
    out = {}
    for run, fit in spec["fit"].items():
        if run not in bases:
            raise CalibrationError(f"fit.{run}: no scene for run {run} in this profile")
        for phi in fit["solid_fraction"]:
            for seed in spec["seeds"]:
                s = scene(bases[run], phi, spec, fit, seed)
                out[s["name"]] = s
    for run, source in spec.get("follow", {}).items():
        if source not in spec["fit"]:
            raise CalibrationError(f"follow.{run}: '{source}' is not a run under fit")
    return out


BRACKET = 0.01  # the widest step of phi allowed around a crossing (config grids are at most this)
FLAT = 0.03  # an interval wider than this: the observable is flat within the tolerance there

# The summary's value of each observable a claim can be fitted to or checked with.
OBSERVABLES = {
    "mean_pstar": lambda s: s["P_star"]["mean"],
    "mean_free_time": lambda s: s.get("mean_free_time"),
    "pstar_drift": lambda s: s.get("P_star_drift"),
    "crystalline_fraction": lambda s: s.get("crystalline_fraction"),
    "crystal_z_min": lambda s: s.get("crystal_z_min"),
    "crystal_z_max": lambda s: s.get("crystal_z_max"),
}


def band(claim):
    """The claim's tolerance band [lo, hi] about the paper's value (claims.py's verdict rules)."""
    p = claim["paper"]
    if claim["kind"] == "factor":
        tol = claim.get("tol", 2.0)
        return [p / tol, p * tol]
    if claim["kind"] == "value":
        tol = claim.get("tol", 0.10)
        return sorted([p * (1 - tol), p * (1 + tol)])
    if claim["kind"] == "abs":
        return [p - claim["tol"], p + claim["tol"]]
    raise CalibrationError(f"claim {claim['id']}: a '{claim['kind']}' claim pins no state")


def _finite(x):
    return x is not None and math.isfinite(x)


def scan(values):
    """{phi: [value per seed]} -> sorted phi, mean, min, max arrays (non-finite values dropped)."""
    phis, mean, lo, hi = [], [], [], []
    for phi in sorted(values):
        v = [x for x in values[phi] if _finite(x)]
        if v:
            phis.append(phi)
            mean.append(float(np.mean(v)))
            lo.append(min(v))
            hi.append(max(v))
    return np.array(phis), np.array(mean), np.array(lo), np.array(hi)


def first_crossing(phis, mean, target):
    """(phi where the mean first reaches the target, scanning up in phi; the bracket) or None."""
    for i in range(len(phis) - 1):
        a, b = mean[i] - target, mean[i + 1] - target
        if a == 0:
            return float(phis[i]), (float(phis[i]), float(phis[i]))
        if a * b < 0:
            return float(phis[i] + (phis[i + 1] - phis[i]) * a / (a - b)), (float(phis[i]), float(phis[i + 1]))
    if len(phis) and mean[-1] == target:
        return float(phis[-1]), (float(phis[-1]), float(phis[-1]))
    return None


def stretches(phis, lo, hi, tol_band, step=1e-4):
    """Every stretch [a, b] of phi where [seeds' min, max] (interpolated) overlaps the tolerance band."""
    grid = np.arange(phis[0], phis[-1] + step / 2, step)
    ok = (np.interp(grid, phis, hi) >= tol_band[0]) & (np.interp(grid, phis, lo) <= tol_band[1])
    out, start = [], None
    for i, inside in enumerate(ok):
        if inside and start is None:
            start = i
        if start is not None and (not inside or i == len(ok) - 1):
            end = i if inside else i - 1
            out.append([round(float(grid[start]), 4), round(float(grid[end]), 4)])
            start = None
    return out


def interval(phis, lo, hi, tol_band, phi0):
    """The stretch about phi0 (where the tolerance band and the seeds' spread meet), and the others."""
    all_ = stretches(phis, lo, hi, tol_band)
    for s in all_:
        if s[0] - 1e-4 <= phi0 <= s[1] + 1e-4:
            return s, [o for o in all_ if o is not s]
    return [phi0, phi0], all_


def fit_run(run, fit, claim, summaries):
    """One fitted run's record: phi, interval, the points used, notes, the checks."""
    measure = claim["measure"]
    values = defaultdict(list)
    points = []
    for s in summaries:
        v = OBSERVABLES[measure](s)
        values[s["solid_fraction"]].append(v)
        points.append({"phi": s["solid_fraction"], "seed": s["seed"], "value": v, "t_star": s["t_star"],
                       "collisions": s["collisions"], "point": s["name"]})
    phis, mean, lo, hi = scan(values)
    target = claim["paper"]
    where = f"fit.{run}.solid_fraction"
    if len(phis) < 2:
        raise CalibrationError(f"{where}: run {run} has fewer than two measured solid fractions")
    found = first_crossing(phis, mean, target)
    notes = []
    if found is None:
        if not fit.get("nearest"):
            raise CalibrationError(
                f"{where}: run {run}'s {measure} ({', '.join(f'{m:.3g}' for m in mean)} over phi "
                f"{phis[0]:g} to {phis[-1]:g}) never crosses the paper's {target:g} ({claim['id']}): widen the scan")
        # The scan cannot reach the paper's number (a packing limit): the point nearest it, in ratio.
        k = int(np.argmin(np.abs(np.log(mean / target))))
        phi, bracket = float(phis[k]), (float(phis[k]), float(phis[k]))
        notes.append(f"{measure} never reaches the paper's {target:g} over phi {phis[0]:g} to {phis[-1]:g} "
                     f"({mean[0]:.3g} to {mean[-1]:.3g}): the nearest point, phi {phi:g} ({mean[k]:.3g}), is taken")
    else:
        phi, bracket = found
    tol_band = band(claim)
    iv, others = interval(phis, lo, hi, tol_band, phi)
    if bracket[1] - bracket[0] > BRACKET + 1e-9:
        notes.append(f"the crossing's bracket {bracket[0]:g} to {bracket[1]:g} is wider than {BRACKET:g}: add points")
    if iv[1] - iv[0] > FLAT:
        notes.append(f"{measure} is within the tolerance of {claim['id']} over phi {iv[0]:g} to {iv[1]:g}: "
                     f"flat there; the first crossing from below is taken")
    for end, edge in ((iv[0], phis[0]), (iv[1], phis[-1])):
        if iv[1] > iv[0] and abs(end - edge) < 1e-9:
            notes.append(f"the interval reaches the scan's end at phi {edge:g}: it may extend beyond it")
    record = {"phi": round(phi, 4), "interval": iv, "fitted_to": [claim["id"]], "from": run,
              "reached": found is not None,
              "target": {"claim": claim["id"], "measure": measure, "paper": target, "tolerance_band": tol_band},
              "bracket": list(bracket), "notes": notes, "points": sorted(points, key=lambda p: (p["phi"], p["seed"])),
              "scan": {"phi": phis.tolist(), "mean": mean.tolist(), "min": lo.tolist(), "max": hi.tolist()}}
    record["check"] = checks(fit.get("check", []), summaries, phi)
    if measure == "mean_pstar":
        notes += steadiness(record, summaries, phi, target, tol_band)
    # Further stretches that also give the paper's number (a curve that falls back, as run E's where
    # it crystallises): reported with the checks at their middle, never chosen.
    record["other_intervals"] = [{"interval": o, "check": checks(fit.get("check", []), summaries, sum(o) / 2)}
                                 for o in others]
    for o in others:
        notes.append(f"phi {o[0]:g} to {o[1]:g} gives the paper's number too (not chosen: the first crossing is)")
    return record


def steadiness(record, summaries, phi, target, tol_band):
    """The drift of mean P* between the halves of the averaging window at phi (seeds' mean, interpolated):
    a drift above half the claim's tolerance says the calibration runs are too short for a steady mean."""
    drift = checks(["pstar_drift"], summaries, phi)["pstar_drift"]
    record["steady"] = drift
    tol = 0.5 * (tol_band[1] - tol_band[0]) / target
    if drift["value"] is None or abs(drift["value"]) <= 0.5 * tol:
        return []
    return [f"not steady: mean P* moved by {100 * drift['value']:+.1f} % from the first half of the averaging "
            f"window to the second (seeds {100 * drift['min']:+.1f} to {100 * drift['max']:+.1f} %), above "
            f"{50 * tol:.0f} %, half the claim's {100 * tol:.0f} % tolerance: longer calibration runs would move phi"]


def checks(names, summaries, phi):
    """Each secondary observable's seeds' mean, interpolated at phi (reported, not fitted)."""
    out = {}
    for obs in names:
        values = defaultdict(list)
        for s in summaries:
            values[s["solid_fraction"]].append(OBSERVABLES[obs](s))
        phis, mean, lo, hi = scan(values)
        out[obs] = {"value": float(np.interp(phi, phis, mean)) if len(phis) else None,
                    "min": float(np.interp(phi, phis, lo)) if len(phis) else None,
                    "max": float(np.interp(phi, phis, hi)) if len(phis) else None}
    return out


def calibrate(spec, claims, summaries, runs):
    """{run: record} for every run of `runs`: fitted (spec fit), followed (spec follow)."""
    by_id = {c["id"]: c for c in claims}
    per_run = defaultdict(list)
    for s in summaries:
        per_run[run_of(s["name"])].append(s)
    out = {}
    for run, fit in spec["fit"].items():
        if fit["claim"] not in by_id:
            raise CalibrationError(f"fit.{run}.claim: '{fit['claim']}' is not in claims.yaml")
        out[run] = fit_run(run, fit, by_id[fit["claim"]], per_run[run])
    for run, source in spec.get("follow", {}).items():
        s = out[source]
        out[run] = {"phi": s["phi"], "interval": s["interval"], "fitted_to": s["fitted_to"], "from": source,
                    "notes": [f"no number of its own: takes run {source}'s phi (same stated solid fraction, "
                              f"nearest grains)"], "points": []}
    missing = [r for r in runs if r not in out]
    if missing:
        raise CalibrationError(f"runs {', '.join(missing)} are neither fitted nor followed")
    return {r: out[r] for r in runs}


def fitted_claims(cal):
    """The claim ids a calibration was fitted to: they are no evidence at the calibrated state."""
    return sorted({c for rec in cal["runs"].values() for c in rec["fitted_to"]})

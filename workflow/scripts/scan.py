#!/usr/bin/env python3
"""Every claim along the scan: results/<profile>/scan.csv and windows.json (docs/WORKFLOW.md, "Every
claim along the scan"). A map of the model, not a verdict: the report's three columns stay the evidence.

    scan.py --points JSON --calibration calibration.json --scenes DIR --table scan.csv --windows windows.json \
        --details scan.json --states states.csv

JSON: the scan study's points ({point: {"dir", "run_h5", "run", "values", "seed", "reuses"}}, the rules
write it). Each claim of claims.yaml is measured at every point of its run with the report's own
measure and verdict (granular_workflow.claims). Its window is the point's: the spectra stage's window
is the steady part of the scan's length ([transient, t*] of the scene), where the paper's runs use
their own (50 < t* < 220, say): the ci profile maps the paper's windows onto its short runs the same
way. A claim that pairs two runs (D over C, E against C, G over E) pairs the points of the two at
the same phi and seed, and is not judged where the other has no point.

scan.csv, one row a claim, point and seed: claim, run, phi, seed, value, error, verdict, point.
windows.json: for each claim, the stretches [lo, hi] of its run's grid where it agrees at every seed
(empty where it agrees nowhere). scan.json: for each claim, those (`holds`), `verdicts`: {phi: the
verdict across seeds}, `P_star`: {phi: the mean P* of the claim's run there}, and the run's `stated`
and `calibrated` phi.
states.csv, one row a point and seed: its state from c(z), the crystalline fraction of the gap's
bottom, middle and top thirds (c_bottom, c_middle, c_top): fluid (no third above 0.4), a crystal at
one wall, at both walls, or across the gap (the middle third too); and its mean P*.
"""

import argparse
import csv
import json
import os
import sys
from collections import defaultdict

import numpy as np

from granular_workflow import claims, gap_profile, stage_files, studies

SOLID_FRACTION = "/grains/solid_fraction"


def across(verdicts):
    """The verdict across seeds, by the report's rule (claims.across_seeds): one word where every
    measured seed gives it, else seed-dependent."""
    measured = [v for v in verdicts if v != "n/a"]
    if not measured:
        return "n/a"
    return measured[0] if len(set(measured)) == 1 else claims.SEED_DEPENDENT


def stretches(phis, ok):
    """[lo, hi] of each run of consecutive grid points where ok holds."""
    out, start = [], None
    for i, (phi, good) in enumerate(zip(phis, ok)):
        if good and start is None:
            start = phi
        if start is not None and (not good or i == len(phis) - 1):
            out.append([start, phi if good else phis[i - 1]])
            start = None
    return out


CRYSTAL = 0.4  # a third of the gap whose grains are this crystalline (ten Wolde-Frenkel) holds a crystal
STATES = ("fluid", "crystal at one wall", "crystal at both walls", "crystal across the gap")


def state(info):
    """The point's state from c(z) in thirds of the gap (bottom, middle, top), over its steady window."""
    order = os.path.join(info["dir"], "order.h5")
    if not os.path.exists(order):
        return None, (float("nan"),) * 3
    with stage_files.open_h5(info["run_h5"]) as f, stage_files.open_h5(order) as o:
        prof = gap_profile.profile(f)
        c = gap_profile.crystal(f, o, prof["edges"], prof["window"][0])
        lz = stage_files.box(f)[2]
    if c is None:
        return None, (float("nan"),) * 3
    n = np.nan_to_num(prof["n"] * np.diff(prof["edges"]))
    thirds = []
    for lo, hi in ((0, lz / 3), (lz / 3, 2 * lz / 3), (2 * lz / 3, lz)):
        m = (prof["z"] >= lo) & (prof["z"] < hi) & np.isfinite(c)
        thirds.append(float(np.sum(c[m] * n[m]) / np.sum(n[m])) if np.sum(n[m]) > 0 else float("nan"))
    bottom, middle, top = (t > CRYSTAL for t in thirds)
    if bottom and middle and top:
        word = STATES[3]
    elif bottom and top:
        word = STATES[2]
    elif bottom or top:
        word = STATES[1] if not middle else STATES[3]
    else:
        word = STATES[0] if not middle else STATES[3]
    return word, tuple(thirds)


def mean_pstar(info):
    with stage_files.open_h5(info["run_h5"]) as f:
        sc = stage_files.scene(f)
        w = studies.summary_window(f, sc)
        t, p = stage_files.stress(f, "top")
    return float(np.mean(p[t >= w[0]])) if np.any(t >= w[0]) else float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--points", required=True)
    ap.add_argument("--calibration", required=True)
    ap.add_argument("--scenes", required=True)
    ap.add_argument("--table", required=True)
    ap.add_argument("--windows", required=True)
    ap.add_argument("--details", required=True)
    ap.add_argument("--states", required=True)
    a = ap.parse_args()
    points = json.loads(a.points)
    with open(a.calibration) as f:
        calibrated = {r: v["phi"] for r, v in json.load(f)["runs"].items()}
    at = defaultdict(dict)  # (phi, seed) -> run -> (folder, run.h5)
    for info in points.values():
        at[(info["values"][SOLID_FRACTION], info["seed"])][info["run"]] = (info["dir"], info["run_h5"])
    point_pstar = {p: mean_pstar(info) for p, info in points.items()}
    pstar = defaultdict(list)  # (run, phi) -> mean P* of each seed
    for p, info in points.items():
        pstar[(info["run"], info["values"][SOLID_FRACTION])].append(point_pstar[p])
    rows = []
    for (phi, seed), by_run in sorted(at.items()):
        data = claims.PointData(by_run)
        here = [c for c in claims.all_claims() if c["run"] in by_run]
        for r in claims.claims_table(data, here):
            rows.append({"claim": r["id"], "run": r["run"], "phi": phi, "seed": seed, "value": r["ours"],
                         "error": r["error"], "verdict": r["verdict"],
                         "point": os.path.basename(by_run[r["run"]][0])})
    windows = {}
    for c in claims.all_claims():
        mine = [r for r in rows if r["claim"] == c["id"]]
        phis = sorted({r["phi"] for r in mine})
        verdicts = {phi: across([r["verdict"] for r in mine if r["phi"] == phi]) for phi in phis}
        with open(os.path.join(a.scenes, f"{c['run']}.json")) as f:
            stated = json.load(f)["grains"]["solid_fraction"]
        windows[c["id"]] = {
            "run": c["run"], "holds": stretches(phis, [verdicts[p] == "agrees" for p in phis]),
            "verdicts": {f"{p:g}": v for p, v in verdicts.items()},
            "P_star": {f"{p:g}": float(np.nanmean(pstar[(c["run"], p)])) for p in phis},
            "paper": c.get("paper"), "short": c.get("short", c["id"]), "kind": c["kind"],
            "stated": stated, "calibrated": calibrated.get(c["run"])}
    tmp = f"{a.table}.tmp-{os.getpid()}"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["claim", "run", "phi", "seed", "value", "error", "verdict", "point"])
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) and np.isfinite(v) else "" if isinstance(v, float)
                            else v) for k, v in r.items()})
    os.replace(tmp, a.table)
    for path, data in ((a.windows, {c: w["holds"] for c, w in windows.items()}), (a.details, windows)):
        tmp = f"{path}.tmp-{os.getpid()}"
        with open(tmp, "w") as f:
            json.dump(data, f, indent=1)
        os.replace(tmp, path)
    tmp = f"{a.states}.tmp-{os.getpid()}"
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["run", "phi", "seed", "state", "c_bottom", "c_middle", "c_top", "P_star", "point"])
        for p, info in sorted(points.items()):
            word, thirds = state(info)
            w.writerow([info["run"], info["values"][SOLID_FRACTION], info["seed"], word or "",
                        *(f"{t:.4g}" for t in thirds), f"{point_pstar[p]:.6g}", p])
    os.replace(tmp, a.states)
    held = sum(bool(w["holds"]) for w in windows.values())
    print(f"scan: {len(rows)} rows; {held} of {len(windows)} claims hold somewhere on the grid", file=sys.stderr)


if __name__ == "__main__":
    main()

"""What the speed-against-accuracy sweep found (tradeoff.h5): each run's points, the cheapest point
within each accuracy, the ci points' place in the sweep, as the data of its page section."""

import json
import os

import h5py
import numpy as np

from .pages import Figure, Tradeoff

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


def cheapest(d):
    """For each target X of TARGETS, the cheapest point of the sweep that gets the mean P* within X %
    (rms over seeds): {"floor": the reference's own error in %, "rows": [(X, point)], "missed": the X no
    point reaches, "best": the most accurate point (None without any)}."""
    p, ref = d["points"], d["reference"]
    rows, missed = [], []
    cand = np.where((p["is_reference"] == 0) & np.isfinite(p["err_mean_P"]))[0]
    for x in TARGETS:
        ok = [i for i in cand if 100 * p["err_mean_P"][i] <= x]
        if not ok:
            missed.append(x)
            continue
        rows.append((x, min(ok, key=lambda k: p["cpu"][k])))
    best = min(cand, key=lambda i: p["err_mean_P"][i]) if len(cand) else None
    return {"floor": 100 * ref["mean_P_error"] / abs(ref["mean_P"]), "rows": rows, "missed": missed, "best": best}


def ci_point(run, ci_scenes):
    """(size, t*) of the ci profile's run, to find it among the sweep's points."""
    if not ci_scenes:
        return None
    path = os.path.join(ci_scenes, f"{run}.json")
    if not os.path.exists(path):
        return None
    s = json.load(open(path))
    return s["geometry"]["box"][0], s["run"]["end"].get("t_star")


def ci_index(p, cp):
    """The sweep point that is the ci run (its size and t*, not the reference), None if there is none."""
    hit = [] if cp is None else [
        i for i in range(len(p["axis"]))
        if abs(p["size"][i] - cp[0]) < 1e-9 and abs(p["t_star"][i] - cp[1]) < 1e-9 and p["is_reference"][i] == 0]
    return hit[0] if hit else None


def study(path, figdir, profile, ci_scenes=None):
    """The section's data (page.Tradeoff): each run's points, reference and finite-size comparison with
    its cheapest points, its ci point and its figure."""
    data = read(path)
    for run, d in data.items():
        d["cheapest"] = cheapest(d)
        d["ci"] = ci_index(d["points"], ci_point(run, ci_scenes))
        d["with_low_slope"] = int(np.isfinite(d["points"]["err_slope_low"]).sum())
    figs = [Figure(f"tradeoff_{run}", f"accuracy against cost of run {run}'s sweep; the line is the Pareto front.",
                   os.path.join(figdir, f"tradeoff_{run}.png")) for run in data]
    return Tradeoff(profile, data, figs)

#!/usr/bin/env python3
"""The scan's two figures (docs/WORKFLOW.md, "Every claim along the scan"):

- scan_map.png: the claims down, the solid fraction across, each cell the claim's verdict across the
  seeds at that point of its run's grid (agrees, differs, seed-dependent, inconclusive, n/a); on each
  row the run's stated phi (black triangle) and calibrated phi (open diamond);
- states.png: a row per run, its points along phi coloured by the state c(z) shows (fluid, a crystal
  at one wall, at both walls, across the gap), each labelled with its mean P* over the seeds.

    scan_figures.py --details scan.json --states states.csv --scan-map scan_map.png --states-png states.png
"""

import argparse
import csv
import json
from collections import defaultdict

import numpy as np

from granular_workflow import figure_style

import matplotlib.pyplot as plt  # noqa: E402 (figure_style chose the backend)
from matplotlib.patches import Patch, Rectangle  # noqa: E402

VERDICT_COLOURS = {"agrees": "#7fc97f", "differs": "#f0027f", "seed-dependent": "#fdc086",
                   "inconclusive": "#ffff99", "qualitative": "#beaed4", "n/a": "#e0e0e0"}
STATE_COLOURS = {"fluid": "#a6cee3", "crystal at one wall": "#ff7f00", "crystal at both walls": "#fb9a99",
                 "crystal across the gap": "#6a3d9a", "": "#e0e0e0"}


def _cells(phis):
    """Each grid point's cell [lo, hi] in phi: halfway to its neighbours (0.01 wide alone)."""
    phis = sorted(phis)
    mids = [(a + b) / 2 for a, b in zip(phis, phis[1:])]
    lo = [phis[0] - (mids[0] - phis[0] if mids else 0.005)] + mids
    hi = mids + [phis[-1] + (phis[-1] - mids[-1] if mids else 0.005)]
    return dict(zip(phis, zip(lo, hi)))


def _below(fig, ax, inches=0.55):
    """A legend's top this far under the axes (past the x label), in axes fractions."""
    return inches / (fig.get_figheight() * ax.get_position().height)


def scan_map(windows, path):
    ids = list(windows)
    fig, ax = plt.subplots(figsize=(figure_style.WIDTH * 1.25, 0.26 * len(ids) + 1.4))
    for row, cid in enumerate(ids):
        w = windows[cid]
        verdicts = {float(p): v for p, v in w["verdicts"].items()}
        for phi, (lo, hi) in _cells(verdicts).items():
            ax.add_patch(Rectangle((lo, row - 0.42), hi - lo, 0.84, color=VERDICT_COLOURS.get(verdicts[phi], "w"),
                                   ec="white", lw=0.5))
        ax.plot(w["stated"], row, "k^", ms=5)
        if w.get("calibrated") is not None:
            ax.plot(w["calibrated"], row, "D", mfc="none", mec="#1f3b99", ms=5)
    ax.set_yticks(range(len(ids)), [f"{windows[c]['short']} ({windows[c]['run']})" for c in ids], fontsize=6.5)
    ax.set_ylim(len(ids) - 0.5, -0.5)
    phis = [float(p) for w in windows.values() for p in w["verdicts"]]
    ax.set_xlim(min(phis) - 0.02, max(phis) + 0.02)
    ax.set_xlabel("solid fraction phi of the claim's run")
    handles = [Patch(color=c, label=v) for v, c in VERDICT_COLOURS.items()]
    handles += [plt.Line2D([], [], color="k", marker="^", ls="", label="stated phi"),
                plt.Line2D([], [], color="#1f3b99", marker="D", mfc="none", ls="", label="calibrated phi")]
    ax.legend(handles=handles, fontsize=6.5, ncol=4, loc="upper center", bbox_to_anchor=(0.5, -_below(fig, ax)))
    ax.set_title("Each claim along the scan: its verdict across the seeds (a map of the model, not a verdict)",
                 fontsize=9)
    figure_style.save(fig, [path])


def states(rows, path):
    rows = [r for r in rows if r["state"]]
    by = defaultdict(list)
    for r in rows:
        by[(r["run"], float(r["phi"]))].append(r)
    runs = sorted({r["run"] for r in rows if r["state"]})  # a run measured without order.h5 has no state
    fig, ax = plt.subplots(figsize=(figure_style.WIDTH * 1.25, 0.5 * len(runs) + 1.3))
    for row, run in enumerate(runs):
        phis = sorted(p for (r, p) in by if r == run)
        for phi, (lo, hi) in _cells(phis).items():
            rs = by[(run, phi)]
            words = {r["state"] for r in rs}
            word = words.pop() if len(words) == 1 else None
            colour = STATE_COLOURS.get(word, "white") if word is not None else "white"
            ax.add_patch(Rectangle((lo, row - 0.4), hi - lo, 0.8, color=colour, ec="0.3", lw=0.5,
                                   hatch=None if word is not None else "///"))
            p = np.nanmean([float(r["P_star"]) for r in rs])
            ax.text(phi, row, f"{p:.3g}", ha="center", va="center", fontsize=6.5)
    ax.set_yticks(range(len(runs)), [f"run {r}" for r in runs])
    ax.set_ylim(len(runs) - 0.5, -0.5)
    phis = [float(r["phi"]) for r in rows]
    ax.set_xlim(min(phis) - 0.02, max(phis) + 0.02)
    ax.set_xlabel("solid fraction phi")
    handles = [Patch(color=c, label=s) for s, c in STATE_COLOURS.items() if s]
    handles.append(Patch(fc="white", ec="0.3", hatch="///", label="seeds disagree"))
    ax.legend(handles=handles, fontsize=7, ncol=3, loc="upper center", bbox_to_anchor=(0.5, -_below(fig, ax)))
    ax.set_title("The state c(z) shows at each point (in each cell: the mean P* over the seeds)", fontsize=9)
    figure_style.save(fig, [path])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--details", required=True)
    ap.add_argument("--states", required=True)
    ap.add_argument("--scan-map", required=True)
    ap.add_argument("--states-png", required=True)
    a = ap.parse_args()
    with open(a.details) as f:
        windows = json.load(f)
    with open(a.states) as f:
        rows = [r for r in csv.DictReader(f)]
    scan_map(windows, a.scan_map)
    states(rows, a.states_png)


if __name__ == "__main__":
    main()

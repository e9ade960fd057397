#!/usr/bin/env python3
"""A study's figures: each plotted measure (the study file's `plot`, a column of summary.csv) against
each varied key that moves, one panel a key: every seed a dot, their mean a line, the bar their
spread (min to max). Where other keys move too (combine: cross), one line per combination of them.

    study_figures.py --study config/studies/NAME.yaml --in summary.csv --figures DIR   # DIR/<measure>.png
"""

import argparse
import csv
import json
import os
from collections import defaultdict

import yaml

from granular_workflow import figure_style, study_file

import matplotlib.pyplot as plt  # noqa: E402 (figure_style chose the backend)


def _number(x):
    try:
        return float(x)
    except (TypeError, ValueError):
        return float("nan")


def moving_keys(spec, rows):
    names = [study_file.key_name(k) for k in spec["vary"]]
    moving = [k for k in names if len({r[k] for r in rows}) > 1]
    if spec.get("combine") == "zip":
        return moving[:1]
    return moving


def panel(ax, rows, key, others, measure):
    groups = defaultdict(list)
    for r in rows:
        groups[tuple(r[o] for o in others)].append(r)
    for label, rs in groups.items():
        xs = sorted({r[key] for r in rs}, key=lambda v: (_number(v), v))
        numeric = all(v != "" and _number(v) == _number(v) for v in xs)
        pos = {v: (_number(v) if numeric else i) for i, v in enumerate(xs)}
        means, los, his = [], [], []
        for v in xs:
            ys = [_number(r.get(measure)) for r in rs if r[key] == v]
            ys = [y for y in ys if y == y]
            ax.plot([pos[v]] * len(ys), ys, ".", color="0.55", ms=4)
            means.append(sum(ys) / len(ys) if ys else float("nan"))
            los.append(min(ys) if ys else float("nan"))
            his.append(max(ys) if ys else float("nan"))
        xp = [pos[v] for v in xs]
        yerr = [[m - lo for m, lo in zip(means, los)], [hi - m for m, hi in zip(means, his)]]
        name = ", ".join(f"{o} {v}" for o, v in zip(others, label)) or None
        ax.errorbar(xp, means, yerr=yerr, marker="o", ms=5, capsize=3, lw=1.2, label=name)
        if not numeric:
            ax.set_xticks(xp, xs)
    ax.set_xlabel(key)
    ax.set_ylabel(measure)
    if others:
        ax.legend(fontsize=7)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--study", required=True)
    ap.add_argument("--in", dest="inp", required=True)
    ap.add_argument("--figures", required=True)
    a = ap.parse_args()
    with open(a.study) as f:
        spec = yaml.safe_load(f)
    with open(a.inp) as f:
        rows = list(csv.DictReader(f))
    keys = moving_keys(spec, rows) or [study_file.key_name(next(iter(spec["vary"])))]
    os.makedirs(a.figures, exist_ok=True)
    for measure in spec.get("plot", study_file.DEFAULT_PLOT):
        fig, axes = plt.subplots(1, len(keys), figsize=(figure_style.WIDTH * (0.75 + 0.55 * (len(keys) - 1)),
                                                        figure_style.HEIGHT * 0.8), squeeze=False)
        for ax, key in zip(axes[0], keys):
            panel(ax, rows, key, [k for k in keys if k != key], measure)
        if measure not in rows[0]:
            axes[0][0].text(0.5, 0.5, f"{measure}: not in summary.csv", transform=axes[0][0].transAxes, ha="center")
        fig.suptitle(f"{measure}, {len({r['seed'] for r in rows})} seeds (dots), their mean and spread", fontsize=9)
        figure_style.save(fig, [os.path.join(a.figures, f"{measure}.png")])
    print(json.dumps({"figures": spec.get("plot", study_file.DEFAULT_PLOT), "keys": keys}))


if __name__ == "__main__":
    main()

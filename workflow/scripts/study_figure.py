#!/usr/bin/env python3
"""A study's figure of one measure (a column of summary.csv, one of the study file's `plot`) against
each varied key that moves, one panel a key: every seed a dot, their mean a line, the bar their
spread (min to max). Where other keys move too (combine: cross), one line per combination of them;
in a study of groups, one line per run.

    study_figure.py --study config/studies/NAME.yaml --in summary.csv --measure P_star --png OUT.png
"""

import argparse
import csv
from collections import defaultdict

import yaml

from granular_workflow import figure_style, study_file

import matplotlib.pyplot as plt  # noqa: E402 (figure_style chose the backend)


def moving_keys(spec, rows):
    names = [study_file.key_name(k) for k in study_file.all_vary(spec)]
    moving = [k for k in names if len({r[k] for r in rows}) > 1]
    if spec.get("combine") == "zip":
        return moving[:1]
    return moving


def panel(ax, rows, key, others, measure):
    groups = defaultdict(list)
    for r in rows:
        groups[tuple(r[o] for o in others)].append(r)
    for label, rs in groups.items():
        xs = sorted({r[key] for r in rs}, key=lambda v: (study_file.number(v), v))
        numeric = all(v != "" and study_file.number(v) == study_file.number(v) for v in xs)
        pos = {v: (study_file.number(v) if numeric else i) for i, v in enumerate(xs)}
        means, los, his = [], [], []
        for v in xs:
            ys = [study_file.number(r.get(measure)) for r in rs if r[key] == v]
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
    ap.add_argument("--measure", required=True)
    ap.add_argument("--png", required=True)
    a = ap.parse_args()
    with open(a.study) as f:
        spec = yaml.safe_load(f)
    with open(a.inp) as f:
        rows = list(csv.DictReader(f))
    keys = moving_keys(spec, rows) or [study_file.key_name(next(iter(study_file.all_vary(spec))))]
    others = ["run"] if "groups" in spec else []
    fig, axes = plt.subplots(1, len(keys), figsize=(figure_style.WIDTH * (0.75 + 0.55 * (len(keys) - 1)),
                                                    figure_style.HEIGHT * 0.8), squeeze=False)
    for ax, key in zip(axes[0], keys):
        panel(ax, rows, key, others + [k for k in keys if k != key], a.measure)
    if a.measure not in rows[0]:
        axes[0][0].text(0.5, 0.5, f"{a.measure}: not in summary.csv", transform=axes[0][0].transAxes, ha="center")
    fig.suptitle(f"{a.measure}, {len({r['seed'] for r in rows})} seeds (dots), their mean and spread", fontsize=9)
    figure_style.save(fig, [a.png])


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Speed against accuracy of one swept run: the error of each quantity against the cost of one run
(CPU s of packing and shear), one marker per point, coloured by the knob it turns; the line is the
Pareto front (no cheaper point is as accurate). Error bars: the spread over seeds. Hollow squares
on the mean P* panel: the block-averaged standard error each run claims for itself.

    tradeoff_figure.py --in tradeoff.h5 --run B --png OUT.png --pdf OUT.pdf
"""

import argparse
import sys

import matplotlib.ticker as ticker
import numpy as np

from granular_workflow import figure_style, tradeoff

plt = figure_style.plt

PANELS = [  # dataset, label, scale (100: percent)
    ("err_mean_P", "mean P*: |error| (%)", 100),
    ("ks", "PDF of P*: KS distance", 1),
    ("err_skewness", "PDF skewness: |error|", 1),
    ("err_slope_low", "low-f slope: |error|", 1),
    ("err_slope_high", "high-f slope: |error|", 1),
    ("err_mft", "mean free time: |error| (%)", 100),
]
AXES = {"grid": ("size x t*", "#1f77b4", "o"), "transient": ("transient", "#2ca02c", "^"),
        "sample": ("sample interval", "#d62728", "s"), "tc": ("tc", "#9467bd", "D")}


def tag(d, axis, i):
    """What a point turned, short: the knob's value."""
    a = axis[i]
    if a == "transient":
        return f"tr {d['transient'][i]:g}"
    if a == "sample":
        return f"dt {d['sample'][i]:g}"
    if a == "tc":
        return f"tc {d['tc'][i]:g}"
    return f"N {int(d['grains'][i])}\nt* {d['t_star'][i]:g}"


def pareto(cost, err):
    """Indices of the front, cheapest first: each more accurate than every cheaper point."""
    order = np.argsort(cost)
    best, front = np.inf, []
    for i in order:
        if np.isfinite(err[i]) and err[i] < best:
            best = err[i]
            front.append(i)
    return front


def plot(axs, d, ref, run):
    """The six panels (PANELS) on a 2 x 3 array of Axes, from one run's points `d` and reference `ref`
    (tradeoff.read)."""
    fig = axs.flat[0].figure
    axis = np.array([x.decode() if isinstance(x, bytes) else x for x in d["axis"]])
    cost = d["cpu"]
    others = d["is_reference"] == 0
    for ax, (key, label, scale) in zip(axs.flat, PANELS):
        err = d[key] * scale
        spread = d.get(key.replace("err_", "spread_"), np.full_like(err, np.nan)) * scale
        shown = others & np.isfinite(err) & (err > 0)
        for name, (lab, col, mk) in AXES.items():
            m = shown & (axis == name)
            if m.any():
                yerr = np.where(np.isfinite(spread[m]), spread[m], 0)
                ax.errorbar(cost[m], err[m], yerr=[np.minimum(yerr, 0.9 * err[m]), yerr], fmt=mk, color=col,
                            ms=5, lw=0.8, capsize=2, label=lab)
        if key == "err_mean_P":
            m = others & np.isfinite(d["block_se"])
            ax.plot(cost[m], 100 * d["block_se"][m], "s", mfc="none", mec="0.4", ms=6, label="block std. error")
        idx = np.where(shown)[0]
        if len(idx):
            front = idx[pareto(cost[idx], err[idx])]
            ax.step(cost[front], err[front], where="post", color="k", lw=0.9, alpha=0.7, label="Pareto front")
            for i in front:
                ax.annotate(tag(d, axis, i), (cost[i], err[i]), fontsize=6, xytext=(3, 3),
                            textcoords="offset points", color="0.3")
            ax.set_yscale("log")
        else:
            ax.text(0.5, 0.5, "not measured\n(run too short)", transform=ax.transAxes, ha="center", va="center",
                    color="0.4")
        ax.axvline(cost[d["is_reference"] == 1][0], color="0.6", ls="--", lw=0.8)
        ax.set_xscale("log")
        ax.xaxis.set_major_locator(ticker.LogLocator(subs=(1.0, 2.0, 5.0)))
        ax.xaxis.set_major_formatter(ticker.FuncFormatter(lambda x, _: f"{x:g}"))
        ax.xaxis.set_minor_formatter(ticker.NullFormatter())
        ax.set_xlabel("CPU s per run (packing + shear)")
        ax.set_ylabel(label)
    handles, labels = axs.flat[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(labels), fontsize=8, bbox_to_anchor=(0.5, -0.06))
    n_ref = int(d["grains"][d["is_reference"] == 1][0])
    t_ref = d["t_star"][d["is_reference"] == 1][0]
    fig.suptitle(f"Run {run}: accuracy against cost; reference (dashed) N = {n_ref}, t* = {t_ref:g}, "
                 f"mean P* = {ref['mean_P']:.3g}\nerror = root mean square over seeds of (point - reference); "
                 f"bars: spread over seeds", fontsize=10)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--in", dest="inp", required=True)
    ap.add_argument("--run", required=True)
    ap.add_argument("--png", required=True)
    ap.add_argument("--pdf", required=True)
    a = ap.parse_args()
    data = tradeoff.read(a.inp)
    if a.run not in data:
        print(f"tradeoff_figure: {a.inp}: no run '{a.run}'", file=sys.stderr)
        sys.exit(2)
    fig, axs = plt.subplots(2, 3, figsize=(11, 6.4), constrained_layout=True)
    plot(axs, data[a.run]["points"], data[a.run]["reference"], a.run)
    figure_style.save(fig, (a.png, a.pdf))


if __name__ == "__main__":
    main()

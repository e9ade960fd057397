#!/usr/bin/env python3
"""Fig 4: P* against t* of runs C (smooth), D (steel, Lun & Bent) and B (rough, e 0.84) on one
plot; inset run D over 150 <= t* <= 165: sudden drops of P* for rough particles.

Inputs: C/run.h5 D/run.h5 B/run.h5"""
import numpy as np

from granular_workflow import figure_style, stage_files


def plot(ax, *runs):
    series = []
    for f in runs:
        sc = stage_files.scene(f)
        t, p = stage_files.stress(f, "top")
        series.append((sc["name"], t, p))
        every = max(1, len(t) // 5000)
        ax.plot(t[::every], p[::every], color=figure_style.COLORS.get(sc["name"], "k"), lw=0.5,
                label=figure_style.short_label(f))
    ax.set_yscale("log")
    ax.set_xlabel("t*")
    ax.set_ylabel("P* (top wall)")
    allp = np.concatenate([p for _, _, p in series])
    ax.set_ylim(max(np.percentile(allp, 0.5) / 3, 1e-3), np.percentile(allp, 99.9) * 30)
    ax.set_xlim(min(t[0] for _, t, _ in series), max(t[-1] for _, t, _ in series))
    ax.legend(loc="upper left", frameon=False, fontsize=8)
    name, t, p = series[1]
    lo, hi, clipped = stage_files.clip_window((150, 165), t[0], t[-1])
    ins = figure_style.inset(ax, [0.50, 0.56, 0.47, 0.34])
    m = (t >= lo) & (t <= hi)
    ins.plot(t[m], p[m], color=figure_style.COLORS.get(name, "k"), lw=0.7)
    ins.text(0.02, 0.97, f"run {name}, {lo:.3g} <= t* <= {hi:.3g}", fontsize=7, transform=ins.transAxes, va="top")
    ins.tick_params(labelsize=7)
    note = None
    if clipped:
        note = f"zoom window 150-165 t* of 250 mapped onto this run's {t[0]:g}-{t[-1]:g} t* (same fractions)"
    return note


if __name__ == "__main__":
    figure_style.main(__doc__, plot, 3)

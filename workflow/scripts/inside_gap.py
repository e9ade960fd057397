#!/usr/bin/env python3
"""Inside the gap: across z, the streaming velocity u_x / U, the solid fraction, the granular
temperature about u_x(z) and the crystalline fraction (runs with order.h5), every run over its
steady window, the seeds' mean as a line and their spread shaded; the walls' planes and the reach
of their hemispheres (z < sigma / 2 from each plane) grey.

Inputs: <run>/profiles.h5 of every run (inside_gap.py --in PROFILES.h5 ... --png OUT.png --pdf OUT.pdf)"""

import h5py
import numpy as np

from granular_workflow import figure_style

PANELS = (("u_x", "u_x / U"), ("phi", "solid fraction"), ("T", "T / (sigma gamma)^2"), ("c", "crystalline fraction"))


def plot(axes, *files):
    """One panel a quantity on `axes` (four Axes sharing z); returns the note: each run's wall slip."""
    notes = []
    lz = None
    for f in files:
        a = f.attrs
        run = str(a["run"])
        lz, sigma = float(a["Lz"]), float(a["sigma"])
        z = f["z"][()]
        color = figure_style.COLORS.get(run, "k")
        for ax, (q, _) in zip(axes, PANELS):
            if f"mean/{q}" not in f:
                continue
            m, s = f[f"mean/{q}"][()], f[f"spread/{q}"][()]
            ax.plot(m, z, color=color, lw=0.9, label=run)
            if len(f["seed"]) > 1:
                ax.fill_betweenx(z, m - s, m + s, color=color, alpha=0.2, lw=0)
        slip = f"{run} {np.mean(a['slip_bottom']):.2f}/{np.mean(a['slip_top']):.2f}"
        notes.append(slip)
    for ax, (_, label) in zip(axes, PANELS):
        ax.set_xlabel(label)
        ax.set_ylim(0, lz)
        for wall in (0, lz):
            ax.axhline(wall, color="k", lw=0.8)
        ax.axhspan(0, sigma / 2, color="0.85", lw=0, zorder=-1)
        ax.axhspan(lz - sigma / 2, lz, color="0.85", lw=0, zorder=-1)
    axes[0].set_ylabel("z (box units)")
    axes[0].set_xlim(-1.05, 1.05)
    axes[0].axvline(0, color="0.6", lw=0.5, ls=":")
    axes[0].plot([-1, 1], [0, lz], color="0.5", lw=0.6, ls="--", label="no slip, linear")
    axes[3].set_xlim(-0.02, 1.02)
    axes[0].legend(loc="upper left", frameon=False, fontsize=7)
    return "wall slip (bottom/top: the part of U the first layer misses): " + ", ".join(notes)


def main(argv=None):
    a = figure_style.args(__doc__, None, argv)
    fig, axes = figure_style.figure(ncols=4, sharey=True, figsize=(11, 4.2))
    note = plot(axes, *[h5py.File(p, "r") for p in a.inputs])
    fig.subplots_adjust(wspace=0.08)
    figure_style.save(fig, (a.png, a.pdf), note)


if __name__ == "__main__":
    main()

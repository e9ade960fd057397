#!/usr/bin/env python3
"""Fig 7: g(r*) of run E (dashed; phi 0.6: an extra peak between the first and second neighbour
peaks, fewer pairs at r* = 2.8 and more at 3.5: partial crystallisation) and run C (solid, fluid-like).

Inputs: E/gr.h5 C/gr.h5"""
import numpy as np

from granular_workflow import figure_style


def plot(ax, e_gr, c_gr):
    times = []
    for f, ls, name in ((e_gr, "--", "E"), (c_gr, "-", "C")):
        r, g = f["/rdf/r_star"][()], f["/rdf/g"][()]
        ax.plot(r, g, ls, color="k" if name == "C" else figure_style.COLORS["E"], lw=1.1,
                label=figure_style.run_label(f))
        ft = f["/rdf/frame_time"][()] if "/rdf/frame_time" in f else []
        times.append(f"{name}: t* {', '.join(f'{v:g}' for v in np.unique(ft))}")
    for x in (2.8, 3.5):
        ax.axvline(x, color="0.6", ls=":", lw=0.7)
    ax.axhline(1.0, color="0.8", lw=0.6)
    ax.set_xlabel("r* = r / R")
    ax.set_ylabel("g(r*)")
    ax.set_xlim(1.5, 6.0)
    ax.set_ylim(0, None)
    ax.legend(loc="upper right", frameon=False, fontsize=8)
    return ("frames averaged (/rdf/frame_time): " + "; ".join(times)
            + " (paper: samples at t* ~ 150); dotted: r* = 2.8, 3.5")


if __name__ == "__main__":
    figure_style.main(__doc__, plot, 2)

#!/usr/bin/env python3
"""Fig 10: <dZ*^2>(tau*) (Z* = z / sigma, Eq. 9) of crystalline and non-crystalline grains of run E:
the crystal does not diffuse. Inset: a streamline (one grain's path) in the non-crystalline region.

Inputs: E/order.h5"""
import numpy as np

from granular_workflow import figure_style, stage_files


def plot(ax, f):
    g = f["/msd"]
    tau, cr, fl = g["tau_star"][()], g["crystal"][()], g["fluid"][()]
    m = tau > 0
    for y, lab, c, mk in ((fl, "non-crystalline", "tab:blue", "o"), (cr, "crystalline", "tab:red", "s")):
        ok = m & np.isfinite(y) & (y > 0)
        if ok.any():
            ax.loglog(tau[ok], y[ok], mk + "-", ms=3, color=c, lw=0.9, label=lab)
    pos = [y[(y > 0) & m & np.isfinite(y)] for y in (cr, fl)]
    pos = [v for v in pos if len(v)]
    if pos:
        ax.set_ylim(min(v.min() for v in pos) / 30, max(v.max() for v in pos) * 2)  # room below for the inset
    else:
        ax.text(0.5, 0.5, "no mean square displacement: fewer than 3 trajectory frames\n(set run.trajectory)",
                ha="center", va="center", transform=ax.transAxes, fontsize=9)
    ax.set_xlabel("tau*")
    ax.set_ylabel("<dZ*^2>")
    if pos:
        ax.legend(loc="upper left", frameon=False)
    ax.set_title("run E: mean square displacement along z")
    p = f["/path/position"][()] if "/path/position" in f else np.empty((0, 3))
    if len(p):  # no path when no grain is ever fluid
        sc = stage_files.scene(f)
        ins = figure_style.inset(ax, [0.60, 0.06, 0.37, 0.30])
        ins.plot(p[:, 0], p[:, 2], "k-", lw=0.7)
        ins.plot(p[0, 0], p[0, 2], "go", ms=3)
        ins.set_xlabel("x (unwrapped)", fontsize=7, labelpad=1)
        ins.set_ylabel("z", fontsize=7, labelpad=1)
        ins.set_ylim(0, sc["geometry"]["box"][2])
        ins.tick_params(labelsize=6)
        ins.set_title(f"grain {stage_files.attrs(f['/path']).get('grain')}", fontsize=7, pad=2)
    at = stage_files.attrs(g)
    return f"{at.get('frames')} trajectory frames; class of each grain taken at the time origin"


if __name__ == "__main__":
    figure_style.main(__doc__, plot, 1)

#!/usr/bin/env python3
"""Fig 9: centres of run E projected on the (y, z) plane, coloured by crystallinity
(ten Wolde-Frenkel), with the paper's crystal top and thin layer (claims.yaml, crystal_top_E); at the
left edge the extent in z of the paper's crystal (black) and of our largest one (red).

Inputs: E/order.h5"""
import numpy as np

from granular_workflow import claims, figure_style, stage_files


def plot(ax, f):
    x = f["/projection/position"][()]
    cr = f["/projection/crystalline"][()].astype(bool)
    pa = stage_files.attrs(f["/projection"])
    sc = stage_files.scene(f)
    Ly, Lz = sc["geometry"]["box"][1], sc["geometry"]["box"][2]
    ax.scatter(x[~cr, 1], x[~cr, 2], s=4, c="0.6", lw=0, label=f"non-crystalline ({(~cr).sum()})")
    ax.scatter(x[cr, 1], x[cr, 2], s=6, c="tab:red", lw=0, label=f"crystalline ({cr.sum()})")
    zmin, zmax = f["/order/frames/z_min"][()], f["/order/frames/z_max"][()]
    ours = None
    if len(zmax) and np.isfinite(zmax[-1]):
        ours = (zmin[-1], zmax[-1])
        ax.axhspan(*ours, color="tab:red", alpha=0.08, lw=0, label="largest crystal's z range")
    top = claims.value("crystal_top_E")
    bottom = claims.value("crystal_bottom_E")
    layer = claims.claim("crystal_top_E")["layer"]  # drawn, not measured
    for z in (top, *layer):
        ax.axhline(z, color="k", ls=":", lw=0.6)
    # The crystal's extent in z, ours beside the paper's: two bars at the left edge.
    ax.plot([0.01 * Ly] * 2, [bottom, top], color="k", lw=3, solid_capstyle="butt", label="paper's crystal z")
    if ours:
        ax.plot([0.03 * Ly] * 2, ours, color="tab:red", lw=3, solid_capstyle="butt", label="ours")
    ax.text(1.01, top / Lz, f"paper: crystal\ntop {top:g}", transform=ax.transAxes, fontsize=7, va="center")
    ax.text(1.01, np.mean(layer) / Lz, f"layer {layer[0]:g}-{layer[1]:g}", transform=ax.transAxes, fontsize=7,
            va="bottom")
    ax.set_xlim(0, Ly)
    ax.set_ylim(0, Lz)
    ax.set_aspect("equal")
    ax.set_xlabel("y")
    ax.set_ylabel("z")
    t = pa.get("time")
    ax.set_title(f"run E, centres on (y, z) at t* = {t:g}" if t is not None else "run E")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=3, frameon=False, fontsize=8)
    frac = f["/order/frames/crystalline_fraction"][()]
    extent = (f"largest crystal at z {ours[0]:.3g} to {ours[1]:.3g} (paper {bottom:g} to {top:g}); " if ours
              else "no crystal; ")
    return extent + f"crystalline fraction per analysed frame: {', '.join(f'{v:.2f}' for v in frac)}"


if __name__ == "__main__":
    figure_style.main(__doc__, plot, 1, figsize=(6.4, 4.4))

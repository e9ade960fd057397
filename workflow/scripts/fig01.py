#!/usr/bin/env python3
"""Fig 1: g(r*) (r* = r/R) of run A (phi 0.6, e 0.84, rough) after its collisions; inset the
centres projected on the (y, z) plane. Paper (claims.yaml mft_A): barely shearable.

Inputs: A/gr.h5 A/run.h5"""
from granular_workflow import claims, figure_style, stage_files


def plot(ax, gr, run):
    r, g = gr["/rdf/r_star"][()], gr["/rdf/g"][()]
    ax.plot(r, g, "k-", lw=1.0)
    ax.axhline(1.0, color="0.6", ls=":", lw=0.7)
    ax.set_xlabel("r* = r / R")
    ax.set_ylabel("g(r*)")
    ax.set_xlim(0, r[-1])
    ax.set_ylim(0, None)
    mft = stage_files.mean_free_time(run)
    col = stage_files.collisions(run)
    ax.set_title(figure_style.run_label(run))
    ax.text(0.30, 0.92, f"mean free time {mft:.2g} s (paper: about {claims.value('mft_A'):.2g} s)\n"
            f"{int(col['total']):.3g} collisions", transform=ax.transAxes, fontsize=8, va="top")
    ins = figure_style.inset(ax, [0.55, 0.30, 0.42, 0.42])
    x = gr["/projection/position"][()]
    L = stage_files.box(run)
    ins.scatter(x[:, 1], x[:, 2], s=1.5, c="k", lw=0)
    ins.set_xlim(0, L[1])
    ins.set_ylim(0, L[2])
    ins.set_aspect("equal")
    ins.set_xlabel("y", fontsize=8, labelpad=1)
    ins.set_ylabel("z", fontsize=8, labelpad=1)
    ins.tick_params(labelsize=7)
    t_end = col.get("end_time_seconds")
    return f"g(r*) over the frames of analysis.gr.window; projection: the last frame (t = {t_end:.3g} s)"


if __name__ == "__main__":
    figure_style.main(__doc__, plot, 2)

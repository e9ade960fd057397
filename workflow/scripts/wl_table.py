#!/usr/bin/env python3
"""The W_l table: W_l-hat (Eq. 7, Wigner 3j, q_lm averaged over the bonds to the 12 nearest
neighbours) of the crystal region of run E, beside the paper's (claims.yaml W4_E .. W10_E) and the
ideal fcc, hcp and icosahedral values. Writes PNG, PDF and a CSV beside them.

Inputs: E/order.h5"""
import csv
import os

import numpy as np

from granular_workflow import claims, figure_style, stage_files

PAPER = {l: claims.value(f"W{l}_E") for l in (4, 6, 8, 10)}
# Ideal 12-neighbour shells (docs/REFERENCES.md, "12-neighbour shells"; all four recomputed with sympy 3j).
FCC = {4: -0.159317, 6: -0.013161, 8: 0.058455, 10: -0.090130}
HCP = {4: 0.134097, 6: -0.012442, 8: 0.051259, 10: -0.079851}
ICO = {4: float("nan"), 6: -0.169754, 8: float("nan"), 10: -0.093968}


def rows(f):
    """(l, ours, error over frames, paper, fcc, hcp) for each l of an order.h5."""
    ls = [int(v) for v in f["/order/l"][()]]
    W = f["/order/W_hat"][()]
    per = f["/order/frames/crystal/W_hat"][()]
    out = []
    for k, l in enumerate(ls):
        col = per[:, k] if per.ndim == 2 else per
        col = col[np.isfinite(col)]
        err = float(np.std(col, ddof=1) / np.sqrt(len(col))) if len(col) > 1 else float("nan")
        out.append((l, float(W[k]), err, PAPER.get(l, float("nan")), FCC.get(l, float("nan")),
                    HCP.get(l, float("nan"))))
    return out


def write_csv(path, table):
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["l", "W_hat_ours", "error_frames", "W_hat_paper", "W_hat_fcc", "W_hat_hcp"])
        for r in table:
            w.writerow([r[0]] + [f"{v:.6g}" for v in r[1:]])


def plot(ax, f):
    ax.axis("off")
    cells = [[f"W{r[0]}", f"{r[1]:.4f} +- {r[2]:.4f}", f"{r[3]:.3f}", f"{r[4]:.4f}", f"{r[5]:.4f}"] for r in rows(f)]
    t = ax.table(cellText=cells, colLabels=["l", "run E crystal (ours)", "paper", "fcc", "hcp"],
                 loc="center", cellLoc="center")
    t.scale(1, 1.5)
    bonds = stage_files.attrs(f["/order"]).get("bonds")
    ax.set_title(f"W_l-hat of the crystal region of run E ({bonds} bonds)")
    return "error: standard error over analysed frames; fcc/hcp: ideal 12-neighbour shells"


def main(argv=None):
    a = figure_style.args(__doc__, 1, argv)
    f = stage_files.open_h5(a.inputs[0])
    write_csv(os.path.splitext(a.png)[0] + ".csv", rows(f))
    fig, ax = figure_style.figure(figsize=(6.4, 2.2))
    figure_style.save(fig, (a.png, a.pdf), plot(ax, f))


if __name__ == "__main__":
    main()

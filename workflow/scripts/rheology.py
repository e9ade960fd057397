#!/usr/bin/env python3
"""Rheology in today's terms: the effective friction mu = tau / P and the bulk solid fraction against
the inertial number I = gamma_dot d / sqrt(P / rho_p) (bulk shear rate), every run and study point
of rheology.csv; between walls filled, Lees-Edwards open, one marker a collision law. References:
the mu(I) law of Jop, Forterre & Pouliquen (2006, glass beads) and the frictionless 3D values of
Peyneau & Roux (2008); the fit of the same law to our points describes this model, it is no evidence.

Inputs: rheology.csv (rheology.py --in RHEOLOGY.csv --png OUT.png --pdf OUT.pdf)"""

import math

import numpy as np

from granular_workflow import figure_style, rheology_table

# Jop, Forterre & Pouliquen, Nature 441, 727 (2006): mu(I) = mu_s + (mu_2 - mu_s) / (I_0 / I + 1).
JOP = {"mu_s": math.tan(math.radians(20.9)), "mu_2": math.tan(math.radians(32.76)), "I_0": 0.279}
# Peyneau & Roux, PRE 78, 011307 (2008): frictionless spheres in 3D simple shear, I -> 0.
FRICTIONLESS = {"mu_s": 0.10, "phi_c": 0.639}
MARKERS = ["o", "s", "^", "D", "v", "P", "X", "*"]
SOURCES = {"as stated": "tab:red", "calibrated": "tab:blue"}  # the studies: greys and greens below


def mu_of_I(I, mu_s, mu_2, I_0):
    return mu_s + (mu_2 - mu_s) / (I_0 / np.asarray(I) + 1)


def fit(rows):
    """mu_s, mu_2, I_0 of the law fitted to the points with a finite mu and I, or None."""
    from scipy.optimize import curve_fit

    I = np.array([r["I"] for r in rows])
    mu = np.array([r["mu"] for r in rows])
    ok = np.isfinite(I) & np.isfinite(mu) & (I > 0)
    if ok.sum() < 4:
        return None
    try:
        p, _ = curve_fit(mu_of_I, I[ok], mu[ok], p0=(0.1, 0.6, 0.3), bounds=([0, 0, 1e-4], [2, 5, 100]))
    except (RuntimeError, ValueError):
        return None
    return dict(zip(("mu_s", "mu_2", "I_0"), p))


def plot(axes, rows):
    ax_mu, ax_phi = axes
    laws = sorted({r["law"] for r in rows})
    others = sorted({r["source"] for r in rows} - set(SOURCES))
    palette = dict(SOURCES, **{s: c for s, c in zip(others, ["0.45", "tab:green", "tab:olive", "0.7", "tab:cyan"])})
    for r in rows:
        if not (np.isfinite(r["I"]) and r["I"] > 0):
            continue
        style_kw = dict(marker=MARKERS[laws.index(r["law"]) % len(MARKERS)], ms=5, ls="none", alpha=0.85,
                        color=palette[r["source"]])
        if r["kind"] == "lees-edwards":
            style_kw.update(mfc="none")
        ax_mu.plot(r["I"], r["mu"], **style_kw)
        ax_phi.plot(r["I"], r["phi_bulk"], **style_kw)
    finite = [r["I"] for r in rows if np.isfinite(r["I"]) and r["I"] > 0]
    lo, hi = (min(finite) / 2, max(finite) * 2) if finite else (1e-3, 10)
    I = np.logspace(math.log10(lo), math.log10(hi), 200)
    ax_mu.plot(I, mu_of_I(I, **JOP), "k-", lw=1, label="Jop et al. 2006 (glass beads)")
    ax_mu.axhline(FRICTIONLESS["mu_s"], color="k", ls=":", lw=0.8, label="frictionless, I -> 0 (Peyneau & Roux 2008)")
    ax_phi.axhline(FRICTIONLESS["phi_c"], color="k", ls=":", lw=0.8, label="frictionless phi_c (Peyneau & Roux 2008)")
    ours = fit(rows)
    if ours:
        ax_mu.plot(I, mu_of_I(I, **ours), color="tab:purple", ls="--", lw=1,
                   label="this model, fitted: mu_s {mu_s:.2f}, mu_2 {mu_2:.2f}, I_0 {I_0:.2g}".format(**ours))
    for ax in axes:
        ax.set_xscale("log")
        ax.set_xlabel("I (bulk shear rate)")
    ax_mu.set_ylabel("mu = tau / P")
    ax_phi.set_ylabel("solid fraction of the bulk")
    # The legend: sources by colour, laws by marker, then the reference lines.
    for s, c in palette.items():
        ax_phi.plot([], [], "s", color=c, label=s)
    for k, law in enumerate(laws):
        ax_phi.plot([], [], MARKERS[k % len(MARKERS)], color="0.3", label=law)
    ax_phi.plot([], [], "o", mfc="none", color="0.3", label="open: Lees-Edwards")
    ax_mu.legend(loc="upper left", frameon=False, fontsize=7)
    ax_phi.legend(loc="lower left", frameon=False, fontsize=7)
    n_wall = sum(r["kind"] == "couette" for r in rows)
    return (f"{n_wall} points between walls, {len(rows) - n_wall} under Lees-Edwards (rheology.csv); "
            "the dashed fit describes this model's points and is not evidence")


def main(argv=None):
    a = figure_style.args(__doc__, 1, argv)
    fig, axes = figure_style.figure(ncols=2, figsize=(11, 4.4))
    note = plot(axes, rheology_table.read(a.inputs[0]))
    figure_style.save(fig, (a.png, a.pdf), note)


if __name__ == "__main__":
    main()

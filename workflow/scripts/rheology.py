#!/usr/bin/env python3
"""Rheology in today's terms: the effective friction mu = tau / P and the bulk solid fraction against
the inertial number I = gamma_dot d / sqrt(P / rho_p) (bulk shear rate), every run and study point
of rheology.csv; between walls filled, Lees-Edwards open, one marker a collision law. References:
the mu(I) law of Jop, Forterre & Pouliquen (2006, glass beads) and the frictionless 3D values of
Peyneau & Roux (2008); the same law fitted to each collision law's points (over its own range of I,
a straight line where they show no plateau) describes this model, it is no evidence.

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


BOUNDS = ([0, 0, 1e-4], [2, 5, 100])  # mu_s, mu_2, I_0
FIT_LEAST = 8  # points a collision law needs for a fit of its own


def fittable(rows):
    """The points a fit can use: a finite mu and I > 0."""
    return [r for r in rows if np.isfinite(r["I"]) and r["I"] > 0 and np.isfinite(r["mu"])]


def fit(rows):
    """The law fitted to the fittable points: {mu_s, mu_2, I_0}; or, where the points do not saturate
    (a parameter ends at its bound: over I << I_0 the law is mu_s + (mu_2 - mu_s) I / I_0, and only
    that slope is resolved), the straight line {mu_s, slope}; None with fewer than FIT_LEAST points."""
    from scipy.optimize import curve_fit

    rows = fittable(rows)
    if len(rows) < FIT_LEAST:
        return None
    I = np.array([r["I"] for r in rows])
    mu = np.array([r["mu"] for r in rows])
    try:
        p, _ = curve_fit(mu_of_I, I, mu, p0=(0.1, 0.6, 0.3), bounds=BOUNDS)
    except (RuntimeError, ValueError):
        p = None
    lo, hi = np.array(BOUNDS[0]), np.array(BOUNDS[1])
    if p is not None and np.all((p - lo) > 1e-3 * (hi - lo)) and np.all((hi - p) > 1e-3 * (hi - lo)):
        return dict(zip(("mu_s", "mu_2", "I_0"), p))
    slope, mu_s = np.polyfit(I, mu, 1)
    return {"mu_s": float(mu_s), "slope": float(slope)}


def fit_curve(I, law):
    return mu_of_I(I, **law) if "I_0" in law else law["mu_s"] + law["slope"] * np.asarray(I)


def fit_label(name, law, I_max):
    if "I_0" in law:
        return "{}: mu_s {mu_s:.2f}, mu_2 {mu_2:.2f}, I_0 {I_0:.2g}".format(name, **law)
    return f"{name}: {law['mu_s']:.2f} + {law['slope']:.2f} I (no plateau up to I {I_max:.2g})"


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
    # One fit a collision law with enough points (a frictional law's mu(I) is not a frictionless one's).
    for k, law in enumerate(laws):
        mine = fittable([r for r in rows if r["law"] == law])
        ours = fit(mine)
        if ours:
            lo, hi = min(r["I"] for r in mine), max(r["I"] for r in mine)
            I_law = np.logspace(math.log10(lo), math.log10(hi), 100)
            ax_mu.plot(I_law, fit_curve(I_law, ours), color="tab:purple", lw=1,
                       ls=["--", "-.", ":", (0, (5, 1, 1, 1, 1, 1))][k % 4],
                       label=fit_label(f"fit, {law}", ours, hi))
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
            "the purple fits describe this model's points, one a collision law, and are not evidence")


def main(argv=None):
    a = figure_style.args(__doc__, 1, argv)
    fig, axes = figure_style.figure(ncols=2, figsize=(11, 4.4))
    note = plot(axes, rheology_table.read(a.inputs[0]))
    figure_style.save(fig, (a.png, a.pdf), note)


if __name__ == "__main__":
    main()

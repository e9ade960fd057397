#!/usr/bin/env python3
"""The fidelity study's figures and table (docs/FIDELITY.md).

    fidelity_figures.py fidelity.json --figures DIR --table fidelity.md

Each figure is a function of the study's data (fidelity.json) and its Axes (an array of them);
FIGURES names them and their figure size. The table is fidelity_report.markdown.

fidelity_theory: smooth spheres in Lees-Edwards shear against kinetic theory
(Lun et al. 1984; Garzo & Dufty 1999, Carnahan-Starling contact value) and a
peer code. fidelity_scan: the paper's runs B, C, E between walls and in
Lees-Edwards over the solid fraction, the paper's values drawn across.
"""

import argparse
import os

import numpy as np

from granular_workflow import fidelity_report, figure_style, kinetic_theory as kt, stage_files

MARK = {"couette": "o", "lees-edwards": "s"}


def plot_theory(axes, data):
    """Smooth spheres in Lees-Edwards shear against kinetic theory and a peer: 2 x 2 axes."""
    pts = [p for p in data["points"] if p["name"].startswith("theory-")]
    panels = [("p", "p_star", r"$p\,/\,\rho_p\sigma^2\gamma^2$", True),
              ("ratio", "stress_ratio", r"$-P_{zx}/p$", False),
              ("T_star", "T_star", r"$T\,/\,(\sigma\gamma)^2$", True),
              ("gamma_tau", "gamma_tau", r"$\gamma\tau$ (mean free time)", True)]
    phis = np.linspace(0.02, 0.62, 120)
    for e, color in ((0.93, "tab:purple"), (0.84, "tab:blue")):
        mine = sorted((p for p in pts if p["collision"]["restitution"] == e), key=lambda p: p["solid_fraction"])
        peer = sorted((q for q in data.get("peer", []) if abs(q["e"] - e) < 1e-9), key=lambda q: q["phi"])
        for ax, (key, tkey, label, log) in zip(axes.flat, panels):
            for name, ls in (("lsjc", "-"), ("garzo-dufty", "--")):
                r = kt.simple_shear(phis, e, theory=name)
                ax.plot(phis, r[tkey], ls, color=color, lw=0.9, alpha=0.7,
                        label=f"{'LSJC 1984' if name == 'lsjc' else 'Garzo-Dufty 1999'}, e = {e}")
            x = [p["solid_fraction"] for p in mine]
            if key == "ratio":
                y = [-p["P_zx"]["mean"] / p["p"]["mean"] for p in mine]
                err = [0.0] * len(y)
            else:
                y, err = zip(*[fidelity_report.value(p, key) for p in mine]) if mine else ([], [])
            ax.errorbar(x, y, yerr=err, fmt="o", color=color, ms=4, label=f"ours (Lees-Edwards), e = {e}")
            if peer:
                qk = {"p": "p_star", "ratio": "stress_ratio", "T_star": "T_star", "gamma_tau": "gamma_tau"}[key]
                qs = [q for q in peer if q.get(qk) is not None]
                ax.plot([q["phi"] for q in qs], [q[qk] for q in qs], "s", mfc="none", color=color, ms=7,
                        label=f"DynamO, e = {e}")
            ax.set_ylabel(label)
            if log:
                ax.set_yscale("log")
    for ax in axes[1]:
        ax.set_xlabel(r"solid fraction $\phi$")
    axes[0, 0].legend(fontsize=7, ncol=1, loc="upper left")
    axes[0, 0].figure.suptitle("Homogeneous simple shear of smooth inelastic spheres: ours, kinetic theory, a peer",
                               fontsize=11)


def _paper_label(ax, y, text, color):
    """A paper value's label at the left edge of the axes (x in axes units), whatever the scan's range."""
    ax.text(0.02, y, text, color=color, fontsize=8, transform=ax.get_yaxis_transform())


def plot_scan(axes, data):
    """The paper's runs over the solid fraction, between walls and in Lees-Edwards: 2 x 2 axes."""
    pts = [p for p in data["points"] if p["name"].split("-")[0] in ("le", "couette")]
    paper = data["paper"]
    ax_p, ax_t, ax_T, ax_c = axes.flat
    for run in ("B", "C", "E"):
        color = figure_style.COLORS[run]
        for kind in ("couette", "lees-edwards"):
            both = sorted((p for p in pts if fidelity_report.run_of(p) == run and p["kind"] == kind),
                          key=lambda p: p["solid_fraction"])
            # A run its collision budget ended early shows its start-up only: drawn apart, not joined.
            cut = [p for p in both if p.get("note")]
            sel = [p for p in both if not p.get("note")]
            for p in cut:
                stress = fidelity_report.value(p, "P_star" if kind == "couette" else "P_zz")[0]
                ax_p.plot(p["solid_fraction"], stress, "x", color=color, ms=7)
                ax_t.plot(p["solid_fraction"], p["gamma_tau"], "x", color=color, ms=7)
            if not sel:
                continue
            x = [p["solid_fraction"] for p in sel]
            label = (f"{run}, between walls" if kind == "couette"
                     else f"{'C and E' if run == 'E' else run}'s grains, Lees-Edwards")
            fill = color if kind == "couette" else "none"
            stress = [fidelity_report.value(p, "P_star" if kind == "couette" else "P_zz") for p in sel]
            ax_p.errorbar(x, [s[0] for s in stress], yerr=[s[1] for s in stress], fmt=MARK[kind] + "-",
                          color=color, mfc=fill, ms=5, lw=0.8, label=label)
            ax_t.plot(x, [p["gamma_tau"] for p in sel], MARK[kind] + "-", color=color, mfc=fill, ms=5, lw=0.8)
            ax_T.plot(x, [fidelity_report.value(p, "T_star")[0] for p in sel], MARK[kind] + "-", color=color,
                      mfc=fill, ms=5, lw=0.8)
            if kind == "couette":
                ax_c.plot(x, [p.get("crystalline_fraction", np.nan) for p in sel], "o-", color=color, ms=5, lw=0.8,
                          label=run)
    shear_rate = fidelity_report.SHEAR_RATE  # the paper's free time as gamma tau
    for run, vals in paper.items():
        if run not in ("B", "C", "E"):
            continue
        color = figure_style.COLORS[run]
        if "P_star" in vals:
            ax_p.axhline(vals["P_star"], color=color, ls=":", lw=1.2)
            _paper_label(ax_p, vals["P_star"] * 1.08, f"paper {run}: P* = {vals['P_star']}", color)
        if "mean_free_time" in vals:
            g = vals["mean_free_time"] * shear_rate
            ax_t.axhline(g, color=color, ls=":", lw=1.2)
            _paper_label(ax_t, g * 1.08, f"paper {run}: {vals['mean_free_time']:g} s", color)
    ax_c.axhline(0.0, color=figure_style.COLORS["C"], ls=":", lw=1.2)
    _paper_label(ax_c, 0.03, "paper C: fluid", figure_style.COLORS["C"])
    ax_p.set_ylabel(r"normal stress $P^* = P_{zz}/\rho_p\sigma^2\gamma^2$")
    ax_t.set_ylabel(r"$\gamma\tau$ (mean free time, every collision)")
    ax_T.set_ylabel(r"$T/(\sigma\gamma)^2$")
    ax_c.set_ylabel("crystalline fraction (between walls)")
    for ax in (ax_p, ax_t, ax_T):
        ax.set_yscale("log")
    for ax in axes[1]:
        ax.set_xlabel(r"solid fraction $\phi$ (grains' volume over the cell's)")
    ax_p.plot([], [], "x", color="0.3", label="cut by its collision budget: start-up only")
    ax_p.legend(fontsize=7, loc="upper left")
    ax_c.set_ylim(-0.05, 1.05)
    ax_c.set_xlim(ax_p.get_xlim())
    ax_p.figure.suptitle("The paper's runs over the solid fraction (filled: between walls; open: Lees-Edwards)",
                         fontsize=11)


def plot_collisions(axes, data):
    """Run B's grains (any run's where B was not run): impulses and free times, every collision against the
    repeats (the pair met among a grain's last four collisions): 1 x 2 axes."""
    pts = [p for p in data["points"] if p.get("histograms") and p["name"].split("-")[0] in ("le", "couette")]
    if any(fidelity_report.run_of(p) == "B" for p in pts):  # the paper gives B's free times: B's alone where there
        pts = [p for p in pts if fidelity_report.run_of(p) == "B"]
    # The loosest and the stated solid fraction, where both are there: two states, two geometries.
    phis = sorted({p["solid_fraction"] for p in pts})
    keep = {phis[0], 0.565} if 0.565 in phis else set(phis[:1] + phis[-1:])
    pts = [p for p in pts if p["solid_fraction"] in keep and not p.get("note")]
    ax_i, ax_f = axes
    colors = {}
    for k, p in enumerate(sorted(pts, key=lambda p: (p["kind"], p["solid_fraction"]))):
        h = p["histograms"]
        e = np.array(h["edges"])
        mid = np.sqrt(e[:-1] * e[1:])
        color = colors.setdefault(p["name"], f"C{k}")
        where = "between walls" if p["kind"] == "couette" else "Lees-Edwards"
        label = f"{where}, phi {p['solid_fraction']:g}"
        imp, rep = np.array(h["impulse_counts"]), np.array(h["impulse_repeat_counts"])
        width = np.diff(np.log10(e))
        x = mid / h["sigma_gamma"]
        ax_i.loglog(x, imp / max(imp.sum(), 1) / width, "-", color=color, label=label)
        if rep.sum():
            ax_i.loglog(x, rep / max(imp.sum(), 1) / width, ":", color=color)
        free, frep = np.array(h["free_counts"]), np.array(h["free_repeat_counts"])
        gamma = h["sigma_gamma"] / p["sigma"] if p.get("sigma") else None
        for counts, ls, what in ((free, "-", "every collision"), (free - frep, "--", "without repeats")):
            if counts.sum() <= 0:
                continue
            surv = stage_files.survival(counts)
            t = e * (gamma if gamma else 1.0)
            ok = surv > 0
            ax_f.semilogx(t[ok], surv[ok], ls, color=color,
                          label=f"{label}: {what} ({100 * p.get('repeat_share', 0):.0f} % repeats)"
                          if ls == "-" else None)
    ax_i.set_xlabel(r"impulse $|\Delta p| / m\sigma\gamma$")
    ax_i.set_ylabel("collisions per decade (fraction); dotted: repeats")
    ax_i.set_ylim(1e-6, None)
    ax_i.set_xlim(1e-5, 1e2)
    ax_f.set_xlim(1e-7, 10)
    ax_f.set_xlabel(r"free time $\gamma t$" if pts and pts[0].get("sigma") else "free time (s)")
    ax_f.set_ylabel("P(free time > t); dashed: without repeats")
    ax_i.legend(fontsize=7, loc="lower left")
    ax_f.legend(fontsize=6, loc="lower left")
    runs = sorted({fidelity_report.run_of(p) for p in pts})
    ax_i.figure.suptitle(f"Run {', '.join(runs)}'s collisions: how hard, how often, how many are repeats",
                         fontsize=11)


# name -> (figure function, its subplots); the names are fidelity_report.CAPTIONS'.
FIGURES = {
    "fidelity_theory": (plot_theory, dict(nrows=2, ncols=2, figsize=(9.5, 7.0))),
    "fidelity_scan": (plot_scan, dict(nrows=2, ncols=2, figsize=(9.5, 7.0))),
    "fidelity_collisions": (plot_collisions, dict(ncols=2, figsize=(10.5, 4.4))),
}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("data")
    ap.add_argument("--figures", required=True)
    ap.add_argument("--table", required=True)
    a = ap.parse_args()
    data = fidelity_report.load(a.data)
    for name, (draw, layout) in FIGURES.items():
        fig, axes = figure_style.figure(**layout)
        draw(axes, data)
        fig.tight_layout()
        figure_style.save(fig, [os.path.join(a.figures, f"{name}.{x}") for x in ("png", "pdf")])
    with open(a.table, "w") as f:
        f.write(fidelity_report.markdown(data))


if __name__ == "__main__":
    main()

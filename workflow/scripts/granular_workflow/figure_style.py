"""Shared look of every figure, and the command line every figure script takes.

    figNN.py --in FILE [FILE ...] --png OUT.png --pdf OUT.pdf

Files are given in the order of FIGURES in figure_list.py. Each script is a function
of its data and an Axes, plot(ax, *files) -> a note for the bottom of the figure or None, which a
notebook, a test or the report may call; main(doc, plot, n_in) is the command line around it.
"""

import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 (after the backend is chosen)
import numpy as np  # noqa: E402

from . import stage_files  # noqa: E402

WIDTH, HEIGHT = 6.4, 4.4
COLORS = {"A": "#444444", "B": "#1f77b4", "C": "#d62728", "D": "#2ca02c", "E": "#9467bd", "F": "#8c564b",
          "G": "#e377c2"}

plt.rcParams.update(
    {
        "figure.figsize": (WIDTH, HEIGHT),
        "figure.dpi": 100,
        "savefig.dpi": 150,
        "font.size": 10,
        "axes.labelsize": 11,
        "axes.titlesize": 11,
        "legend.fontsize": 9,
        "xtick.direction": "in",
        "ytick.direction": "in",
        "xtick.top": True,
        "ytick.right": True,
        "axes.grid": False,
        "lines.linewidth": 1.0,
        "pdf.fonttype": 42,
    }
)


def args(doc, n_in=None, argv=None):
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--in", dest="inputs", nargs="+", required=True)
    ap.add_argument("--png", required=True)
    ap.add_argument("--pdf", required=True)
    a = ap.parse_args(argv)
    if n_in is not None and len(a.inputs) != n_in:
        ap.error(f"expected {n_in} input files, got {len(a.inputs)}")
    return a


def figure(**kw):
    return plt.subplots(**kw)


def save(fig, paths, note=None):
    """Save the figure to each of `paths` (PNG, PDF); `note` (e.g. windows clipped on a reduced run)
    goes bottom-left."""
    renderer = fig.canvas.get_renderer()
    if note:
        # Below everything drawn (tick labels, x label, a legend under the axes), never over it:
        # hang the note under the tight box of what is already there.
        bottom = fig.get_tightbbox(renderer).y0 / fig.get_figheight()
        fig.text(0.01, bottom - 0.01, note, fontsize=7, color="0.4", ha="left", va="top")
    # The tight box once, for both files (bbox_inches="tight" would draw the figure again for each).
    box = fig.get_tightbbox(renderer).padded(plt.rcParams["savefig.pad_inches"])
    for path in paths:
        os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
        fig.savefig(path, bbox_inches=box)
    plt.close(fig)


def main(doc, plot, n_in, argv=None, **figure_kw):
    """The command line of a figure script: open its --in files (HDF5), plot them on one Axes, save."""
    a = args(doc, n_in, argv)
    fig, ax = figure(**figure_kw)
    note = plot(ax, *[stage_files.open_h5(p) for p in a.inputs])
    save(fig, (a.png, a.pdf), note)


def run_label(f):
    """'run E (1074 grains, phi 0.6, e 0.93, smooth)' from a file's recorded scene."""
    sc = stage_files.scene(f)
    c = sc.get("collision", {})
    mu = c.get("friction", 0.0) or 0.0
    rough = "smooth" if mu == 0 else f"mu {mu:g}, beta0 {c.get('beta0')}"
    v0 = f", V0 {c['V0']:g}" if c.get("V0") else ""
    return (
        f"run {sc['name']} ({sc['grains']['count']} grains, phi {sc['grains']['solid_fraction']:g}, "
        f"e {c.get('restitution', 1.0):g}, {rough}{v0})"
    )


def short_label(f):
    """'C: phi 0.565, e 0.93, smooth'"""
    sc = stage_files.scene(f)
    c = sc.get("collision", {})
    mu = c.get("friction", 0.0) or 0.0
    rough = "smooth" if mu == 0 else f"mu {mu:g}"
    return f"{sc['name']}: phi {sc['grains']['solid_fraction']:g}, e {c.get('restitution', 1.0):g}, {rough}"


def inset(ax, bounds):
    """An inset axes at [x0, y0, w, h] in axes fractions."""
    return ax.inset_axes(bounds)


def pstar_series(f, wall="top"):
    t, p = stage_files.stress(f, wall)
    return t, p


def pdf_of(spec):
    g = spec["/pdf"]
    return g["P_star"][()], g["density"][()], stage_files.attrs(g)


def pstar_plot(ax, f, s, paper_window, every=1, paper_mean=None, title=None, inset_loc=None):
    """P* against t* of one run (run.h5 `f`) with the PDF over the spectra window (spectra.h5 `s`) as an
    inset; returns the figure's note.

    paper_window is the paper's inset window (for the caption); the PDF itself
    is the spectra stage's, over the scene's analysis.spectra.window."""
    x, dens, pa = pdf_of(s)
    wall = pa.get("wall", "top")
    t, p = pstar_series(f, wall)
    w = [float(v) for v in pa.get("window_t_star", [t[0], t[-1]])]
    # The paper thins Fig 6 to every 20th of ~50000 samples; a short run keeps
    # the same number of plotted points at most (all of them when fewer).
    every = max(1, min(every, len(t) // 2500))
    ax.plot(t[::every], p[::every], color=COLORS.get(stage_files.scene(f)["name"], "k"), lw=0.6)
    ax.axvspan(w[0], w[1], color="0.92", zorder=-1, lw=0)
    ax.axhline(pa["mean"], color="k", ls=":", lw=0.8, label=f"mean over window {pa['mean']:.3g}")
    if paper_mean is not None:
        ax.axhline(paper_mean, color="tab:orange", ls="--", lw=0.8, label=f"paper mean {paper_mean:g}")
    ax.set_xlabel("t*")
    ax.set_ylabel(f"P* ({wall} wall)")
    ax.set_xlim(t[0], t[-1])
    inw = (t >= w[0]) & (t <= w[1])
    top = np.percentile(p[inw] if inw.any() else p, 99.8) * 1.8
    ax.set_ylim(0, top)
    ax.set_title(title or run_label(f))
    ax.legend(loc="upper left", frameon=False)
    if p.max() > top:
        ax.text(0.01, 0.80, f"start-up transient clipped (max {p.max():.3g})", transform=ax.transAxes, fontsize=7,
                color="0.4", bbox=dict(facecolor="white", edgecolor="none", alpha=0.8, pad=1))
    ins = inset(ax, inset_loc or [0.62, 0.58, 0.35, 0.38])
    ins.plot(x, dens, "k-", lw=0.9)
    ins.axvline(pa["mean"], color="k", ls=":", lw=0.7)
    ins.set_xlabel("P*", fontsize=8, labelpad=1)
    ins.set_ylabel("PDF", fontsize=8, labelpad=1)
    ins.tick_params(labelsize=7)
    ins.text(0.97, 0.95, f"{w[0]:g} < t* < {w[1]:g}\nskewness {pa['skewness']:.2f}", fontsize=7,
             transform=ins.transAxes, ha="right", va="top")
    note = None
    if [float(paper_window[0]), float(paper_window[1])] != w:
        note = (
            f"PDF window {w[0]:g}-{w[1]:g} t* (the scene's analysis.spectra.window; "
            f"paper: {paper_window[0]:g}-{paper_window[1]:g}); shaded on the trace"
        )
    if every > 1:
        note = (note + "; " if note else "") + f"every {every}th point plotted"
    return note

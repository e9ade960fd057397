"""The paper's figures, in the report's order: name -> the files it reads, as
(run, file) pairs. The workflow builds a figure by default only when every run
it needs is configured with that measurement (common.smk); the report shows
them in this order; the tests expect exactly these. Figure and Movie: a figure
or a movie as a page shows it (its files, its caption, the calibrated twin's)."""

from dataclasses import dataclass

FIGURES = {
    "fig01": [("A", "gr.h5"), ("A", "run.h5")],
    "fig02": [("B", "run.h5")],
    "fig03": [("B", "run.h5"), ("B", "spectra.h5")],
    "fig04": [("C", "run.h5"), ("D", "run.h5"), ("B", "run.h5")],
    "fig05": [("C", "run.h5"), ("C", "spectra.h5")],
    "fig06": [("E", "run.h5"), ("E", "spectra.h5")],
    "fig07": [("E", "gr.h5"), ("C", "gr.h5")],
    "fig08a": [("E", "spectra.h5")],
    "fig08b": [("E", "spectra.h5")],
    "fig09": [("E", "order.h5")],
    "fig10": [("E", "order.h5")],
    "fig11": [("F", "run.h5"), ("F", "spectra.h5")],
    "fig12": [("G", "run.h5"), ("G", "spectra.h5")],
    "wl_table": [("E", "order.h5")],
}

# Beyond the paper (workflow/rules/gap.smk): the flow inside the gap, every run, and the rheology of
# every run and study point: name -> (the paper's figure it follows in the report, whether it is
# shown beside its calibrated twin's; the rheology's points hold the twin's runs already).
GAP_FIGURES = {"inside_gap": ("fig09", True), "rheology": ("wl_table", False)}


@dataclass
class Figure:
    name: str
    caption: str
    path: str  # a PNG; a figure whose file is missing is left out
    twin_path: str = None  # the calibrated twin's PNG, drawn beside it


@dataclass
class Movie:
    run: str
    caption: str
    path: str  # movie.mp4; a movie whose file is missing is left out
    poster: str  # its first frame, PNG
    href: str  # the movie relative to the page, for a movie too large to embed
    twin_path: str = None  # the calibrated twin's, drawn beside it
    twin_poster: str = None
    twin_href: str = None

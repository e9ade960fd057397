#!/usr/bin/env python3
"""Fig 12: P* against t* of run G (smooth, phi 0.6, e(Vn) with V0 = 0.5), inset the PDF for
70 < t* < 240: large fluctuations, closer to experiment.

Inputs: G/run.h5 G/spectra.h5"""
from granular_workflow import figure_style


def plot(ax, run, spectra):
    return figure_style.pstar_plot(ax, run, spectra, paper_window=(70, 240))


if __name__ == "__main__":
    figure_style.main(__doc__, plot, 2)

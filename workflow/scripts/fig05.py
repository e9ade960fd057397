#!/usr/bin/env python3
"""Fig 5: P* against t* of run C (smooth, phi 0.565), inset the PDF for 50 < t* < 220: symmetric about the mean.

Inputs: C/run.h5 C/spectra.h5"""
from granular_workflow import figure_style


def plot(ax, run, spectra):
    return figure_style.pstar_plot(ax, run, spectra, paper_window=(50, 220))


if __name__ == "__main__":
    figure_style.main(__doc__, plot, 2)

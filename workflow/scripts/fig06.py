#!/usr/bin/env python3
"""Fig 6: P* against t* of run E (smooth, phi 0.6), every 20th point plotted; inset the PDF
for 50 < t* < 220: marked asymmetry; the paper's mean: claims.yaml meanP_E.

Inputs: E/run.h5 E/spectra.h5"""
from granular_workflow import claims, figure_style


def plot(ax, run, spectra):
    return figure_style.pstar_plot(ax, run, spectra, paper_window=(50, 220), every=20,
                                   paper_mean=claims.value("meanP_E"))


if __name__ == "__main__":
    figure_style.main(__doc__, plot, 2)

#!/usr/bin/env python3
"""Fig 3: P* against t* of run B, inset the PDF for t* > 200 (the paper's mean: claims.yaml meanP_B).

Inputs: B/run.h5 B/spectra.h5"""
from granular_workflow import claims, figure_style


def plot(ax, run, spectra):
    return figure_style.pstar_plot(ax, run, spectra, paper_window=(200, 250), paper_mean=claims.value("meanP_B"))


if __name__ == "__main__":
    figure_style.main(__doc__, plot, 2)

#!/usr/bin/env python3
"""Fig 11: P* against t* of run F (rough, phi 0.6), inset the PDF for 20 < t* < 200: symmetric;
the paper's mean: claims.yaml meanP_F.

Inputs: F/run.h5 F/spectra.h5"""
from granular_workflow import claims, figure_style


def plot(ax, run, spectra):
    return figure_style.pstar_plot(ax, run, spectra, paper_window=(20, 200), paper_mean=claims.value("meanP_F"))


if __name__ == "__main__":
    figure_style.main(__doc__, plot, 2)

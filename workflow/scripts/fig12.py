#!/usr/bin/env python3
"""Fig 12: P* against t* of run G (smooth, phi 0.6, e(Vn) with V0 = 0.5), inset the PDF for
70 < t* < 240: large fluctuations, closer to experiment.

Inputs: G/run.h5 G/spectra.h5"""
import style

a = style.args(__doc__, 2)
style.pstar_figure(a.inputs[0], a.inputs[1], a, paper_window=(70, 240))

#!/usr/bin/env python3
"""Fig 5: P* against t* of run C (smooth, phi 0.565), inset the PDF for 50 < t* < 220: symmetric about the mean.

Inputs: C/run.h5 C/spectra.h5"""
import style

a = style.args(__doc__, 2)
style.pstar_figure(a.inputs[0], a.inputs[1], a, paper_window=(50, 220))

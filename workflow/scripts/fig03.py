#!/usr/bin/env python3
"""Fig 3: P* against t* of run B, inset the PDF for t* > 200 (paper mean P* = 0.81).

Inputs: B/run.h5 B/spectra.h5"""
import style

a = style.args(__doc__, 2)
style.pstar_figure(a.inputs[0], a.inputs[1], a, paper_window=(200, 250), paper_mean=0.81)

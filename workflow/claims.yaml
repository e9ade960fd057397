# Every number and claim PAPER.md states, and how the report measures ours
# (`short`: its name in the report's lists).
# kind:
#   value     ours +- error against the paper's number; agrees within `tol`
#             (relative, default 0.10); outside it but within 2 standard errors: inconclusive
#   abs       as value, with an absolute tolerance `tol`
#   factor    order-of-magnitude claims ("about"): agrees within a factor `tol` (default 2)
#   below     agrees when ours < threshold;  above: when ours > threshold
#   qualitative  shown with an indicator; judged by eye on the figure
- {id: mft_A, short: "mean free time about 8e-7 s (barely shearable)", figure: "Fig 1", run: A, claim: "mean free time about 8e-7 s: barely shearable", paper: 8.0e-7, unit: s, kind: factor, measure: mean_free_time}
- {id: mft_B, short: "mean free time about 0.015 s", figure: "Fig 2", run: B, claim: "mean free time about 0.015 s", paper: 0.015, unit: s, kind: factor, measure: mean_free_time}
- {id: few_short_B, short: "few free times below 1e-3 s", figure: "Fig 2", run: B, claim: "few free times below 1e-3 s (fraction; 'few' read as < 10 %)", paper: 0.10, kind: below, measure: fraction_free_below_1ms}
- {id: meanP_B, short: "mean P* = 0.81", figure: "Fig 3", run: B, claim: "mean P* = 0.81 (t* > 200)", paper: 0.81, kind: value, measure: mean_pstar}
- {id: drops_D, short: "sudden drops of P* for rough particles", figure: "Fig 4", run: D, claim: "sudden drops of P* for rough particles (D) that smooth ones (C) lack: largest one-sample fall of P* in units of its std, D over C (> 1)", paper: 1.0, kind: above, measure: drop_ratio_D_C}
- {id: sym_C, short: "symmetric PDF of P* (smooth C)", figure: "Fig 5", run: C, claim: "PDF of P* symmetric about the mean, 50 < t* < 220 (skewness; 'symmetric' read as |skewness| < 0.3)", paper: 0.0, tol: 0.3, kind: abs, measure: skewness}
- {id: meanP_E, short: "mean P* ~ 11.5", figure: "Fig 6", run: E, claim: "mean P* ~ 11.5", paper: 11.5, kind: value, measure: mean_pstar}
- {id: asym_E, short: "marked asymmetry of the PDF of P*", figure: "Fig 6", run: E, claim: "marked asymmetry of the PDF of P*, 50 < t* < 220 (skewness > 0.5)", paper: 0.5, kind: above, measure: skewness}
- {id: g28_E, short: "fewer pairs at r* = 2.8 (partial crystal)", figure: "Fig 7", run: E, claim: "fewer pairs at r* = 2.8 in E than in C: g_E(2.8) / g_C(2.8) < 1", paper: 1.0, kind: below, measure: g_ratio_2.8}
- {id: g35_E, short: "more pairs at r* = 3.5 (partial crystal)", figure: "Fig 7", run: E, claim: "more pairs at r* = 3.5 in E than in C: g_E(3.5) / g_C(3.5) > 1", paper: 1.0, kind: above, measure: g_ratio_3.5}
- {id: slope_low_E, short: "spectrum ~ f^-0.6 at low f", figure: "Fig 8a", run: E, claim: "power spectrum ~ f^-0.6 at low f", paper: -0.6, tol: 0.2, kind: abs, measure: slope_low}
- {id: slope_high_E, short: "spectrum ~ f^-2 at high f", figure: "Fig 8a", run: E, claim: "power spectrum ~ f^-2 at high f (f > 30 Hz)", paper: -2.0, tol: 0.3, kind: abs, measure: slope_high}
- {id: peaks_E, short: "stick-slip peaks in 4-25 Hz", figure: "Fig 8a", run: E, claim: "harmonic peaks in 4 < f < 25 Hz (stick-slip): highest Welch peak over the band's median (> 3)", paper: 3.0, band: [4, 25], kind: above, measure: peak_ratio}
- {id: stft_E, short: "long-lived frequencies in the STFT", figure: "Fig 8b", run: E, claim: "long-lived frequencies in the STFT, 50 < t* < 150, 4 < f < 30 Hz: fraction of segments whose strongest frequency is the overall strongest one", paper: null, kind: qualitative, measure: stft_persistence}
- {id: crystal_top_E, short: "crystal up to z 0.18", figure: "Fig 9", run: E, claim: "a crystal at z in (0, 0.18): top of the largest crystal (and a thin layer at z in (0.2, 0.22), drawn in Fig 9, not measured)", paper: 0.18, layer: [0.2, 0.22], unit: length, tol: 0.03, kind: abs, measure: crystal_z_max}
- {id: crystal_bottom_E, short: "crystal from the wall (z 0)", figure: "Fig 9", run: E, claim: "a crystal at z in (0, 0.18): bottom of the largest crystal", paper: 0.0, unit: length, tol: 0.03, kind: abs, measure: crystal_z_min}
- {id: W4_E, short: "W4-hat of the crystal", figure: "W_l table", run: E, claim: "W4-hat of the crystal region", paper: -0.135, tol: 0.02, kind: abs, measure: W_4}
- {id: W6_E, short: "W6-hat of the crystal", figure: "W_l table", run: E, claim: "W6-hat of the crystal region", paper: -0.013, tol: 0.005, kind: abs, measure: W_6}
- {id: W8_E, short: "W8-hat of the crystal", figure: "W_l table", run: E, claim: "W8-hat of the crystal region", paper: 0.057, tol: 0.02, kind: abs, measure: W_8}
- {id: W10_E, short: "W10-hat of the crystal", figure: "W_l table", run: E, claim: "W10-hat of the crystal region (paper: fcc but for the sign of W10; fcc -0.090)", paper: 0.036, tol: 0.02, kind: abs, measure: W_10}
- {id: msd_E, short: "the crystal does not diffuse", figure: "Fig 10", run: E, claim: "the crystal does not diffuse: <dZ*^2> crystalline / non-crystalline at the longest lag (< 0.2)", paper: 0.2, kind: below, measure: msd_ratio}
- {id: meanP_F, short: "mean P* ~ 7.6", figure: "Fig 11", run: F, claim: "mean P* ~ 7.6", paper: 7.6, kind: value, measure: mean_pstar}
- {id: sym_F, short: "symmetric PDF of P* (rough F)", figure: "Fig 11", run: F, claim: "PDF of P* symmetric, 20 < t* < 200 (|skewness| < 0.3)", paper: 0.0, tol: 0.3, kind: abs, measure: skewness}
- {id: fluct_G, short: "larger fluctuations with e(Vn)", figure: "Fig 12", run: G, claim: "large fluctuations with e(Vn): std/mean of P* of G over that of E (> 1)", paper: 1.0, kind: above, measure: fluct_ratio_G_E}

# The scan of the ci profile (issue 35; docs/WORKFLOW.md, "Every claim along the scan"): every run
# from below its calibrated solid fraction up to its stated one, C and D on B's grid, G on E's, at
# the calibration's length and seeds, so the calibration's points are the scan's where they meet.
# The densest points (0.6: runs E, F, G jam towards it) stop at a collision budget and average over
# their second half. (At 0.565 a budget does not serve: run B's grains there collide 2e6 times in
# their first 0.11 t*, too short for the spectra.)
# Built by the default target; results/ci/scan.csv, windows.json, figures/scan_map.png, states.png.
question: "Where does each of the paper's claims hold between the calibrated and the stated solid fraction (ci size)?"
profile: ci
groups:
  - {runs: [B, C, D], vary: {/grains/solid_fraction: [0.37, 0.47, 0.52, 0.565]}}
  - {runs: [E, G], vary: {/grains/solid_fraction: [0.46, 0.52, 0.565]}}
  - {runs: [F], vary: {/grains/solid_fraction: [0.565]}}
  - runs: [E, F, G]
    vary: {/grains/solid_fraction: [0.6]}
    length: {t_star: 20, transient: 8, collisions: 2.0e+6}
  - {runs: [A], vary: {/grains/solid_fraction: [0.6, 0.605]}, length: own, measure: []}
seeds: [1, 2]
length: {t_star: 20, transient: 8}
measure: [gr, order, spectra]
plot: [P_star, crystalline_fraction, mu, skewness]

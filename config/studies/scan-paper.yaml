# The scan of the paper profile (issue 35; docs/WORKFLOW.md, "Every claim along the scan"): every run
# from below its calibrated solid fraction up to its stated one, C and D on B's grid, G on E's, at
# the calibration's length and seeds, so the calibration's points are the scan's where they meet.
# E and G meet C at 0.5 and 0.565, where the claims that set E against C pair them.
# The densest points (0.6: runs E, F, G jam towards it) stop at a collision budget and average over
# their second half. Built by make paper; results/paper/scan.csv, windows.json, figures/scan_map.png.
question: "Where does each of the paper's claims hold between the calibrated and the stated solid fraction?"
profile: paper
groups:
  - {runs: [B, C, D], vary: {/grains/solid_fraction: [0.35, 0.37, 0.39, 0.45, 0.5, 0.565]}}
  - {runs: [E, G], vary: {/grains/solid_fraction: [0.44, 0.46, 0.48, 0.5, 0.565]}}
  - runs: [E, F, G]
    vary: {/grains/solid_fraction: [0.6]}
    length: {t_star: 20, transient: 8, collisions: 1.0e+8}
  - {runs: [F], vary: {/grains/solid_fraction: [0.55, 0.565, 0.575]}}
  - {runs: [A], vary: {/grains/solid_fraction: [0.59, 0.6, 0.605]}, length: own, measure: []}
seeds: [1, 2, 3]
length: {t_star: 20, transient: 8}
measure: [gr, order, spectra]
plot: [P_star, crystalline_fraction, mu, skewness]

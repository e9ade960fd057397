"""What the workflow's scripts share. The entry points are the scripts beside this package
(workflow/scripts/*.py, one per rule); they import it as `granular_workflow`, the rules as
`scripts.granular_workflow` (Snakemake puts workflow/ on the path), the tests through pytest.ini.

  stage_files     reading the four stage files: run.h5, gr.h5, order.h5, spectra.h5 (H5MD)
  claims          the paper's claims (workflow/claims.yaml): its numbers, our measure, the verdicts,
                  the verdicts counted and the phenomena (as stated, calibrated)
  formatting      numbers and text as pages and names spell them
  markdown        Markdown tables as the generated docs spell them
  templates       the pages' Jinja2 templates (workflow/report/: report.html, tradeoff.html,
                  calibrated.md, page.css) and their filters
  figure_list     which figure reads which run's files; a figure and a movie as a page shows them
  figure_style    the figures' look and their command line
  gap_profile     profiles across the gap, wall slip, the bulk, mu and I (run.h5 gap_profile)
  rheology_table  rheology.csv: its rows, written and read
  kinetic_theory  kinetic theory of sheared smooth spheres (the fidelity study's reference)
  scene_schema    the scene schema's first error, as one line
  studies         what the studies share: a point's scene, a finished point's summary
  study_file      a study in one file (config/studies/*.yaml): checked, expanded into its points
  fidelity        the fidelity study's points
  fidelity_report the fidelity study's findings, for the pages
  calibration     the calibration's points and the fit of each run's solid fraction
  scan_findings   what the scan found (scan.json): where each claim holds, for the pages
  tradeoff        the speed-against-accuracy sweep: its points, scenes and findings (with their
                  decisions: resolved or not, how many sigma, shapes that differ)
"""

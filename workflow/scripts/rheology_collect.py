#!/usr/bin/env python3
"""This model's rheology in today's terms: results/<profile>/rheology.csv, one row a run or study
point and seed (docs/WORKFLOW.md).

    rheology_collect.py [--runs RUN.h5 ...] [--calibrated RUN.h5 ...] [--summaries SUMMARY.json ...] --out CSV

mu = tau / P and the inertial number I = gamma_dot d / sqrt(P / rho_p) over
each run's steady window (granular_workflow/gap_profile.py): between walls from the walls'
stresses, with the bulk shear rate of the central half of the gap (I) and the
nominal 2U/Lz beside it (I_nominal), and the solid fraction of that bulk;
under Lees-Edwards from the pressure tensor (-P_zx / P_zz, the imposed rate).
`--runs` are the profile's runs as stated, `--calibrated` its calibrated twin's,
`--summaries` the study points' summary.json (study_summary.py), which carry
the same numbers.
"""

import argparse

from granular_workflow import rheology_table


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", nargs="*", default=[])
    ap.add_argument("--calibrated", nargs="*", default=[])
    ap.add_argument("--summaries", nargs="*", default=[])
    ap.add_argument("--out", required=True)
    a = ap.parse_args(argv)
    rows = ([rheology_table.run_row(p, "as stated") for p in a.runs]
            + [rheology_table.run_row(p, "calibrated") for p in a.calibrated]
            + [rheology_table.summary_row(p) for p in a.summaries])
    rheology_table.write(rows, a.out)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""The report's speed-against-accuracy section (issue 6), from tradeoff.h5, as data (tradeoff.study):
workflow/report/_tradeoff.html renders it in report.html, and alone (tradeoff.html):

    tradeoff_report.py --in results/<profile>/tradeoff.h5 --figures results/<profile>/figures \
        --profile ci [--ci-scenes config/scenes/ci] --out results/<profile>/tradeoff.html
"""

import argparse
import os
import sys

from granular_workflow import templates
from granular_workflow.tradeoff import study

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--in", dest="inp", required=True)
    ap.add_argument("--figures", required=True)
    ap.add_argument("--profile", required=True)
    ap.add_argument("--ci-scenes", default=os.path.join(ROOT, "config", "scenes", "ci"))
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    if not os.path.exists(a.inp):
        print(f"tradeoff_report: {a.inp}: no such file", file=sys.stderr)
        sys.exit(2)
    tmp = a.out + ".tmp"
    with open(tmp, "w") as f:
        f.write(templates.render("tradeoff.html", tradeoff=study(a.inp, a.figures, a.profile, a.ci_scenes)))
    os.replace(tmp, a.out)


if __name__ == "__main__":
    main()

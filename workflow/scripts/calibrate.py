#!/usr/bin/env python3
"""The solid fraction at which each run, between its walls at the profile's size, gives the paper's
number (docs/FIDELITY.md): results/<profile>/calibration.json.

    calibrate.py --profile ci --spec JSON --claims workflow/claims.yaml --runs A B ... --out calibration.json \
        SUMMARY.json...

JSON is config.yaml's calibration.<profile>, as text. For each run under `fit`, the claim it is fitted
to gives the observable, the paper's value and the tolerance (claims.yaml, the one home of the paper's
numbers). Over the scan the seeds' mean is interpolated linearly in phi and its first crossing of the
paper's value from below in phi is the calibrated phi; the interval is the stretch of phi around it
where the seeds' spread (their min to max) overlaps the claim's tolerance band. A run under `follow`
takes the phi of the run named. Secondary observables (`check`) are interpolated at the chosen phi:
they are reported, never fitted.
"""

import argparse
import json
import sys

import yaml

from granular_workflow.calibration import CalibrationError, calibrate


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--spec", required=True)
    ap.add_argument("--claims", required=True)
    ap.add_argument("--profile", required=True)
    ap.add_argument("--runs", nargs="+", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("summaries", nargs="+")
    a = ap.parse_args()
    spec = json.loads(a.spec)
    with open(a.claims) as f:
        claims = yaml.safe_load(f)
    summaries = []
    for p in a.summaries:
        with open(p) as f:
            summaries.append(json.load(f))
    try:
        runs = calibrate(spec, claims, summaries, a.runs)
    except CalibrationError as e:
        print(f"config/config.yaml: calibration.{a.profile}.{e}", file=sys.stderr)
        sys.exit(2)
    out = {"profile": a.profile, "length": {"t_star": spec["t_star"], "transient": spec["transient"]},
           "seeds": spec["seeds"], "runs": runs}
    with open(a.out, "w") as f:
        json.dump(out, f, indent=1)
    for run, r in runs.items():
        print(f"{run}: phi {r['phi']:.4g} [{r['interval'][0]:.4g}, {r['interval'][1]:.4g}] from {r['from']}",
              file=sys.stderr)


if __name__ == "__main__":
    main()

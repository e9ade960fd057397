#!/usr/bin/env python3
"""A study in one file in numbers: results/<profile>/studies/<name>/summary.csv, one row a point and
seed (docs/WORKFLOW.md, "A study in one file").

    study_table.py --study config/studies/NAME.yaml --points JSON --out summary.csv

JSON: {point: {"dir", "run_h5", "run", "values", "seed", "reuses"}} (the rules write it). Columns: the point, its seed,
each varied key (its last part: friction), the run it reuses (a calibration or fidelity point, or
empty); every number of the point's summary (granular_workflow.studies.summary: P_star, mu, I,
phi_bulk, crystalline_fraction, the wall slip, ...; an error beside each mean as <name>_error); the
skewness of P* over the summary's window; and the measure of each claim of claims.yaml about the base
run that one run can give, as claim.<id> (empty where its stage was not measured). A study of groups
has a column `run`.
"""

import argparse
import csv
import json
import os
import sys

import numpy as np
import yaml

from granular_workflow import claims, stage_files, studies, study_file

SKIP = {"name", "collision", "histograms", "window", "kind"}
CROSS_RUN = {"drop_ratio_D_C", "g_ratio_2.8", "g_ratio_3.5", "fluct_ratio_G_E"}  # measures that pair two runs


def flat(summary):
    """The summary's numbers as columns: P_star.mean -> P_star, P_star.error -> P_star_error."""
    out = {}

    def put(prefix, x):
        if isinstance(x, dict):
            if set(x) == {"mean", "error"}:
                out[prefix], out[f"{prefix}_error"] = x["mean"], x["error"]
            else:
                for k, v in x.items():
                    put(f"{prefix}.{k}" if prefix not in ("rheology",) else k, v)
        elif isinstance(x, (int, float)) and not isinstance(x, bool) or x is None:
            out[prefix] = x

    for k, v in summary.items():
        if k not in SKIP:
            put(k, v)
    return out


def skewness(run_path, window):
    with stage_files.open_h5(run_path) as f:
        t, p = stage_files.stress(f, "top")
    p = p[(t >= window[0]) & (t <= window[1])]
    return stage_files.skewness(p), stage_files.block_skewness_error(p)


def row(point, info, keys, base_claims):
    d, run_h5 = info["dir"], info["run_h5"]
    order = os.path.join(d, "order.h5")
    s = studies.summary(run_h5, order if os.path.exists(order) else None)
    r = {"point": point, "run": info["run"] or "", "seed": info["seed"],
         **{study_file.key_name(k): info["values"].get(k) for k in keys}, "reuses": info["reuses"] or ""}
    r.update(flat(studies.finite(s)))
    r["skewness"], r["skewness_error"] = skewness(run_h5, s["window"])
    data = claims.PointData({info["run"]: (d, run_h5)})
    for c in base_claims:
        extra = {"band": c["band"]} if "band" in c else {}
        try:
            r[f"claim.{c['id']}"] = claims.MEASURES[c["measure"]](data, c["run"], **extra)[0]
        except (LookupError, KeyError, ValueError, IndexError):
            r[f"claim.{c['id']}"] = None
    return r


def cell(v):
    if v is None or (isinstance(v, float) and not np.isfinite(v)):
        return ""
    return f"{v:.6g}" if isinstance(v, float) else v


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--study", required=True)
    ap.add_argument("--points", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    points = json.loads(a.points)
    with open(a.study) as f:
        spec = yaml.safe_load(f)  # checked when the workflow was parsed
    keys = list(study_file.all_vary(spec))
    one_run = [c for c in claims.all_claims() if c["measure"] not in CROSS_RUN]
    rows = [row(p, info, keys, [c for c in one_run if c["run"] == info["run"]]) for p, info in points.items()]
    columns = []
    for r in rows:
        columns += [k for k in r if k not in columns]
    columns = [k for k in columns if any(cell(r.get(k)) != "" for r in rows) or k in ("point", "seed", "reuses")]
    tmp = f"{a.out}.tmp-{os.getpid()}"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns)
        w.writeheader()
        for r in rows:
            w.writerow({k: cell(r.get(k)) for k in columns})
    os.replace(tmp, a.out)
    print(f"study_table: {len(rows)} rows, {len(columns)} columns -> {a.out}", file=sys.stderr)


if __name__ == "__main__":
    main()

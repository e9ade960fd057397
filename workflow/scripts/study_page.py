#!/usr/bin/env python3
"""A study's page, study.html beside its summary.csv, from the template workflow/report/study.html.j2:
the question, what was varied and held, which runs it reused, its figures embedded and a table of
each point's plotted measures (mean over seeds, min to max).

    study_page.py --study config/studies/NAME.yaml --in summary.csv --figures DIR --out study.html
"""

import argparse
import base64
import csv
import os
from collections import defaultdict

import yaml

from granular_workflow import study_file, templates
from granular_workflow.formatting import fmt


def table(spec, rows):
    """One row a point: its varied values, then each plotted measure as mean (min to max) over seeds."""
    keys = [study_file.key_name(k) for k in study_file.all_vary(spec)]
    measures = spec.get("plot", study_file.DEFAULT_PLOT)
    by_point = defaultdict(list)
    for r in rows:
        by_point[r["point"].rsplit("-s", 1)[0]].append(r)
    keys = (["run"] if rows and rows[0].get("run") and "groups" in spec else []) + keys
    out = []
    for point, rs in by_point.items():
        cells = [rs[0][k] for k in keys]
        for m in measures:
            ys = [study_file.number(r.get(m)) for r in rs]
            ys = [y for y in ys if y == y]
            cells.append(f"{fmt(sum(ys) / len(ys))} ({fmt(min(ys))} to {fmt(max(ys))})" if ys else "-")
        out.append(cells)
    return {"head": keys + measures, "rows": out}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--study", required=True)
    ap.add_argument("--in", dest="inp", required=True)
    ap.add_argument("--figures", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    with open(a.study) as f:
        spec = yaml.safe_load(f)
    with open(a.inp) as f:
        rows = list(csv.DictReader(f))
    figures = []
    for m in spec.get("plot", study_file.DEFAULT_PLOT):
        with open(os.path.join(a.figures, f"{m}.png"), "rb") as f:
            figures.append({"name": m, "png": base64.b64encode(f.read()).decode()})
    runs = ", ".join(r for g in spec.get("groups", []) for r in g["runs"])
    study = {"name": os.path.splitext(os.path.basename(a.study))[0], "path": os.path.relpath(a.study),
             "question": spec["question"], "profile": spec["profile"],
             "base": spec.get("base", spec.get("scene", runs)),
             "base_is_run": "base" in spec or "groups" in spec, "length": spec["length"], "seeds": spec["seeds"],
             "set": spec.get("set", {}), "vary": study_file.all_vary(spec), "combine": spec.get("combine", "cross")}
    html = templates.render(
        "study.html.j2", study=study, figures=figures, table=table(spec, rows),
        points=sorted({r["point"] for r in rows}), reused=sorted({r["reuses"] for r in rows if r["reuses"]}))
    tmp = f"{a.out}.tmp-{os.getpid()}"
    with open(tmp, "w") as f:
        f.write(html)
    os.replace(tmp, a.out)


if __name__ == "__main__":
    main()

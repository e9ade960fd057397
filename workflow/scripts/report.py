#!/usr/bin/env python3
"""Build results/<profile>/report.html: one self-contained page (figures base64-embedded) with
every figure and run E's movie, a table of every number the paper states beside ours (error, verdict), the W_l table,
the cost of each run (benchmark files), the scene parameters and the provenance of each file.

    report.py --profile ci --root results/ci --runs A B C D E F G --claims workflow/claims.yaml --out report.html

This file gathers the data; granular_workflow's claims measures and judges, the templates
(workflow/report/report.html and calibrated.md, granular_workflow.templates) render it.
"""

import argparse
import ast
import csv
import datetime
import hashlib
import json
import os
import platform
import sys
from dataclasses import dataclass, field

import yaml

from granular_workflow import (calibration, claims as cl, fidelity_report, scan_findings, stage_files, templates,
                               tradeoff)
from granular_workflow.claims import Calibrated
from granular_workflow.figure_list import FIGURES, GAP_FIGURES, Figure, Movie
from granular_workflow.tradeoff import Tradeoff

HERE = os.path.dirname(os.path.abspath(__file__))
NAN = float("nan")


@dataclass
class Head:
    profile: str
    generated: str  # ISO time
    host: str
    runs: list
    description: str = ""  # the profile's, from config.yaml
    why: tuple = None  # the fidelity study's two sentences, for the top


@dataclass
class Fidelity:
    sentences: tuple
    figures: list
    tables: list  # (title, head, rows)


@dataclass
class Cost:
    run: str
    stage: str
    wall: float
    cpu: float
    rss: float
    collisions: int = None  # the shear stage's
    rate: float = None  # collisions per CPU second


@dataclass
class Provenance:
    file: str
    stage: str
    version: str = ""
    input_sha256: str = ""
    sha256: str = ""


@dataclass
class Page:
    """What report.html shows (workflow/report/report.html names these fields)."""
    head: Head
    claims: list = field(default_factory=list)  # claims.across_seeds rows
    fidelity: Fidelity = None
    wl: list = None  # the W_l table's CSV rows (header first); None: no table
    figures: list = field(default_factory=list)
    costs: list = field(default_factory=list)
    tradeoff: Tradeoff = None  # tradeoff.study
    scenes: list = field(default_factory=list)  # (run, scene dict)
    provenance: list = field(default_factory=list)
    calibrated: Calibrated = None
    wl_twin: list = None  # the twin's W_l table
    movie: Movie = None  # run E's, after Fig 9
    scan: dict = None  # where along the scan each claim holds (scan_findings.opening)

    @property
    def verdicts(self):
        return cl.counts(self.claims)

    @property
    def phenomena(self):
        return cl.phenomena(self.claims, self.calibrated)

    @property
    def wall_total(self):
        return sum(c.wall for c in self.costs)


def caption(fig):
    """A figure's caption: its script's docstring up to "Inputs:"."""
    p = os.path.join(HERE, f"{fig}.py")
    try:
        doc = ast.get_docstring(ast.parse(open(p).read())) or fig
    except OSError:
        return fig
    return doc.split("\nInputs:")[0].strip()


def paper_figures(root, twin=None):
    """Every figure, the gap's after the paper's they follow (GAP_FIGURES); with a twin, each beside
    the twin's (its path in Figure.twin_path) where GAP_FIGURES does not say otherwise."""
    def one(fig, paired=True):
        return Figure(fig, caption(fig), os.path.join(root, "figures", f"{fig}.png"),
                      os.path.join(twin, "figures", f"{fig}.png") if twin and paired else None)

    out = []
    for fig in FIGURES:
        out.append(one(fig))
        out += [one(g, paired) for g, (after, paired) in GAP_FIGURES.items() if after == fig]
    return out


def movie(run, root, twin, page_dir):
    """The run's movie.mp4 and poster (workflow/scripts/movie.py), and the twin's where it was made."""
    def files(folder):
        path = os.path.join(folder, run, "movie.mp4")
        return path, os.path.join(folder, run, "movie-poster.png"), os.path.relpath(path, page_dir)

    doc = ast.get_docstring(ast.parse(open(os.path.join(HERE, "movie.py")).read()))
    m = Movie(run, doc.split("\n\n")[0], *files(root))
    if twin and os.path.exists(files(twin)[0]):
        m.twin_path, m.twin_poster, m.twin_href = files(twin)
    return m


def claim_rows(root, claims, seeds):
    """The claims judged on a profile's runs, across its seeds."""
    return cl.across_seeds([cl.claims_table(cl.Data(root), claims)]
                           + [cl.claims_table(cl.Data(root, f"~s{k}"), claims) for k in seeds])


def calibrated(a, claims):
    """The twin's rows and the calibration, or None without a twin."""
    if not a.twin:
        return None
    with open(a.calibration) as f:
        cal = json.load(f)
    return Calibrated(claim_rows(a.twin, claims, a.twin_seeds), cal, calibration.fitted_claims(cal))


def wl_rows(root):
    p = os.path.join(root, "figures", "wl_table.csv")
    if not os.path.exists(p):
        return None
    with open(p) as f:
        return list(csv.reader(f))


def read_benchmark(p):
    if not os.path.exists(p):
        return None
    with open(p) as f:
        rows = list(csv.DictReader(f, delimiter="\t"))
    return rows[-1] if rows else None


def costs(d, runs, label=""):
    out = []
    for run in runs:
        for stage in ("initialise", "shear", "gr", "order", "spectra"):
            b = read_benchmark(os.path.join(d.root, run, "benchmarks", f"{stage}.tsv"))
            if b is None:
                continue
            cpu = float(b.get("cpu_time", "nan") or "nan")
            c = Cost(run + label, stage, float(b.get("s", "nan")), cpu, float(b.get("max_rss", "nan") or "nan"))
            if stage == "shear" and d.get(run, "run") is not None:
                c.collisions = int(stage_files.collisions(d.get(run, "run"))["total"])
                cs = float(stage_files.parameters(d.get(run, "run")).get("cpu_seconds", cpu))
                c.rate = c.collisions / cs if cs > 0 else NAN
            out.append(c)
    return out


def scenes(d, runs, label=""):
    return [(run + label, stage_files.scene(d.get(run, "run"))) for run in runs if d.get(run, "run") is not None]


def sha256(p):
    h = hashlib.sha256()
    with open(p, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def provenance(d, runs, scene_dir):
    out = []
    for run in runs:
        sp = os.path.join(scene_dir, f"{run}.json") if scene_dir else None
        if sp and os.path.exists(sp):
            out.append(Provenance(sp, "scene", sha256=sha256(sp)))
        for stage in ("init", "run", "gr", "order", "spectra"):
            p = d.path(run, stage)
            if not os.path.exists(p):
                continue
            pa = stage_files.parameters(d.get(run, stage))
            out.append(Provenance(os.path.relpath(p, os.path.dirname(d.root)), str(pa.get("stage")),
                                  str(pa.get("version")), str(pa.get("input_sha256", "")), sha256(p)))
    return out


def fidelity(folder, figdir):
    data = fidelity_report.load(os.path.join(folder, "fidelity.json"))
    figs = [Figure(name, text, os.path.join(figdir, f"{name}.png")) for name, text in fidelity_report.CAPTIONS.items()]
    return Fidelity(fidelity_report.sentences(data), figs, fidelity_report.tables(data))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--profile", required=True)
    ap.add_argument("--description", default="", help="the profile's description (config.yaml), under the title")
    ap.add_argument("--root", required=True, help="results/<profile>")
    ap.add_argument("--runs", nargs="+", required=True)
    ap.add_argument("--claims", required=True)
    ap.add_argument("--scenes", default=None, help="folder of the profile's scene files (for their sha256)")
    ap.add_argument("--tradeoff", default=None, help="tradeoff.h5: add the speed-against-accuracy section")
    ap.add_argument("--fidelity", default=None, help="the fidelity study's folder: add why our numbers differ")
    ap.add_argument("--seeds", nargs="*", type=int, default=[],
                    help="extra seeds: results/<profile>/<run>~s<seed>/ (runs without them keep one seed)")
    ap.add_argument("--twin", default=None, help="results/<profile>-calibrated: judge the claims there too")
    ap.add_argument("--calibration", default=None, help="results/<profile>/calibration.json (with --twin)")
    ap.add_argument("--twin-seeds", nargs="*", type=int, default=[], help="the twin's extra seeds")
    ap.add_argument("--ci-scenes", default=os.path.join(HERE, "..", "..", "config", "scenes", "ci"))
    ap.add_argument("--movie-run", default=None, help="the run whose movie.mp4 stands after Fig 9 (E)")
    ap.add_argument("--scan", default=None, help="results/<profile>/scan.json: where each claim holds, the scan")
    ap.add_argument("--out", required=True)
    ap.add_argument("--markdown", default=None,
                    help="calibrated.md: the claims as stated and calibrated (docs/FIDELITY.md's generated part)")
    a = ap.parse_args()
    if bool(a.twin) != bool(a.calibration):
        ap.error("--twin and --calibration go together")
    d = cl.Data(a.root)
    with open(a.claims) as f:
        claims = yaml.safe_load(f)
    rows = claim_rows(a.root, claims, a.seeds)
    figdir = os.path.join(a.root, "figures")
    fid = fidelity(a.fidelity, figdir) if a.fidelity else None
    head = Head(a.profile, datetime.datetime.now().astimezone().isoformat(timespec="seconds"), platform.node(),
                a.runs, a.description, fid.sentences if fid else None)
    twin = cl.Data(a.twin) if a.twin else None
    cal = calibrated(a, claims)
    figures = paper_figures(a.root, a.twin)
    if a.scan:
        figures += [Figure(name, caption, os.path.join(figdir, f"{name}.png"))
                    for name, caption in scan_findings.CAPTIONS.items()]
    page = Page(
        head, rows, fid, wl_rows(a.root), figures,
        costs(d, a.runs) + (costs(twin, a.runs, " calibrated") if twin else []),
        tradeoff.study(a.tradeoff, figdir, a.profile, a.ci_scenes) if a.tradeoff else None,
        scenes(d, a.runs) + (scenes(twin, a.runs, " calibrated") if twin else []),
        provenance(d, a.runs, a.scenes) + (provenance(twin, a.runs, None) if twin else []),
        cal, wl_rows(a.twin) if twin else None,
        movie(a.movie_run, a.root, a.twin, os.path.dirname(os.path.abspath(a.out))) if a.movie_run else None,
        scan_findings.opening(scan_findings.read(a.scan)) if a.scan else None)
    with open(a.out, "w") as f:
        f.write(templates.render("report.html", page=page))
    if a.markdown:
        with open(a.markdown, "w") as f:
            f.write(templates.render("calibrated.md", profile=a.profile, rows=rows, cal=cal,
                                     phenomena=page.phenomena) if cal else
                    f"The {a.profile} profile has no calibrated twin.\n")
    print(f"report: {len(rows)} claims ({page.verdicts}) -> {a.out}", file=sys.stderr)


if __name__ == "__main__":
    main()

"""The scan (config/studies/scan-ci.yaml, scan.py): every claim at every point of its run, where each
holds, the state of each point, and the runs it shares with the calibration."""

import csv
import json

import pytest

from granular_workflow import claims


@pytest.fixture(scope="module")
def scan(ci_run):
    d = ci_run.profile_dir
    holds = json.load(open(d / "windows.json"))
    details = json.load(open(d / "scan.json"))
    assert holds == {c: w["holds"] for c, w in details.items()}  # windows.json: each claim's [lo, hi] list
    return {"rows": list(csv.DictReader(open(d / "scan.csv"))), "windows": details,
            "states": list(csv.DictReader(open(d / "states.csv"))), "dir": d}


def test_every_claim_at_every_point_of_its_run_and_seed(scan):
    points = {(r["run"], r["phi"], r["seed"]) for r in scan["states"]}
    for c in claims.all_claims():
        mine = {(r["run"], r["phi"], r["seed"]) for r in scan["rows"] if r["claim"] == c["id"]}
        assert mine == {p for p in points if p[0] == c["run"]}, c["id"]
    assert set(scan["windows"]) == {c["id"] for c in claims.all_claims()}


def test_a_window_is_where_every_seed_agrees(scan):
    for cid, w in scan["windows"].items():
        agree = {float(p) for p, v in w["verdicts"].items() if v == "agrees"}
        inside = {float(p) for p in w["verdicts"] if any(lo <= float(p) <= hi for lo, hi in w["holds"])}
        assert inside == agree, cid
        for p, v in w["verdicts"].items():
            seeds = {r["verdict"] for r in scan["rows"] if r["claim"] == cid and float(r["phi"]) == float(p)} - {"n/a"}
            assert v == (seeds.pop() if len(seeds) == 1 else "n/a" if not seeds else claims.SEED_DEPENDENT), (cid, p)


def test_a_fluid_presses_harder_when_denser(scan):
    """Kinetic theory: in a sheared fluid the pressure rises with the solid fraction (Enskog's g(sigma)
    grows), so along each run's fluid points the mean P* must rise with phi."""
    fluid = [r for r in scan["states"] if r["state"] == "fluid"]
    assert len({r["run"] for r in fluid}) >= 4
    for run in {r["run"] for r in fluid}:
        by_phi = {}
        for r in fluid:
            if r["run"] == run:
                by_phi.setdefault(float(r["phi"]), []).append(float(r["P_star"]))
        means = [sum(v) / len(v) for _, v in sorted(by_phi.items())]
        assert all(b > a for a, b in zip(means, means[1:])), (run, sorted(by_phi.items()))


def test_the_states_run_from_fluid_to_crystal(scan):
    """The dilute end of every run with a crystal on its grid is fluid, its dense end a crystal across
    the gap (the stated states of the report's first column)."""
    for run in ("B", "C", "D", "E", "G"):
        rows = sorted((float(r["phi"]), r["state"]) for r in scan["states"] if r["run"] == run)
        assert rows[0][1] == "fluid" and rows[-1][1] == "crystal across the gap", (run, rows)


def test_the_scan_reads_the_calibrations_runs_where_they_are_the_same(scan):
    d = scan["dir"] / "studies" / "scan-ci"
    shared = (("B-solid_fraction0.37-s1", "calib-B-phi0.37-s1"), ("E-solid_fraction0.46-s2", "calib-E-phi0.46-s2"))
    for point, calib in shared:
        assert not (d / point / "run.h5").exists() and (d / point / "order.h5").exists(), point
        assert (scan["dir"] / "calibration" / calib / "run.h5").exists()
    assert (d / "C-solid_fraction0.37-s1" / "run.h5").exists()


def test_the_report_opens_with_where_each_claim_holds(scan):
    page = (scan["dir"] / "report.html").read_text()
    assert 'id="scan"' in page and "a map of the model, not a verdict" in page
    assert page.count('id="scan_map"') == 1 and page.count('id="states"') == 1
    for name in ("scan_map", "states"):
        assert (scan["dir"] / "figures" / f"{name}.png").stat().st_size > 20000

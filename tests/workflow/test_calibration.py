"""The calibration (issue 24): where each run gives the paper's number, and the calibrated twin.

The first tests feed granular_workflow.calibration summaries of known curves; the last read the ci profile's
calibration.json, the twin's scenes and the report that judges both."""

import json
import os
import re
import subprocess

import pytest
import yaml

from conftest import ROOT, RUNS

from granular_workflow import calibration

CLAIMS = yaml.safe_load(open(os.path.join(ROOT, "workflow", "claims.yaml")))
SCRIPT = os.path.join(ROOT, "workflow", "scripts", "calibrate.py")
PY = "/usr/bin/python3"


def _summary(run, phi, seed, p_star=None, mft=None, drift=None):
    return {"name": calibration.name(run, phi, seed), "seed": seed, "solid_fraction": phi, "t_star": 20.0,
            "collisions": 1000, "P_star": {"mean": p_star if p_star is not None else float("nan")},
            "mean_free_time": mft, "P_star_drift": drift}


def _spec(follow=None, **fit):
    return {"t_star": 20, "transient": 8, "seeds": [1, 2], "fit": fit, "follow": follow or {}}


def _linear_b(phi, seed):
    """P* rising 0.1 per 0.01 of phi through the paper's 0.81 at phi 0.375; seeds 0.02 apart."""
    return 0.81 + 10 * (phi - 0.375) + (0.01 if seed == 1 else -0.01)


def _fits(summaries):
    spec = _spec(follow={"C": "B", "D": "B", "G": "E"},
                 B={"claim": "meanP_B", "solid_fraction": [0.36, 0.37, 0.38, 0.39]},
                 E={"claim": "meanP_E", "solid_fraction": [0.45, 0.46]},
                 F={"claim": "meanP_F", "solid_fraction": [0.55, 0.56]},
                 A={"claim": "mft_A", "solid_fraction": [0.6, 0.605], "nearest": True})
    return calibration.calibrate(spec, CLAIMS, summaries, RUNS)


def _others():
    out = []
    for seed in (1, 2):
        out += [_summary("E", 0.45, seed, 11.0), _summary("E", 0.46, seed, 12.0),
                _summary("F", 0.55, seed, 7.0), _summary("F", 0.56, seed, 8.0),
                _summary("A", 0.6, seed, mft=8.4e-6), _summary("A", 0.605, seed, mft=6e-6)]
    return out


def test_crossing_and_interval_of_a_known_curve():
    s = [_summary("B", phi, seed, _linear_b(phi, seed)) for phi in (0.36, 0.37, 0.38, 0.39) for seed in (1, 2)]
    out = _fits(s + _others())
    b = out["B"]
    assert b["phi"] == pytest.approx(0.375, abs=1e-4)
    # tolerance 10 %: 0.729 to 0.891, widened by the seeds' +-0.01: phi 0.3659 to 0.3841
    assert b["interval"][0] == pytest.approx(0.3659, abs=2e-4) and b["interval"][1] == pytest.approx(0.3841, abs=2e-4)
    assert b["fitted_to"] == ["meanP_B"] and b["from"] == "B" and b["reached"]
    assert len(b["points"]) == 8
    assert out["E"]["phi"] == pytest.approx(0.455, abs=1e-4)
    # followers take the phi of the run they follow, and say so
    for run, source in (("C", "B"), ("D", "B"), ("G", "E")):
        assert out[run]["phi"] == out[source]["phi"] and out[run]["from"] == source
        assert out[run]["fitted_to"] == out[source]["fitted_to"]
    assert list(out) == RUNS


def test_a_mean_that_drifts_within_the_window_is_called_not_steady():
    """Run F's P* fell 5 to 16 % from t* 8-14 to 14-20 at the paper's size: half the 10 % tolerance is
    the line; a steady B (drift 2 %) gets no note, and the drift is recorded either way."""
    def b(drift):
        return [_summary("B", phi, seed, _linear_b(phi, seed), drift=drift)
                for phi in (0.36, 0.37, 0.38, 0.39) for seed in (1, 2)]
    steady, drifting = _fits(b(-0.02) + _others())["B"], _fits(b(-0.06) + _others())["B"]
    assert steady["steady"]["value"] == pytest.approx(-0.02) and not any("steady" in n for n in steady["notes"])
    assert drifting["steady"]["value"] == pytest.approx(-0.06)
    assert any(n.startswith("not steady: mean P* moved by -6.0 %") for n in drifting["notes"])
    assert drifting["phi"] == steady["phi"]  # reported, never fitted


def test_a_scan_that_never_reaches_the_number_takes_its_nearest_point_only_when_told():
    s = [_summary("B", phi, seed, _linear_b(phi, seed)) for phi in (0.36, 0.37, 0.38, 0.39) for seed in (1, 2)]
    out = _fits(s + _others())
    a = out["A"]
    assert not a["reached"] and a["phi"] == 0.605 and "never reaches" in a["notes"][0]
    spec = _spec(B={"claim": "meanP_B", "solid_fraction": [0.36, 0.37]})
    low = [_summary("B", phi, 1, 0.5) for phi in (0.36, 0.37)]
    with pytest.raises(calibration.CalibrationError, match="never crosses the paper's 0.81"):
        calibration.calibrate(spec, CLAIMS, low, ["B"])


def test_a_flat_curve_takes_the_first_crossing_from_below_and_says_it_is_flat():
    # E-like: rises to the number, then stays within 5 % of it
    values = {0.45: 10.0, 0.46: 11.6, 0.47: 11.4, 0.48: 11.7, 0.49: 11.8, 0.5: 11.9}
    s = [_summary("E", phi, 1, v) for phi, v in values.items()]
    out = calibration.calibrate(_spec(E={"claim": "meanP_E", "solid_fraction": list(values)}), CLAIMS, s, ["E"])
    e = out["E"]
    assert e["phi"] == pytest.approx(0.45 + 0.01 * 1.5 / 1.6, abs=1e-4)  # 0.4594, not a later one
    assert e["interval"][1] == 0.5 and any("flat" in n for n in e["notes"])
    assert any("scan's end" in n for n in e["notes"]) and e["other_intervals"] == []


def test_a_curve_that_falls_back_reports_its_other_stretch():
    # E at the paper's size: up through 11.5, a peak, down as it crystallises, and back within tolerance
    values = {0.45: 10.0, 0.46: 11.2, 0.47: 12.4, 0.48: 13.5, 0.49: 14.4, 0.5: 12.0, 0.51: 12.1}
    s = [_summary("E", phi, 1, v) for phi, v in values.items()]
    e = calibration.calibrate(_spec(E={"claim": "meanP_E", "solid_fraction": list(values)}), CLAIMS, s, ["E"])["E"]
    assert 0.46 < e["phi"] < 0.47 and e["interval"][1] < 0.48
    (other,) = e["other_intervals"]
    assert other["interval"][0] > 0.49 and other["interval"][1] == 0.51
    assert any("gives the paper's number too" in n for n in e["notes"])


def test_a_bracket_wider_than_the_step_is_noted():
    s = [_summary("B", phi, 1, _linear_b(phi, 1)) for phi in (0.35, 0.4)]
    out = calibration.calibrate(_spec(B={"claim": "meanP_B", "solid_fraction": [0.35, 0.4]}), CLAIMS, s, ["B"])
    assert any("wider than 0.01" in n for n in out["B"]["notes"])


def test_bad_spec_is_one_line_and_exit_2(tmp_path):
    p = tmp_path / "B.json"
    p.write_text(json.dumps(_summary("B", 0.36, 1, 0.7)))
    spec = json.dumps(_spec(B={"claim": "meanP_X", "solid_fraction": [0.36, 0.37]}))
    out = tmp_path / "calibration.json"
    r = subprocess.run([PY, SCRIPT, "--profile", "ci", "--spec", spec, "--claims",
                        os.path.join(ROOT, "workflow", "claims.yaml"), "--runs", "B", "--out", str(out), str(p)],
                       capture_output=True, text=True)
    assert r.returncode == 2 and not out.exists()
    assert r.stderr.strip() == "config/config.yaml: calibration.ci.fit.B.claim: 'meanP_X' is not in claims.yaml"


# ---------------------------------------------------------------- the ci pair, end to end

def test_calibration_json_holds_every_run(ci_run):
    assert ci_run.proc.returncode == 0, ci_run.proc.stderr[-3000:]
    c = json.loads((ci_run.profile_dir / "calibration.json").read_text())
    assert list(c["runs"]) == RUNS
    spec = yaml.safe_load(open(os.path.join(ROOT, "config", "config.yaml")))["calibration"]["ci"]
    for run, r in c["runs"].items():
        assert {"phi", "interval", "fitted_to", "from", "points"} <= set(r), run
        lo, hi = r["interval"]
        assert lo <= r["phi"] <= hi, run
        if run in spec["fit"]:
            assert r["from"] == run and r["fitted_to"] == [spec["fit"][run]["claim"]]
            assert len(r["points"]) == len(spec["fit"][run]["solid_fraction"]) * len(spec["seeds"])
            assert min(spec["fit"][run]["solid_fraction"]) <= r["phi"] <= max(spec["fit"][run]["solid_fraction"])
        else:
            assert r["from"] == spec["follow"][run] and r["phi"] == c["runs"][r["from"]]["phi"]


def test_twin_scenes_differ_from_the_base_only_in_the_solid_fraction(ci_run):
    c = json.loads((ci_run.profile_dir / "calibration.json").read_text())
    for run in RUNS:
        base = json.loads((ci_run.scenes / f"{run}.json").read_text())
        twin = json.loads((ci_run.results / "ci-calibrated" / "scenes" / f"{run}.json").read_text())
        assert twin["grains"].pop("solid_fraction") == c["runs"][run]["phi"]
        base["grains"].pop("solid_fraction")
        assert twin == base, run
        assert (ci_run.results / "ci-calibrated" / run / "run.h5").exists()
        seeds = yaml.safe_load(open(os.path.join(ROOT, "config", "config.yaml")))["seeds"]["ci-calibrated"]
        assert seeds
        for k in seeds:
            assert (ci_run.results / "ci-calibrated" / f"{run}~s{k}" / "run.h5").exists()


def test_report_judges_each_claim_as_stated_and_calibrated(ci_run):
    html = (ci_run.profile_dir / "report.html").read_text()
    table = re.search(r'<table id="claims">(.*?)</table>', html, re.S).group(1)
    head = re.findall(r"<th>(.*?)</th>", table)
    assert head[3:8] == ["paper", "as stated: ours", "as stated: verdict", "calibrated: ours", "calibrated: verdict"]
    fitted = {r["fitted_to"][0] for r in json.loads((ci_run.profile_dir / "calibration.json").read_text())
              ["runs"].values()}
    for row in re.findall(r'<tr class="claim" data-claim="([^"]+)">(.*?)</tr>', table, re.S):
        cid, cells = row
        calibrated = re.findall(r"<td[^>]*>(.*?)</td>", cells, re.S)[7]
        assert ("<b>fitted</b>" in calibrated) == (cid in fitted), cid
    assert 'id="phenomena"' in html and html.index('id="phenomena"') < html.index('id="claims"')
    assert html.count('class="pair"') >= 13  # every paper figure beside its calibrated twin

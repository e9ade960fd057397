"""A study in one file (config/studies/*.yaml, rules/studies.smk): the points a file makes, its refusals,
and the example study run on the ci results, reusing the calibration's runs where they are the same."""

import csv
import json
import os

import pytest

from conftest import ROOT, snakemake, write_config
from granular_workflow import study_file

E = json.load(open(os.path.join(ROOT, "config", "scenes", "ci", "E.json")))


def _bases(profile):
    return {"E": E} if profile == "ci" else None


def _write(tmp_path, text, name="s"):
    p = tmp_path / f"{name}.yaml"
    p.write_text("question: q\nprofile: ci\nbase: E\nseeds: [1, 2]\nlength: {t_star: 2, transient: 1}\n" + text)
    return str(p)


def test_cross_makes_every_combination_and_zip_pairs_them(tmp_path):
    cross = study_file.load(_write(tmp_path, "vary: {/collision/restitution: [0.8, 0.9], /grains/solid_fraction: "
                                             "[0.45, 0.5, 0.55]}\n"), ROOT, _bases)
    assert len(cross.points) == 2 * 3 * 2
    assert "restitution0.8-solid_fraction0.55-s2" in cross.points
    s = cross.points["restitution0.8-solid_fraction0.55-s2"]
    assert (s["collision"]["restitution"], s["grains"]["solid_fraction"], s["seed"]) == (0.8, 0.55, 2)
    assert s["run"]["end"]["t_star"] == 2 and s["run"]["free_times"]["t_star"] == 1
    zipped = study_file.load(_write(tmp_path, "combine: zip\nvary: {/collision/friction: [0.0, 0.2], "
                                              "/collision/beta0: [null, 0.4]}\n"), ROOT, _bases)
    assert sorted(zipped.points) == ["friction0-s1", "friction0-s2", "friction0.2-s1", "friction0.2-s2"]
    assert zipped.points["friction0.2-s1"]["collision"]["beta0"] == 0.4


def test_a_null_key_is_the_same_run_as_an_absent_one():
    a = json.loads(json.dumps(E))
    b = json.loads(json.dumps(E))
    b["collision"]["beta0"] = None
    b["name"] = "another"
    assert study_file.scene_key(a) == study_file.scene_key(b)
    b["collision"]["friction"] = 0.1
    assert study_file.scene_key(a) != study_file.scene_key(b)


@pytest.mark.parametrize("text, message", [
    ("vary: {/collision/friction: [0.1]}\ncolour: red\n", "Additional properties are not allowed ('colour'"),
    ("vary: {/nosuch/friction: [0.1]}\n", "/vary/nosuch/friction: the scene has no object at /nosuch"),
    ("vary: {/collision/friction: [-1]}\n", "at /collision/friction: -1 is less than the minimum of 0"),
    ("combine: zip\nvary: {/collision/friction: [0.1, 0.2], /collision/beta0: [0.4]}\n",
     "zip needs lists of one length"),
    ("vary: {/collision/friction: 0.1}\n", "/vary//collision/friction: 0.1 is not of type 'array'"),
])
def test_a_bad_study_is_refused_in_one_line_with_exit_2(tmp_path, text, message):
    path = _write(tmp_path, text, "bad")
    cfg = write_config(tmp_path / "c.yaml", tmp_path / "res", os.path.join(ROOT, "config", "scenes", "ci"))
    (tmp_path / "w").mkdir()
    p = snakemake(tmp_path / "w", "-n", "--cores", "1", "study", "--config", f"study={path}", config=cfg, timeout=120)
    assert p.returncode == 2, p.stderr[-2000:]
    assert p.stderr.strip().count("\n") == 0 and message in p.stderr and path in p.stderr, p.stderr
    assert not (tmp_path / "res").exists()


def test_the_example_study(ci_run):
    p = ci_run.smk("--cores", "2", "study", "--config", "study=example", timeout=1200)
    assert p.returncode == 0, p.stderr[-4000:]
    d = ci_run.profile_dir / "studies" / "example"
    rows = list(csv.DictReader(open(d / "summary.csv")))
    assert len(rows) == 4 * 3 and {r["friction"] for r in rows} == {"0", "0.1", "0.2", "0.4"}
    # mu 0 at phi 0.48, seeds 1 and 2, over the calibration's length: the calibration's own runs.
    reused = {r["point"]: r["reuses"] for r in rows if r["reuses"]}
    assert reused == {"friction0-s1": "calibration/calib-E-phi0.48-s1",
                      "friction0-s2": "calibration/calib-E-phi0.48-s2"}
    assert not (d / "friction0-s1").exists() and (d / "friction0-s3" / "run.h5").exists()
    for r in rows:
        if r["reuses"]:
            cal = json.load(open(ci_run.profile_dir / r["reuses"] / "summary.json"))
            assert float(r["P_star"]) == pytest.approx(cal["P_star"]["mean"], rel=1e-5)
        # Energy: the walls' work is the collisions' dissipation, at every friction (a check that can fail).
        assert float(r["work_over_dissipation"]) == pytest.approx(1.0, abs=0.03), r
        assert 0 < float(r["mu"]) < 1 and float(r["I"]) > 0 and 0 <= float(r["crystalline_fraction"]) <= 1
    for m in ("P_star", "skewness", "crystalline_fraction", "mu"):
        assert (d / "figures" / f"{m}.png").stat().st_size > 5000
    page = (d / "study.html").read_text()
    assert "Walton friction mu 0, 0.1, 0.2, 0.4" in page and page.count("<img") == 4
    assert "calibration/calib-E-phi0.48-s1" in page


def test_the_calibration_scan_is_a_study_file():
    """A study file of run E's calibration grid makes the calibration's very runs (the same scenes but
    for their names): the calibration's points are study-file points, so it gives the numbers it gave."""
    import yaml

    from granular_workflow import calibration

    spec = yaml.safe_load(open(os.path.join(ROOT, "config", "config.yaml")))["calibration"]["ci"]
    fit = spec["fit"]["E"]
    text = (f"vary: {{/grains/solid_fraction: {fit['solid_fraction']}}}\nmeasure: [order]\n")
    p = os.path.join(os.environ.get("TMPDIR", "/tmp"), f"calibration-E-{os.getpid()}.yaml")
    with open(p, "w") as f:
        f.write(f"question: q\nprofile: ci\nbase: E\nseeds: {spec['seeds']}\n"
                f"length: {{t_star: {spec['t_star']}, transient: {spec['transient']}}}\n{text}")
    try:
        study = study_file.load(p, ROOT, _bases)
    finally:
        os.remove(p)
    ours = {study_file.scene_key(s) for s in study.points.values()}
    only_e = dict(spec, fit={"E": fit}, follow={})
    theirs = {study_file.scene_key(s) for s in calibration.points(only_e, {"E": E}).values()}
    assert ours == theirs and len(ours) == len(fit["solid_fraction"]) * len(spec["seeds"])


def test_the_example_study_on_the_slurm_profile(ci_run):
    p = ci_run.smk("-n", "--profile", os.path.join(ROOT, "config", "profiles", "slurm"), "study",
                   "--config", "study=example")
    assert p.returncode == 0, p.stderr[-3000:]

"""The workflow on the ci profile (issue 5): end to end, up to date, one scene, bad config, slurm."""

import os
import re
import xml.etree.ElementTree as ET

import h5py
import pytest
import yaml

from conftest import FIGURES, GAP_FIGURES, ROOT, RUNS, snakemake, write_config


def _ok(proc):
    assert proc.returncode == 0, f"snakemake failed ({proc.returncode}):\n{proc.stderr[-4000:]}"


def _jobs(proc):
    """(rule, outputs) of every job a dry run lists."""
    out, rule = [], None
    for line in (proc.stdout + proc.stderr).splitlines():
        m = re.match(r"^(?:local)?rule (\w+):", line.strip())
        if m:
            rule = m.group(1)
            continue
        m = re.match(r"^output: (.*)$", line.strip())
        if m and rule:
            out.append((rule, [p.strip() for p in m.group(1).split(",")]))
            rule = None
    return out


def test_end_to_end_every_figure(ci_run):
    _ok(ci_run.proc)
    for fig in FIGURES:
        for ext in ("png", "pdf"):
            p = ci_run.profile_dir / "figures" / f"{fig}.{ext}"
            assert p.exists() and p.stat().st_size > 1000, f"missing figure {p}"
    for run in RUNS:
        assert (ci_run.profile_dir / run / "run.h5").exists()
        assert (ci_run.profile_dir / run / "run.xdmf").exists()
        assert (ci_run.profile_dir / run / "benchmarks" / "shear.tsv").exists()
        for stage in ("initialise", "shear"):
            assert (ci_run.profile_dir / run / "logs" / f"{stage}.log").exists()


def test_report_has_every_claim_and_embeds_figures(ci_run):
    _ok(ci_run.proc)
    html = (ci_run.profile_dir / "report.html").read_text()
    claims = yaml.safe_load(open(os.path.join(ROOT, "workflow", "claims.yaml")))
    ids = re.findall(r'data-claim="([^"]+)"', html)
    assert sorted(ids) == sorted(c["id"] for c in claims)
    assert len(claims) >= 20
    # a verdict on every row
    rows = re.findall(r'<tr class="(\w+)" data-claim=', html)
    assert len(rows) == len(claims)
    # self-contained: every figure inline, nothing fetched
    # the paper's figures, and the tradeoff section's (issue 6), one per swept run
    config = yaml.safe_load(open(os.path.join(ROOT, "config", "config.yaml")))
    tradeoff = config["tradeoff"]["ci"]["runs"]
    fidelity = 3 if "ci" in config.get("fidelity", {}) else 0  # fidelity_theory, _scan, _collisions
    has_twin = "ci" in config.get("calibration", {})
    twin = len(FIGURES) if has_twin else 0  # each beside its calibrated twin
    gap = sum(1 + (paired and has_twin) for _, paired in GAP_FIGURES.values())  # inside the gap, rheology
    scan = 2 if os.path.exists(os.path.join(ROOT, "config", "studies", "scan-ci.yaml")) else 0  # map, states
    assert html.count('src="data:image/png;base64,') == len(FIGURES) + twin + len(tradeoff) + fidelity + gap + scan
    assert 'id="why"' in html  # why our numbers differ, above the claims
    assert not re.search(r'src="(?!data:)', html)
    for section in ("Cost of each run", "Scene parameters", "Provenance", "W_l-hat"):
        assert section in html


def test_nothing_to_do_after_a_run(ci_run):
    _ok(ci_run.proc)
    p = ci_run.smk("-n", "--cores", "2")
    _ok(p)
    assert "Nothing to be done" in p.stdout + p.stderr, p.stdout[-3000:]


def test_editing_one_scene_reruns_only_that_run(ci_run):
    # Snakemake 7.21 keeps checksums of small inputs: a bare `touch` of an
    # unchanged scene reruns nothing; an edit (here one more newline) does.
    _ok(ci_run.proc)
    scene = ci_run.scenes / "C.json"
    st = os.stat(scene)
    text = scene.read_text()
    try:
        scene.write_text(text + "\n")
        p = ci_run.smk("-n", "--cores", "2")
        _ok(p)
        jobs = _jobs(p)
        assert jobs, p.stdout[-3000:]
        per_run = [(r, o) for r, o in jobs
                   if r not in ("all", "figure", "report", "fidelity_collect", "fidelity_figures", "inside_gap",
                                "rheology_collect", "rheology", "scan", "scan_figures")]
        assert {r for r, _ in per_run} >= {"initialise", "shear", "measure_gr", "spectra", "calibrated_scene"}
        # Run C's own jobs, its other seeds', the fidelity study's runs derived from it, and its calibrated twin's.
        own = re.compile(r"/ci(-calibrated)?/(C/|C~s\d+/|seeds/C~s\d+\.json|scenes/C\.json|"
                         r"fidelity/(le|couette|reading)-C-|studies/scan-ci/C-)")  # and the scan's points of run C
        for rule, outs in per_run:
            for o in outs:
                assert own.search(o), f"{rule} -> {o} is not run C's"
        figs = {os.path.basename(o).split(".")[0] for r, outs in jobs if r == "figure" for o in outs}
        assert figs == {"fig04", "fig05", "fig07"}, figs  # in both profiles
    finally:
        scene.write_text(text)
        os.utime(scene, ns=(st.st_atime_ns, st.st_mtime_ns))
    p = ci_run.smk("-n", "--cores", "2")
    assert "Nothing to be done" in p.stdout + p.stderr


def test_every_figure_draws_on_a_given_axes(ci_run):
    # The figure scripts are functions of their files and an Axes (a notebook's, a test's).
    import importlib

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    import fidelity_figures
    from granular_workflow import fidelity_report
    from granular_workflow import stage_files
    from granular_workflow.figure_list import FIGURES as READS

    _ok(ci_run.proc)
    for fig in FIGURES:
        files = [stage_files.open_h5(str(ci_run.profile_dir / run / name)) for run, name in READS[fig]]
        _, ax = plt.subplots()
        note = importlib.import_module(fig).plot(ax, *files)
        assert note is None or isinstance(note, str)
        assert ax.has_data() or ax.tables or ax.texts, fig
        plt.close("all")
    data = fidelity_report.load(ci_run.profile_dir / "fidelity" / "fidelity.json")
    for name, (draw, layout) in fidelity_figures.FIGURES.items():
        _, axes = plt.subplots(**layout)
        draw(axes, data)
        assert all(ax.has_data() for ax in axes.flat), name
        plt.close("all")


def test_one_stage_by_file_name(ci_run):
    _ok(ci_run.proc)
    target = ci_run.profile_dir / "C" / "spectra.h5"
    os.remove(target)
    p = ci_run.smk("--cores", "2", str(target))
    _ok(p)
    assert target.exists()
    assert [r for r, _ in _jobs(ci_run.smk("-n", "--cores", "2", str(target)))] == []
    # the rest (figures, report) is now older than spectra.h5: rebuild them
    _ok(ci_run.smk("--cores", "2"))


def test_paper_stage_dry_run_needs_only_its_run(ci_run, tmp_path):
    cfg = write_config(tmp_path / "c.yaml", tmp_path / "res", ci_run.scenes)
    with open(cfg) as f:
        c = yaml.safe_load(f)
    c["profiles"]["paper"] = {"scenes": os.path.join(ROOT, "config", "scenes")}
    with open(cfg, "w") as f:
        yaml.safe_dump(c, f)
    (tmp_path / "w").mkdir()
    target = str(tmp_path / "res" / "paper" / "E" / "spectra.h5")
    # --config takes every word after it: the target goes first
    p = snakemake(tmp_path / "w", "-n", "--cores", "2", target, "--config", "profile=paper", config=cfg)
    _ok(p)
    rules = sorted(r for r, _ in _jobs(p))
    assert rules == ["initialise", "shear", "spectra"], rules
    assert all("/paper/E/" in o for _, outs in _jobs(p) for o in outs)


def test_gsd_and_xdmf_by_file_name(ci_run):
    import gsd.hoomd

    _ok(ci_run.proc)
    for stage in ("init", "run"):
        target = ci_run.profile_dir / "E" / f"{stage}.gsd"
        _ok(ci_run.smk("--cores", "1", str(target)))
        with gsd.hoomd.open(str(target), "rb") as t:
            with h5py.File(ci_run.profile_dir / "E" / f"{stage}.h5") as f:
                n = f["/particles/grains/position/value"].shape
            assert len(t) == n[0]
            assert (t[0].particles.typeid == 0).sum() == n[1]
    x = ET.parse(ci_run.profile_dir / "E" / "run.xdmf")
    refs = [d.text for d in x.iter("DataItem") if d.get("Format") == "Binary"]
    assert refs and all(r == "run.h5" for r in refs)


@pytest.mark.parametrize(
    "change, message",
    [
        ({"profile": "nosuch"}, "profile 'nosuch' is not one of the profiles"),
        ({"runs": {"E": ["bogus"]}}, "bogus"),
        ({"profiles": {"ci": {"scenes": "/nonexistent/scenes"}}}, "has no scene"),
        ({"bin": 3}, "3 is not of type 'string'"),
        ({"unknown_key": 1}, "unknown_key"),
    ],
)
def test_bad_config_is_refused(tmp_path, change, message):
    cfg = write_config(tmp_path / "bad.yaml", tmp_path / "res", os.path.join(ROOT, "config", "scenes", "ci"))
    with open(cfg) as f:
        c = yaml.safe_load(f)
    c.update(change)
    with open(cfg, "w") as f:
        yaml.safe_dump(c, f)
    (tmp_path / "w").mkdir()
    p = snakemake(tmp_path / "w", "-n", "--cores", "1", config=cfg)
    assert p.returncode != 0
    assert message in p.stdout + p.stderr, (p.stdout + p.stderr)[-3000:]


def test_slurm_profile_dry_run(ci_run, tmp_path):
    cfg = write_config(tmp_path / "c.yaml", tmp_path / "res", ci_run.scenes)
    (tmp_path / "w").mkdir()
    p = snakemake(tmp_path / "w", "-n", "--profile", os.path.join(ROOT, "config", "profiles", "slurm"), config=cfg)
    _ok(p)
    rules = {r for r, _ in _jobs(p)}
    assert {"initialise", "shear", "spectra", "figure", "report"} <= rules

"""shear_resume.py, every branch, on the real shear and a small scene: no checkpoint (start), a good
checkpoint (resumed), a refused one (kept as .refused, started again), and a resumed run that fails
otherwise (its exit status, the checkpoint left where it is)."""

import json
import os
import shutil
import signal
import subprocess
import sys
import time

import pytest

from conftest import ROOT

BIN = os.path.join(ROOT, "build", "bin")
SCRIPT = os.path.join(ROOT, "workflow", "scripts", "shear_resume.py")
# 400 grains between walls, ended by 1e6 collisions: about a CPU second, long enough to be stopped.
SCENE = {"name": "resume", "seed": 4,
         "geometry": {"kind": "couette", "box": [0.5, 0.5, 0.497], "walls": {"lattice": [10, 10], "speed": 0.994}},
         "grains": {"count": 400, "solid_fraction": 0.45}, "collision": {"restitution": 0.93},
         "run": {"end": {"t_star": 300, "collisions": 1000000}, "sample": {"t_star": 0.01}}}


def write(path, scene):
    with open(path, "w") as f:
        json.dump(scene, f)
    return str(path)


def resume(folder, scene, shear=os.path.join(BIN, "shear")):
    out, log = folder / "run.h5", folder / "shear.log"
    p = subprocess.run([sys.executable, SCRIPT, "--shear", shear, "--config", scene, "--in",
                        str(folder.parent / "init.h5"), "--out", str(out), "--log", str(log)],
                       capture_output=True, text=True, timeout=300)
    return p.returncode, log.read_text()


@pytest.fixture(scope="module")
def made(tmp_path_factory):
    """init.h5 and a good checkpoint: shear stopped by SIGINT once it runs (a later signal if it was too early)."""
    if not os.path.exists(os.path.join(BIN, "shear")):
        pytest.skip("build/bin/shear missing: build first")
    base = tmp_path_factory.mktemp("resume")
    scene = write(base / "scene.json", SCENE)
    subprocess.run([os.path.join(BIN, "initialise"), "--config", scene, "--out", str(base / "init.h5")],
                   check=True, capture_output=True)
    stop = base / "stop"
    for delay in (0.4, 0.8, 1.6, 3.2):
        shutil.rmtree(stop, ignore_errors=True)
        stop.mkdir()
        child = subprocess.Popen([os.path.join(BIN, "shear"), "--config", scene, "--in", str(base / "init.h5"),
                                  "--out", str(stop / "run.h5")], stderr=subprocess.DEVNULL)
        time.sleep(delay)
        child.send_signal(signal.SIGINT)
        child.wait(timeout=120)
        if (stop / "run.h5.checkpoint").exists():
            return base, scene, stop
    pytest.fail("shear left no checkpoint when stopped by SIGINT")


def folder_with_checkpoint(base, stopped, name):
    """A copy of the stopped run's folder: its checkpoint and the partial run beside it (run.h5.tmp-<pid>)."""
    d = base / name
    shutil.copytree(stopped, d)
    return d


def partial(d):
    return [n for n in os.listdir(d) if n.startswith("run.h5.tmp-")]


def test_no_checkpoint_starts(made):
    base, scene, _ = made
    d = base / "fresh"
    d.mkdir()
    (d / "shear.log").write_text("an old log\n")
    rc, log = resume(d, scene)
    assert rc == 0, log
    assert (d / "run.h5").exists()
    assert "an old log" not in log and "workflow:" not in log  # emptied, nothing decided
    assert sorted(os.listdir(d)) == ["run.h5", "shear.log"]


def test_good_checkpoint_resumes(made):
    base, scene, checkpoint = made
    d = folder_with_checkpoint(base, checkpoint, "good")
    rc, log = resume(d, scene)
    assert rc == 0, log
    assert f"workflow: resuming from {d / 'run.h5.checkpoint'}" in log
    assert "resuming at t = " in log and "refused" not in log and "starting again" not in log
    assert sorted(os.listdir(d)) == ["run.h5", "shear.log"]


def test_refused_checkpoint_is_kept_and_the_run_starts_again(made):
    base, _, checkpoint = made
    d = folder_with_checkpoint(base, checkpoint, "refused")
    # Another scene than the checkpoint's (the packing's still: only the run's end differs).
    edited = write(d / "scene.json", dict(SCENE, run=dict(SCENE["run"], end={"t_star": 300, "collisions": 900000})))
    rc, log = resume(d, edited)
    assert rc == 0, log
    kept = d / "run.h5.checkpoint.refused"
    assert kept.read_bytes() == (checkpoint / "run.h5.checkpoint").read_bytes()
    assert f"kept as {d / 'run.h5.checkpoint'}.refused; starting again" in log
    assert log.index("refused (exit 2)") < log.rindex("collisions to t =")  # the new run after the refusal
    assert "900000 collisions to t =" in log  # the edited scene's run, from its start
    left = sorted(set(os.listdir(d)) - set(partial(d)))
    assert left == ["run.h5", "run.h5.checkpoint.refused", "scene.json", "shear.log"]


def test_other_failure_of_the_resumed_run_is_its_exit_status(made, tmp_path):
    base, scene, checkpoint = made
    d = folder_with_checkpoint(base, checkpoint, "broken")
    fake = tmp_path / "shear"
    fake.write_text("#!/bin/sh\necho 'out of memory' >&2\nexit 3\n")
    fake.chmod(0o755)
    rc, log = resume(d, scene, shear=str(fake))
    assert rc == 3
    assert "out of memory" in log and "starting again" not in log
    assert sorted(set(os.listdir(d)) - set(partial(d))) == ["run.h5.checkpoint", "shear.log"]  # kept for later

"""Shared fixtures: the ci profile run once, end to end, in a temporary folder.

The workflow is run with /usr/bin/snakemake from a scratch directory
(--directory), with a config that points at the repository's programs and at
a *copy* of the ci scenes, so that touching a scene never disturbs the
repository. GRANULAR_CI_SCENES overrides the folder copied (default
config/scenes/ci).
"""

import os
import shutil
import subprocess
import time

import pytest
import yaml
from granular_workflow.figure_list import FIGURES as _FIGURES, GAP_FIGURES  # noqa: F401 (tests import it)

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SNAKEFILE = os.path.join(ROOT, "workflow", "Snakefile")
SNAKEMAKE = "/usr/bin/snakemake"
RUNS = ["A", "B", "C", "D", "E", "F", "G"]
FIGURES = list(_FIGURES)
# The ci workflow's wall time is printed and written beside the results, not
# asserted: tests never fail on time (the budget, 5 minutes, is checked by eye).


def snakemake(workdir, *args, config=None, timeout=900):
    cmd = [SNAKEMAKE, "-s", SNAKEFILE, "--directory", str(workdir)]
    if config:
        cmd += ["--configfile", str(config)]
    cmd += list(args)
    return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)


def write_config(path, results, scenes, **extra):
    cfg = {
        "profile": "ci",
        "bin": os.path.join(ROOT, "build", "bin"),
        "results": str(results),
        "profiles": {"ci": {"scenes": str(scenes)}},
    }
    cfg.update(extra)
    with open(path, "w") as f:
        yaml.safe_dump(cfg, f)
    return path


class CiRun:
    def __init__(self, base):
        self.base = base
        self.workdir = base / "work"
        self.results = base / "results"
        self.scenes = base / "scenes"
        self.config = base / "config.yaml"
        self.elapsed = None
        self.proc = None

    @property
    def profile_dir(self):
        return self.results / "ci"

    def smk(self, *args, **kw):
        return snakemake(self.workdir, *args, config=self.config, **kw)


@pytest.fixture(scope="session")
def ci_run(tmp_path_factory):
    if not os.path.exists(os.path.join(ROOT, "build", "bin", "shear")):
        pytest.skip("build/bin/shear missing: build first (cmake -S . -B build && cmake --build build -j2)")
    base = tmp_path_factory.mktemp("ci")
    run = CiRun(base)
    src = os.environ.get("GRANULAR_CI_SCENES", os.path.join(ROOT, "config", "scenes", "ci"))
    shutil.copytree(src, run.scenes)
    run.workdir.mkdir()
    write_config(run.config, run.results, run.scenes)
    t0 = time.monotonic()
    run.proc = run.smk("--cores", "2", timeout=2400)  # a guard, not a budget: a loaded machine is slow
    run.elapsed = time.monotonic() - t0
    print(f"\nci workflow: {run.elapsed:.1f} s wall on 2 cores")
    with open(base / "timing.txt", "w") as f:
        f.write(f"{run.elapsed:.1f}\n")
    return run

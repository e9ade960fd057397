"""The movie of a run (workflow/scripts/movie.py, rule movie): one frame a distinct snapshot, H.264
that ffprobe reads back, its poster the first frame, the same bytes twice; a run with fewer than 2
snapshots or an order.h5 of another run gets one line, exit 2 and no file. The report's movie
(workflow/report/_parts.html, its macro movie): embedded while small, linked beside the page when
large, the twin's beside it. The ci run
E's movie itself, made by the workflow for the report, and what it costs (printed).
"""

import json
import os
import subprocess
import sys

import h5py
import numpy as np
import pytest

from conftest import ROOT
from granular_workflow import templates
from granular_workflow.figure_list import Movie

SCRIPTS = os.path.join(ROOT, "workflow", "scripts")

MOVIE = os.path.join(SCRIPTS, "movie.py")
FFPROBE = "/usr/bin/ffprobe"
GRAINS = 40


def write_run(folder, times, grains=GRAINS, order_times=None, order_grains=None):
    """A run.h5 and order.h5 as the stages lay them out (docs/FORMAT.md, docs/ANALYSIS.md), reduced to
    what the movie reads: the scene, the snapshots' positions and velocities, the classification."""
    scene = {"name": "T", "geometry": {"kind": "couette", "box": [0.5, 0.5, 0.5], "walls": {"speed": 1.0}}}
    rng = np.random.default_rng(1)
    run, order = folder / "run.h5", folder / "order.h5"
    with h5py.File(run, "w") as f:
        f.create_group("parameters").attrs["scene_json"] = json.dumps(scene)
        f.create_group("/particles/grains").attrs["diameter"] = 0.05
        for name in ("position", "velocity"):
            g = f.create_group(f"/particles/grains/{name}")
            g["time"] = np.asarray(times, float)
            g["step"] = np.arange(len(times))
            g["value"] = rng.uniform(0, 0.5, (len(times), grains, 3))
    order_times = times if order_times is None else order_times
    with h5py.File(order, "w") as f:
        f.create_group("parameters").attrs["scene_json"] = json.dumps(scene)
        f["/order/time"] = np.asarray(order_times, float)
        f["/order/crystalline"] = rng.integers(0, 2, (len(order_times), order_grains or grains)).astype(np.uint8)
    return run, order


def make(folder, run, order):
    out, poster = folder / "movie.mp4", folder / "movie-poster.png"
    proc = subprocess.run([sys.executable, MOVIE, "--run", str(run), "--order", str(order), "--out", str(out),
                           "--poster", str(poster)], capture_output=True, text=True, timeout=300,
                          env=dict(os.environ, MPLBACKEND="Agg"))
    return proc, out, poster


def probe(path):
    proc = subprocess.run([FFPROBE, "-v", "error", "-count_frames", "-show_entries",
                           "stream=codec_name,width,height,nb_read_frames:format=duration", "-of", "json", str(path)],
                          capture_output=True, text=True, check=True)
    info = json.loads(proc.stdout)
    return info["streams"][0], float(info["format"]["duration"])


def test_one_frame_a_snapshot(tmp_path):
    # the final state repeats the last snapshot's time, as shear writes it; the first is not classified
    run, order = write_run(tmp_path, [0.05, 0.1, 0.15, 0.15], order_times=[0.1, 0.15])
    proc, out, poster = make(tmp_path, run, order)
    assert proc.returncode == 0, proc.stderr
    stream, duration = probe(out)
    assert stream["codec_name"] == "h264" and int(stream["nb_read_frames"]) == 3
    assert duration == pytest.approx(3.0)  # a frame a second for so few snapshots
    from PIL import Image

    with Image.open(poster) as im:
        assert im.size == (stream["width"], stream["height"])
    assert sorted(p.name for p in tmp_path.iterdir()) == ["movie-poster.png", "movie.mp4", "order.h5", "run.h5"]
    first = out.read_bytes()
    again = tmp_path / "again"
    again.mkdir()
    proc, out2, _ = make(again, run, order)
    assert proc.returncode == 0 and out2.read_bytes() == first


@pytest.mark.parametrize("times", [[0.15], [0.15, 0.15]])
def test_fewer_than_two_snapshots_is_one_line_and_no_file(tmp_path, times):
    run, order = write_run(tmp_path, times)
    proc, out, poster = make(tmp_path, run, order)
    assert proc.returncode == 2
    assert proc.stderr.count("\n") == 1 and "expected at least 2" in proc.stderr and str(run) in proc.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["order.h5", "run.h5"]


def test_an_order_file_of_another_run_is_refused(tmp_path):
    run, order = write_run(tmp_path, [0.05, 0.1], order_grains=GRAINS + 1)
    proc, out, poster = make(tmp_path, run, order)
    assert proc.returncode == 2 and proc.stderr.count("\n") == 1 and "/order/crystalline" in proc.stderr
    assert not out.exists() and not poster.exists()


def _movie(tmp_path, twin=False):
    files = []
    for folder in ("ci", "ci-calibrated") if twin else ("ci",):
        d = tmp_path / folder / "E"
        d.mkdir(parents=True)
        (d / "movie.mp4").write_bytes(b"\0" * 100)
        (d / "movie-poster.png").write_bytes(b"png")
        files.append((str(d / "movie.mp4"), str(d / "movie-poster.png"), f"../{folder}/E/movie.mp4"))
    m = Movie("E", "caption", *files[0])
    if twin:
        m.twin_path, m.twin_poster, m.twin_href = files[1]
    return m


def movie_html(m):
    return str(templates.macro("movie")(m))


def test_the_report_embeds_a_small_movie_and_links_a_large_one(tmp_path, monkeypatch):
    shown = movie_html(_movie(tmp_path))
    assert shown.count("<video") == 1 and 'src="data:video/mp4;base64,' in shown
    assert 'poster="data:image/png;base64,' in shown
    monkeypatch.setattr(templates, "EMBED_VIDEO_BYTES", 99)
    assert 'src="../ci/E/movie.mp4"' in movie_html(_movie(tmp_path / "large"))


def test_the_twins_movie_stands_beside_it(tmp_path):
    shown = movie_html(_movie(tmp_path, twin=True))
    assert shown.count("<video") == 2 and "calibrated" in shown and 'class="pair"' in shown
    assert movie_html(Movie("E", "c", str(tmp_path / "none.mp4"), "", "")) == ""


def test_the_ci_movie_of_run_e(ci_run):
    assert ci_run.proc.returncode == 0, ci_run.proc.stderr[-3000:]
    folder = ci_run.profile_dir / "E"
    with h5py.File(folder / "run.h5") as f:
        snapshots = len(np.unique(f["/particles/grains/position/time"][()]))
    stream, duration = probe(folder / "movie.mp4")
    assert int(stream["nb_read_frames"]) == snapshots >= 2 and duration > 0
    assert f"movie: {snapshots} snapshots of" in (folder / "logs" / "movie.log").read_text()
    with open(folder / "benchmarks" / "movie.tsv") as f:
        cost = dict(zip(*(line.rstrip("\n").split("\t") for line in f)))
    print(f"\nci run E's movie: {snapshots} frames, {os.path.getsize(folder / 'movie.mp4')} bytes, "
          f"{float(cost['s']):.1f} s wall, {cost['cpu_time']} CPU s")

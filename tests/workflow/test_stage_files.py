"""The readers of workflow/scripts/granular_workflow/stage_files.py against files whose contents are known
(written here with h5py, as a stage lays them out: docs/FORMAT.md), their refusals,
and the statistics helpers against closed forms. Parametrised, one case a row."""

import json
import math

import h5py
import numpy as np
import pytest

from granular_workflow import stage_files


def _run_file(path, *, strings_as="fixed", free_times=True, repeats=True):
    scene = {"name": "t", "geometry": {"kind": "couette", "box": [0.5, 0.5, 0.497], "walls": {"speed": 0.994}}}
    with h5py.File(path, "w") as f:
        p = f.create_group("parameters")
        text = json.dumps(scene)
        if strings_as == "fixed":
            p.attrs["scene_json"] = np.bytes_(text)
        else:
            p.attrs["scene_json"] = text  # h5py's default: variable-length UTF-8
        p.attrs["cpu_seconds"] = 2.5
        g = f.create_group("/particles/grains")
        g.attrs["diameter"] = 0.05
        for wall, level in (("top", 2.0), ("bottom", 4.0)):
            o = f.create_group(f"/observables/wall_normal_stress_{wall}")
            o["time"] = np.arange(5.0)
            o["value"] = np.full(5, level)
        c = f.create_group("/statistics/collisions")
        c.attrs["total"] = 10
        c.attrs["counted"] = 8
        c.attrs["repeats"] = 2
        c.attrs["counted_virial"] = 4.0
        c.attrs["repeat_virial"] = 1.0
        if free_times:
            f["/statistics/free_time/edges"] = np.array([1e-4, 1e-3, 1e-2])
            f["/statistics/free_time/counts"] = np.array([1, 3], dtype=np.uint64)
            f["/statistics/mean_free_time"] = np.array([4e-3])
        if free_times and repeats:
            f["/statistics/free_time/repeat_counts"] = np.array([1, 0], dtype=np.uint64)
            f["/statistics/impulse/edges"] = np.array([1e-4, 1e-3, 1e-2])
            f["/statistics/impulse/counts"] = np.array([5, 3], dtype=np.uint64)
            f["/statistics/impulse/repeat_counts"] = np.array([2, 0], dtype=np.uint64)
            f["/statistics/repeat_gap/counts"] = np.array([1, 1], dtype=np.uint64)
    return path


@pytest.mark.parametrize("strings_as", ["fixed", "variable"])
def test_scene_and_parameters_in_either_string_form(tmp_path, strings_as):
    f = stage_files.open_h5(_run_file(tmp_path / "run.h5", strings_as=strings_as))
    assert stage_files.scene(f)["geometry"]["kind"] == "couette"
    assert stage_files.cpu_seconds(f) == 2.5
    assert stage_files.diameter(f) == 0.05


@pytest.mark.parametrize("wall, level", [("top", 2.0), ("bottom", 4.0), ("mean", 3.0)])
def test_wall_stress(tmp_path, wall, level):
    t, p = stage_files.stress(stage_files.open_h5(_run_file(tmp_path / "run.h5")), wall)
    assert len(t) == 5 and np.all(p == level)


def test_free_times_and_repeats(tmp_path):
    f = stage_files.open_h5(_run_file(tmp_path / "run.h5"))
    edges, counts = stage_files.free_times(f)
    assert list(counts) == [1.0, 3.0] and len(edges) == 3
    assert stage_files.mean_free_time(f) == 4e-3
    # a quarter of the free times lie below 1e-3 s (the first bin's upper edge)
    assert stage_files.fraction_free_below(f, 1e-3) == pytest.approx(0.25)
    r = stage_files.repeats(f)
    assert r["share"] == pytest.approx(2 / 8)
    assert r["free_time_share"] == pytest.approx(1 / 4)
    assert r["virial_share"] == pytest.approx(1 / 4)


@pytest.mark.parametrize("free_times, repeats, mft_nan, repeats_none", [
    (True, True, False, False),
    (True, False, False, True),   # a file that predates the repeat statistics
    (False, False, True, True),   # a run that recorded no free times
])
def test_what_older_or_smaller_runs_lack(tmp_path, free_times, repeats, mft_nan, repeats_none):
    f = stage_files.open_h5(_run_file(tmp_path / "run.h5", free_times=free_times, repeats=repeats))
    assert math.isnan(stage_files.mean_free_time(f)) == mft_nan
    assert (stage_files.repeats(f) is None) == repeats_none
    assert (stage_files.repeat_free_times(f) is None) == (not (free_times and repeats))


@pytest.mark.parametrize("content, error", [
    (b"not an HDF5 file", OSError),
    (b"", OSError),
])
def test_open_refuses_what_is_not_hdf5(tmp_path, content, error):
    p = tmp_path / "bad.h5"
    p.write_bytes(content)
    with pytest.raises(error):
        stage_files.open_h5(p)


def test_missing_paths_are_key_errors_naming_them(tmp_path):
    with h5py.File(tmp_path / "empty.h5", "w"):
        pass
    f = stage_files.open_h5(tmp_path / "empty.h5")
    with pytest.raises(KeyError, match="statistics"):
        stage_files.free_times(f)
    with pytest.raises(KeyError, match="wall_normal_stress_top"):
        stage_files.stress(f, "top")


@pytest.mark.parametrize("name, particles, path", [
    ("position", "grains", "/particles/grains/position"),
    ("velocity", "grains", "/particles/grains/velocity"),
    ("position", "walls", "/particles/walls/position"),
])
def test_element_paths(name, particles, path):
    assert stage_files.element(name, particles) == path


@pytest.mark.parametrize("geometry, gamma, seconds", [
    ({"kind": "couette", "box": [1, 1, 0.5], "walls": {"speed": 2.0}}, 8.0, 0.25),
    ({"kind": "lees-edwards", "box": [1, 1, 1], "shear_rate": 4.0}, 4.0, 0.25),
    ({"kind": "periodic", "box": [1, 1, 1]}, 0.0, 1.0),
])
def test_time_units(geometry, gamma, seconds):
    sc = {"geometry": geometry}
    assert stage_files.shear_rate(sc) == gamma
    assert stage_files.seconds_per_time_unit(sc) == seconds


@pytest.mark.parametrize("window, t0, t1, expected", [
    ((2, 8), 0, 10, (2, 8, False)),          # inside the data: as given
    ((5, 20), 0, 10, (5, 10, True)),         # half outside: clipped
    ((150, 165), 0, 10, (6.0, 6.6, True)),   # a paper window on a short run: mapped by fractions of 250 t*
])
def test_clip_window(window, t0, t1, expected):
    lo, hi, clipped = stage_files.clip_window(window, t0, t1)
    assert (lo, hi) == pytest.approx(expected[:2]) and clipped == expected[2]


def test_block_error_of_white_noise_is_sigma_over_root_n():
    rng = np.random.default_rng(1)
    x = rng.normal(0, 2.0, 100000)
    assert stage_files.block_error(x) == pytest.approx(2.0 / math.sqrt(len(x)), rel=0.5)
    assert math.isnan(stage_files.block_error([1.0, 2.0]))


@pytest.mark.parametrize("x, skew", [
    ([1.0, 2.0, 3.0], 0.0),
    ([0.0, 0.0, 0.0, 1.0], 2.0 / math.sqrt(3.0)),  # a two-point law with p = 1/4: (1 - 2p) / sqrt(p (1 - p))
    ([5.0, 5.0], float("nan")),
])
def test_skewness(x, skew):
    s = stage_files.skewness(x)
    assert (math.isnan(s) and math.isnan(skew)) or s == pytest.approx(skew)

"""Readers for the stage outputs (run.h5, gr.h5, order.h5, spectra.h5).

Plain h5py; every function takes an open h5py.File or a path. Shared by the
figure scripts, the exports and the report so that each HDF5 path of the
contract (docs/FORMAT.md) is spelled in one place.
"""

import json

import h5py
import numpy as np


def open_h5(path):
    return h5py.File(path, "r")


def need(f, path):
    """f[path], or a KeyError naming the file and the path."""
    if path not in f:
        raise KeyError(f"{f.filename}: {path}: missing; expected it as the stages write it (docs/FORMAT.md)")
    return f[path]


def _str(v):
    if isinstance(v, bytes):
        return v.decode()
    if isinstance(v, np.ndarray) and v.dtype.kind in "SO":
        return _str(v.item())
    return v


def scene(f):
    """The scene after defaults, as recorded by the stage that wrote f."""
    s = _str(need(f, "/parameters").attrs["scene_json"])
    # Some writers wrap the JSON in a bytes repr: b'...'
    if s.startswith("b'") and s.endswith("'"):
        s = s[2:-1]
    return json.loads(s)


def parameters(f):
    return {k: _str(v) for k, v in need(f, "/parameters").attrs.items() if k != "scene_json"}


def attrs(obj):
    return {k: _str(v) for k, v in obj.attrs.items()}


def stress(f, wall="top", kind="wall_normal_stress"):
    """(t, P) of one wall, or of the mean of both walls for wall='mean'."""
    if wall == "mean":
        t, top = stress(f, "top", kind)
        _, bottom = stress(f, "bottom", kind)
        n = min(len(top), len(bottom))
        return t[:n], 0.5 * (top[:n] + bottom[:n])
    g = need(f, f"/observables/{kind}_{wall}")
    return g["time"][()], g["value"][()]


def element(name, particles="grains"):
    """The H5MD path of a time-dependent element: element("position") is /particles/grains/position
    (with step, time and value inside); particles="walls" for the walls'."""
    return f"/particles/{particles}/{name}"


def diameter(f):
    return float(need(f, "/particles/grains").attrs["diameter"])


def box(f):
    """Lx, Ly, Lz: the diagonal of the grains' box vectors (edges, frames x 3 x 3) at the last frame."""
    return np.diagonal(need(f, "/particles/grains/box/edges/value")[-1]).copy()


def frames(f, name="position"):
    g = need(f, element(name))
    return g["time"][()], g["value"]


def is_couette(sc):
    return sc["geometry"]["kind"] == "couette"


def is_lees_edwards(sc):
    return sc["geometry"]["kind"] == "lees-edwards"


def shear_rate(sc):
    """2U/Lz between walls, the imposed rate under Lees-Edwards, 0 otherwise (1/s)."""
    g = sc["geometry"]
    if is_lees_edwards(sc):
        return float(g["shear_rate"])
    if is_couette(sc):
        return 2 * g["walls"]["speed"] / g["box"][2]
    return 0.0


def seconds_per_time_unit(sc):
    """Seconds per unit of the files' time axis: Lz / U for Couette scenes, 1 / gamma under
    Lees-Edwards, 1 otherwise."""
    if is_couette(sc):
        return sc["geometry"]["box"][2] / sc["geometry"]["walls"]["speed"]
    if is_lees_edwards(sc):
        return 1.0 / shear_rate(sc)
    return 1.0


def observable(f, name):
    """(time, value) of /observables/<name>."""
    g = need(f, f"/observables/{name}")
    return g["time"][()], g["value"][()]


def mean_free_time(f):
    """Seconds between successive collisions of a grain, over the recorded free times; NaN where the
    run recorded none."""
    p = "/statistics/mean_free_time"
    return float(np.ravel(f[p][()])[0]) if p in f else float("nan")


def free_times(f):
    """(edges, counts) of the free-time histogram (seconds)."""
    return need(f, "/statistics/free_time/edges")[()], need(f, "/statistics/free_time/counts")[()].astype(float)


def repeat_free_times(f):
    """Counts of the free times that ended in a repeat collision, on free_times' edges; None in files
    that predate them."""
    p = "/statistics/free_time/repeat_counts"
    return f[p][()].astype(float) if p in f else None


def repeats(f):
    """Repeat collisions (the pair met among a grain's last four collisions) from run.free_times on, or None if
    the file predates them: their share of the collisions, of the free times and of the collisional virial, the
    free-time and impulse histograms (all and repeats) and the times since the pair last met, on shared edges."""
    if "/statistics/impulse" not in f:
        return None
    a = attrs(need(f, "/statistics/collisions"))
    _, free = free_times(f)
    free_repeat = repeat_free_times(f)
    imp = need(f, "/statistics/impulse/counts")[()].astype(float)
    imp_repeat = need(f, "/statistics/impulse/repeat_counts")[()].astype(float)
    counted = float(a["counted"])
    return {
        "share": float(a["repeats"]) / counted if counted else float("nan"),
        "free_time_share": float(free_repeat.sum() / free.sum()) if free.sum() else float("nan"),
        "virial_share": float(a["repeat_virial"] / a["counted_virial"]) if a["counted_virial"] else float("nan"),
        "edges": need(f, "/statistics/impulse/edges")[()],
        "free_counts": free, "free_repeat_counts": free_repeat,
        "impulse_counts": imp, "impulse_repeat_counts": imp_repeat,
        "gap_counts": need(f, "/statistics/repeat_gap/counts")[()].astype(float),
    }


def cumulative(counts):
    """Fraction of a histogram's counts below each of its edges (0 at the first, 1 at the last)."""
    return np.concatenate([[0.0], np.cumsum(counts)]) / np.sum(counts)


def survival(counts):
    """Survival at each edge of a free-time histogram: P(free time > t)."""
    return 1.0 - cumulative(counts)


def fraction_free_below(f, seconds):
    """Fraction of the recorded free times below `seconds`, interpolated on the log bins."""
    e, c = free_times(f)
    cum = cumulative(c)
    return float(np.interp(np.log10(seconds), np.log10(np.maximum(e, 1e-300)), cum))


def cpu_seconds(f):
    return float(need(f, "/parameters").attrs["cpu_seconds"])


def collisions(f):
    return attrs(need(f, "/statistics/collisions"))


def crystalline_fraction(f):
    """Fraction of the grains counted crystalline (ten Wolde-Frenkel) in each analysed snapshot of order.h5."""
    return need(f, "/order/frames/crystalline_fraction")[()]


def clip_window(window, t0, t1, min_fraction=0.2):
    """A [lo, hi] window clipped to the data's range [t0, t1].

    A window that lies wholly or mostly outside the data (a paper window on a
    short reduced run) is mapped onto the data by the same fractions of the
    paper's 250 t*-long run, so that e.g. 150 <= t* <= 165 of 250 becomes
    0.6 to 0.66 of the run. Returns (lo, hi, clipped_flag)."""
    lo, hi = float(window[0]), float(window[1])
    a, b = max(lo, t0), min(hi, t1)
    if b - a >= min_fraction * (hi - lo):
        return a, b, (a, b) != (lo, hi)
    span = 250.0
    return t0 + (t1 - t0) * lo / span, t0 + (t1 - t0) * min(hi, span) / span, True


def block_error(x, nblocks=10):
    """Standard error of the mean of a correlated series by block averaging."""
    x = np.asarray(x, dtype=float)
    n = len(x) // nblocks
    if n < 1:
        return float("nan")
    b = x[: n * nblocks].reshape(nblocks, n).mean(axis=1)
    return float(b.std(ddof=1) / np.sqrt(nblocks))


def skewness(x):
    x = np.asarray(x, dtype=float)
    d = x - x.mean()
    m2 = np.mean(d**2)
    return float(np.mean(d**3) / m2**1.5) if m2 > 0 else float("nan")


def block_skewness_error(x, nblocks=10):
    x = np.asarray(x, dtype=float)
    n = len(x) // nblocks
    if n < 3:
        return float("nan")
    s = [skewness(b) for b in x[: n * nblocks].reshape(nblocks, n)]
    return float(np.std(s, ddof=1) / np.sqrt(nblocks))

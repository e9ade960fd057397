"""The speed-against-accuracy sweep (issue 6): its points and their scenes.

A sweep of one paper run (B, E) is read from config.yaml's
`tradeoff.<profile>.runs.<run>` and expanded into points:

- `grid`: every size (Lx = Ly) by every run length t*, at the base's
  transient, sample interval and tc;
- `transient`, `sample`, `tc`: one knob at a time, the rest at the base;
- `reference`: the largest and longest run, which every other point is
  measured against.

A point is a shear run (`Sim`: size, t*, sample interval, tc, seed) plus an
analysis window (the discarded transient). Points that differ only in their
transient share one run; runs that differ only in t*, sample or tc share one
packing (init.h5: shear needs only the same grains and box).

Used by workflow/rules/tradeoff.smk (at parse time, so a bad sweep stops
before any job) and by the scene rule, which writes derived scene files.
`study` reads a finished sweep's findings back (tradeoff.h5) for the pages:
the cheapest point for each accuracy, the ci run's point, the finite-size
comparison with its decisions (how many sigma, whether the shapes differ);
the templates (workflow/report/) only spell them.
"""

import copy
import json
import math
import os
import re
from dataclasses import dataclass
from typing import Optional

import h5py
import numpy as np


class SweepError(ValueError):
    pass


def _num(x):
    """The shortest spelling that reads back as the same float (file names carry the knobs)."""
    r = repr(float(x))
    return r[:-2] if r.endswith(".0") else r


@dataclass(frozen=True)
class Sim:
    run: str
    size: float
    t_star: float
    sample: float
    tc: Optional[float]
    seed: int

    @property
    def init_id(self):
        return f"L{_num(self.size)}-s{self.seed}"

    @property
    def sim_id(self):
        tc = "none" if self.tc is None else _num(self.tc)
        return f"L{_num(self.size)}_T{_num(self.t_star)}_dt{_num(self.sample)}_tc{tc}-s{self.seed}"

    @staticmethod
    def from_id(run, sim_id):
        """The Sim a sim_id names (exactly: the id spells every knob)."""
        m = re.fullmatch(r"L([^_]+)_T([^_]+)_dt([^_]+)_tc([^_]+)-s([0-9]+)", sim_id)
        if not m:
            raise SweepError(f"'{sim_id}' is not a sweep run id (L<size>_T<t*>_dt<sample>_tc<tc|none>-s<seed>)")
        size, t, dt, tc, seed = m.groups()
        return Sim(run, float(size), float(t), float(dt), None if tc == "none" else float(tc), int(seed))


@dataclass(frozen=True)
class Point:
    axis: str  # reference, grid, transient, sample or tc
    run: str
    size: float
    t_star: float
    transient: float
    sample: float
    tc: Optional[float]
    seeds: tuple

    def sims(self):
        return [Sim(self.run, self.size, self.t_star, self.sample, self.tc, s) for s in self.seeds]

    @property
    def key(self):
        """What the point measures, independent of the knob it was made for."""
        return (self.size, self.t_star, self.transient, self.sample, self.tc)


def _where(profile, run, key=None):
    w = f"config/config.yaml: tradeoff.{profile}.runs.{run}"
    return w + (f".{key}" if key else "")


def points(profile, run, spec, base_scene):
    """Every point of the sweep of `run`, the reference first; duplicates merged (first axis wins)."""
    b = spec["base"]
    coll = base_scene.get("collision", {})
    base_tc = b.get("tc", coll.get("tc"))
    base_sample = b.get("sample", base_scene["run"]["sample"]["t_star"])
    seeds = tuple(spec["seeds"])
    ref = spec["reference"]

    def point(axis, size=None, t_star=None, transient=None, sample=None, tc="base", seeds=seeds):
        return Point(axis, run,
                     float(b["size"] if size is None else size),
                     float(b["t_star"] if t_star is None else t_star),
                     float(b["transient"] if transient is None else transient),
                     float(base_sample if sample is None else sample),
                     base_tc if tc == "base" else tc,
                     tuple(seeds))

    out = [point("reference", ref["size"], ref["t_star"], ref.get("transient"), ref.get("sample"),
                 seeds=ref.get("seeds", [seeds[0]]))]
    for size in spec.get("size", [b["size"]]):
        for t in spec.get("t_star", [b["t_star"]]):
            out.append(point("grid", size, t))
    out.append(point("grid"))  # the base itself, if the grid misses it
    out += [point("transient", transient=x) for x in spec.get("transient", [])]
    out += [point("sample", sample=x) for x in spec.get("sample", [])]
    out += [point("tc", tc=x) for x in spec.get("tc", [])]
    seen, unique = set(), []
    for p in out:
        if (p.key, p.seeds) not in seen:
            seen.add((p.key, p.seeds))
            unique.append(p)
    for p in unique:
        check(profile, run, p, base_scene)
    return unique


def _lattice(base_scene, size):
    """Wall hemispheres per side at cross-section `size`: the base's spacing kept exactly."""
    g = base_scene["geometry"]
    out = []
    for k in range(2):
        n = g["walls"]["lattice"][k] * size / g["box"][k]
        if abs(n - round(n)) > 1e-9 or round(n) < 1:
            raise SweepError(f"size {size:g} gives {n:g} wall hemispheres along {'xy'[k]}; "
                             f"expected a whole number (the base has {g['walls']['lattice'][k]} per {g['box'][k]:g})")
        out.append(int(round(n)))
    return out


def grains(base_scene, size):
    """round(N0 Lx Ly / (Lx0 Ly0)): the base's grains per unit cross-section (4296 per unit area)."""
    g = base_scene["geometry"]["box"]
    return int(round(base_scene["grains"]["count"] * size * size / (g[0] * g[1])))


def _samples(p):
    return int(math.floor((p.t_star - p.transient) / p.sample + 1e-9))


def check(profile, run, p, base_scene):
    where = _where(profile, run)
    if not base_scene["geometry"]["kind"] == "couette":
        raise SweepError(f"{where}: the base scene of run {run} is not a Couette scene (no P* to measure)")
    if p.transient >= p.t_star:
        raise SweepError(f"{where}: transient {p.transient:g} is not shorter than the run ({p.t_star:g} t*) "
                         f"of the {p.axis} point")
    try:
        _lattice(base_scene, p.size)
    except SweepError as e:
        raise SweepError(f"{where}: {e}")
    if _samples(p) < 16:
        raise SweepError(f"{where}: the {p.axis} point (t* {p.transient:g} to {p.t_star:g}, sample {p.sample:g}) "
                         f"has {_samples(p)} stress samples after its transient; expected at least 16 (spectra)")


def reference(pts):
    return pts[0]


def check_reference(profile, run, pts):
    """The reference must be the largest and longest run of the sweep."""
    ref = reference(pts)
    for p in pts[1:]:
        if p.size > ref.size or p.t_star > ref.t_star:
            raise SweepError(f"{_where(profile, run, 'reference')}: the {p.axis} point (size {p.size:g}, "
                             f"t* {p.t_star:g}) is larger or longer than the reference "
                             f"(size {ref.size:g}, t* {ref.t_star:g})")


def derived_scene(base_scene, sim, transient):
    """The base scene with the point's knobs turned, its observers trimmed to what the sweep reads."""
    s = copy.deepcopy(base_scene)
    s["seed"] = int(sim.seed)
    g = s["geometry"]
    g["box"] = [sim.size, sim.size, g["box"][2]]
    g["walls"]["lattice"] = _lattice(base_scene, sim.size)
    s["grains"]["count"] = grains(base_scene, sim.size)
    c = s.setdefault("collision", {})
    if sim.tc is None:
        c.pop("tc", None)
    else:
        c["tc"] = sim.tc
    r = s["run"]
    T, dt = sim.t_star, sim.sample
    r["end"] = {"t_star": T}
    r["sample"] = {"t_star": dt}
    # Three snapshots after the transient (crystal fraction); no trajectory:
    # the sweep does not read one, and an observer that is off costs nothing.
    r["snapshots"] = {"t_star": [transient + (T - transient) * k / 3 for k in (1, 2)] + [T]}
    r.pop("trajectory", None)
    # Free times after the transient only, like every other measurement of the point.
    r["free_times"] = {"t_star": transient} if transient > 0 else True
    a = s.setdefault("analysis", {})
    a.pop("gr", None)
    sp = a.setdefault("spectra", {})
    n = int(math.floor((T - transient) / dt + 1e-9))
    sp["window"] = [transient, T]
    sp["stft_window"] = [transient, T]
    # Welch segments of at least 16 samples and an STFT segment inside the
    # window: what the spectra stage accepts for the shortest runs.
    sp["welch_segments"] = max(1, min(sp.get("welch_segments", 8), 2 * n // 16 - 1))
    seg = sp.get("stft_segment", 2.0)
    sp["stft_segment"] = min(max(seg, 8 * dt), max(8 * dt, 0.5 * (T - transient)))
    a["order"] = dict(a.get("order", {}), window=[transient, T])
    return s


def write_if_changed(path, obj):
    """Write JSON only when it differs, so an unchanged scene keeps its time stamp."""
    text = json.dumps(obj, indent=2, sort_keys=True) + "\n"
    if os.path.exists(path) and open(path).read() == text:
        return
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def packing_sim(s):
    """The run whose scene makes the packing of `s`: only grains, box, walls and seed matter to it."""
    return Sim(s.run, s.size, 1.0, 1.0 / 64, None, s.seed)


def manifest_entry(p, paths):
    """A point as plain JSON for the collect script: knobs and the files of each seed."""
    return {
        "axis": p.axis, "run": p.run, "size": p.size, "t_star": p.t_star, "transient": p.transient,
        "sample": p.sample, "tc": p.tc, "seeds": list(p.seeds), "files": paths,
    }


TARGETS = (1, 2, 5, 10, 20, 50)  # percent, for the mean P* table


def read(path):
    out = {}
    with h5py.File(path, "r") as f:
        for run in f:
            g = f[run]
            pts = {k: g["points"][k][()] for k in g["points"]}
            pts["axis"] = np.array([x.decode() if isinstance(x, bytes) else x for x in pts["axis"]])
            out[run] = {"points": pts, "reference": dict(g["reference"].attrs),
                        "finite_size": dict(g["finite_size"].attrs)}
    return out


def cheapest(d):
    """For each target X of TARGETS, the cheapest point of the sweep that gets the mean P* within X %
    (rms over seeds): {"floor": the reference's own error in %, "rows": [(X, point, resolved)], "missed":
    the X no point reaches, "best": the most accurate point (None without any)}. A target under twice
    the floor is not resolved by the sweep (resolved False)."""
    p, ref = d["points"], d["reference"]
    floor = 100 * ref["mean_P_error"] / abs(ref["mean_P"])
    rows, missed = [], []
    cand = np.where((p["is_reference"] == 0) & np.isfinite(p["err_mean_P"]))[0]
    for x in TARGETS:
        ok = [i for i in cand if 100 * p["err_mean_P"][i] <= x]
        if not ok:
            missed.append(x)
            continue
        rows.append((x, min(ok, key=lambda k: p["cpu"][k]), x >= 2 * floor))
    best = min(cand, key=lambda i: p["err_mean_P"][i]) if len(cand) else None
    return {"floor": floor, "rows": rows, "missed": missed, "best": best}


def finite_size(fs):
    """The finite-size comparison (tradeoff.h5 finite_size) with what follows from it: the larger's mean
    P* less the smaller's (difference, in % of the smaller's: relative) and by how many standard errors
    (sigma, NaN without an error); whether the standardised PDFs' shapes differ beyond twice the
    seed-to-seed KS distance (shape_differs, None with one seed: no noise floor); whether the
    crystalline fractions were measured (crystal)."""
    out = dict(fs)
    if not fs.get("available"):
        return out
    dm = fs["large_mean_P"] - fs["small_mean_P"]
    se = math.hypot(fs["small_mean_P_error"], fs["large_mean_P_error"])
    floor = fs["ks_shape_between_seeds"]
    out.update(difference=dm, relative=100 * dm / fs["small_mean_P"],
               sigma=abs(dm) / se if se > 0 else float("nan"),
               shape_differs=bool(fs["ks_shape"] > 2 * floor) if math.isfinite(floor) else None,
               crystal=math.isfinite(fs.get("large_crystal", float("nan"))))
    return out


def ci_point(run, ci_scenes):
    """(size, t*) of the ci profile's run, to find it among the sweep's points."""
    if not ci_scenes:
        return None
    path = os.path.join(ci_scenes, f"{run}.json")
    if not os.path.exists(path):
        return None
    s = json.load(open(path))
    return s["geometry"]["box"][0], s["run"]["end"].get("t_star")


def ci_index(p, cp):
    """The sweep point that is the ci run (its size and t*, not the reference), None if there is none."""
    hit = [] if cp is None else [
        i for i in range(len(p["axis"]))
        if abs(p["size"][i] - cp[0]) < 1e-9 and abs(p["t_star"][i] - cp[1]) < 1e-9 and p["is_reference"][i] == 0]
    return hit[0] if hit else None


@dataclass
class Tradeoff:
    profile: str
    runs: dict  # run -> read's record with its "cheapest", "ci", "with_low_slope" and "finite_size" finding
    figures: list  # one a run, each a dict of figure_list.Figure's fields (see study)


def study(path, figdir, profile, ci_scenes=None):
    """The section's data (Tradeoff): each run's points, reference and finite-size finding with its
    cheapest points, its ci point (None where the ci run is no point of the sweep), how many points have
    a low-frequency slope, and its figure."""
    data = read(path)
    for run, d in data.items():
        d["cheapest"] = cheapest(d)
        d["ci"] = ci_index(d["points"], ci_point(run, ci_scenes))
        d["with_low_slope"] = int(np.isfinite(d["points"]["err_slope_low"]).sum())
        d["finite_size"] = finite_size(d["finite_size"])
    # Each figure as a dict of figure_list.Figure's fields, which the templates read alike: this module
    # imports no page code, so a page's change reruns none of the sweep's jobs (rules/common.smk: code).
    figs = [{"name": f"tradeoff_{run}", "path": os.path.join(figdir, f"tradeoff_{run}.png"), "twin_path": None,
             "caption": f"accuracy against cost of run {run}'s sweep; the line is the Pareto front."} for run in data]
    return Tradeoff(profile, data, figs)

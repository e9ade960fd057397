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
"""

import copy
import json
import math
import os
import re
from dataclasses import dataclass
from typing import Optional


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

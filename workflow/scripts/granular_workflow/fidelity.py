"""The fidelity study's runs (docs/FIDELITY.md), derived from the config when
the workflow is parsed, as scenes keyed by a name that says what each is.

Families:
  theory   smooth spheres in Lees-Edwards shear over (restitution, solid
           fraction): our engine against kinetic theory and a peer;
  le       the collision laws of the paper's runs in Lees-Edwards shear at the
           scan's solid fractions, the grains as large as in the run's cell;
  couette  the paper's runs between their walls at the scan's solid fractions;
  reading  a paper run under one reading of what the paper left open (its
           solid fraction counted on another volume, the diameter fixed by the
           wall lattice, a regular wall, the start).
Every scene keeps the base scene's seed unless the config lists seeds.
"""

import math

from . import study_file
from .formatting import short
from .studies import couette_scene, le_scene, theory_scene


class FidelityError(ValueError):
    pass


def gap_fraction(base, phi_gap):
    """phi over the whole cell when phi_gap counts the grains in the gap between the hemispheres' tops."""
    lx, ly, lz = base["geometry"]["box"]
    n = base["grains"]["count"]
    # sigma solves n pi sigma^3 / 6 = phi_gap lx ly (lz - sigma): fixed point from the full-cell sigma.
    sigma = (6 * phi_gap * lx * ly * lz / (math.pi * n)) ** (1 / 3)
    for _ in range(100):
        sigma = (6 * phi_gap * lx * ly * (lz - sigma) / (math.pi * n)) ** (1 / 3)
    return n * math.pi * sigma**3 / 6 / (lx * ly * lz)


def free_fraction(base, phi_free):
    """phi over the whole cell when phi_free counts the volume the wall hemispheres leave."""
    lx, ly, lz = base["geometry"]["box"]
    n = base["grains"]["count"]
    nx, ny = base["geometry"]["walls"]["lattice"]
    hemispheres = 2 * nx * ny
    # n v = phi_free (V - hemispheres v / 2), v = pi sigma^3 / 6, so phi = n v / V.
    v = phi_free * lx * ly * lz / (n + phi_free * hemispheres / 2)
    return n * v / (lx * ly * lz)


def reading_scenes(base, spec, seed):
    """One scene per reading of the paper's cell, keyed by the reading's tag."""
    phi = base["grains"]["solid_fraction"]
    out = {}
    out["phi-gap"] = couette_scene(base, gap_fraction(base, phi), spec, seed, "phi-gap")
    out["phi-free"] = couette_scene(base, free_fraction(base, phi), spec, seed, "phi-free")
    # The diameter fixed by the wall lattice (sigma = Lx / nx), the grain count kept: phi follows.
    lx, ly, lz = base["geometry"]["box"]
    nx = base["geometry"]["walls"]["lattice"][0]
    sigma = lx / nx
    phi_lattice = base["grains"]["count"] * math.pi * sigma**3 / 6 / (lx * ly * lz)
    out["sigma-lattice"] = couette_scene(base, phi_lattice, spec, seed, "sigma-lattice")
    regular = couette_scene(base, phi, spec, seed, "regular-walls")
    regular["geometry"]["walls"]["jitter"] = 0.0
    out["regular-walls"] = regular
    # The two readings that each move P* most, together.
    both = couette_scene(base, gap_fraction(base, phi), spec, seed, "phi-gap-regular-walls")
    both["geometry"]["walls"]["jitter"] = 0.0
    out["phi-gap-regular-walls"] = both
    return out


def couette_point(base, phi, spec, seed):
    """A paper run between its walls at phi: a study-file point (study_file.point_scene) measuring
    every stage, over the family's length."""
    length = {k: spec[k] for k in ("t_star", "transient", "collisions") if k in spec}
    return study_file.point_scene(base, {"/grains/solid_fraction": phi},
                                  {"length": length, "measure": ["gr", "order", "spectra"]}, seed,
                                  f"couette-{base['name']}-phi{short(phi)}")


def _seeds(spec, base_seed):
    return spec.get("seeds", [base_seed])


def points(spec, bases):
    """{name: scene} of every run of one profile's study; bases: {run: scene} of the profile."""
    out = {}

    def add(scene):
        key = scene["name"] + f"-s{scene['seed']}"
        if key in out:
            raise FidelityError(f"fidelity: two runs named {key}")
        out[key] = scene

    th = spec.get("theory")
    if th:
        for e in th["restitution"]:
            for phi in th["solid_fraction"]:
                for seed in _seeds(th, 1):
                    add(theory_scene(e, phi, th, seed))
    for family, make in (("le", le_scene), ("couette", couette_point)):
        fs = spec.get(family)
        if not fs:
            continue
        for run in fs["runs"]:
            if run not in bases:
                raise FidelityError(f"fidelity.{family}.runs: no scene for run {run} in this profile")
            for phi in fs["solid_fraction"]:
                for seed in _seeds(fs, bases[run].get("seed", 1)):
                    add(make(bases[run], phi, fs, seed))
    rd = spec.get("reading")
    if rd:
        for run in rd["runs"]:
            for seed in _seeds(rd, bases[run].get("seed", 1)):
                for scene in reading_scenes(bases[run], rd, seed).values():
                    add(scene)
    return out

"""The calibration's runs (docs/FIDELITY.md, "The paper where its numbers hold"): each run whose paper
number pins a state, between its own walls at the profile's size, over the solid fractions of
config.yaml `calibration.<profile>.fit.<run>`, with every seed of `seeds`.

    points(spec, bases) -> {point name: scene}; point names "calib-<run>-phi<phi>-s<seed>"

A run's calibration runs last `t_star` with the first `transient` left out of every average, except a
run fitted `length: own` (run A, whose paper number belongs to its first 5e7 collisions): that one keeps
its own end and averages over the whole run.
"""

import copy

import fidelity_points as fpts

PREFIX = "calib"


class CalibrationError(ValueError):
    pass


def _fmt(x):
    return f"{x:g}"


def name(run, phi, seed):
    return f"{PREFIX}-{run}-phi{_fmt(phi)}-s{seed}"


def run_of(point):
    """The paper run a point belongs to."""
    return point.split("-")[1]


def scene(base, phi, spec, fit, seed):
    if fit.get("length") == "own":
        s = copy.deepcopy(base)
        s["grains"]["solid_fraction"] = phi
        s["seed"] = seed
        s["run"].pop("free_times", None)  # free times from the start, as the run's own
    else:
        s = fpts.couette_scene(base, phi, {"t_star": spec["t_star"], "transient": spec["transient"]}, seed)
        if not fit.get("order"):
            s["run"]["snapshots"] = {}
    s["name"] = name(base["name"], phi, seed)
    s["run"].pop("trajectory", None)  # the calibration needs the stresses and free times only
    s.pop("analysis", None)
    return s


def needs_order(spec, run):
    """Whether a run's calibration points measure the crystal (measure-order) for the check."""
    return bool(spec["fit"][run].get("order"))


def points(spec, bases):
    """{name: scene} of every calibration run of one profile; bases: {run: scene} of the profile."""
    out = {}
    for run, fit in spec["fit"].items():
        if run not in bases:
            raise CalibrationError(f"fit.{run}: no scene for run {run} in this profile")
        for phi in fit["solid_fraction"]:
            for seed in spec["seeds"]:
                s = scene(bases[run], phi, spec, fit, seed)
                out[s["name"]] = s
    for run, source in spec.get("follow", {}).items():
        if source not in spec["fit"]:
            raise CalibrationError(f"follow.{run}: '{source}' is not a run under fit")
    return out

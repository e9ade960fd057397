"""What the studies share (fidelity, calibration, tradeoff points between walls): the scene of a
point, made from a paper run or from scratch, and the summary of a finished point in numbers.

Scenes: `theory_scene` (smooth spheres under Lees-Edwards), `le_scene` (a paper run's collision law
under Lees-Edwards, its grains as large as in its cell), `couette_scene` (a paper run between its
walls at another solid fraction).

Summary (`summary(run.h5, order.h5)`): averages over t* >= the scene's run.free_times (the transient
it skips): stresses in rho_p sigma^2 gamma^2, T* = T / (sigma gamma)^2, the dissipation in
rho_p sigma^2 gamma^3, gamma tau (tau the mean free time), each with a block-averaged standard
error. Under Lees-Edwards the pressure tensor; between walls the walls' P* and shear stress, the bulk
shear rate of the middle half of the gap over 2U/Lz, and the crystalline fraction (order.h5).
"""

import copy
import math

import numpy as np

from . import gap_profile, stage_files
from .formatting import short


def theory_scene(e, phi, spec, seed):
    """Smooth spheres at (e, phi) under Lees-Edwards, unit box and shear rate."""
    t_end, transient = spec["t_star"], spec["transient"]
    return {
        "name": f"theory-e{short(e)}-phi{short(phi)}",
        "seed": seed,
        "geometry": {"kind": "lees-edwards", "box": [1.0, 1.0, 1.0], "shear_rate": 1.0},
        "grains": {"count": spec["grains"], "solid_fraction": phi},
        "collision": {"restitution": e},
        # A slow compression where a fast one jams (above 0.55).
        "initialise": {"temperature": 1e-3, "growth_rate": 0.02 if phi < 0.55 else 0.005},
        "run": _run_block(t_end, transient, spec.get("sample", 0.05), spec.get("collisions")),
    }


def _run_block(t_end, transient, sample, budget=None):
    """t_end (t*) or, where the spec sets one, a collision budget, whichever comes first."""
    end = {"t_star": t_end}
    if budget:
        end["collisions"] = int(budget)
    return {
        "end": end,
        "sample": {"t_star": sample},
        "snapshots": {"t_star": [t_end]},
        "free_times": {"t_star": transient},
    }


def le_scene(base, phi, spec, seed):
    """The collision law of a paper run at phi under Lees-Edwards, its grains as large as in its cell."""
    lx, ly, lz = base["geometry"]["box"]
    n = spec["grains"]
    side = (n * lx * ly * lz / base["grains"]["count"]) ** (1 / 3)
    rate = 2 * base["geometry"]["walls"]["speed"] / lz
    return {
        "name": f"le-{base['name']}-phi{short(phi)}",
        "seed": seed,
        "geometry": {"kind": "lees-edwards", "box": [side, side, side], "shear_rate": rate},
        "grains": {"count": n, "solid_fraction": phi, "density": base["grains"].get("density", 2500.0)},
        "collision": copy.deepcopy(base["collision"]),
        "initialise": {"temperature": 1e-4, "growth_rate": 0.02 if phi < 0.55 else 0.005},
        "run": _run_block(spec["t_star"], spec["transient"], spec.get("sample", 0.01), spec.get("collisions")),
    }


def couette_scene(base, phi, spec, seed, tag=None):
    """A paper run between its walls at phi (its own packing speed), measured over the spec's window."""
    s = copy.deepcopy(base)
    s["name"] = f"couette-{base['name']}-phi{short(phi)}" if tag is None else f"reading-{base['name']}-{tag}"
    s["seed"] = seed
    s["grains"]["solid_fraction"] = phi
    t_end, transient = spec["t_star"], spec["transient"]
    s["run"] = {
        "end": {"t_star": t_end, **({"collisions": int(spec["collisions"])} if spec.get("collisions") else {})},
        "sample": base["run"].get("sample", {"t_star": 0.005}),
        "snapshots": {"t_star": [t_end]},
        "free_times": {"t_star": transient},
    }
    s.setdefault("analysis", {})["spectra"] = {"window": [transient, t_end]}
    # Dense cells pack slowly, or the compression jams short of phi (docs/MODEL.md).
    if phi >= 0.58:
        s.setdefault("initialise", {})["growth_rate"] = min(s.get("initialise", {}).get("growth_rate", 0.02), 0.003)
    return s


def _mean(x):
    x = np.asarray(x, dtype=float)
    return {"mean": float(x.mean()), "error": stage_files.block_error(x)}


def _transient(sc):
    """The scene's transient (t*): free times and averages start after it (true or absent: from the start)."""
    free = sc["run"].get("free_times", True)
    return float(free["t_star"]) if isinstance(free, dict) else 0.0


def _start(f, sc):
    """Where the averages start: after the scene's transient, or, in a run its collision budget ended
    before 1.5 transients, over its second half."""
    transient = _transient(sc)
    reached = _reached(f, sc)
    return transient if reached >= 1.5 * transient else 0.5 * reached


def summary_window(f, sc):
    """[start, end] (t*) of a point's averages: from after its transient (or its second half) to where
    it reached."""
    return [_start(f, sc), _reached(f, sc)]


def _reached(f, sc):
    """t* the run reached (a collision budget may end it early)."""
    return float(stage_files.collisions(f)["end_time_seconds"]) / stage_files.seconds_per_time_unit(sc)


def lees_edwards(f, sc, out):
    t, P = stage_files.observable(f, "stress_tensor")
    m = t >= _start(f, sc)
    out["P_zz"] = _mean(P[m, 2, 2])
    out["P_xx"] = _mean(P[m, 0, 0])
    out["P_yy"] = _mean(P[m, 1, 1])
    out["P_zx"] = _mean(P[m, 2, 0])
    out["p"] = _mean(np.trace(P[m], axis1=1, axis2=2) / 3)
    out["T_star"] = _mean(stage_files.observable(f, "granular_temperature")[1][m])
    out["Z"] = _mean(stage_files.observable(f, "compressibility_factor")[1][m])
    d = stage_files.observable(f, "dissipation")[1][m]
    out["dissipation"] = _mean(d)
    # Steady state: the shear's work -P_zx gamma equals the dissipation (both in rho_p sigma^2 gamma^3).
    out["work_over_dissipation"] = float(-P[m, 2, 0].mean() / d.mean())
    prof = gap_profile.profile(f, _start(f, sc))
    ok = np.isfinite(prof["u"][0])
    out["profile_slope"] = float(np.polyfit(prof["z"][ok], prof["u"][0][ok], 1)[0] / stage_files.shear_rate(sc))
    out["rheology"] = gap_profile.lees_edwards_rheology(f, prof, _start(f, sc))


def couette(f, sc, out, order):
    w = _start(f, sc)
    for wall in ("top", "bottom"):
        t, p = stage_files.stress(f, wall)
        m = t >= w
        out[f"P_{wall}"] = _mean(p[m])
        out[f"tau_{wall}"] = _mean(stage_files.stress(f, wall, "wall_shear_stress")[1][m])
    t, p = stage_files.stress(f, "mean")
    m = t >= w
    out["P_star"] = _mean(p[m])
    # Steady or not: the change of the mean P* from the window's first half to its second, over the mean.
    half = 0.5 * (w + _reached(f, sc))
    out["P_star_drift"] = float((p[t >= half].mean() - p[m & (t < half)].mean()) / p[m].mean())
    sigma_gamma = stage_files.diameter(f) * stage_files.shear_rate(sc)
    T = stage_files.observable(f, "temperature")[1]
    out["T_star"] = _mean(T[m] / sigma_gamma**2)
    d = stage_files.observable(f, "dissipation")[1][m]
    out["dissipation"] = _mean(d)
    # Steady state: the walls' work, U (tau_top + tau_bottom) per unit area, is (tau_top + tau_bottom) / 2
    # in these units; the dissipation must match it.
    tau = 0.5 * (out["tau_top"]["mean"] + out["tau_bottom"]["mean"])
    out["work_over_dissipation"] = float(tau / d.mean())
    prof = gap_profile.profile(f, w)
    rate = gap_profile.bulk(prof, sc)[0]
    out["bulk_shear_rate"] = rate if math.isfinite(rate) else None
    out["rheology"] = gap_profile.couette_rheology(f, prof, w)
    out["wall_slip"] = dict(zip(("bottom", "top"), gap_profile.wall_slip(prof, sc, stage_files.diameter(f))))
    if order is not None:
        c = stage_files.crystalline_fraction(order)
        out["crystalline_fraction"] = float(np.mean(c))
        for end in ("z_min", "z_max"):  # the largest crystal's extent, mean over the frames that have one
            z = order[f"/order/frames/{end}"][()]
            z = z[np.isfinite(z)]
            out[f"crystal_{end}"] = float(z.mean()) if len(z) else None


def summary(run_path, order_path=None):
    f = stage_files.open_h5(run_path)
    sc = stage_files.scene(f)
    gamma = stage_files.shear_rate(sc)
    col = stage_files.collisions(f)
    out = {
        "name": sc["name"],
        "seed": sc.get("seed", 1),
        "kind": sc["geometry"]["kind"],
        "solid_fraction": sc["grains"]["solid_fraction"],
        "grains": sc["grains"]["count"],
        "sigma": stage_files.diameter(f),
        "collision": sc["collision"],
        "t_star": _reached(f, sc),
        "window": [_start(f, sc), _reached(f, sc)],
        "collisions": int(col["total"]),
        "cpu_seconds": stage_files.cpu_seconds(f),
    }
    out["collisions_per_cpu_second"] = out["collisions"] / max(out["cpu_seconds"], 1e-9)
    if _reached(f, sc) > _transient(sc):
        out["gamma_tau"] = gamma * stage_files.mean_free_time(f)
        out["free_below_1ms"] = stage_files.fraction_free_below(f, 1e-3)
    else:  # no free time recorded: the collision rate of the whole run
        out["gamma_tau"] = gamma / float(col["rate_per_grain"])
        out["free_below_1ms"] = None
        out["note"] = f"collision budget: ended at t* {_reached(f, sc):.3g}; averages over its second half"
    out["mean_free_time"] = out["gamma_tau"] / gamma  # s
    rep = stage_files.repeats(f)
    if rep is not None:
        # A burst of repeats taken as one long free time: the mean free time over the other free times.
        out["repeat_share"] = rep["share"]
        out["repeat_virial_share"] = rep["virial_share"]
        out["gamma_tau_without_repeats"] = out["gamma_tau"] / (1 - rep["free_time_share"])
        keep = ("free_counts", "free_repeat_counts", "impulse_counts", "impulse_repeat_counts", "gap_counts")
        out["histograms"] = {"edges": rep["edges"].tolist(), **{k: rep[k].tolist() for k in keep},
                             "impulse_unit": "m/s", "sigma_gamma": stage_files.diameter(f) * gamma}
    if stage_files.is_lees_edwards(sc):
        lees_edwards(f, sc, out)
    else:
        couette(f, sc, out, stage_files.open_h5(order_path) if order_path else None)
    return out


def finite(x):
    """NaN and infinities as None (JSON null), through dicts."""
    if isinstance(x, float) and not math.isfinite(x):
        return None
    if isinstance(x, dict):
        return {k: finite(v) for k, v in x.items()}
    return x

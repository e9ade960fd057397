"""The flow across the gap, from run.h5's /statistics/gap_profile (docs/FORMAT.md).

The engine sums, in slabs of z and blocks of time, the grains' centres, their
volume inside each slab and their velocity and its square, at every sample;
this module averages the blocks of a steady window into profiles (solid
fraction, streaming velocity, granular temperature about it), reads the wall
slip and the bulk off them, the crystalline fraction in the same slabs from
order.h5, and the rheology of a run in today's terms: mu = tau / P against the
inertial number I = gamma_dot d / sqrt(P / rho_p) (GDR MiDi 2004).
"""

import math

import numpy as np

from . import stage_files

GROUP = "/statistics/gap_profile"
CENTRES, VOLUME, V, VV = 0, 1, slice(2, 5), slice(5, 8)  # the quantities of a slab (gap_profile.hpp)


def steady_start(sc):
    """Where a run's steady window starts (the files' time unit): the start of its spectra window,
    else the transient its free times skip (a study point's), else the run's start."""
    window = sc.get("analysis", {}).get("spectra", {}).get("window")
    if window:
        return float(window[0])
    free = sc["run"].get("free_times", True)
    return float(free["t_star"]) if isinstance(free, dict) and "t_star" in free else 0.0


def profile(f, start=None):
    """The profiles over the blocks that start at or after `start` (the files' time unit; None: the
    scene's steady start; a run that never got there: its last block), as a dict of arrays by slab:
    z (centres), edges, phi (solid fraction), n (centres per slab volume), u (3 x slabs, m/s; NaN in a
    slab no centre visited), T (<|v - u|^2> / 3, (m/s)^2), and window (t0, t1) and samples."""
    sc = stage_files.scene(f)
    g = stage_files.need(f, GROUP)
    edges = g["edges"][()]
    per = stage_files.seconds_per_time_unit(sc)
    end = g["block_end"][()] / per
    begin = np.concatenate([[0.0], end[:-1]])
    start = steady_start(sc) if start is None else start
    use = begin >= start * (1 - 1e-9) - 1e-12
    if not use.any():
        use[-1] = True
    sums = g["sums"][()][use].sum(axis=0)  # slabs x quantities
    samples = float(g["samples"][()][use].sum())
    Lx, Ly = sc["geometry"]["box"][0], sc["geometry"]["box"][1]
    width = np.diff(edges)
    centres = sums[:, CENTRES]
    with np.errstate(invalid="ignore", divide="ignore"):
        u = (sums[:, V] / centres[:, None]).T
        T = ((sums[:, VV] / centres[:, None]).T - u**2).sum(axis=0) / 3
    return {
        "z": 0.5 * (edges[1:] + edges[:-1]),
        "edges": edges,
        "phi": sums[:, VOLUME] / (samples * Lx * Ly * width),
        "n": centres / (samples * Lx * Ly * width),
        "u": u,
        "T": T,
        "window": (float(begin[use][0]), float(end[use][-1])),
        "samples": samples,
        "grains": float(centres.sum() / samples),
    }


def grains_in(prof, sc):
    """The grains phi(z) holds: its integral over the gap over one grain's volume (the check that
    the volumes were cut and summed right: the run's count, where every sphere lies inside the gap)."""
    Lx, Ly = sc["geometry"]["box"][0], sc["geometry"]["box"][1]
    g = sc["grains"]
    sigma = (6 * g["solid_fraction"] * np.prod(sc["geometry"]["box"]) / (math.pi * g["count"])) ** (1 / 3)
    return float(np.sum(prof["phi"] * np.diff(prof["edges"])) * Lx * Ly / (math.pi * sigma**3 / 6))


def bulk(prof, sc):
    """The central half of the gap: the shear rate du_x/dz (a straight fit, in units of the nominal
    2U/Lz between walls, of the imposed rate under Lees-Edwards) and the mean solid fraction there."""
    lz = sc["geometry"]["box"][2]
    z, ux = prof["z"], prof["u"][0]
    mid = (z > 0.25 * lz) & (z < 0.75 * lz) & np.isfinite(ux)
    rate = float(np.polyfit(z[mid], ux[mid], 1)[0] / stage_files.shear_rate(sc)) if mid.sum() > 1 else float("nan")
    phi = float(np.mean(prof["phi"][(z > 0.25 * lz) & (z < 0.75 * lz)]))
    return rate, phi


def shear_rate(prof, sc):
    """du_x/dz by slab (central differences), over the nominal rate."""
    with np.errstate(invalid="ignore"):
        return np.gradient(prof["u"][0], prof["z"]) / stage_files.shear_rate(sc)


def wall_slip(prof, sc, sigma):
    """(bottom, top): the part of each wall's speed U that the first layer of grains (centres within
    1.5 diameters of the wall plane: on the hemispheres and between them) does not follow;
    0 no slip, 1 a layer at rest."""
    U = sc["geometry"]["walls"]["speed"]
    lz = sc["geometry"]["box"][2]
    z, n, ux = prof["z"], prof["n"], prof["u"][0]
    ok = np.isfinite(ux)

    def layer(m):
        m = m & ok
        return float(np.sum(n[m] * ux[m]) / np.sum(n[m])) if n[m].sum() > 0 else float("nan")

    return (layer(z < 1.5 * sigma) + U) / U, (U - layer(z > lz - 1.5 * sigma)) / U


def crystal(run, order, edges, start):
    """Crystalline fraction by slab of the grains' centres, over the order.h5 frames from `start`
    on (the files' time unit), with the positions of the run.h5 snapshots at those times; NaN in a
    slab with no centre, None when no analysed frame is in the window."""
    times = stage_files.need(order, "/order/time")[()]
    flags = stage_files.need(order, "/order/crystalline")
    t_pos, pos = stage_files.frames(run)
    use = [k for k, t in enumerate(times) if t >= start * (1 - 1e-9)] or ([len(times) - 1] if len(times) else [])
    if not use:
        return None
    bins = len(edges) - 1
    total, crystalline = np.zeros(bins), np.zeros(bins)
    for k in use:
        j = int(np.argmin(np.abs(t_pos - times[k])))
        z = pos[j][:, 2]
        b = np.clip(np.searchsorted(edges, z, side="right") - 1, 0, bins - 1)
        total += np.bincount(b, minlength=bins)
        crystalline += np.bincount(b, weights=flags[k].astype(float), minlength=bins)
    with np.errstate(invalid="ignore", divide="ignore"):
        return crystalline / total


def couette_rheology(run, prof, start=None):
    """A Couette run's rheology over the steady window: mu = wall shear stress / wall normal stress
    (both walls' means), the inertial number I with the bulk shear rate and with the nominal 2U/Lz
    (P* = P / (rho_p sigma^2 gamma^2), so I = (gamma_used / gamma) / sqrt(P*)), the bulk's solid fraction."""
    sc = stage_files.scene(run)
    start = steady_start(sc) if start is None else start
    t, P = stage_files.stress(run, "mean")
    m = t >= start
    if not m.any():
        m = t >= t[len(t) // 2]
    _, tau = stage_files.stress(run, "mean", "wall_shear_stress")
    p, s = float(P[m].mean()), float(tau[m].mean())
    rate, phi = bulk(prof, sc)
    return _rheology(s / p if p > 0 else float("nan"), p, rate, phi)


def lees_edwards_rheology(run, prof, start=None):
    """Lees-Edwards: mu = -P_zx / P_zz of the pressure tensor (in rho_p sigma^2 gamma^2, so
    I = 1 / sqrt(P_zz)), the imposed rate the bulk rate."""
    sc = stage_files.scene(run)
    start = steady_start(sc) if start is None else start
    t, P = stage_files.observable(run, "stress_tensor")
    m = t >= start
    zz, zx = float(P[m, 2, 2].mean()), float(P[m, 2, 0].mean())
    rate, _ = bulk(prof, sc)
    return _rheology(-zx / zz if zz > 0 else float("nan"), zz, rate, float(np.mean(prof["phi"])))


def _rheology(mu, p_star, rate, phi):
    nominal = 1 / math.sqrt(p_star) if p_star > 0 else float("nan")
    return {"mu": mu, "P_star": p_star, "I": rate * nominal, "I_nominal": nominal, "bulk_shear_rate": rate,
            "phi_bulk": phi}

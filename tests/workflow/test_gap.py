"""Inside the gap and the rheology on the ci profile and its twin: the profiles hold every grain,
the flow runs from one wall's speed to the other's, Lees-Edwards shear gives a flat solid fraction
and a straight velocity profile, and rheology.csv has a row for every run, seed and study point."""

import csv
import math

import h5py
import numpy as np
import pytest

from conftest import RUNS

from granular_workflow import gap_profile
from granular_workflow import stage_files


def _ok(ci_run):
    assert ci_run.proc.returncode == 0, ci_run.proc.stderr[-3000:]


@pytest.mark.parametrize("profile", ["ci", "ci-calibrated"])
def test_profiles_hold_every_grain_and_run_from_wall_to_wall(ci_run, profile):
    _ok(ci_run)
    for run in RUNS:
        with h5py.File(ci_run.results / profile / run / "profiles.h5", "r") as f:
            a = f.attrs
            seeds = len(f["seed"])
            assert seeds == 2, run  # the ci profiles' two seeds
            # phi(z) integrates to the grains: the exact cuts, summed over every slab.
            np.testing.assert_allclose(a["grains_in_phi"], a["grains"], rtol=5e-3, err_msg=run)
            assert np.diff(f["edges"][()]).max() <= a["sigma"] / 4 * (1 + 1e-9), run
            for k in range(seeds):
                u = f["seeds/u_x"][k]
                ok = np.flatnonzero(np.isfinite(u))
                # From the bottom wall's -U to the top wall's +U, at most the wall's own speed.
                assert -1.05 <= u[ok[0]] < 0 < u[ok[-1]] <= 1.05, (run, u[ok[0]], u[ok[-1]])
                # The slip at each wall is reported and between no slip and a layer at rest.
                for wall in ("slip_bottom", "slip_top"):
                    assert -0.05 <= a[wall][k] <= 1.0, (run, wall, a[wall][k])
            if "seeds/c" in f:
                c = f["seeds/c"][()]
                assert np.all((c[np.isfinite(c)] >= 0) & (c[np.isfinite(c)] <= 1)), run


def test_lees_edwards_profile_is_flat_and_straight(ci_run):
    # Homogeneous shear of smooth spheres (the fidelity study's theory points): no walls, so the
    # solid fraction is the same across z and u_x(z) is the imposed gamma (z - Lz / 2).
    _ok(ci_run)
    points = sorted((ci_run.profile_dir / "fidelity").glob("theory-*/run.h5"))
    assert points
    for path in points:
        with stage_files.open_h5(path) as f:
            sc = stage_files.scene(f)
            prof = gap_profile.profile(f)
            phi, lz = sc["grains"]["solid_fraction"], sc["geometry"]["box"][2]
            assert gap_profile.grains_in(prof, sc) == pytest.approx(sc["grains"]["count"], rel=1e-9)
            # Slabs of two diameters (eight quarter-diameter slabs): within 10 % of the mean, which
            # ci run C between its walls misses by 14 %; 500 grains at phi 0.1 over 200 samples
            # vary by 6 % from slab to slab.
            n = len(prof["phi"]) // 8 * 8
            coarse = prof["phi"][:n].reshape(-1, 8).mean(axis=1)
            assert np.max(np.abs(coarse / phi - 1)) < 0.1, (path.parent.name, coarse)
            u, z = prof["u"][0], prof["z"]
            ok = np.isfinite(u)
            gamma = stage_files.shear_rate(sc)
            slope, offset = np.polyfit(z[ok] - lz / 2, u[ok], 1)
            assert slope / gamma == pytest.approx(1, abs=0.05), path.parent.name
            assert abs(offset) < 0.05 * gamma * lz
            residual = u[ok] - (slope * (z[ok] - lz / 2) + offset)
            assert np.sqrt(np.mean(residual**2)) < 0.05 * gamma * lz, path.parent.name


def test_rheology_has_every_run_seed_and_point(ci_run):
    _ok(ci_run)
    with open(ci_run.profile_dir / "rheology.csv") as f:
        rows = list(csv.DictReader(f))
    for col in ("run", "phi", "seed", "mu", "I", "phi_bulk", "kind"):
        assert col in rows[0]
    for source in ("as stated", "calibrated"):
        got = {(r["run"], r["seed"]) for r in rows if r["source"] == source}
        assert got == {(run, s) for run in RUNS for s in ("1", "2")}, source
    points = {p.parent.name for study in ("calibration", "fidelity")
              for p in (ci_run.profile_dir / study).glob("*/summary.json")}
    assert {r["point"] for r in rows if r["point"]} == points
    for r in rows:
        if r["source"] in ("as stated", "calibrated"):
            mu, inertial = float(r["mu"]), float(r["I"])
            assert 0 < mu < 1.5 and 0 < inertial < 10, r  # a sheared cell resists, at a finite I
            assert float(r["I_nominal"]) == pytest.approx(1 / math.sqrt(float(r["P_star"])), rel=1e-4)
    le = [r for r in rows if r["kind"] == "lees-edwards"]
    assert le and all(float(r["mu"]) > 0 for r in le)


def test_the_rheology_fit_recovers_a_law_and_says_when_it_cannot():
    """Points on the mu(I) law over I from 1e-3 to 10 give back its three parameters; points that
    never reach a plateau (I << I_0: the law is a straight line there) give the straight line, not
    mu_2 and I_0 at the bounds of the search."""
    import rheology

    law = {"mu_s": 0.25, "mu_2": 0.7, "I_0": 0.3}
    I = np.logspace(-3, 1, 30)
    rows = [{"I": i, "mu": m} for i, m in zip(I, rheology.mu_of_I(I, **law))]
    fitted = rheology.fit(rows)
    assert set(fitted) == set(law)
    for k, v in law.items():
        assert fitted[k] == pytest.approx(v, rel=0.02), (k, fitted)
    I = np.linspace(0.01, 0.6, 20)
    rows = [{"I": i, "mu": 0.21 + 0.22 * i} for i in I]
    assert rheology.fit(rows) == pytest.approx({"mu_s": 0.21, "slope": 0.22})

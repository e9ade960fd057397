"""Kinetic theory of steady simple shear (workflow/scripts/granular_workflow/kinetic_theory.py): limits and identities.

Pure numpy, no fixtures: independent of the C++ build and of conftest's ci_run.
"""

import os
import subprocess
import sys

import numpy as np
import pytest

from granular_workflow import kinetic_theory as kt
SCRIPTS = os.path.join(os.path.dirname(__file__), "..", "..", "workflow", "scripts")

THEORIES = list(kt.THEORIES)
CONTACT_VALUES = list(kt.CONTACT_VALUES)
RESTITUTIONS = [0.5, 0.7, 0.8, 0.84, 0.9, 0.93, 0.97, 0.99]
FRACTIONS = [0.01, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.565, 0.6]
# The mass of a sphere in units rho_p = sigma = 1.
MASS = np.pi / 6.0


def enskog_compressibility(phi, g0):
    """Elastic Enskog: p / (n m T) = 1 + 4 phi g0 (b n = 4 phi, b = 2 pi sigma^3 / 3)."""
    return 1.0 + 4.0 * phi * g0


def enskog_viscosity_over_eta0(phi, g0):
    """Elastic Enskog viscosity in Chapman & Cowling's form b n (1/y + 4/5 + (4/25)(1 + 12/pi) y), y = b n g0."""
    bn = 4.0 * phi
    y = bn * g0
    return bn * (1.0 / y + 0.8 + 0.16 * (1.0 + 12.0 / np.pi) * y)


def dilute_eta0():
    """eta0 = (5 / (16 sigma^2)) sqrt(m k_B T / pi) with k_B T = m T, divided by rho_p sigma sqrt(T)."""
    return 5.0 / 16.0 * np.sqrt(MASS * MASS / np.pi)


# --- contact values ----------------------------------------------------------------------------

@pytest.mark.parametrize("phi", [1e-4, 1e-3])
def test_carnahan_starling_virial(phi):
    # g0 = 1 + (5/2) phi + O(phi^2): the second virial coefficient of hard spheres.
    assert kt.contact_value(phi) == pytest.approx(1.0 + 2.5 * phi, rel=5 * phi ** 2)


@pytest.mark.parametrize("phi", [0.1, 0.3, 0.45, 0.489])
def test_torquato_is_carnahan_starling_below_freezing(phi):
    assert kt.contact_value(phi, "torquato") == pytest.approx(kt.contact_value(phi, "carnahan-starling"))


def test_torquato_continuous_at_freezing():
    below = kt.contact_value(0.49 - 1e-9, "torquato")
    above = kt.contact_value(0.49 + 1e-9, "torquato")
    assert above == pytest.approx(below, rel=1e-6)


@pytest.mark.parametrize("phi", [0.5, 0.565, 0.6, 0.63])
def test_torquato_exceeds_carnahan_starling_above_freezing(phi):
    assert kt.contact_value(phi, "torquato") > kt.contact_value(phi, "carnahan-starling")


def test_torquato_diverges_at_random_close_packing():
    assert kt.contact_value(0.6399999, "torquato") > 1e5
    assert np.isinf(kt.contact_value(0.64, "torquato"))


def test_unknown_names_are_refused():
    with pytest.raises(ValueError):
        kt.contact_value(0.3, "percus-yevick-typo")
    with pytest.raises(ValueError):
        kt.simple_shear(0.3, 0.9, theory="no-such-theory")


# --- the hand check of the brief ---------------------------------------------------------------

def test_lsjc_hand_numbers():
    r = kt.simple_shear(0.565, 0.84, "lsjc")
    assert float(r["g0"]) == pytest.approx(8.7167, rel=1e-4)
    assert float(r["f1"]) == pytest.approx(10.805, rel=1e-3)
    assert float(r["f2"]) == pytest.approx(2.8833, rel=1e-3)
    assert float(r["f5"]) == pytest.approx(5.546, rel=1e-3)
    assert float(r["T_star"]) == pytest.approx(0.5199, rel=1e-3)
    assert float(r["p_star"]) == pytest.approx(5.617, rel=1e-3)


# --- elastic limits ----------------------------------------------------------------------------

@pytest.mark.parametrize("theory", THEORIES)
@pytest.mark.parametrize("phi", FRACTIONS)
def test_elastic_pressure_is_enskog(theory, phi):
    g0 = kt.contact_value(phi)
    f1, _, _ = kt.constitutive_functions(phi, 1.0, g0, theory)
    assert f1 / phi == pytest.approx(enskog_compressibility(phi, g0), rel=1e-12)


@pytest.mark.parametrize("theory", THEORIES)
@pytest.mark.parametrize("phi", FRACTIONS)
def test_elastic_viscosity_is_enskog(theory, phi):
    g0 = kt.contact_value(phi)
    _, (kinetic, collisional), f5 = kt.constitutive_functions(phi, 1.0, g0, theory)
    assert (kinetic + collisional) / dilute_eta0() == pytest.approx(enskog_viscosity_over_eta0(phi, g0), rel=1e-12)
    assert f5 == 0.0


@pytest.mark.parametrize("theory", THEORIES)
def test_dilute_elastic_viscosity_is_eta0(theory):
    phi = 1e-9
    _, (kinetic, collisional), _ = kt.constitutive_functions(phi, 1.0, kt.contact_value(phi), theory)
    assert kinetic + collisional == pytest.approx(dilute_eta0(), rel=1e-8)


@pytest.mark.parametrize("phi", FRACTIONS)
def test_near_elastic_temperature_scaling_shared(phi):
    # T* diverges as 1 / (1 - e^2); its prefactor is the elastic one in both theories.
    e = 1.0 - 1e-5
    lsjc = kt.simple_shear(phi, e, "lsjc")["T_star"]
    gd = kt.simple_shear(phi, e, "garzo-dufty")["T_star"]
    assert gd == pytest.approx(lsjc, rel=1e-4)


# --- LSJC against Garzo-Dufty ------------------------------------------------------------------

@pytest.mark.parametrize("e", RESTITUTIONS)
@pytest.mark.parametrize("phi", FRACTIONS)
def test_garzo_dufty_without_cooling_and_sonine_is_lsjc(phi, e):
    # Garzo-Dufty's structure with c* = 0 and zeta* out of the viscosity is LSJC's, term by term.
    g0 = kt.contact_value(phi)
    gd = kt.garzo_dufty_functions(phi, e, g0, c_star=0.0, cooling_in_viscosity=False)
    lsjc = kt.lsjc_functions(phi, e, g0)
    assert gd[0] == pytest.approx(lsjc[0], rel=1e-12)
    assert gd[1][0] == pytest.approx(lsjc[1][0], rel=1e-12)
    assert gd[1][1] == pytest.approx(lsjc[1][1], rel=1e-12)
    assert gd[2] == pytest.approx(lsjc[2], rel=1e-12)


@pytest.mark.parametrize("e", RESTITUTIONS)
def test_dilute_viscosities_closed_form(e):
    # Boltzmann limit: LSJC eta* = 4 / ((1+e)(3-e)); Garzo-Dufty (c* = 0) eta* = 24 / ((1+e)(13-e)).
    phi = 1e-9
    g0 = kt.contact_value(phi)
    _, (kinetic, collisional), _ = kt.lsjc_functions(phi, e, g0)
    assert (kinetic + collisional) / kt.ETA0 == pytest.approx(4.0 / ((1 + e) * (3 - e)), rel=1e-7)
    _, (kinetic, collisional), _ = kt.garzo_dufty_functions(phi, e, g0, c_star=0.0)
    assert (kinetic + collisional) / kt.ETA0 == pytest.approx(24.0 / ((1 + e) * (13 - e)), rel=1e-7)


@pytest.mark.parametrize("e", [0.5, 0.7, 0.9, 0.99])
def test_dilute_cooling_rate_is_lsjc_dissipation(e):
    # Without the Sonine correction the cooling rate is the Maxwellian one LSJC's f5 carries.
    phi = 1e-9
    g0 = kt.contact_value(phi)
    _, _, f5_gd = kt.garzo_dufty_functions(phi, e, g0, c_star=0.0)
    assert f5_gd == pytest.approx(kt.lsjc_dissipation_function(phi, e, g0), rel=1e-12)


# Within 3 % at phi <= 0.1 only near e = 1: T* and p* from e ~ 0.94, the shear stress (= dissipation,
# which carries the viscosity gap once more) from e ~ 0.96. See test_low_density_gap_is_the_cooling_term.
NEAR_ELASTIC = ([(key, e) for key in ("T_star", "p_star", "stress_ratio", "gamma_tau") for e in (0.95, 0.97, 0.99)]
                + [(key, e) for key in ("P_xz_star", "dissipation_star") for e in (0.97, 0.99)])


@pytest.mark.parametrize("phi", [0.01, 0.05, 0.1])
@pytest.mark.parametrize("key, e", NEAR_ELASTIC)
def test_theories_agree_near_elastic_low_density(phi, e, key):
    lsjc = kt.simple_shear(phi, e, "lsjc")[key]
    gd = kt.simple_shear(phi, e, "garzo-dufty")[key]
    assert gd == pytest.approx(lsjc, rel=0.03)


@pytest.mark.parametrize("e", [0.7, 0.8, 0.9])
def test_low_density_gap_is_the_cooling_term(e):
    # Below e ~ 0.94 the two differ by more than 3 % by design: T* ratio = dilute viscosity ratio
    # over the Sonine factor of the cooling rate.
    phi = 1e-6
    c_star = kt.garzo_dufty_c_star(e)
    nu_eta = (1 - 0.25 * (1 - e) ** 2) * (1 - c_star / 64)
    zeta = 5 / 12 * (1 - e ** 2) * (1 + 3 * c_star / 32)
    expected = (4.0 / ((1 + e) * (3 - e))) ** -1 / (nu_eta - zeta / 2) / (1 + 3 * c_star / 32)
    ratio = kt.simple_shear(phi, e, "garzo-dufty")["T_star"] / kt.simple_shear(phi, e, "lsjc")["T_star"]
    assert ratio == pytest.approx(expected, rel=1e-4)
    assert ratio > 1.03


@pytest.mark.parametrize("e", [0.3, 0.5, 0.7, 0.9, 0.99])
def test_c_star_sign_and_size(e):
    # c* = 2 a2, the cooling state's fourth cumulant: small, negative for e > 1/sqrt(2), positive below.
    c = kt.garzo_dufty_c_star(e)
    assert abs(c) < 0.4
    assert np.sign(c) == np.sign(2 * e ** 2 - 1) * -1


def test_c_star_vanishes_elastic():
    assert kt.garzo_dufty_c_star(1.0) == 0.0


# --- the steady state --------------------------------------------------------------------------

@pytest.mark.parametrize("g0", CONTACT_VALUES)
@pytest.mark.parametrize("theory", THEORIES)
@pytest.mark.parametrize("e", RESTITUTIONS)
def test_energy_balance(theory, g0, e):
    # -P_xz gamma = Gamma: with gamma = 1, the shear stress is the dissipation rate.
    r = kt.simple_shear(np.array(FRACTIONS), e, theory, g0)
    np.testing.assert_allclose(-r["P_xz_star"], r["dissipation_star"], rtol=1e-12)


@pytest.mark.parametrize("theory", THEORIES)
@pytest.mark.parametrize("e", RESTITUTIONS)
def test_parts_add_up(theory, e):
    r = kt.simple_shear(np.array(FRACTIONS), e, theory)
    np.testing.assert_allclose(r["p_kinetic_star"] + r["p_collisional_star"], r["p_star"], rtol=1e-12)
    np.testing.assert_allclose(r["P_xz_kinetic_star"] + r["P_xz_collisional_star"], r["P_xz_star"], rtol=1e-12)
    np.testing.assert_allclose(r["stress_ratio"], -r["P_xz_star"] / r["p_star"], rtol=1e-12)
    np.testing.assert_allclose(r["p_kinetic_star"], np.array(FRACTIONS) * r["T_star"], rtol=1e-12)


@pytest.mark.parametrize("theory", THEORIES)
@pytest.mark.parametrize("e", RESTITUTIONS)
def test_pressure_is_enskog_equation_of_state(theory, e):
    phi = np.array(FRACTIONS)
    r = kt.simple_shear(phi, e, theory)
    np.testing.assert_allclose(r["p_star"], phi * r["T_star"] * (1 + 2 * (1 + e) * phi * r["g0"]), rtol=1e-12)


@pytest.mark.parametrize("theory", THEORIES)
def test_navier_stokes_has_no_normal_stress_differences(theory):
    r = kt.simple_shear(np.array(FRACTIONS), 0.84, theory)
    assert np.all(r["N1_star"] == 0.0) and np.all(r["N2_star"] == 0.0)


@pytest.mark.parametrize("theory", THEORIES)
def test_broadcasting(theory):
    phi = np.array(FRACTIONS)[:, None]
    e = np.array(RESTITUTIONS)[None, :]
    r = kt.simple_shear(phi, e, theory)
    assert r["T_star"].shape == (len(FRACTIONS), len(RESTITUTIONS))
    assert r["g0"].shape == (len(FRACTIONS), len(RESTITUTIONS))
    one = kt.simple_shear(FRACTIONS[3], RESTITUTIONS[2], theory)
    assert float(r["T_star"][3, 2]) == pytest.approx(float(one["T_star"]))


@pytest.mark.parametrize("g0", [1.0, 2.5, 10.0])
@pytest.mark.parametrize("phi", [0.1, 0.5])
def test_mean_free_time_definition(phi, g0):
    T_star = 0.7
    omega = 24 * phi * g0 * np.sqrt(T_star / np.pi)
    assert kt.enskog_mean_free_time(phi, T_star, g0) == pytest.approx(1 / omega, rel=1e-12)


def test_mean_free_time_takes_a_closure_name():
    assert kt.enskog_mean_free_time(0.3, 1.0, "torquato") == pytest.approx(
        kt.enskog_mean_free_time(0.3, 1.0, kt.contact_value(0.3)))


# --- monotonic trends --------------------------------------------------------------------------

DENSE = np.linspace(0.25, 0.62, 60)
ALL = np.linspace(0.005, 0.62, 120)


@pytest.mark.parametrize("g0", CONTACT_VALUES)
@pytest.mark.parametrize("theory", THEORIES)
@pytest.mark.parametrize("e", RESTITUTIONS)
def test_temperature_falls_with_density(theory, g0, e):
    assert np.all(np.diff(kt.simple_shear(ALL, e, theory, g0)["T_star"]) < 0)


@pytest.mark.parametrize("g0", CONTACT_VALUES)
@pytest.mark.parametrize("theory", THEORIES)
@pytest.mark.parametrize("e", RESTITUTIONS)
def test_pressure_grows_with_density_when_dense(theory, g0, e):
    assert np.all(np.diff(kt.simple_shear(DENSE, e, theory, g0)["p_star"]) > 0)


@pytest.mark.parametrize("theory", THEORIES)
@pytest.mark.parametrize("e", RESTITUTIONS)
def test_pressure_falls_with_density_when_dilute(theory, e):
    # p* ~ 1 / phi in the Boltzmann limit (T* ~ 1 / phi^2): the minimum sits near phi 0.15-0.2.
    dilute = np.linspace(0.005, 0.1, 40)
    assert np.all(np.diff(kt.simple_shear(dilute, e, theory)["p_star"]) < 0)


@pytest.mark.parametrize("theory", THEORIES)
@pytest.mark.parametrize("phi", [0.05, 0.3, 0.565])
def test_more_inelastic_is_colder_and_more_frictional(theory, phi):
    e = np.array(RESTITUTIONS)
    r = kt.simple_shear(phi, e, theory)
    assert np.all(np.diff(r["T_star"]) > 0)
    assert np.all(np.diff(r["stress_ratio"]) < 0)


@pytest.mark.parametrize("theory", THEORIES)
@pytest.mark.parametrize("phi", [0.5, 0.565, 0.6])
def test_torquato_raises_dense_pressure(theory, phi):
    cs = kt.simple_shear(phi, 0.84, theory, "carnahan-starling")["p_star"]
    torquato = kt.simple_shear(phi, 0.84, theory, "torquato")["p_star"]
    assert torquato > cs


# --- inversion ---------------------------------------------------------------------------------

@pytest.mark.parametrize("g0", CONTACT_VALUES)
@pytest.mark.parametrize("theory", THEORIES)
@pytest.mark.parametrize("e", [0.5, 0.84, 0.93, 0.99])
def test_inversion_round_trip(theory, g0, e):
    phi = np.array(FRACTIONS)
    r = kt.simple_shear(phi, e, theory, g0)
    g0_back, T_back = kt.contact_value_from_pressure_and_free_time(r["p_star"], r["gamma_tau"], phi, e)
    np.testing.assert_allclose(g0_back, r["g0"], rtol=1e-10)
    np.testing.assert_allclose(T_back, r["T_star"], rtol=1e-10)


@pytest.mark.parametrize("seed", range(5))
def test_inversion_of_arbitrary_states(seed):
    rng = np.random.default_rng(seed)
    phi = rng.uniform(1e-3, 0.64, 50)
    e = rng.uniform(0.0, 1.0, 50)
    g0 = rng.uniform(1.0, 1e3, 50)
    T_star = 10 ** rng.uniform(-4, 3, 50)
    p_star = phi * T_star * (1 + 2 * (1 + e) * phi * g0)
    gamma_tau = kt.enskog_mean_free_time(phi, T_star, g0)
    g0_back, T_back = kt.contact_value_from_pressure_and_free_time(p_star, gamma_tau, phi, e)
    np.testing.assert_allclose(g0_back, g0, rtol=1e-10)
    np.testing.assert_allclose(T_back, T_star, rtol=1e-10)


# --- command line ------------------------------------------------------------------------------

def test_command_line_prints_a_table():
    out = subprocess.run([sys.executable, os.path.join(SCRIPTS, "granular_workflow", "kinetic_theory.py"),
                          "--phi", "0.1", "0.3", "0.565", "--e", "0.84", "--theory", "lsjc"],
                         capture_output=True, text=True, check=True).stdout.splitlines()
    assert len(out) == 4
    assert out[0].split()[:3] == ["theory", "e", "phi"]
    last = out[-1].split()
    assert last[0] == "lsjc" and float(last[2]) == 0.565
    assert float(last[4]) == pytest.approx(0.5199, rel=1e-3)

#!/usr/bin/env python3
"""Kinetic theory of steady homogeneous simple shear of smooth inelastic hard spheres.

Theory only: what an unbounded, uniformly sheared (Lees-Edwards) granular gas of monodisperse,
smooth hard spheres with a constant normal restitution e should do at solid fraction phi.

Conventions
-----------
3D; sigma is the sphere diameter; rho_p the material density, so a sphere's mass is
m = rho_p pi sigma^3 / 6 and the mass density is rho_p phi. T is the granular temperature per unit
mass, T = <|c|^2> / 3 with c the peculiar velocity (energy temperature = m T). Flow along x,
gradient along z, u_x = gamma z. P is the pressure tensor (positive in compression), so in this
sign convention the shear stress P_xz is negative; p = tr(P) / 3, kinetic plus collisional.
Every returned quantity is reduced by rho_p, sigma and gamma:

    T* = T / (sigma gamma)^2            p* = p / (rho_p sigma^2 gamma^2)    P_xz* likewise
    gamma tau (tau = 1 / Enskog collision frequency per particle)
    dissipation* = Gamma / (rho_p sigma^2 gamma^3)   (Gamma: energy lost per unit volume and time)

Both theories are written in the constitutive-function form of Lun et al. (1984):

    p = rho_p T f1,   mu = rho_p sigma sqrt(T) f2 (P_xz = -mu gamma),   Gamma = rho_p T^(3/2) f5 / sigma,

and the steady state is the energy balance mu gamma^2 = Gamma, so T* = f2 / f5,
p* = f1 T*, P_xz* = -f2 sqrt(T*), dissipation* = f5 T*^(3/2) = -P_xz*, and
-P_xz / p = f2 / (f1 sqrt(T*)). Both are Navier-Stokes (first order in gradients) theories, so their
normal stress differences N1* = (P_xx - P_zz)*, N2* = (P_zz - P_yy)* vanish; they are returned as
zeros to say so, not as a measurement of anything.

Formulas and sources (equation numbers are not given where they were not checked against the paper;
full citations in docs/REFERENCES.md, "Kinetic theory of simple shear")
-----------------------------------------------------------------------------------------------------
Dilute elastic viscosity (Chapman-Enskog, first Sonine approximation; Chapman & Cowling):
    eta0 = (5 / (16 sigma^2)) sqrt(m (m T) / pi) = (5 sqrt(pi) / 96) rho_p sigma sqrt(T).

Enskog collision frequency per particle of a Maxwellian at contact value g0:
    omega = 24 phi g0 sqrt(T / pi) / sigma,   so   gamma tau = sqrt(pi) / (24 phi g0 sqrt(T*)).

(a) "lsjc": Lun, Savage, Jeffrey & Chepurniy 1984, J. Fluid Mech. 140, 223, with eta = (1 + e) / 2,
    nu = phi (their constitutive functions f1, f2, f5):
    f1 = nu (1 + 4 eta nu g0)
    f2 = (5 sqrt(pi) / 96) [ (1 + (8/5) eta nu g0) (1 + (8/5) eta (3 eta - 2) nu g0) / (eta (2 - eta) g0)
                             + (768 / (25 pi)) eta nu^2 g0 ]
    f5 = (48 / sqrt(pi)) eta (1 - eta) nu^2 g0
    The kinetic part of f2 is its first term without the factor (1 + (8/5) eta nu g0); the rest is
    collisional transfer.

(b) "garzo-dufty": Garzo & Dufty 1999, Phys. Rev. E 59, 5895, dense-gas Enskog Navier-Stokes transport
    coefficients in the first Sonine approximation, chi = g0, alpha = e, reduced by eta0 and by
    nu0 = n (m T) / eta0 (n the number density):
    c* = 32 (1 - e) (1 - 2 e^2) / (81 - 17 e + 30 e^2 (1 - e))   (= 2 a2, a2 the homogeneous cooling
         state's fourth cumulant of van Noije & Ernst 1998, Granular Matter 1, 57)
    p / (n m T) = 1 + 2 (1 + e) phi g0
    zeta* = (5/12) g0 (1 - e^2) (1 + 3 c* / 32)                 (cooling rate, zeta = nu0 zeta*)
    nu_eta* = g0 (1 - (1 - e)^2 / 4) (1 - c* / 64)
    eta_k* = (1 - (2/5) (1 + e) (1 - 3 e) phi g0) / (nu_eta* - zeta* / 2)      (kinetic part)
    kappa* = (128 / (5 pi)) phi^2 g0 (1 + e) (1 - c* / 32)                   (bulk viscosity)
    eta* = eta_k* (1 + (4/5) phi g0 (1 + e)) + (3/5) kappa*                  (shear viscosity)
    The energy balance uses the zeroth-order cooling rate only (the div u term vanishes in simple
    shear; Burnett-order terms are outside the theory). In the LSJC form:
    f1 = phi p / (n m T),  f2 = (5 sqrt(pi) / 96) eta*,  f5 = (144 / (5 sqrt(pi))) phi^2 zeta*,
    the last from Gamma = (3/2) n m T zeta.
    The coefficients were cross-checked against MFIX's implementation of the same paper.

How the two relate: with c* = 0 and zeta* dropped from the viscosity's denominator, Garzo-Dufty's
f1, f2 and f5 are exactly LSJC's (LSJC take the elastic Chapman-Enskog solution for the
distribution; Garzo-Dufty expand around the homogeneous cooling state). The cooling term raises the
dilute viscosity by 1 / (1 - (5/6) (1 - e) / (3 - e)) (4 % at e = 0.9, 12 % at e = 0.7), so the
two agree closely only near e = 1, at any density; they share the elastic Enskog limits
p = n m T (1 + 4 phi g0) and eta / eta0 = (1 + (8/5) phi g0)^2 / g0 + (768 / (25 pi)) phi^2 g0.

Contact values g0 (the pair distribution at contact):
    "carnahan-starling": (1 - phi / 2) / (1 - phi)^3 (Carnahan & Starling 1969, J. Chem. Phys. 51, 635).
    "torquato": Carnahan-Starling below freezing phi_f = 0.49, above it
        g0(phi_f) (phi_c - phi_f) / (phi_c - phi) with phi_c = 0.64, diverging at random close packing
        (Torquato 1995, Phys. Rev. E 51, 3170).

Command line (prints a table):

    /usr/bin/python3 workflow/scripts/granular_workflow/kinetic_theory.py --phi 0.1 0.3 0.565 --e 0.84 --theory lsjc
"""

import argparse

import numpy as np

THEORIES = ("lsjc", "garzo-dufty")
CONTACT_VALUES = ("carnahan-starling", "torquato")
SQRT_PI = np.sqrt(np.pi)
# eta0 / (rho_p sigma sqrt(T)): the dilute elastic viscosity in the reduced units.
ETA0 = 5.0 * SQRT_PI / 96.0
# Torquato's freezing and random-close-packing fractions.
TORQUATO_FREEZING = 0.49
TORQUATO_RANDOM_CLOSE = 0.64


def _carnahan_starling(phi):
    return (1.0 - 0.5 * phi) / (1.0 - phi) ** 3


def contact_value(phi, kind="carnahan-starling"):
    """Pair distribution at contact g0(phi) for the named closure (see CONTACT_VALUES)."""
    phi = np.asarray(phi, dtype=float)
    if kind == "carnahan-starling":
        return _carnahan_starling(phi)
    if kind == "torquato":
        frozen = _carnahan_starling(TORQUATO_FREEZING) * (TORQUATO_RANDOM_CLOSE - TORQUATO_FREEZING)
        with np.errstate(divide="ignore", invalid="ignore"):
            dense = np.where(phi < TORQUATO_RANDOM_CLOSE, frozen / (TORQUATO_RANDOM_CLOSE - phi), np.inf)
        return np.where(phi < TORQUATO_FREEZING, _carnahan_starling(phi), dense)
    raise ValueError(f"unknown contact value {kind!r}; choose from {CONTACT_VALUES}")


def _g0(phi, g0):
    """g0 given either as a closure's name or as values."""
    if isinstance(g0, str):
        return contact_value(phi, g0)
    return np.asarray(g0, dtype=float)


# --- (a) Lun, Savage, Jeffrey & Chepurniy 1984 -------------------------------------------------

def lsjc_pressure_function(phi, e, g0):
    """f1 = p / (rho_p T)."""
    eta = 0.5 * (1.0 + e)
    return phi * (1.0 + 4.0 * eta * phi * g0)


def lsjc_viscosity_parts(phi, e, g0):
    """(kinetic, collisional) parts of f2 = mu / (rho_p sigma sqrt(T))."""
    eta = 0.5 * (1.0 + e)
    kinetic = ETA0 * (1.0 + 1.6 * eta * (3.0 * eta - 2.0) * phi * g0) / (eta * (2.0 - eta) * g0)
    collisional = (kinetic * 1.6 * eta * phi * g0
                   + ETA0 * 768.0 / (25.0 * np.pi) * eta * phi ** 2 * g0)
    return kinetic, collisional


def lsjc_dissipation_function(phi, e, g0):
    """f5 = Gamma sigma / (rho_p T^(3/2))."""
    eta = 0.5 * (1.0 + e)
    return 48.0 / SQRT_PI * eta * (1.0 - eta) * phi ** 2 * g0


# --- (b) Garzo & Dufty 1999 --------------------------------------------------------------------

def garzo_dufty_c_star(e):
    """c* (= 2 a2): the Sonine coefficient of the homogeneous cooling state."""
    e = np.asarray(e, dtype=float)
    return 32.0 * (1.0 - e) * (1.0 - 2.0 * e ** 2) / (81.0 - 17.0 * e + 30.0 * e ** 2 * (1.0 - e))


def garzo_dufty_compressibility(phi, e, g0):
    """p / (n m T) = 1 + 2 (1 + e) phi g0."""
    return 1.0 + 2.0 * (1.0 + e) * phi * g0


def garzo_dufty_cooling_rate(e, g0, c_star):
    """zeta* = zeta / nu0, zeroth order in the gradients."""
    return 5.0 / 12.0 * g0 * (1.0 - e ** 2) * (1.0 + 3.0 * c_star / 32.0)


def garzo_dufty_bulk_viscosity(phi, e, g0, c_star):
    """kappa* = kappa / eta0 (collisional only)."""
    return 128.0 / (5.0 * np.pi) * phi ** 2 * g0 * (1.0 + e) * (1.0 - c_star / 32.0)


def garzo_dufty_viscosity_parts(phi, e, g0, c_star, zeta_star):
    """(kinetic, collisional) parts of eta* = eta / eta0.

    c_star and zeta_star are arguments so that setting both to zero exposes the LSJC structure."""
    nu_eta = g0 * (1.0 - 0.25 * (1.0 - e) ** 2) * (1.0 - c_star / 64.0)
    kinetic = (1.0 - 0.4 * (1.0 + e) * (1.0 - 3.0 * e) * phi * g0) / (nu_eta - 0.5 * zeta_star)
    collisional = (kinetic * 0.8 * phi * g0 * (1.0 + e)
                   + 0.6 * garzo_dufty_bulk_viscosity(phi, e, g0, c_star))
    return kinetic, collisional


def garzo_dufty_functions(phi, e, g0, c_star=None, cooling_in_viscosity=True):
    """Garzo-Dufty in the LSJC form: (f1, (f2 kinetic, f2 collisional), f5)."""
    if c_star is None:
        c_star = garzo_dufty_c_star(e)
    zeta_star = garzo_dufty_cooling_rate(e, g0, c_star)
    kinetic, collisional = garzo_dufty_viscosity_parts(
        phi, e, g0, c_star, zeta_star if cooling_in_viscosity else 0.0)
    f1 = phi * garzo_dufty_compressibility(phi, e, g0)
    f5 = 144.0 / (5.0 * SQRT_PI) * phi ** 2 * zeta_star
    return f1, (ETA0 * kinetic, ETA0 * collisional), f5


def lsjc_functions(phi, e, g0):
    """LSJC: (f1, (f2 kinetic, f2 collisional), f5)."""
    return (lsjc_pressure_function(phi, e, g0), lsjc_viscosity_parts(phi, e, g0),
            lsjc_dissipation_function(phi, e, g0))


def constitutive_functions(phi, e, g0, theory):
    """(f1, (f2 kinetic, f2 collisional), f5) of the named theory, g0 given as values."""
    if theory == "lsjc":
        return lsjc_functions(phi, e, g0)
    if theory == "garzo-dufty":
        return garzo_dufty_functions(phi, e, g0)
    raise ValueError(f"unknown theory {theory!r}; choose from {THEORIES}")


# --- the steady state --------------------------------------------------------------------------

def enskog_mean_free_time(phi, T_star, g0="carnahan-starling"):
    """gamma tau, tau = 1 / omega with omega = 24 phi g0 sqrt(T / pi) / sigma (g0: values or a name)."""
    phi = np.asarray(phi, dtype=float)
    return SQRT_PI / (24.0 * phi * _g0(phi, g0) * np.sqrt(T_star))


def simple_shear(phi, e, theory="lsjc", g0="carnahan-starling"):
    """Steady simple shear at solid fraction phi and restitution e (arrays broadcast).

    Returns a dict of arrays: g0, T_star, p_star (and its p_kinetic_star, p_collisional_star parts),
    P_xz_star (negative; and P_xz_kinetic_star, P_xz_collisional_star), stress_ratio = -P_xz / p,
    N1_star, N2_star (zero: Navier-Stokes order), gamma_tau, dissipation_star, f1, f2, f5."""
    phi, e = np.broadcast_arrays(np.asarray(phi, dtype=float), np.asarray(e, dtype=float))
    g = _g0(phi, g0) * np.ones_like(phi)
    f1, (f2_kinetic, f2_collisional), f5 = constitutive_functions(phi, e, g, theory)
    f2 = f2_kinetic + f2_collisional
    # Steady state: viscous heating mu gamma^2 equals the collisional loss Gamma.
    T_star = f2 / f5
    root_T = np.sqrt(T_star)
    p_kinetic = phi * T_star
    p_star = f1 * T_star
    return {
        "g0": g,
        "T_star": T_star,
        "p_star": p_star,
        "p_kinetic_star": p_kinetic,
        "p_collisional_star": p_star - p_kinetic,
        "P_xz_star": -f2 * root_T,
        "P_xz_kinetic_star": -f2_kinetic * root_T,
        "P_xz_collisional_star": -f2_collisional * root_T,
        "stress_ratio": f2 / (f1 * root_T),
        "N1_star": np.zeros_like(T_star),
        "N2_star": np.zeros_like(T_star),
        "gamma_tau": enskog_mean_free_time(phi, T_star, g),
        "dissipation_star": f5 * T_star ** 1.5,
        "f1": f1,
        "f2": f2,
        "f5": f5,
    }


def contact_value_from_pressure_and_free_time(p_star, gamma_tau, phi, e):
    """(g0, T*) such that p* = phi T* (1 + 2 (1 + e) phi g0) and gamma tau = sqrt(pi) / (24 phi g0 sqrt(T*)).

    Eliminating phi g0 leaves phi s^2 + b s - p* = 0 in s = sqrt(T*), b = (1 + e) sqrt(pi) phi / (12 gamma tau),
    whose one positive root gives T*, then g0 from the free time."""
    p_star, gamma_tau, phi, e = (np.asarray(v, dtype=float) for v in (p_star, gamma_tau, phi, e))
    b = (1.0 + e) * SQRT_PI * phi / (12.0 * gamma_tau)
    # The root written as 2 p* / (b + sqrt(b^2 + 4 phi p*)) avoids cancellation when b dominates.
    s = 2.0 * p_star / (b + np.sqrt(b ** 2 + 4.0 * phi * p_star))
    g0 = SQRT_PI / (24.0 * phi * gamma_tau * s)
    return g0, s ** 2


# --- command line ------------------------------------------------------------------------------

COLUMNS = [("g0", "g0"), ("T_star", "T*"), ("p_star", "p*"), ("P_xz_star", "P_xz*"),
           ("stress_ratio", "-P_xz/p"), ("gamma_tau", "gamma*tau"), ("dissipation_star", "dissip*")]


def table(phis, es, theories, g0):
    lines = [f"{'theory':<12} {'e':>5} {'phi':>6} " + " ".join(f"{label:>10}" for _, label in COLUMNS)]
    for theory in theories:
        for e in es:
            for phi in phis:
                r = simple_shear(phi, e, theory, g0)
                lines.append(f"{theory:<12} {e:>5.3g} {phi:>6.3g} "
                             + " ".join(f"{float(r[key]):>10.4g}" for key, _ in COLUMNS))
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--phi", type=float, nargs="+", default=[0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.565, 0.6])
    ap.add_argument("--e", type=float, nargs="+", default=[0.84, 0.93])
    ap.add_argument("--theory", choices=THEORIES + ("all",), default="all")
    ap.add_argument("--g0", choices=CONTACT_VALUES, default="carnahan-starling")
    a = ap.parse_args(argv)
    theories = THEORIES if a.theory == "all" else (a.theory,)
    print(table(a.phi, a.e, theories, a.g0))


if __name__ == "__main__":
    main()

"""Shock physics of aluminium: Hugoniot states, the elastic precursor, the spall plane.

SI units throughout (Pa, kg/m^3, m/s, m^3/kg, K). The deck tests of tests/decks compare the SPH
runs with these functions (test_planar_impact, test_elastic_wave, test_failure_regime).

References:
- Rankine-Hugoniot jump conditions with a linear Us-up Hugoniot Us = C + S1 up; Steinberg, LLNL
  UCRL-MA-106439 Change 1 (1996) for C, S1 (NOTES.md section 5);
- J. M. Walsh, R. H. Christian, Phys. Rev. 97 (1955) 1544: the Hugoniot temperature;
- uniaxial-strain elasticity: longitudinal speed and Hugoniot elastic limit (VALIDATION.md
  section 5);
- the acoustic spall estimate (VALIDATION.md section 5).
"""
from __future__ import annotations

import math

from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from analysis.references import Source
from analysis.references.materials import Hugoniot

STEINBERG = Source(
    name="Steinberg Hugoniots of 6061-T6 and 2024",
    citation="D. J. Steinberg, LLNL UCRL-MA-106439 Change 1 (1996), via NOTES.md section 4-5 "
             "(checked against the Uintah material files, not against the report itself)",
    confidence="high for rho0, C, S1, Gamma0; a = 0.48 from a comment only")

ELASTIC_PRECURSOR = Source(
    name="elastic precursor in uniaxial strain",
    citation="C_L = sqrt((K + 4G/3)/rho0), HEL = Y (1 - nu)/(1 - 2 nu) (VALIDATION.md section 5); "
             "6061-T6 about 0.6-0.7 GPa",
    confidence="exact elasticity; Y = Johnson-Cook A of Lesuer (not verified in the report)")

SPALL_PLANE = Source(
    name="acoustic spall plane",
    citation="VALIDATION.md section 5: the releases from the flyer's back and the target's rear "
             "face meet about f in front of the rear face; spall strength of 6061-T6 about "
             "1-1.5 GPa (Kanel, Int. J. Fract. 163 (2010) 173)",
    confidence="acoustic estimate")


def linear_hugoniot_pressure(up: float, material: Hugoniot) -> float:
    """Rankine-Hugoniot pressure P = rho0 Us up with Us = C + S1 up (Pa; up in m/s)."""
    return material.rho0 * (material.c0 + material.s1 * up) * up


def symmetric_impact_state(v: float, material: Hugoniot) -> tuple[float, float, float]:
    """(P, Us, up) of a planar impact of identical materials at speed v (m/s): up = v/2,
    Us = C + S1 up, P = rho0 Us up."""
    up = v / 2.0
    us = material.c0 + material.s1 * up
    return material.rho0 * us * up, us, up


def impedance_match(v: float, projectile: Hugoniot, target: Hugoniot) -> tuple[float, float]:
    """(P, up in the target) of a planar impact of projectile on target at v (m/s): equal
    pressure and particle velocity at the interface, P_t(up) = P_p(v - up)."""
    up = brentq(lambda u: linear_hugoniot_pressure(u, target)
                - linear_hugoniot_pressure(v - u, projectile), 0.0, v, xtol=1e-9)
    return linear_hugoniot_pressure(up, target), up


def polynomial_compression_pressure(mu: float, e: float, c1: float, c2: float, c3: float,
                                    c4: float) -> float:
    """LS-DYNA *EOS_LINEAR_POLYNOMIAL in compression with C0 = C5 = C6 = 0 (the study's form):
    P = C1 mu + C2 mu^2 + C3 mu^3 + C4 E, E internal energy per initial volume (Pa)."""
    return c1 * mu + c2 * mu ** 2 + c3 * mu ** 3 + c4 * e


def polynomial_symmetric_impact_state(v: float, rho0: float, c1: float, c2: float, c3: float,
                                      c4: float) -> tuple[float, float, float]:
    """(P, Us, up) of a symmetric impact with the polynomial EOS: the jump conditions
    P = rho0 up^2 (1 + mu)/mu and E = rho0 up^2/2 (energy per initial volume) solved for mu."""
    up = v / 2.0
    e = rho0 * up ** 2 / 2.0
    mu = brentq(lambda m: polynomial_compression_pressure(m, e, c1, c2, c3, c4)
                - rho0 * up ** 2 * (1.0 + m) / m, 1e-6, 3.0)
    us = up * (1.0 + mu) / mu
    return rho0 * us * up, us, up


def hugoniot_pressure_of_volume(volume: float, material: Hugoniot) -> float:
    """P_H(V) of the linear Us-up Hugoniot through (V0, 0): with eta = 1 - V/V0,
    P_H = rho0 C^2 eta / (1 - S1 eta)^2 (Pa; V specific volume, m^3/kg)."""
    eta = 1.0 - volume * material.rho0
    return material.rho0 * material.c0 ** 2 * eta / (1.0 - material.s1 * eta) ** 2


def walsh_christian_temperature(volume: float, material: Hugoniot, cv: float,
                                t_room: float = 293.15) -> float:
    """Hugoniot temperature (K) at specific volume V (Walsh & Christian 1955), integrated along
    the Hugoniot with constant c_v and Gamma rho = Gamma0 rho0:

        c_v dT/dV + c_v T Gamma/V = 1/2 [P_H + (V0 - V) dP_H/dV],   T(V0) = T_room."""
    v0 = 1.0 / material.rho0

    def rhs(v, t):
        h = 1e-7 * v0
        dpdv = (hugoniot_pressure_of_volume(v + h, material)
                - hugoniot_pressure_of_volume(v - h, material)) / (2 * h)
        return [(0.5 * (hugoniot_pressure_of_volume(v, material) + (v0 - v) * dpdv)
                 - cv * t[0] * material.gamma0 * material.rho0) / cv]

    return solve_ivp(rhs, (v0, volume), [t_room], rtol=1e-9, atol=1e-9).y[0, -1]


def bulk_modulus(material: Hugoniot) -> float:
    """Zero-pressure bulk modulus of the Mie-Gruneisen / polynomial EOS: K = rho0 C^2 (= C1)."""
    return material.rho0 * material.c0 ** 2


def longitudinal_wave_speed(bulk: float, shear: float, rho0: float) -> float:
    """Elastic wave speed in uniaxial strain C_L = sqrt((K + 4G/3)/rho0) (m/s)."""
    return math.sqrt((bulk + 4.0 * shear / 3.0) / rho0)


def poisson_ratio(bulk: float, shear: float) -> float:
    """nu = (3K - 2G) / (2 (3K + G))."""
    return (3.0 * bulk - 2.0 * shear) / (2.0 * (3.0 * bulk + shear))


def hugoniot_elastic_limit(yield_strength: float, nu: float) -> float:
    """Axial stress of the elastic precursor at yield in uniaxial strain (von Mises):
    HEL = Y (1 - nu)/(1 - 2 nu) (Pa)."""
    return yield_strength * (1.0 - nu) / (1.0 - 2.0 * nu)


def spall_plane_distance_from_rear(flyer_thickness: float) -> float:
    """Acoustic estimate: in a symmetric impact of a flyer of thickness f on a thicker target the
    release fans from the flyer's back and the target's free rear face meet (first tension)
    about f in front of the rear face. Returns that distance (unit of f)."""
    return flyer_thickness

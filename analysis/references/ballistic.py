"""Single-wall ballistic limit: Cour-Palais / Christiansen crater depth and thickness thresholds,
with the Rockwell and Fish-Summers equations as cross-checks.

The cratering equations are in their published cgs units (d in cm, densities in g/cm^3, V in km/s,
depths in cm); the `*_mm` helpers convert at the boundary, so the equations read as printed.
"""
from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq

from analysis.references import Source
from analysis.references.materials import A2024_T3, A6061_T6, PROJECTILE_DIAMETER_MM, Solid

COUR_PALAIS = Source(
    name="Cour-Palais / Christiansen single-wall equation",
    citation="E. L. Christiansen, \"Shield Sizing and Response Equations\", NASA JSC SN3-91-42 "
             "(1991); E. L. Christiansen, \"Meteoroid/Debris Shielding\", NASA TP-2003-210788; "
             "Christiansen et al., NASA/TM-2009-214785; B. G. Cour-Palais, Int. J. Impact Eng. 5 "
             "(1987) 221",
    confidence="coefficients high (two independent public implementations agree); fitted to "
               "gas-gun data at about 2-8 km/s, so 1 and 10 km/s are extrapolations",
    scatter="about +-20-30 % in thickness (MEMORY)",
    memory=("C_t = sqrt(E/rho) = 5.05 km/s for 6061-T6", "scatter +-20-30 % in thickness",
            "NASA TP-2003-210788 as a source of the equation"))

ROCKWELL = Source(
    name="Rockwell crater-depth equation",
    citation="quoted in the same NASA compilations (JSC SN3-91-42; NASA/TM-2009-214785)",
    confidence="medium", scatter="not stated")

FISH_SUMMERS = Source(
    name="Fish-Summers ballistic-limit equation",
    citation="quoted in the same NASA compilations (JSC SN3-91-42)",
    confidence="low: K = 0.57 for aluminium is MEMORY", scatter="not stated",
    memory=("K = 0.57 for aluminium",))

# Thickness thresholds t = k P_inf of the single-wall equation (Christiansen, JSC SN3-91-42).
THRESHOLD_FACTORS = {"perforation": 1.8, "detached_spall": 2.2, "incipient_spall": 3.0}

# Relative scatter in thickness used to call a disagreement "beyond the scatter": the upper end
# of the +-20-30 % of VALIDATION.md (MEMORY), so that only clear disagreements are flagged.
COUR_PALAIS_SCATTER = 0.30


def cour_palais_crater_depth_cm(d_cm, v_km_s, brinell, rho_p, rho_t, c_t_km_s):
    """Cour-Palais crater depth in a semi-infinite target, the equation of JSC SN3-91-42:

        P_inf = 5.24 d^(19/18) HB^(-1/4) (rho_p/rho_t)^(1/2) (V/C_t)^(2/3)

    cgs units: d projectile diameter (cm), HB target Brinell hardness, rho_p and rho_t projectile
    and target densities (g/cm^3), V normal impact speed and C_t target sound speed (km/s);
    P_inf in cm. The density exponent 1/2 holds for rho_p/rho_t < 1.5 (the only range this
    package uses: a ValueError otherwise)."""
    if rho_p / rho_t >= 1.5:
        raise ValueError(f"rho_p/rho_t = {rho_p / rho_t:.3g} >= 1.5: the Cour-Palais density "
                         "exponent is then not 1/2 (not implemented)")
    v = np.asarray(v_km_s, dtype=float)
    return (5.24 * d_cm ** (19.0 / 18.0) * brinell ** -0.25 * (rho_p / rho_t) ** 0.5
            * (v / c_t_km_s) ** (2.0 / 3.0))


def crater_depth_mm(v_km_s, d_mm: float = PROJECTILE_DIAMETER_MM,
                    projectile: Solid = A2024_T3, target: Solid = A6061_T6):
    """Cour-Palais P_inf (mm) of a sphere of d_mm (mm) at v_km_s (km/s), for the study's pair by
    default (C_t = sqrt(E/rho) of the target, MEMORY definition of VALIDATION.md)."""
    return 10.0 * cour_palais_crater_depth_cm(d_mm / 10.0, v_km_s, target.brinell,
                                              projectile.rho_g_cm3, target.rho_g_cm3,
                                              target.bar_sound_speed_km_s)


def threshold_thickness_mm(v_km_s, regime: str = "perforation", **pair):
    """Single-wall threshold thickness t = k P_inf (mm): the plate is perforated when t <= 1.8
    P_inf, has a detached spall when t <= 2.2 P_inf, an incipient spall when t <= 3.0 P_inf
    (Christiansen, JSC SN3-91-42)."""
    return THRESHOLD_FACTORS[regime] * crater_depth_mm(v_km_s, **pair)


def predicted_regime(thickness_mm: float, v_km_s: float, **pair) -> str:
    """The damage the single-wall thresholds predict: perforation, detached_spall,
    incipient_spall or none (the first threshold the plate is thinner than, or equal to)."""
    p_inf = float(crater_depth_mm(v_km_s, **pair))
    for regime, k in THRESHOLD_FACTORS.items():      # ordered from perforation up
        if thickness_mm <= k * p_inf:
            return regime
    return "none"


def _limit_speed(thickness_mm: float, depth_of_speed, lo: float = 1e-3, hi: float = 1e3) -> float:
    """Speed (km/s) at which depth_of_speed(V) (mm, increasing in V) equals thickness_mm."""
    return brentq(lambda v: float(depth_of_speed(v)) - thickness_mm, lo, hi, xtol=1e-12)


def ballistic_limit_speed_km_s(thickness_mm: float, regime: str = "perforation", **pair) -> float:
    """Cour-Palais ballistic-limit speed (km/s): the V at which t = k P_inf(V) for the plate
    thickness (mm); k = 1.8 for perforation (2.2, 3.0 for the spall thresholds)."""
    return _limit_speed(thickness_mm, lambda v: threshold_thickness_mm(v, regime, **pair))


def rockwell_crater_depth_cm(d_cm, v_km_s, brinell, rho_p, rho_t):
    """Rockwell crater-depth equation, as quoted in the NASA compilations (cgs as Cour-Palais):

        p = 1.38 d^1.1 BH^(-0.25) rho_p^0.5 rho_t^(-0.167) V^0.67      (cm)

    perforation at t = 1.8 p. Medium confidence; a cross-check of Cour-Palais."""
    v = np.asarray(v_km_s, dtype=float)
    return 1.38 * d_cm ** 1.1 * brinell ** -0.25 * rho_p ** 0.5 * rho_t ** -0.167 * v ** 0.67


def rockwell_crater_depth_mm(v_km_s, d_mm: float = PROJECTILE_DIAMETER_MM,
                             projectile: Solid = A2024_T3, target: Solid = A6061_T6):
    return 10.0 * rockwell_crater_depth_cm(d_mm / 10.0, v_km_s, target.brinell,
                                           projectile.rho_g_cm3, target.rho_g_cm3)


def rockwell_limit_speed_km_s(thickness_mm: float, **pair) -> float:
    """Rockwell perforation speed (km/s): t = 1.8 p(V)."""
    return _limit_speed(thickness_mm, lambda v: 1.8 * rockwell_crater_depth_mm(v, **pair))


def fish_summers_limit_thickness_cm(m_g, v_km_s, rho_p, k: float = 0.57):
    """Fish-Summers ballistic-limit thickness, as quoted in the NASA compilations:

        t = K m^0.352 V^0.875 rho_p^(1/6)      (cm; m in g, V in km/s, rho_p in g/cm^3)

    K = 0.57 for aluminium targets is MEMORY (VALIDATION.md): a low-confidence cross-check."""
    v = np.asarray(v_km_s, dtype=float)
    return k * m_g ** 0.352 * v ** 0.875 * rho_p ** (1.0 / 6.0)


def sphere_mass_g(d_mm: float, rho_g_cm3: float) -> float:
    return rho_g_cm3 * math.pi / 6.0 * (d_mm / 10.0) ** 3


def fish_summers_limit_thickness_mm(v_km_s, d_mm: float = PROJECTILE_DIAMETER_MM,
                                    projectile: Solid = A2024_T3):
    return 10.0 * fish_summers_limit_thickness_cm(
        sphere_mass_g(d_mm, projectile.rho_g_cm3), v_km_s, projectile.rho_g_cm3)


def fish_summers_limit_speed_km_s(thickness_mm: float, **projectile) -> float:
    return _limit_speed(thickness_mm, lambda v: fish_summers_limit_thickness_mm(v, **projectile))

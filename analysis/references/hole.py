"""Hole diameter of a perforated thin plate.

Maiden, Gehring & McMillan, "Investigation of fundamental mechanism of damage to thin targets by
hypervelocity projectiles", GM Defense Research Laboratories TR 63-225 (1963), as quoted in
VALIDATION.md section 3 (MEMORY, medium-low confidence).
"""
from __future__ import annotations

from analysis.references import Source

MAIDEN = Source(
    name="Maiden-Gehring-McMillan thin-plate hole diameter",
    citation="C. J. Maiden, J. W. Gehring, A. R. McMillan, GM Defense Research Laboratories "
             "TR 63-225 (1963)",
    confidence="medium-low: the equation is MEMORY; fitted to thin sheets, t/d below about 0.5",
    scatter="not stated",
    memory=("D_h/d = 0.45 V (t/d)^(2/3) + 0.90 (form and coefficients)",
            "validity t/d < 0.5"))

HOLE_BOUND = Source(
    name="physical bound on the hole diameter",
    citation="VALIDATION.md section 3: d <= D_h <= about 1.2 x 2 P_inf (P_inf Cour-Palais)",
    confidence="a bound, not a prediction", scatter="'about' 1.2")

# t/d ranges of Maiden's fit: inside below 0.5; up to 1 an extrapolation; beyond that outside
MAIDEN_FIT_MAX_T_OVER_D = 0.5
MAIDEN_EXTRAPOLATION_MAX_T_OVER_D = 1.0

# Maiden's scatter is not stated: the report flags differences beyond this (our choice)
MAIDEN_FLAG = 0.20


def maiden_hole_diameter_mm(v_km_s, t_mm: float, d_mm: float) -> float:
    """Maiden, Gehring & McMillan (1963):  D_h/d = 0.45 V (t/d)^(2/3) + 0.90,  V in km/s.
    Returns D_h in the unit of d (mm). MEMORY; check `maiden_validity` before using it."""
    return d_mm * (0.45 * v_km_s * (t_mm / d_mm) ** (2.0 / 3.0) + 0.90)


def maiden_validity(t_mm: float, d_mm: float) -> str:
    """'fit' for t/d < 0.5 (the thin sheets of the fit), 'extrapolated' up to t/d = 1,
    'outside' beyond."""
    ratio = t_mm / d_mm
    if ratio < MAIDEN_FIT_MAX_T_OVER_D:
        return "fit"
    if ratio <= MAIDEN_EXTRAPOLATION_MAX_T_OVER_D:
        return "extrapolated"
    return "outside"


def hole_diameter_bounds_mm(d_mm: float, p_inf_mm: float) -> tuple[float, float]:
    """Physical bound d <= D_h <= 1.2 x 2 P_inf (mm): the hole is not narrower than the
    projectile, nor wider than the crater a semi-infinite target would have (diameter about
    2 P_inf, VALIDATION.md section 3) with 20 % margin."""
    return d_mm, 1.2 * 2.0 * p_inf_mm

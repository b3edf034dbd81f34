"""Shape of hypervelocity craters in aluminium: depth over diameter, and the ridge-to-ridge
(lip) diameter that a Cour-Palais depth implies.

The study measures the front crater "as the distance between the ridges" (ridge to ridge); the
cratering literature gives depth over the crater diameter. Both are here, with their ranges.
"""
from __future__ import annotations

from analysis.references import Source

CRATER_SHAPE = Source(
    name="crater depth/diameter of aluminium",
    citation="ESA MASTER damage equations (about 0.5); J. Love, D. E. Brownlee, N. L. King, "
             "F. Hoerz, Int. J. Impact Eng. 16 (1995) 405 (LDEF craters: 0.56-0.60, independent "
             "of hardness and of speed above 5 km/s)",
    confidence="medium (two sources); lip over surface-level diameter 1.1-1.3 is MEMORY, low",
    scatter="range 0.5-0.6 (depth/diameter); 1.1-1.3 (lip/surface diameter, MEMORY)",
    memory=("ridge-to-ridge (lip) over surface-level diameter 1.1-1.3",))

DEPTH_OVER_DIAMETER = (0.50, 0.60)     # ESA MASTER ~0.5 .. LDEF 0.56-0.60
LIP_OVER_SURFACE_DIAMETER = (1.1, 1.3)  # MEMORY, low confidence


def surface_diameter_range_mm(depth_mm: float) -> tuple[float, float]:
    """Surface-level crater diameter D = P / (P/D) for the depth/diameter range 0.5-0.6 (mm)."""
    lo, hi = DEPTH_OVER_DIAMETER
    return depth_mm / hi, depth_mm / lo


def ridge_diameter_range_mm(depth_mm: float) -> tuple[float, float]:
    """Ridge-to-ridge diameter band (mm) implied by a crater depth: the surface-level diameter
    range times the lip factor 1.1-1.3 (MEMORY): [1.1 P/0.6, 1.3 P/0.5]."""
    d_lo, d_hi = surface_diameter_range_mm(depth_mm)
    return LIP_OVER_SURFACE_DIAMETER[0] * d_lo, LIP_OVER_SURFACE_DIAMETER[1] * d_hi

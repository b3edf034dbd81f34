"""Material constants of the references, with where each comes from.

The formulas of this package take their material constants as arguments; these records are the
values the report uses for the study's pair, a 1 mm A2024-T3 sphere on an A6061-T6 plate. They
are the literature values of potentials/Al_literature.sphimpact (what the simulations run with),
plus the two that only the cratering equations need (Brinell hardness, Young's modulus).
"""
from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class Hugoniot:
    """Linear Us-up Hugoniot and Mie-Gruneisen constants (SI: kg/m^3, m/s)."""
    name: str
    rho0: float       # kg/m^3
    c0: float         # m/s, Us intercept
    s1: float         # Us slope
    gamma0: float     # Gruneisen gamma
    a: float          # first-order volume correction of gamma (Steinberg's b)
    citation: str


@dataclass(frozen=True)
class Solid:
    """Elastic-plastic constants of an alloy (SI)."""
    name: str
    hugoniot: Hugoniot
    shear_modulus: float      # Pa
    yield_strength: float     # Pa, Johnson-Cook A (the initial yield stress)
    youngs_modulus: float     # Pa
    brinell: float | None     # Brinell hardness HB (only the target's enters a formula)
    specific_heat: float      # J/(kg K)
    citation: str

    @property
    def rho_g_cm3(self) -> float:
        return self.hugoniot.rho0 / 1000.0

    @property
    def bar_sound_speed_km_s(self) -> float:
        """C_t = sqrt(E / rho0) in km/s: the target sound speed of the Cour-Palais equation
        (VALIDATION.md section 1 defines it so: 5.05 km/s for 6061-T6, MEMORY)."""
        return math.sqrt(self.youngs_modulus / self.hugoniot.rho0) / 1000.0


# Steinberg, "Equation of state and strength properties of selected materials", LLNL
# UCRL-MA-106439 Change 1 (1996), via NOTES.md section 4 and potentials/Al_literature.sphimpact.
STEINBERG_6061_T6 = Hugoniot("Steinberg A6061-T6", 2703.0, 5240.0, 1.40, 1.97, 0.48,
                             "Steinberg UCRL-MA-106439 Change 1 (6061-T6)")
STEINBERG_2024 = Hugoniot("Steinberg A2024", 2785.0, 5328.0, 1.338, 2.00, 0.48,
                          "Steinberg UCRL-MA-106439 Change 1 (2024)")

A6061_T6 = Solid(
    name="A6061-T6", hugoniot=STEINBERG_6061_T6,
    shear_modulus=27.6e9,            # Steinberg G0
    yield_strength=324.1e6,          # Johnson-Cook A, Lesuer et al. UCRL-JC-134118 (1999)
    youngs_modulus=68.9e9,           # the study's Table 1
    brinell=95.0,                    # VALIDATION.md section 1 (Christiansen's value for 6061-T6)
    specific_heat=896.0,             # the study's Table 1 (c_p, used as c_v)
    citation="Steinberg (EOS, G0); Lesuer UCRL-JC-134118 (A); study Table 1 (E, c_p); "
             "Christiansen SN3-91-42 via VALIDATION.md (HB)")

A2024_T3 = Solid(
    name="A2024-T3", hugoniot=STEINBERG_2024,
    shear_modulus=28.6e9,            # Steinberg G0
    yield_strength=369.0e6,          # Johnson-Cook A, Lesuer DOT/FAA/AR-00/25 (2000)
    youngs_modulus=73.1e9,           # the study's Table 1
    brinell=None,                    # not needed: only the target's hardness enters a formula
    specific_heat=875.0,
    citation="Steinberg (EOS, G0); Lesuer DOT/FAA/AR-00/25 (A); study Table 1 (E, c_p)")

PROJECTILE_DIAMETER_MM = 1.0         # the study's sphere

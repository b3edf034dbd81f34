"""Independent references for the validation report (doc/validation.md): published formulas,
each a small pure function with its citation, units and validity in the docstring.

    materials      the material constants the formulas take, with their sources
    ballistic      Cour-Palais / Christiansen crater depth and single-wall thresholds, the ballistic
                   limit speed, the Rockwell and Fish-Summers cross-checks
    crater_shape   crater depth/diameter ratio and the ridge-to-ridge diameter it implies
    hole           Maiden-Gehring-McMillan thin-plate hole diameter and the physical bound
    shock          Rankine-Hugoniot states, impedance match, Walsh-Christian temperature,
                   longitudinal wave speed, Hugoniot elastic limit, acoustic spall plane
    study          the reference study's own gas-gun findings, quoted

Nothing here reads a simulation output: the references are computed from their formulas only.
Values that shared/reference/VALIDATION.md marks "memory" (not read in a source) are marked
MEMORY in the docstrings and listed in each `Source.memory`, so that the report can flag them.
"""
from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class Source:
    """Where a reference comes from and how far to trust it."""
    name: str
    citation: str
    confidence: str
    scatter: str = ""                       # the scatter the source states (or "not stated")
    memory: tuple[str, ...] = field(default_factory=tuple)   # values not read in a source

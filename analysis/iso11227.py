"""The outputs of the ejecta test standard ISO 11227: ejecta mass over projectile mass, and the
cumulative size distribution of the ejecta fragments with its power-law slope.

ISO 11227:2012 (spacecraft material ejecta upon hypervelocity impact) reports the ratio of the
ejecta mass to the projectile mass. With compute sph/ejecta's classes (analysis.ejecta):

    front ratio = M_front / M_p,   rear ratio = M_rear / M_p,

M_p the projectile's mass in the model (the type-2 particles of the first frame, analysis.case:
for the 3D lattice sphere its lattice mass, about the exact one; for the axisymmetric model the
rings of the sphere, scaled by the deck to the exact mass). Lodged debris (class 3) is in neither.

The size distribution is that of the compute's fragments (friends of friends, the fragment_id
column) of each class, in the full model (a symmetric model's images are fragments of their own
unless linked through the plane, analysis.case.mirror_frame). A fragment of n particles has the
volume n dx^3 and the size of the sphere of that volume, L = (6 n dx^3 / pi)^(1/3), as the study
sizes its witness-plate fragments; the cumulative count N(>= L) is the number of fragments at
least that large. The NASA standard breakup model (Johnson et al., Adv. Space Res. 28 (2001)
1377) has N(> L_c) proportional to L_c^-1.71 for collisions; it is fitted to satellite breakups, so
only the slopes compare (VALIDATION.md, section 8), and L_c is a mean of three dimensions, not an
equivalent-sphere diameter.

The slope is the least-squares fit of log N against log L over the fragments of at least
MIN_PARTICLES particles (smaller ones are the spacing's, not the material's: a fragment of one
particle is a cube of the lattice), taken at each distinct size (the largest N of fragments of
that size): it needs MIN_SIZES distinct sizes, else it is not measured (NaN, and the summary's
<side>_size_slope_note says why).
The axisymmetric model's fragments are sets of rings: no size distribution (NotMeasured).
"""
from __future__ import annotations

import csv
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from analysis.case import RZ_FRAGMENTS, AnalysisError, Case, needs_3d

NASA_SLOPE = -1.71       # NASA standard breakup model, collisions: N(>L_c) ~ L_c^-1.71
MIN_PARTICLES = 8        # fragments in the fit: at least two spacings across
MIN_SIZES = 4            # distinct sizes needed for a slope
CLASSES = {"front": 1, "rear": 2}


@dataclass
class SizeDistribution:
    side: str
    sizes: np.ndarray            # m, equivalent-sphere diameter of each fragment, descending
    particles: np.ndarray        # particles of each fragment, same order
    slope: float                 # fitted d log N / d log L (NaN: see reason)
    fitted_fragments: int = 0    # fragments of at least MIN_PARTICLES particles
    fitted_sizes: int = 0        # their distinct sizes
    reason: str = ""             # why there is no slope

    @property
    def cumulative(self) -> np.ndarray:
        """N(>= L) at each fragment's size, in the order of `sizes`."""
        return np.arange(1, len(self.sizes) + 1)


@dataclass
class Iso11227:
    projectile_mass: float                  # kg
    front_ratio: float
    rear_ratio: float
    distributions: dict[str, SizeDistribution] = field(default_factory=dict)

    def summary(self) -> dict[str, object]:
        out: dict[str, object] = {
            "projectile_mass_mg": self.projectile_mass * 1e6,
            "front_ejecta_over_projectile": self.front_ratio,
            "rear_ejecta_over_projectile": self.rear_ratio,
        }
        for side in CLASSES:
            d = self.distributions.get(side)
            if d is None:
                out[f"{side}_size_slope"] = needs_3d(RZ_FRAGMENTS)
                out[f"{side}_size_fitted_fragments"] = needs_3d(RZ_FRAGMENTS)
                continue
            out[f"{side}_size_slope"] = d.slope
            if d.reason:
                out[f"{side}_size_slope_note"] = d.reason
            out[f"{side}_size_fitted_fragments"] = d.fitted_fragments
        out["nasa_breakup_slope"] = NASA_SLOPE
        return out


def fit_slope(sizes: np.ndarray, particles: np.ndarray, min_particles: int = MIN_PARTICLES,
              min_sizes: int = MIN_SIZES) -> tuple[float, int, int, str]:
    """(slope, fragments fitted, distinct sizes fitted, reason if no slope) of log N(>= L) against
    log L over the fragments of at least min_particles particles (sizes descending)."""
    keep = particles >= min_particles
    n_keep = int(keep.sum())
    if n_keep == 0:
        return math.nan, 0, 0, f"no fragment of {min_particles} or more particles"
    L = sizes[keep]
    N = np.arange(1, len(sizes) + 1)[keep]
    # one point per distinct size: the count of all fragments at least that large
    distinct, last = np.unique(L[::-1], return_index=True)
    counts = N[::-1][last]
    if len(distinct) < min_sizes:
        return (math.nan, n_keep, len(distinct),
                f"{len(distinct)} distinct fragment size(s) of {min_particles} or more particles, "
                f"{min_sizes} needed for a slope")
    slope = float(np.polyfit(np.log(distinct), np.log(counts), 1)[0])
    return slope, n_keep, len(distinct), ""


def size_distribution(case: Case, side: str, min_particles: int = MIN_PARTICLES) -> SizeDistribution:
    """The fragments of one class of ejecta (front or rear), their sizes and slope; none, with the
    reason, from an older dump without the fragment column."""
    if case.fragment_column is None:
        return SizeDistribution(side, np.zeros(0), np.zeros(0, dtype=np.int64), math.nan,
                                reason="the dump has no fragment column (compute sph/ejecta's "
                                       "fragment_id)")
    classes = case.classes
    ids = np.rint(case.frame[case.fragment_column]).astype(np.int64)[classes == CLASSES[side]]
    labels, particles = np.unique(ids, return_counts=True)
    sizes = (6.0 * particles * case.geometry.particle_volume / math.pi) ** (1.0 / 3.0)
    order = np.lexsort((labels, -particles))
    sizes, particles = sizes[order], particles[order]
    slope, fitted, distinct, reason = fit_slope(sizes, particles, min_particles)
    return SizeDistribution(side, sizes, particles, slope, fitted, distinct, reason)


def iso11227(case: Case, min_particles: int = MIN_PARTICLES, masses=None) -> Iso11227:
    """The ISO 11227 outputs of a case: ejecta mass ratios and, in 3D, the size distributions.
    `masses`: the case's analysis.ejecta.EjectaMasses when the caller has them already."""
    from analysis.ejecta import ejecta_masses
    if not (case.projectile_mass > 0.0):
        raise AnalysisError(f"{case.dump}: the first frame has no projectile (type 2) particles: "
                            "no ejecta over projectile mass")
    masses = masses if masses is not None else ejecta_masses(case)
    result = Iso11227(case.projectile_mass, masses.front / case.projectile_mass,
                      masses.rear / case.projectile_mass)
    if not case.axisymmetric:
        for side in CLASSES:
            result.distributions[side] = size_distribution(case, side, min_particles)
    return result


def write_distribution_csv(result: Iso11227, path: str | Path) -> Path:
    """One row per fragment and side: side, L in mm, particles, N(>= L) (as
    analysis.witness.write_fragments_csv writes the witness-plate fragments)."""
    path = Path(path)
    with path.open("w", newline="") as stream:
        out = csv.writer(stream)
        out.writerow(["side", "size_mm", "particles", "cumulative_count"])
        for side, d in result.distributions.items():
            for L, n, N in zip(d.sizes, d.particles, d.cumulative):
                out.writerow([side, float(L) * 1e3, int(n), int(N)])
    return path

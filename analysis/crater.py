"""Crater of the target plate: front crater diameter (ridge to ridge) and depth, perforation, rear
crater (the lip around the exit hole) or rear bulge.

Measured on the target particles T of the analysed frame: the target body (class 0 of compute
sph/ejecta) of plate material (type 1) by default (`material="plate"`; `"body"` keeps the
projectile material stuck in the target; without a class column, all type 1 particles).
Lengths in m; the axis (x_c, y_c), dx, z_front and z_rear are those of `analysis.case`.

Front height profile (azimuthally averaged). With r = sqrt((x-x_c)^2 + (y-y_c)^2) and
theta = atan2(y-y_c, x-x_c), ring k (k = 0, 1, ...) holds r in [(k-1/2) w, (k+1/2) w) (ring 0:
r < w/2), its radius r_k = k w; ring width w = dx by default. Each ring is cut into n_s equal
sectors (16 by default). In every non-empty cell (k, s) the surface height is the highest
particle, h_ks = max z; the front profile is

    z_top(r_k) = mean of h_ks over the non-empty cells of ring k        (empty ring: undefined).

Only rings with r_k <= r_max = r_edge - 2 dx (inside the original plate) are used; a ridge in
the outermost of them is flagged (`ridge_at_limit`: the plate may be too small for the crater).
The rear profile z_bot(r_k) is the same with the lowest particle, min z.

Ridge of a profile z(r_k) (`find_ridge`): the crater bottom is k_b = the first ring of the
minimum of z (undefined rings count as -infinity: a hole is the deepest place); the ridge is the
maximum of z over the rings k > k_b. When the maximum is one ring with defined neighbours, its
radius is refined by the vertex of the parabola through the three rings,
r_ridge = r_k + w (z[k-1] - z[k+1]) / (2 (z[k-1] - 2 z[k] + z[k+1])), clipped to r_k +- w/2;
when several consecutive rings share the maximum (within 1e-6 dx), r_ridge = their mean radius.

Front crater diameter (the study's "distance between the ridges on the front side"):

    D = 2 r_ridge of z_top,

with ridge height h_ridge = z_top(r_ridge ring) - z_front and profile depth
d_p = z_front - z_top(r_{k_b}) (infinite through a hole). A crater is found when d_p >= dx/2;
otherwise D is NaN. d_p only decides that; the crater depth is the one below.

Surface-level diameter (`surface_crossing`, crater_surface_diameter_mm): the diameter of the
crater at the original front surface, where the cratering literature measures it (depth over
diameter 0.5-0.6 for aluminium: doc/validation.md):

    D_s = 2 r_s,   r_s = the radius where z_top first reaches z_front going out from the bottom,

searched over the rings k_b < k <= k_ridge and interpolated linearly between the last ring below
z_front and the first at or above it, r_s = r_{k-1} + w (z_front - z[k-1]) / (z[k] - z[k-1]);
when the ring inside is undefined (the hole), r_s = r_k - w/2, the ring's inner edge. NaN when no
crater is found or no ring up to the ridge reaches z_front (a dished plate whose rim stays below
the original surface). Why a second diameter: the ridge stands on the lip, a sheet of the crater
wall a few spacings thick that the impact throws outwards and folds back on the face; its reach
grows at every halving of the spacing (doc/results_fracture.md), and with it the ridge-to-ridge
diameter, while the wall where it crosses the original surface is set by the flow of the bulk.

Second ridge (`second_ridge`, reported as `crater_ridge_ambiguous` and
`crater_second_ridge_diameter_mm`): the highest ring m beyond the bottom, outside the ridge's own
rings, that is a local maximum of z_top (not below either defined neighbour), stands at least
dx/2 above z_front, and is separated from the ridge by a ring at least dx/2 below z_top(r_m); its
radius is refined as the ridge's. When there is one, the crater has two ridges (late in a thick
plate, crater-wall material can rise inside the lip), D is that of the higher one and 2 r_m that
of the other: the ridge-to-ridge diameter is then ambiguous, and the cross-sections may take
either ridge.

No lip (`CraterResult.lipless`, a warning of `analysis crater` and `analysis all`): when the
ridge stands less than LIP_MIN_HEIGHT_DX = 0.1 dx above z_front, no lip rises above the plate (a
1 km/s crater at a coarse spacing: the plate dishes around a bowl without a rim), and the highest
point beyond the bottom may be a lip flattened to the surface but also the rim of the dished
region, the crest of a flexural wave or the held edge: D is still reported, as the rule gives it,
with the warning that it may not be a crater's ridge.

Cross-sections (like the study's Fig. 5): the particles of T in the slab |y - y_c| < s
(s = dx by default) give z_top over |x - x_c| separately for x >= x_c and x <= x_c (bins of
width w centred at k w, highest particle per bin); each half's ridge is found as above and
D_x = r_ridge(+x) + r_ridge(-x). D_y likewise on the slab |x - x_c| < s.

Perforation: the plate body B = the particles of T slower than f_body V (V the impact speed,
f_body = 0.25 by default, `body_speed`): a debris cloud that has gone through the plate but is
still linked to it (class 0) moves at a good fraction of V and is not plate. r_min = smallest
distance from the axis of a particle of B, at any z (a line of sight along the axis through the
whole plate). Perforated when r_min > dx, i.e. the open channel around the axis, taken as
2 r_min - dx wide (particles of diameter dx), is wider than one spacing; hole diameter
D_hole = 2 r_min - dx (0 when not perforated). Without a known impact speed B = T.

Front crater depth (what the Cour-Palais crater-depth equation P_inf predicts: the penetration
into a semi-infinite target, from the original surface to the crater floor), measured on the
plate body B (above: no fast debris, no front ejecta, and no projectile material unless
material="body", which measures to the top of the projectile residue on the floor). The floor
profile is the front profile of B with the median instead of the mean over the non-empty cells
of a ring,

    z_fl(r_k) = median over the non-empty cells (k, s) of max z of B in the cell,

and the floor is its deepest ring among the rings from ring 2 on (FLOOR_FIRST_RING: r >= 1.5 w)
with at least 3 non-empty cells (FLOOR_MIN_CELLS):

    z_floor = min_{k >= 2} z_fl(r_k),    crater depth d = z_front - z_floor      (crater_depth_mm)

Why this estimator: the highest particle of a cell is the surface there, as for z_top; the median
over the sectors makes a ring's floor height independent of particles left loose above the
floor in fewer than half of its cells (a mean moves by their height / the cells); the 3-cell
minimum leaves out ring 0, which on the lattice is one column (one cell), so that a single stray
or missing particle on the axis cannot set the depth; and the deepest ring, not ring 0, finds the
floor wherever it is deepest. Rings 0 and 1 are left out because the few lattice columns on and
next to the axis are driven ahead of the floor into a channel 2 to 3 spacings wide (measured on
the quick matrix: on the 4 mm plate at 3 km/s the quarter model's corner column, mirrored into
ring 1's four cells, reached 3.7 mm against a bowl 1.0 mm deep). On the quarter model's offset
lattice the column next to the axis is four cells of ring 1, so the 3-cell minimum alone does not
leave it out.
Fast debris leaving the floor is not in B at all (body_speed). Leaving rings 0 and 1 out costs
about 5 w^2 / (2 rho) on a floor of radius of curvature rho (ring 2's median is a column at r =
sqrt(5) w on the full model's lattice): 0.03 mm for w = 0.125 mm, rho = 1.2 mm, a quarter of a
spacing. Both z_front and z_floor are particle centres.

Intact-floor depth (`crater_intact_depth_mm`, where the dump has fix sph/damage's D, f_ID[1]):
the same estimator on the intact part of the plate body, B_i = the particles of B with D < 1,

    d_i = z_front - min_{k >= 2} z_fl^{B_i}(r_k)

Why: the floor of a thick target is lined with failed material (D = 1: no strength, no tension).
That lining keeps the velocity the unloading gave it, because nothing can pull it back: on the
4 mm plates the crater depth d shrinks with the read-out time (at 3 km/s the lining drifts
towards the front at 30-36 m/s from 4 us on; doc/results_3d.md, section Read-out time), while
the intact floor below it stays. d is the crater as the particles show it, lining included; d_i
is the depth to material that still has its strength (B_i is a part of B, so d_i >= d up to the
median over fewer cells). We read the two as bounds of a real crater's floor (the lining is
heavily strained metal, not loose debris: whether it would stay is the failure model's
question), and d_i as the one that does not move once the crater has formed. Its status
(`crater_intact_depth_status`) is that of d, or `no_damage` when the dump has no damage column.

Deepest floor (`crater_max_depth_mm`, the 3D models): the crater depth d with the rings centred
on the deepest point instead of the impact axis, for an oblique crater, whose floor lies
downrange of the axis. The centre c moves along the plane of the trajectory, c = (x_c + j w, y_c)
for |j w| <= r_max / 2, and

    d_max = z_front - min_c min_{k >= 2} z_fl^{B, c}(r_k)

(the same median floor and ring rules, so that the axial channel's columns are left out wherever
the centre is). Searched only for an oblique impact (the run record's angle): on a normal impact
the crater is centred on the axis and d_max = d (the axisymmetric model's too). NaN like d (the
same status) when the plate is perforated or d is.

The depth is only defined for an unperforated plate; otherwise it is NaN and
`crater_depth_status` (depth_status) says why:

    measured       d >= dx/2
    perforated     the plate is perforated (above): there is no floor
    too_shallow    d < dx/2: no crater the lattice can resolve (a flat plate gives d = 0)
    no_floor       no ring k >= 2 of r <= r_max has 3 non-empty cells of B

In `CraterResult.summary()` (the JSON answers) every value that is not defined here (depth, rear
crater diameter, lip height, bulge diameter) is None, JSON null, never NaN or inf.

Rear crater (perforated plates): the rear profile of B, z_bot^B(r_k) (lowest particle per cell,
mean over the ring), mirrored: find_ridge of -z_bot^B takes the open hole (empty rings) as the
bottom and the lowest z_bot^B beyond it, the lip around the exit hole, as the ridge (refined as
above). Lip height h_lip = z_rear - z_bot^B(ridge ring); rear crater diameter

    D_rear = 2 r_ridge(-z_bot^B)     when perforated and h_lip >= dx/2      (else NaN)

B, not T: the debris cloud behind the hole, still linked to the plate, would be the lowest
"surface" and be taken for the lip.

Rear damage: bulge height h_b = z_rear - min_k z_bot(r_k) (> 0: the rear surface moved
backwards, -z); bulge radius r_b = the radius of the outermost ring k_e of the run of
consecutive rings whose z_bot < z_rear - dx/2 that holds the lowest ring of z_bot (0 if that
ring is not dx/2 behind z_rear). The run is taken around the lowest ring, not from the axis
outwards, because a plug or spall pushed out of the centre leaves the centre of the rear side
raised inside the bulge (the 1 km/s, 1 mm quick case). Bulge diameter (unperforated plates;
NaN when perforated) D_b = 2 r_e, with the edge r_e where z_bot crosses z_rear - dx/2,
interpolated linearly between rings k_e and k_e + 1:

    r_e = r_{k_e} + w (z_rear - dx/2 - z_bot(r_{k_e})) / (z_bot(r_{k_e + 1}) - z_bot(r_{k_e}))

(r_e = r_{k_e} when ring k_e + 1 is undefined or beyond r_max; D_b = 0 without a run). Like all
ring profiles of cell extremes, z_bot at ring k is set by the particles at the inner side of the
ring's cells on a bulge, so the edge comes out up to about w/2 too far out (measured on a smooth
synthetic bulge: +0.3 to +0.4 w in r_e; without the interpolation, 2 r_b scatters by +-0.65 w
about the true diameter).

Axisymmetric model (`Case.axisymmetric`; analysis.case presents its r-z plane as x = r, y = 0,
z = axial, axis (0, 0)): every measure above is the same with three changes. The model's columns
of rings stand at r = (i + 1/2) dx, on the boundaries of the 3D rings k w +- w/2, where round-off
would put a column in either ring; so ring k holds r in [k w, (k + 1) w) and its radius is
r_k = (k + 1/2) w (RZ_RING_OFFSET), in the half-line profiles as well. A ring has one cell (the
r-z plane is one azimuth: n_s = 1), so its height is its column's highest (lowest) particle, and
the floor takes every ring with that one cell (RZ_FLOOR_MIN_CELLS). The floor leaves out ring 0
only (RZ_FLOOR_FIRST_RING: r < w), the column next to the axis: its rings are the model's lightest
(r = dx/2) and carry the largest hoop terms (~ 1/r), and it does not follow the bowl (on the quick
matrix's unperforated 2 and 4 mm plates at 4 us it stood from 0.15 mm below to 0.13 mm above ring
1, a spacing either way, while the floor was ring 1, or ring 2 at 5 km/s), so that one column would
set the depth by up to a spacing either way. Leaving it out costs about (1.5 w)^2 / (2 rho) on a
floor of radius of curvature rho: 0.015 mm for w = 0.125 mm, rho = 1.2 mm. The x-z and y-z sections
are both the r-z plane (D_x = D_y = D).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from analysis.case import AnalysisError, Case


@dataclass
class Profile:
    """A height profile: bin radii r (m), heights z (NaN: no particle), particles per bin, and
    (ring profiles only) the number of non-empty sector cells per ring."""

    r: np.ndarray
    z: np.ndarray
    count: np.ndarray
    cells: np.ndarray | None = None


@dataclass
class Ridge:
    found: bool
    radius: float = math.nan        # r_ridge (m)
    height: float = math.nan        # z of the ridge ring (m)
    bottom_radius: float = math.nan
    bottom: float = math.nan        # z of the bottom ring (m), -inf through a hole


@dataclass
class CraterResult:
    dx: float
    z_front: float
    z_rear: float
    ring_width: float
    sectors: int
    front: Profile
    rear: Profile
    ridge: Ridge
    found: bool
    diameter: float                 # D = 2 r_ridge (m), NaN if no crater
    surface_diameter: float         # D_s = 2 r_s at the original front surface (m), or NaN
    profile_depth: float            # z_front - z_top(r_kb) (m), inf through a hole: decides found
    depth: float                    # front crater depth z_front - z_floor (m), NaN unless measured
    depth_status: str               # DEPTH_MEASURED, DEPTH_PERFORATED, ... (why depth is NaN)
    floor: Profile = field(repr=False)   # floor profile: median of the body's cell maxima
    floor_z: float                  # z_floor (m), NaN when there is no floor ring
    floor_radius: float             # r_k of the floor ring (m)
    ridge_height: float             # z_ridge - z_front (m)
    diameter_x: float
    diameter_y: float
    perforated: bool
    r_min: float
    hole_diameter: float
    bulge_height: float
    bulge_radius: float
    bulge_diameter: float           # 2 r_edge of the bulge (m), NaN when perforated
    rear_body: Profile = field(repr=False)   # rear profile z_bot of the plate body B
    rear_ridge: Ridge               # ridge of -z_bot(B): the lip around the exit hole
    rear_lip_height: float          # z_rear - z_bot(B) at the rear ridge (m), NaN unless perforated
    rear_crater_diameter: float     # 2 r of the rear ridge (m), NaN unless perforated with a lip
    section_x: tuple[Profile, Profile] = field(repr=False)   # (+x half, -x half)
    section_y: tuple[Profile, Profile] = field(repr=False)
    material: str = "plate"
    r_max: float = math.nan
    intact_depth: float = math.nan       # z_front - z_floor of the intact body (m), or NaN
    intact_depth_status: str = "no_damage"
    second: Ridge = field(default_factory=lambda: Ridge(False))   # second_ridge() of z_top
    max_depth: float = math.nan          # deepest floor, rings centred on it (docstring), or NaN
    body_bottom: float = -math.inf       # z of the lowest particle of the plate body B (m)

    @property
    def ridge_ambiguous(self) -> bool:
        """A second, distinct ridge stands above the original surface: the ridge-to-ridge
        diameter depends on which of the two is higher (module docstring, "Second ridge")."""
        return bool(self.found and self.second.found)

    @property
    def lipless(self) -> bool:
        """The highest point beyond the crater bottom is less than LIP_MIN_HEIGHT_DX spacings above
        the original front surface: no lip stands above the plate, and the ridge-to-ridge
        diameter is that of whatever is highest beyond the crater (module docstring, "No lip")."""
        return bool(self.found and math.isfinite(self.diameter)
                    and self.ridge_height < LIP_MIN_HEIGHT_DX * self.dx)

    @property
    def ridge_at_limit(self) -> bool:
        """The ridge is in the outermost ring used: the plate may be too small for the crater."""
        return bool(self.found and self.ridge.radius >= self.r_max - 0.5 * self.ring_width)

    def summary(self) -> dict[str, object]:
        mm = 1e3
        return {"crater_found": self.found,
                "crater_diameter_mm": self.diameter * mm,
                "crater_surface_diameter_mm": _defined(self.surface_diameter * mm),
                "crater_diameter_x_mm": self.diameter_x * mm,
                "crater_diameter_y_mm": self.diameter_y * mm,
                "crater_depth_mm": _defined(self.depth * mm),
                "crater_depth_status": self.depth_status,
                "crater_max_depth_mm": _defined(self.max_depth * mm),
                "crater_intact_depth_mm": _defined(self.intact_depth * mm),
                "crater_intact_depth_status": self.intact_depth_status,
                "ridge_height_mm": self.ridge_height * mm,
                "ridge_at_search_limit": self.ridge_at_limit,
                "crater_ridge_ambiguous": self.ridge_ambiguous,
                "crater_second_ridge_diameter_mm":
                    _defined(2 * self.second.radius * mm) if self.ridge_ambiguous else None,
                "perforated": self.perforated,
                "hole_diameter_mm": self.hole_diameter * mm,
                "rear_crater_diameter_mm": _defined(self.rear_crater_diameter * mm),
                "rear_lip_height_mm": _defined(self.rear_lip_height * mm),
                "rear_bulge_height_mm": self.bulge_height * mm,
                "rear_bulge_radius_mm": self.bulge_radius * mm,
                "rear_bulge_diameter_mm": _defined(self.bulge_diameter * mm)}


def _defined(value: float) -> float | None:
    """None (JSON null, an empty table cell) for a value that is not defined (NaN or inf)."""
    return float(value) if math.isfinite(value) else None


DEPTH_MEASURED = "measured"
DEPTH_PERFORATED = "perforated"          # no floor: the plate is open along the axis
DEPTH_TOO_SHALLOW = "too_shallow"        # the floor is less than dx/2 below z_front
DEPTH_NO_FLOOR = "no_floor"              # no ring has FLOOR_MIN_CELLS cells of the plate body
DEPTH_NO_DAMAGE = "no_damage"            # intact-floor depth only: the dump has no damage D
FLOOR_MIN_CELLS = 3                      # a single cell (a stray particle) never sets the floor
FLOOR_FIRST_RING = 2                     # rings 0 and 1 (r < 1.5 w): the axial channel (docstring)
LIP_MIN_HEIGHT_DX = 0.1                  # a ridge lower above z_front than this (in dx) is no lip
# the axisymmetric model (docstring, "Axisymmetric model")
RZ_RING_OFFSET = 0.5                     # ring k centred at (k + 1/2) w: on the ring columns
RZ_FLOOR_MIN_CELLS = 1                   # one cell per ring: the ring's column is its floor
RZ_FLOOR_FIRST_RING = 1                  # ring 0 (r < w): the column next to the axis (docstring)


def radial_profile(x, y, z, axis, width: float, r_max: float, sectors: int = 16,
                   upper: bool = True, average: str = "mean", offset: float = 0.0) -> Profile:
    """Highest (upper) or lowest z per sector cell, averaged over the non-empty cells of each ring
    with the mean (z_top, z_bot) or the median (the floor profile); module docstring. Ring k is
    centred at (k + offset) width: offset 0 (the 3D lattice, a column on the axis) or 1/2 (the
    axisymmetric model, whose columns stand at r = (i + 1/2) dx)."""
    if average not in ("mean", "median"):
        raise ValueError(f"average must be 'mean' or 'median', not {average!r}")
    nring = int(math.floor(r_max / width - offset + 1e-9)) + 1
    u, v = np.asarray(x) - axis[0], np.asarray(y) - axis[1]
    r = np.hypot(u, v)
    ring = np.floor(r / width + 0.5 - offset).astype(np.int64)
    keep = ring < nring
    ring, z = ring[keep], np.asarray(z)[keep]
    theta = np.arctan2(v[keep], u[keep])
    sector = np.floor((theta + math.pi) / (2 * math.pi) * sectors).astype(np.int64) % sectors
    cell = ring * sectors + sector
    ncell = nring * sectors
    if upper:
        value = np.full(ncell, -np.inf)
        np.maximum.at(value, cell, z)
    else:
        value = np.full(ncell, np.inf)
        np.minimum.at(value, cell, z)
    count = np.bincount(cell, minlength=ncell).reshape(nring, sectors)
    value = value.reshape(nring, sectors)
    filled = count > 0
    ncells = filled.sum(axis=1)
    if average == "mean":
        total = np.where(filled, value, 0.0).sum(axis=1)
        with np.errstate(invalid="ignore", divide="ignore"):
            height = np.where(ncells > 0, total / np.maximum(ncells, 1), np.nan)
    else:
        height = np.full(nring, np.nan)
        for k in np.flatnonzero(ncells):
            height[k] = np.median(value[k][filled[k]])
    return Profile((np.arange(nring) + offset) * width, height, count.sum(axis=1), ncells)


def half_profile(u, z, width: float, u_max: float, upper: bool = True,
                 offset: float = 0.0) -> Profile:
    """Highest (lowest) z per bin of |u| (bins centred at (k + offset) width, offset as in
    radial_profile) for the given half-line."""
    nbin = int(math.floor(u_max / width - offset + 1e-9)) + 1
    k = np.floor(np.abs(u) / width + 0.5 - offset).astype(np.int64)
    keep = k < nbin
    k, z = k[keep], np.asarray(z)[keep]
    value = np.full(nbin, -np.inf if upper else np.inf)
    (np.maximum if upper else np.minimum).at(value, k, z)
    count = np.bincount(k, minlength=nbin)
    value = np.where(count > 0, value, np.nan)
    return Profile((np.arange(nbin) + offset) * width, value, count)


def find_ridge(profile: Profile, dx: float) -> Ridge:
    """Crater bottom and ridge of a profile (definition in the module docstring)."""
    z = np.where(np.isnan(profile.z), -np.inf, profile.z)
    if len(z) < 2 or not np.isfinite(z).any():
        return Ridge(False)
    kb = int(np.argmin(z))
    beyond = z[kb + 1:]
    if not np.isfinite(beyond).any():
        return Ridge(False, bottom_radius=float(profile.r[kb]), bottom=float(z[kb]))
    top = float(beyond.max())
    k = kb + 1 + int(np.argmax(beyond))
    return Ridge(True, _ridge_radius(profile, z, k, _plateau_end(z, k, dx)), top,
                 float(profile.r[kb]), float(z[kb]))


def _plateau_end(z: np.ndarray, k: int, dx: float) -> int:
    """Last ring of the run of rings from k on that share z[k] (within 1e-6 dx)."""
    end = k
    while end + 1 < len(z) and z[end + 1] >= z[k] - 1e-6 * dx:
        end += 1
    return end


def _ridge_radius(profile: Profile, z: np.ndarray, k: int, end: int) -> float:
    """r_ridge of the maximum at rings k..end: their mean radius, or for one ring the vertex of
    the parabola through it and its neighbours, clipped to r_k +- w/2 (module docstring)."""
    if end > k:
        return float(profile.r[k:end + 1].mean())
    radius = float(profile.r[k])
    if 0 < k < len(z) - 1 and np.isfinite(z[k - 1]) and np.isfinite(z[k + 1]):
        curvature = z[k - 1] - 2 * z[k] + z[k + 1]
        if curvature < 0:
            shift = (z[k - 1] - z[k + 1]) / (2 * curvature)
            radius += (profile.r[1] - profile.r[0]) * float(np.clip(shift, -0.5, 0.5))
    return radius


def _ring_at(profile: Profile, radius: float) -> int:
    """Index of the profile's ring nearest to a radius (a ridge's or its bottom's)."""
    return int(np.argmin(np.abs(profile.r - radius)))


def surface_crossing(profile: Profile, ridge: Ridge, z_front: float) -> float:
    """r_s: the radius where the profile first reaches z_front going out from the crater bottom,
    up to the ridge ring (module docstring, "Surface-level diameter"); NaN when it does not."""
    if not ridge.found:
        return math.nan
    z, r = profile.z, profile.r
    width = float(r[1] - r[0])
    bottom, top = _ring_at(profile, ridge.bottom_radius), _ring_at(profile, ridge.radius)
    for k in range(bottom + 1, top + 1):
        if not (np.isfinite(z[k]) and z[k] >= z_front):
            continue
        inside = z[k - 1]
        if np.isfinite(inside):
            return float(r[k - 1] + width * (z_front - inside) / (z[k] - inside))
        return float(r[k] - 0.5 * width)
    return math.nan


def second_ridge(profile: Profile, ridge: Ridge, z_front: float, dx: float) -> Ridge:
    """The highest other ridge of a profile beyond the crater bottom (module docstring, "Second
    ridge"): a local maximum of z outside the ridge's own rings, at least dx/2 above z_front, with
    a valley at least dx/2 below it between it and the ridge. Ridge(False) when there is none."""
    if not ridge.found:
        return Ridge(False)
    z = np.where(np.isnan(profile.z), -np.inf, profile.z)
    kb = _ring_at(profile, ridge.bottom_radius)
    k = int(np.argmax(np.where(np.arange(len(z)) > kb, z, -np.inf)))
    main = range(k, _plateau_end(z, k, dx) + 1)
    best, best_z = -1, -np.inf
    for m in range(kb + 1, len(z)):
        if m in main or not np.isfinite(z[m]) or z[m] < z_front + 0.5 * dx or z[m] <= best_z:
            continue
        left = z[m - 1] if m > 0 else -np.inf
        right = z[m + 1] if m + 1 < len(z) else -np.inf
        if z[m] < left or z[m] < right:
            continue
        lo, hi = (m + 1, main.start) if m < main.start else (main.stop, m)
        if hi <= lo or z[lo:hi].min() > z[m] - 0.5 * dx:
            continue
        best, best_z = m, float(z[m])
    if best < 0:
        return Ridge(False)
    return Ridge(True, _ridge_radius(profile, z, best, _plateau_end(z, best, dx)), best_z,
                 ridge.bottom_radius, ridge.bottom)


def crater_floor(floor: Profile, min_cells: int = FLOOR_MIN_CELLS,
                 first_ring: int = FLOOR_FIRST_RING) -> tuple[float, float]:
    """(z_floor, radius of its ring): the lowest ring of the floor profile among the rings from
    first_ring on with at least min_cells non-empty sector cells; (NaN, NaN) when there is none."""
    usable = (floor.cells >= min_cells) & np.isfinite(floor.z)
    usable[:first_ring] = False
    if not usable.any():
        return math.nan, math.nan
    k = np.flatnonzero(usable)[int(np.argmin(floor.z[usable]))]
    return float(floor.z[k]), float(floor.r[k])


def deepest_floor_depth(x, y, z, axis, width: float, r_max: float, sectors: int, z_front: float,
                        min_cells: int = FLOOR_MIN_CELLS,
                        first_ring: int = FLOOR_FIRST_RING) -> float:
    """z_front - the deepest median floor over ring centres moved along x (module docstring,
    "Deepest floor"); the rings reach r_max / 2 around each centre."""
    deepest = math.inf
    reach = 0.5 * r_max
    steps = int(math.floor(reach / width))
    for j in range(-steps, steps + 1):
        centre = (axis[0] + j * width, axis[1])
        floor = radial_profile(x, y, z, centre, width, reach, sectors, upper=True, average="median")
        deepest = min(deepest, crater_floor(floor, min_cells, first_ring)[0])
    return z_front - deepest if math.isfinite(deepest) else math.nan


def front_crater_depth(z_floor: float, z_front: float, dx: float,
                       perforated: bool) -> tuple[float, str]:
    """(depth z_front - z_floor, status); the depth is NaN unless the status is DEPTH_MEASURED."""
    if perforated:
        return math.nan, DEPTH_PERFORATED
    if not math.isfinite(z_floor):
        return math.nan, DEPTH_NO_FLOOR
    depth = z_front - z_floor
    if depth < 0.5 * dx:
        return math.nan, DEPTH_TOO_SHALLOW
    return depth, DEPTH_MEASURED


def bulge_run_end(rear: Profile, z_rear: float, dx: float) -> int:
    """Index of the outermost ring of the bulge: of the run of consecutive rings whose
    z_bot < z_rear - dx/2 that holds the lowest ring of z_bot; -1 when that ring is not below
    z_rear - dx/2 (no bulge)."""
    if not np.isfinite(rear.z).any():
        return -1
    k = int(np.nanargmin(rear.z))
    if not rear.z[k] < z_rear - 0.5 * dx:
        return -1
    while k + 1 < len(rear.z) and rear.z[k + 1] < z_rear - 0.5 * dx:
        k += 1
    return k


def bulge_edge_radius(rear: Profile, z_rear: float, dx: float, k: int) -> float:
    """Radius where z_bot crosses z_rear - dx/2 at the outer end of the bulge run, whose last ring
    k is bulge_run_end(): linear interpolation between ring k and ring k + 1 (r_k when ring k + 1
    is undefined or beyond r_max); 0 when there is no run (k < 0)."""
    if k < 0:
        return 0.0
    radius = float(rear.r[k])
    if k + 1 < len(rear.z) and np.isfinite(rear.z[k + 1]):
        level = z_rear - 0.5 * dx
        width = float(rear.r[1] - rear.r[0])
        radius += width * float((level - rear.z[k]) / (rear.z[k + 1] - rear.z[k]))
    return radius


def rear_ridge(rear: Profile, dx: float) -> Ridge:
    """Ridge of the rear side: find_ridge of the mirrored profile -z_bot, so that the lowest z_bot
    beyond the hole (the lip around the exit hole) is the ridge. Returned in z: height = z_bot of
    the ridge ring, bottom = -z_bot mirrored back (+inf through the hole)."""
    mirrored = find_ridge(Profile(rear.r, -rear.z, rear.count), dx)
    return Ridge(mirrored.found, mirrored.radius, -mirrored.height, mirrored.bottom_radius,
                 -mirrored.bottom)


def oblique_angle(case: Case) -> float:
    """The impact's angle from the plate normal (degrees) of the case's run record, 0 without
    one (normal impacts only before the deck's angle variable)."""
    record = case.record or {}
    return float(record.get("case", {}).get("angle_deg", 0.0) or 0.0)


def measure_crater(case: Case, ring_width: float | None = None, sectors: int = 16,
                   slab: float | None = None, r_max: float | None = None,
                   material: str = "plate", body_speed: float = 0.25) -> CraterResult:
    """Front crater, cross-sections, perforation and rear bulge of the case's analysed frame.

    body_speed: particles of the target faster than body_speed x the impact speed are not part of
    the plate body B (perforation, crater depth, rear crater; module docstring)."""
    g = case.geometry
    dx = g.dx
    w = ring_width or dx
    s = slab or dx
    rz = case.axisymmetric
    # RZ (module docstring, "Axisymmetric model"): one cell per ring, the rings centred on the
    # model's columns at r = (k + 1/2) dx, and the floor from the second ring on
    offset = RZ_RING_OFFSET if rz else 0.0
    if rz:
        sectors = 1
    min_cells = RZ_FLOOR_MIN_CELLS if rz else FLOOR_MIN_CELLS
    first_ring = RZ_FLOOR_FIRST_RING if rz else FLOOR_FIRST_RING
    if r_max is None:
        r_max = g.r_edge - 2 * dx
    if r_max <= w:
        raise AnalysisError(f"{case.dump}: the plate is too small for a crater profile "
                            f"(r_max = {r_max:.3g} m, ring width {w:.3g} m)")
    mask = case.target_mask(material)
    if not mask.any():
        raise AnalysisError(f"{case.dump}: no target particles (class 0, type 1) in the frame")
    x, y, z = case.frame["x"][mask], case.frame["y"][mask], case.frame["z"][mask]
    front = radial_profile(x, y, z, g.axis, w, r_max, sectors, upper=True, offset=offset)
    rear = radial_profile(x, y, z, g.axis, w, r_max, sectors, upper=False, offset=offset)
    ridge = find_ridge(front, dx)
    second = second_ridge(front, ridge, g.z_front, dx)
    profile_depth = g.z_front - ridge.bottom if ridge.found else math.nan
    found = ridge.found and profile_depth >= 0.5 * dx
    diameter = 2 * ridge.radius if found else math.nan
    surface_diameter = 2 * surface_crossing(front, ridge, g.z_front) if found else math.nan
    angle = oblique_angle(case)
    if angle:
        # an oblique crater is not round: the mean ridge radius over the sectors around the
        # impact axis is no diameter of it; its axes are the sections' (x downrange, y across)
        diameter = surface_diameter = math.nan
        note = (f"{case.dump}: oblique impact (angle {angle:g} degrees): no crater_diameter_mm "
                f"or crater_surface_diameter_mm (the crater is not round; its axes are "
                f"crater_diameter_x_mm, downrange, and "
                f"crater_diameter_y_mm, across); crater_depth_mm is the floor around the impact "
                f"axis, not the crater's deepest point downrange (crater_max_depth_mm is the "
                f"deepest floor); hole_diameter_mm is twice the "
                f"distance from the impact axis to the nearest plate particle, a lower bound for a "
                f"hole off that axis")
        if note not in case.warnings:
            case.warnings.append(note)
    sections = []
    for u, v in ((x - g.axis[0], y - g.axis[1]), (y - g.axis[1], x - g.axis[0])):
        if rz:
            # the r-z plane is every section through the axis: both halves of both sections
            half = half_profile(x, z, w, r_max, offset=offset)
            sections.append((half, half))
            continue
        inside = np.abs(v) < s
        plus, minus = inside & (u >= 0), inside & (u <= 0)
        halves = (half_profile(u[plus], z[plus], w, r_max), half_profile(u[minus], z[minus], w, r_max))
        sections.append(halves)
    cross = []
    for plus, minus in sections:
        a, b = find_ridge(plus, dx), find_ridge(minus, dx)
        cross.append(a.radius + b.radius if found and a.found and b.found else math.nan)
    r = case.radius[mask]
    body = np.ones(len(r), dtype=bool)
    if math.isfinite(case.impact_speed) and case.impact_speed > 0:
        f = case.frame
        speed = np.sqrt(f["vx"][mask] ** 2 + f["vy"][mask] ** 2 + f["vz"][mask] ** 2)
        body = speed < body_speed * case.impact_speed
    r_min = float(r[body].min()) if body.any() else math.inf
    perforated = r_min > dx
    hole = 2 * r_min - dx if perforated and math.isfinite(r_min) else 0.0
    xb, yb, zb = x[body], y[body], z[body]
    floor = radial_profile(xb, yb, zb, g.axis, w, r_max, sectors, upper=True, average="median",
                           offset=offset)
    floor_z, floor_radius = crater_floor(floor, min_cells, first_ring)
    depth, depth_status = front_crater_depth(floor_z, g.z_front, dx, perforated)
    max_depth = depth
    if angle and depth_status == DEPTH_MEASURED:
        max_depth = deepest_floor_depth(xb, yb, zb, g.axis, w, r_max, sectors, g.z_front,
                                        min_cells, first_ring)
    intact_depth, intact_status = math.nan, DEPTH_NO_DAMAGE
    if case.damage is not None:
        intact = case.damage[mask][body] < 1.0
        intact_floor = radial_profile(xb[intact], yb[intact], zb[intact], g.axis, w, r_max,
                                      sectors, upper=True, average="median", offset=offset)
        intact_depth, intact_status = front_crater_depth(
            crater_floor(intact_floor, min_cells, first_ring)[0], g.z_front, dx, perforated)
    rear_body = radial_profile(xb, yb, zb, g.axis, w, r_max, sectors, upper=False, offset=offset)
    lip = rear_ridge(rear_body, dx)
    lip_height = g.z_rear - lip.height if perforated and lip.found else math.nan
    rear_diameter = 2 * lip.radius if lip_height >= 0.5 * dx else math.nan
    lowest = np.nanmin(rear.z) if np.isfinite(rear.z).any() else math.nan
    bulge_height = g.z_rear - lowest
    run_end = bulge_run_end(rear, g.z_rear, dx)
    bulge_radius = float(rear.r[run_end]) if run_end >= 0 else 0.0
    bulge_diameter = math.nan if perforated else 2 * bulge_edge_radius(rear, g.z_rear, dx, run_end)
    return CraterResult(
        dx=dx, z_front=g.z_front, z_rear=g.z_rear, ring_width=w, sectors=sectors, front=front,
        rear=rear, ridge=ridge, found=found, diameter=diameter,
        surface_diameter=surface_diameter, profile_depth=profile_depth,
        depth=depth, depth_status=depth_status, floor=floor, floor_z=floor_z,
        floor_radius=floor_radius,
        ridge_height=(ridge.height - g.z_front) if ridge.found else math.nan,
        diameter_x=cross[0], diameter_y=cross[1], perforated=perforated, r_min=r_min,
        hole_diameter=hole, bulge_height=float(bulge_height), bulge_radius=bulge_radius,
        bulge_diameter=bulge_diameter, rear_body=rear_body, rear_ridge=lip,
        rear_lip_height=lip_height, rear_crater_diameter=rear_diameter,
        section_x=sections[0], section_y=sections[1], material=material, r_max=float(r_max),
        second=second, intact_depth=intact_depth, intact_depth_status=intact_status,
        max_depth=max_depth, body_bottom=float(zb.min()) if len(zb) else -math.inf)


def ridge_warning(case: Case, result: CraterResult) -> str | None:
    """The warning for a crater with two ridges (CraterResult.ridge_ambiguous) or without a lip
    (CraterResult.lipless), else None."""
    mm = 1e3
    warnings = []
    if result.ridge_ambiguous:
        warnings.append(
            f"{case.dump}: the front crater has two ridges: ridge to ridge {result.diameter * mm:.3g} "
            f"mm at the higher one, {2 * result.second.radius * mm:.3g} mm at the other "
            f"(crater_second_ridge_diameter_mm; x-z section {result.diameter_x * mm:.3g} mm): the "
            "crater diameter depends on which ridge is taken")
    if result.lipless:
        warnings.append(
            f"{case.dump}: the front crater has no lip: the highest point of the plate beyond the "
            f"crater is {result.ridge_height * mm:.3g} mm from the original front surface, less "
            f"than {LIP_MIN_HEIGHT_DX:g} spacing above it, so crater_diameter_mm "
            f"({result.diameter * mm:.3g} mm) is the diameter of that point, which may be a lip "
            "flattened to the surface but also the rim of a dished plate, the crest of a flexural "
            "wave or the held edge; a finer spacing resolves the lip, if there is one")
    return "; ".join(warnings) if warnings else None


def plot_crater(case: Case, result: CraterResult, path: str | Path, slab: float | None = None) -> Path:
    """PNG like the study's Fig. 5: the x-z cross-section of the target (|y - y_c| < slab) with
    its front profile and ridges, and the azimuthally averaged front and rear profiles."""
    from analysis.plotting import new_figure, save
    g = case.geometry
    s = slab or g.dx
    mm = 1e3
    figure = new_figure(8.0, 7.0)
    top, bottom = figure.subplots(2, 1, gridspec_kw={"height_ratios": [3, 2]})
    f = case.frame
    near = np.abs(f["y"] - g.axis[1]) < s
    types = case.types
    target = case.target_mask("body")
    groups = [("target: plate", near & target & (types == 1), "0.55"),
              ("target: projectile", near & target & (types == 2), "tab:red")]
    if case.class_column is not None:
        groups.append(("ejecta", near & ~target, "tab:blue"))
    for label, pick, colour in groups:
        if pick.any():
            u = (f["x"][pick] - g.axis[0]) * mm
            if case.axisymmetric:
                # the r-z plane and its mirror image at the axis: the section through the axis
                u = np.concatenate([u, -u])
                zs = np.concatenate([f["z"][pick], f["z"][pick]]) * mm
            else:
                zs = f["z"][pick] * mm
            top.scatter(u, zs, s=7, c=colour, label=label, linewidths=0)
    plus, minus = result.section_x
    for half, sign in ((plus, 1), (minus, -1)):
        top.plot(sign * half.r * mm, half.z * mm, color="k", lw=0.6, alpha=0.7)
    for z0 in (g.z_front, g.z_rear):
        top.axhline(z0 * mm, color="0.8", lw=0.6, ls="--")
    if result.found:
        r = result.diameter / 2
        for sign in (1, -1):
            top.axvline(sign * r * mm, color="tab:green", lw=1.0, ls=":")
        # two lines, so that the title fits the figure's width
        sizes = (f"crater diameter {result.diameter * mm:.2f} mm (r-z profile)"
                 if case.axisymmetric else
                 f"crater diameter {result.diameter * mm:.2f} mm (rings), "
                 f"{result.diameter_x * mm:.2f} mm (x-z section)")
        top.set_title(f"{case.label}: {sizes}"
                      + (f"\nperforated, hole {result.hole_diameter * mm:.2f} mm"
                         if result.perforated else ""), fontsize=10)
    else:
        top.set_title(f"{case.label}: no crater found")
    top.set_xlabel("r (mm), mirrored at the axis" if case.axisymmetric else "x - x_c (mm)")
    top.set_ylabel("axial z (mm)" if case.axisymmetric else "z (mm)")
    top.set_xlim(-result.r_max * mm, result.r_max * mm)
    top.set_aspect("equal", adjustable="datalim")
    top.legend(loc="lower right", fontsize=7, markerscale=2)
    bottom.plot(result.front.r * mm, result.front.z * mm, label="front z_top(r)")
    bottom.plot(result.rear.r * mm, result.rear.z * mm, label="rear z_bot(r)")
    bottom.axhline(g.z_front * mm, color="0.7", lw=0.6, ls="--")
    bottom.axhline(g.z_rear * mm, color="0.7", lw=0.6, ls="--")
    if result.found:
        bottom.axvline(result.diameter / 2 * mm, color="tab:green", ls=":", label="ridge")
    if result.depth_status == DEPTH_MEASURED:
        bottom.axhline(result.floor_z * mm, color="tab:purple", lw=0.8, ls="-.",
                       label=f"crater floor (depth {result.depth * mm:.2f} mm)")
    if math.isfinite(result.rear_crater_diameter):
        bottom.axvline(result.rear_crater_diameter / 2 * mm, color="tab:orange", ls=":",
                       label=f"rear lip (rear crater {result.rear_crater_diameter * mm:.2f} mm)")
    bottom.set_xlabel("r (mm)")
    bottom.set_ylabel("z (mm)")
    bottom.legend(fontsize=7)
    return save(figure, path)

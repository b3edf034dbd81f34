"""analysis.crater: front crater depth, rear crater and rear bulge diameter on lattice plates whose
crater, hole, lip or bulge is known by construction."""
import json
import math

import numpy as np
import pytest

from analysis.case import load_case
from analysis.crater import (DEPTH_MEASURED, DEPTH_PERFORATED, DEPTH_TOO_SHALLOW,
                             measure_crater, plot_crater)
from analysis.table import to_json
from synth_dumps import (COLUMNS, DX, RHO, crater_plate, dished_plate, first_frame, join, particles,
                         spherical_cap_plate, write_dump)

SPEED = 5000.0           # impact speed of first_frame (m/s): body_speed 0.25 -> 1250 m/s
Z_FRONT = -DX


def _case(tmp_path, last, layers=10, name="dump.crater"):
    dump = write_dump(tmp_path / name, [(0, 0.0, first_frame(layers=layers)), (500, 1e-6, last)])
    return load_case(dump, densities=RHO)          # a bare dump: no log, no run record


def _floor_disc(radius=0.7e-3):
    """x, y of the lattice columns within radius of the axis (a layer on a crater's floor)."""
    i = np.arange(-7, 8) * DX
    gx, gy = (a.ravel() for a in np.meshgrid(i, i, indexing="ij"))
    disc = np.hypot(gx, gy) < radius
    return gx[disc], gy[disc]


def _lattice_floor_depth(depth):
    """Depth of the highest lattice site left on the axis: the first layer at or below
    z_front - depth (layers every DX below z_front)."""
    return DX * math.ceil(depth / DX - 1e-9)


@pytest.mark.parametrize("depth", [0.8e-3, 0.63e-3, 0.35e-3])
def test_front_crater_depth_of_a_spherical_cap(tmp_path, depth):
    case = _case(tmp_path, spherical_cap_plate(depth, 1.0e-3), layers=20)
    result = measure_crater(case)
    expected = _lattice_floor_depth(depth)
    assert result.depth_status == DEPTH_MEASURED and not result.perforated
    assert result.depth == pytest.approx(expected, abs=0.01 * DX)
    summary = result.summary()
    assert summary["crater_depth_mm"] == pytest.approx(expected * 1e3, abs=1e-5)
    assert summary["crater_depth_status"] == "measured"


@pytest.mark.parametrize("radius", [0.83e-3, 1.0e-3, 1.17e-3])
def test_surface_level_diameter_of_a_spherical_cap(tmp_path, radius):
    """The cap's radius at the original front surface is known by construction; no lip rises
    above the plate, so the ridge is the flat plate around it and says nothing of the crater."""
    case = _case(tmp_path, spherical_cap_plate(0.6e-3, radius), layers=20)
    result = measure_crater(case)
    # the lattice resolves the edge to within 0.75 of a spacing in radius
    assert abs(result.surface_diameter - 2 * radius) <= 1.5 * DX
    assert result.summary()["crater_surface_diameter_mm"] == pytest.approx(
        result.surface_diameter * 1e3)
    assert result.diameter > 2 * radius + 10 * DX


def test_front_crater_depth_ignores_debris_residue_and_stray_particles(tmp_path):
    depth = 0.8e-3
    cap = spherical_cap_plate(depth, 1.0e-3)
    z_floor = Z_FRONT - depth
    # a layer of plate material flying off the floor at 0.5 V, still linked to the plate (class 0)
    gx, gy = _floor_disc()
    debris = particles(gx, gy, np.full(len(gx), z_floor + 1.5 * DX), cls=0,
                       v=(0.0, 0.0, 0.5 * SPEED))
    # one slow stray particle in each of the rings 0 to 6, 3 spacings above the floor
    k = np.arange(7)
    stray = particles(k * DX, np.zeros(7), np.full(7, z_floor + 3 * DX), cls=0,
                      v=(0.0, 0.0, 100.0))
    # projectile material lining the floor (type 2, class 0) and front ejecta above (class 1)
    residue = particles(gx, gy, np.full(len(gx), z_floor + DX), type_=2, cls=0)
    ejecta = particles(np.zeros(5), np.zeros(5), Z_FRONT + DX * np.arange(2, 7), cls=1,
                       v=(0.0, 0.0, 2000.0))
    case = _case(tmp_path, join(cap, debris, stray, residue, ejecta), layers=20)
    result = measure_crater(case)
    assert result.depth_status == DEPTH_MEASURED
    assert result.depth == pytest.approx(depth, abs=0.01 * DX)
    # the debris layer is really over the floor: taken as plate (body_speed large), it would be
    # the floor (and the crater 1.5 spacings shallower)
    fooled = measure_crater(case, body_speed=10.0)
    assert fooled.depth == pytest.approx(depth - 1.5 * DX, abs=0.01 * DX)


def test_front_crater_depth_of_a_dent(tmp_path):
    # columns pushed back by u(r) = H (1 - r^2/R^2): the floor is the surface at ring 2, the first
    # one used (r = 2 dx, sqrt(5) dx, sqrt(8) dx: the median of its 16 cells is a sqrt(5) dx
    # column), H (1 - 5 dx^2 / R^2) below z_front
    height, radius = 0.3e-3, 1.5e-3
    result = measure_crater(_case(tmp_path, dished_plate(height, radius)))
    assert result.depth_status == DEPTH_MEASURED and not result.perforated
    assert result.depth == pytest.approx(height * (1 - 5 * DX ** 2 / radius ** 2), abs=0.01 * DX)


def test_axial_channel_does_not_set_the_depth(tmp_path):
    # the dent above with its axis column and the eight columns of ring 1 around it driven 10
    # spacings further in (the axial channel; on the quarter model's offset lattice ring 1 is the
    # corner column, mirrored into four cells)
    height, radius = 0.3e-3, 1.5e-3
    plate = dished_plate(height, radius)
    r = np.hypot(plate["x"], plate["y"])
    plate["z"] = np.where(r < 1.5 * DX, plate["z"] - 10 * DX, plate["z"])
    result = measure_crater(_case(tmp_path, plate))
    assert result.depth == pytest.approx(height * (1 - 5 * DX ** 2 / radius ** 2), abs=0.01 * DX)


@pytest.mark.parametrize("height", [0.0, 0.03e-3])
def test_a_dent_shallower_than_half_a_spacing_has_no_depth(tmp_path, height):
    last = dished_plate(height, 1.5e-3) if height else crater_plate(1.3e-3, bowl_depth=0.0)
    result = measure_crater(_case(tmp_path, last))
    assert result.depth_status == DEPTH_TOO_SHALLOW and math.isnan(result.depth)
    answers = json.loads(to_json(result.summary()))
    assert answers["crater_depth_mm"] is None
    assert answers["crater_depth_status"] == "too_shallow"


def test_perforated_plate_has_no_depth_and_says_why(tmp_path):
    case = _case(tmp_path, crater_plate(1.3e-3, hole_radius=0.45e-3))
    result = measure_crater(case)
    assert result.perforated
    assert result.depth_status == DEPTH_PERFORATED and math.isnan(result.depth)
    text = to_json(result.summary())
    assert "NaN" not in text and "Infinity" not in text
    answers = json.loads(text)
    assert answers["crater_depth_mm"] is None and answers["crater_depth_status"] == "perforated"
    assert answers["rear_bulge_diameter_mm"] is None      # a perforated plate has a rear crater


def _fast_column_behind_the_hole():
    """Debris linked to the plate (class 0) but moving at 0.6 V: a column on the axis."""
    n = 40
    return particles(np.zeros(n), np.zeros(n), -11 * DX - DX * np.arange(n), cls=0,
                     v=(0.0, 0.0, -0.6 * SPEED))


def _fast_ring_behind_the_hole(radius=0.6e-3):
    """Debris linked to the plate (class 0) moving at 0.6 V: a ring 1 mm behind the rear side."""
    angle = np.linspace(0, 2 * math.pi, 48, endpoint=False)
    return particles(radius * np.cos(angle), radius * np.sin(angle), np.full(48, -20 * DX),
                     cls=0, v=(0.0, 0.0, -0.6 * SPEED))


@pytest.mark.parametrize("lip_radius", [0.8e-3, 0.87e-3, 1.02e-3])
def test_rear_crater_diameter_of_a_perforated_plate(tmp_path, lip_radius):
    plate = crater_plate(1.3e-3, hole_radius=0.45e-3, rear_ridge_radius=lip_radius)
    debris = join(_fast_column_behind_the_hole(), _fast_ring_behind_the_hole())
    result = measure_crater(_case(tmp_path, join(plate, debris)))
    assert result.perforated
    assert abs(result.rear_crater_diameter - 2 * lip_radius) <= DX
    # the lip is rear_rim_height = 0.3 mm high at its crest, less averaged over a ring
    assert 0.5 * DX <= result.rear_lip_height <= 0.3e-3 + 1e-9
    summary = result.summary()
    assert summary["rear_crater_diameter_mm"] == pytest.approx(result.rear_crater_diameter * 1e3)
    # the debris ring would be taken for the lip if the fast particles counted as plate (the
    # column is left out here: counted as plate, it would close the hole)
    ring_only = _case(tmp_path, join(plate, _fast_ring_behind_the_hole()), name="dump.ring")
    fooled = measure_crater(ring_only, body_speed=10.0)
    assert fooled.perforated and abs(fooled.rear_crater_diameter - 1.2e-3) <= DX


def test_crater_plot_with_floor_and_rear_lip(tmp_path):
    perforated = crater_plate(1.3e-3, hole_radius=0.45e-3, rear_ridge_radius=0.8e-3)
    for name, last in (("lip", perforated), ("floor", crater_plate(1.3e-3))):
        case = _case(tmp_path, last, name=f"dump.{name}")
        path = plot_crater(case, measure_crater(case), tmp_path / f"{name}.png")
        assert path.stat().st_size > 1000


def test_no_rear_crater_without_perforation_or_lip(tmp_path):
    closed = measure_crater(_case(tmp_path, crater_plate(1.3e-3, rear_ridge_radius=0.8e-3)))
    assert not closed.perforated and math.isnan(closed.rear_crater_diameter)
    assert closed.summary()["rear_crater_diameter_mm"] is None
    # a clean hole with a flat rear side: no lip standing dx/2 out of the rear surface
    clean = measure_crater(_case(tmp_path, crater_plate(1.3e-3, hole_radius=0.45e-3),
                                 name="dump.clean"))
    assert clean.perforated and math.isnan(clean.rear_crater_diameter)
    assert clean.rear_lip_height < 0.5 * DX


@pytest.mark.parametrize("height, radius", [(0.3e-3, 1.5e-3), (0.45e-3, 1.2e-3),
                                            (0.2e-3, 2.0e-3)])
def test_rear_bulge_diameter(tmp_path, height, radius):
    # the rear surface is dx/2 behind z_rear at r = R sqrt(1 - dx / (2 H))
    result = measure_crater(_case(tmp_path, dished_plate(height, radius)))
    expected = 2 * radius * math.sqrt(1 - DX / (2 * height))
    assert not result.perforated
    assert abs(result.bulge_diameter - expected) <= DX
    assert result.summary()["rear_bulge_diameter_mm"] == pytest.approx(result.bulge_diameter * 1e3)
    assert result.bulge_height == pytest.approx(height, abs=0.01 * DX)   # the axis column


def test_rear_bulge_around_a_raised_centre(tmp_path):
    # the bulge of test_rear_bulge_diameter with its 4 rearmost particles of every column within
    # 0.35 mm of the axis gone (a plug or spall pushed out): the centre of the rear side is then
    # behind z_rear by less than dx/2 (u(0) = 3 dx); the bulge around it is the same
    height, radius = 0.3e-3, 1.5e-3
    plate = dished_plate(height, radius)
    x, y, z = plate["x"], plate["y"], plate["z"]
    r = np.hypot(x, y)
    u = height * np.clip(1 - r ** 2 / radius ** 2, 0, None)
    pit = (r < 0.35e-3) & (z - (-10 * DX - u) < 3.5 * DX)
    keep = ~pit
    result = measure_crater(_case(tmp_path, particles(x[keep], y[keep], z[keep])))
    assert not result.perforated
    expected = 2 * radius * math.sqrt(1 - DX / (2 * height))
    assert abs(result.bulge_diameter - expected) <= DX
    assert abs(2 * result.bulge_radius - expected) <= DX + 1e-12


def test_flat_plate_has_no_rear_bulge(tmp_path):
    result = measure_crater(_case(tmp_path, crater_plate(1.3e-3, bowl_depth=0.0)))
    assert result.bulge_diameter == 0.0 and result.summary()["rear_bulge_diameter_mm"] == 0.0


def test_intact_floor_depth_leaves_out_a_failed_lining(tmp_path):
    # a spherical cap 0.8 mm deep whose floor is lined with two layers of failed plate material
    # (D = 1) drifting off it at 35 m/s: the crater depth is to the lining's top, the intact
    # depth to the cap's floor
    depth = 0.8e-3
    cap = spherical_cap_plate(depth, 1.0e-3)
    z_floor = Z_FRONT - depth
    gx, gy = _floor_disc()
    lining = join(*(particles(gx, gy, np.full(len(gx), z_floor + m * DX), cls=0,
                              v=(0.0, 0.0, 35.0)) for m in (1, 2)))
    cap["f_damage[1]"] = np.full(len(cap["x"]), 0.6)        # damaged, not failed
    lining["f_damage[1]"] = np.ones(len(lining["x"]))
    first = first_frame(layers=20)
    first["f_damage[1]"] = np.zeros(len(first["x"]))
    columns = COLUMNS + ["f_damage[1]"]
    dump = write_dump(tmp_path / "dump.lined", [(0, 0.0, first), (500, 1e-6, join(cap, lining))],
                      columns=columns)
    result = measure_crater(load_case(dump, densities=RHO))
    assert result.depth == pytest.approx(depth - 2 * DX, abs=0.01 * DX)
    assert result.intact_depth_status == DEPTH_MEASURED
    assert result.intact_depth == pytest.approx(depth, abs=0.01 * DX)
    summary = result.summary()
    assert summary["crater_intact_depth_mm"] == pytest.approx(depth * 1e3, abs=1e-5)
    # the damage column found through the log's fix ID
    log = tmp_path / "log.lammps"
    log.write_text("fix             dmg all sph/damage spall off\n")
    renamed = {"f_dmg[1]" if c == "f_damage[1]" else c: None for c in columns}
    dump2 = write_dump(tmp_path / "dump.renamed",
                       [(0, 0.0, {**first, "f_dmg[1]": first["f_damage[1]"]}),
                        (500, 1e-6, {**join(cap, lining),
                                     "f_dmg[1]": join(cap, lining)["f_damage[1]"]})],
                       columns=list(renamed))
    renamed_case = load_case(dump=dump2, log=log, densities=RHO)
    assert renamed_case.damage_column == "f_dmg[1]"
    assert measure_crater(renamed_case).intact_depth == pytest.approx(depth, abs=0.01 * DX)


def test_intact_floor_depth_without_a_damage_column_says_so(tmp_path):
    case = _case(tmp_path, spherical_cap_plate(0.8e-3, 1.0e-3), layers=20)
    result = measure_crater(case)
    assert case.damage_column is None and math.isnan(result.intact_depth)
    assert result.summary()["crater_intact_depth_mm"] is None
    assert result.summary()["crater_intact_depth_status"] == "no_damage"


def test_deepest_floor_finds_a_crater_downrange_of_the_axis():
    """A spherical cap 0.8 mm deep centred 1.2 mm downrange (x) of the impact axis: the median
    floor with its rings moved along x finds the cap's lattice floor depth; the floor around the
    axis is shallower (it only sees the cap's flank)."""
    from analysis.crater import crater_floor, deepest_floor_depth, radial_profile
    depth, x0 = 0.8e-3, 12 * DX
    plate = spherical_cap_plate(depth, 1.0e-3, layers=20, x0=x0)
    x, y, z = plate["x"], plate["y"], plate["z"]
    r_max = 28 * DX
    deepest = deepest_floor_depth(x, y, z, (0.0, 0.0), DX, r_max, 16, Z_FRONT)
    assert deepest == pytest.approx(_lattice_floor_depth(depth), abs=0.01 * DX)
    around_axis = Z_FRONT - crater_floor(radial_profile(x, y, z, (0.0, 0.0), DX, r_max, 16,
                                                        average="median"))[0]
    assert around_axis < deepest - 2 * DX

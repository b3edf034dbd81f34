"""analysis.crater on lattice plates with a machined crater, hole or bulge of known size."""
import math

import numpy as np
import pytest

from analysis.case import load_case
from analysis.crater import (Profile, Ridge, find_ridge, measure_crater, plot_crater, second_ridge,
                             surface_crossing)
from synth_dumps import (DX, RHO, crater_plate, first_frame, join, lattice_plate, particles, rim_layers,
                         write_dump)


def _case(tmp_path, last, name="dump.crater"):
    dump = write_dump(tmp_path / name, [(0, 0.0, first_frame()), (500, 1e-6, last)])
    return load_case(dump, densities=RHO)          # a bare dump: no log, no run record


@pytest.mark.parametrize("ridge_radius", [1.2e-3, 1.27e-3, 1.41e-3])
def test_front_crater_diameter_within_one_spacing(tmp_path, ridge_radius):
    last = crater_plate(ridge_radius)
    # ejecta above the plate and projectile material left in the bowl must not count
    ejecta = particles([2.0e-3, -2.2e-3], [0.0, 0.3e-3], [2.0e-3, 1.5e-3], cls=1)
    stuck = particles(np.zeros(12), np.zeros(12), -0.6e-3 + DX * np.arange(1, 13), type_=2)
    case = _case(tmp_path, join(last, ejecta, stuck))
    result = measure_crater(case)
    expected = 2 * ridge_radius
    assert result.found and not result.perforated
    assert abs(result.diameter - expected) <= DX
    assert abs(result.diameter_x - expected) <= DX
    assert abs(result.diameter_y - expected) <= DX
    assert result.depth == pytest.approx(0.5e-3)          # bowl 0.45 mm: top layer left 0.6 mm
    assert result.ridge_height > 0
    assert not result.ridge_at_limit
    # with the projectile column (up to z = +0.6 mm, above the ridge) in the target body, the
    # central peak comes before the bottom and the ridge is still the rim
    body = measure_crater(case, material="body")
    assert abs(body.diameter - expected) <= DX


def test_oblique_impact_gives_the_crater_axes_not_a_diameter(tmp_path):
    """A case whose run record has an angle: the sections' ridge-to-ridge lengths (the axes) as
    for a round crater, no ridge-to-ridge diameter, and a warning that says why."""
    case = _case(tmp_path, crater_plate(1.27e-3))
    case.record = {"case": {"angle_deg": 30.0}, "physics": {}}
    result = measure_crater(case)
    assert result.found and math.isnan(result.diameter) and math.isnan(result.surface_diameter)
    assert abs(result.diameter_x - 2.54e-3) <= DX and abs(result.diameter_y - 2.54e-3) <= DX
    assert any("oblique impact (angle 30 degrees): no crater_diameter_mm" in w
               for w in case.warnings)
    measure_crater(case)
    assert sum("oblique impact" in w for w in case.warnings) == 1


def test_flat_plate_has_no_crater(tmp_path):
    case = _case(tmp_path, particles(*lattice_plate()))
    result = measure_crater(case)
    assert not result.found and math.isnan(result.diameter)
    assert not result.perforated and result.hole_diameter == 0
    assert result.bulge_height == pytest.approx(0.0) and result.bulge_radius == 0


def test_perforated_plate_and_hole_diameter(tmp_path):
    hole = 0.45e-3
    case = _case(tmp_path, crater_plate(1.3e-3, hole_radius=hole))
    result = measure_crater(case)
    assert result.perforated
    assert abs(result.hole_diameter - 2 * hole) <= DX
    # no floor through a hole: the depth is not defined (status perforated), while the ridge
    # search still takes the hole as the deepest place
    assert math.isnan(result.depth) and result.depth_status == "perforated"
    assert math.isinf(result.profile_depth)
    assert abs(result.diameter - 2.6e-3) <= DX


def test_debris_cloud_linked_to_the_plate_does_not_close_the_hole(tmp_path):
    # the cloud behind the hole is still class 0 (linked to the plate by a chain of particles) but
    # moves at 0.6 V: it is debris, and the line of sight through the plate body is open
    hole = 0.45e-3
    plate = crater_plate(1.3e-3, hole_radius=hole)
    n = 40
    cloud = particles(np.zeros(n), np.zeros(n), -11 * DX - DX * np.arange(n), cls=0,
                      v=(0.0, 0.0, -3000.0))
    case = _case(tmp_path, join(plate, cloud))
    assert case.impact_speed == pytest.approx(5000.0)
    result = measure_crater(case)
    assert result.perforated
    assert abs(result.hole_diameter - 2 * hole) <= DX
    # the same column moving slowly is a bulge of the plate: no line of sight
    slow = particles(np.zeros(n), np.zeros(n), -11 * DX - DX * np.arange(n), cls=0,
                     v=(0.0, 0.0, -300.0))
    closed = measure_crater(_case(tmp_path, join(plate, slow), name="dump.slow"))
    assert not closed.perforated and closed.hole_diameter == 0
    # and with every target particle counted as plate (body_speed large) the cloud closes it
    assert not measure_crater(case, body_speed=10.0).perforated


def test_blind_hole_is_not_perforated(tmp_path):
    case = _case(tmp_path, crater_plate(1.3e-3, hole_radius=0.45e-3, blind=True))
    result = measure_crater(case)
    assert not result.perforated and result.hole_diameter == 0
    assert result.r_min == pytest.approx(0.0, abs=1e-12)


def test_rear_bulge_height_and_radius(tmp_path):
    x, y, z = lattice_plate()
    height, radius = 0.3e-3, 1.5e-3          # bulge z_rear - H (1 - r^2/R^2), in layers of DX
    z_rear = -10 * DX
    gx, gy = x[z == z.max()], y[z == z.max()]
    r = np.hypot(gx, gy)
    extra = []
    for m in (1, 2, 3):
        pick = height * (1 - r ** 2 / radius ** 2) >= m * DX - 1e-12
        extra.append(particles(gx[pick], gy[pick], np.full(pick.sum(), z_rear - m * DX)))
    case = _case(tmp_path, join(particles(x, y, z), *extra))
    result = measure_crater(case)
    assert result.bulge_height == pytest.approx(height)
    # the outermost displaced lattice sites are at H (1 - r^2/R^2) = DX
    assert abs(result.bulge_radius - radius * math.sqrt(1 - DX / height)) <= 1.5 * DX


def test_find_ridge_rules():
    w = 1.0
    r = np.arange(8) * w
    # unique maximum: parabola vertex; plateau: centre of the plateau; hole counts as deepest
    z = np.array([-5, -4, -2, 0, 3, 1, 0, 0], float)
    ridge = find_ridge(Profile(r, z, np.ones(8)), 1.0)
    vertex = 4 + (0 - 1) / (2 * (0 - 6 + 1))
    assert ridge.found and ridge.radius == pytest.approx(vertex) and ridge.bottom_radius == 0
    z = np.array([np.nan, np.nan, -2, 0, 3, 3, 0, 0])
    ridge = find_ridge(Profile(r, z, np.ones(8)), 1.0)
    assert ridge.radius == pytest.approx(4.5) and ridge.bottom == -np.inf


def test_surface_crossing_rules():
    w = 1.0
    r = np.arange(8) * w
    front = 0.0
    # the wall rises through the surface between rings 2 (-1) and 3 (+3): a quarter of the way
    z = np.array([-5, -4, -1, 3, 4, 1, 0, 0], float)
    ridge = find_ridge(Profile(r, z, np.ones(8)), 1.0)
    assert surface_crossing(Profile(r, z, np.ones(8)), ridge, front) == pytest.approx(2.25)
    # a ring exactly at the surface is the crossing
    z = np.array([-5, -4, -2, 0, 4, 1, 0, 0], float)
    ridge = find_ridge(Profile(r, z, np.ones(8)), 1.0)
    assert surface_crossing(Profile(r, z, np.ones(8)), ridge, front) == pytest.approx(3.0)
    # a hole (rings 0-2 empty) with a wall already above the surface at ring 3: the ring's inner
    # edge, r_3 - w/2
    z = np.array([np.nan, np.nan, np.nan, 1, 4, 1, 0, 0])
    ridge = find_ridge(Profile(r, z, np.ones(8)), 1.0)
    assert surface_crossing(Profile(r, z, np.ones(8)), ridge, front) == pytest.approx(2.5)
    # the rim stays below the original surface (a dished plate): no crossing up to the ridge,
    # although the far plate (ring 7) is at it
    z = np.array([-5, -4, -2, -0.5, -0.2, -0.4, -0.3, 0], float)
    profile = Profile(r, z, np.ones(8))
    ridge = Ridge(True, 4.0, -0.2, 0.0, -5.0)
    assert math.isnan(surface_crossing(profile, ridge, front))
    assert math.isnan(surface_crossing(profile, Ridge(False), front))


def test_a_second_ridge_inside_the_lip_is_flagged_with_its_diameter(tmp_path):
    # one rim: not ambiguous
    single = measure_crater(_case(tmp_path, crater_plate(1.4e-3), "dump.single"))
    assert single.found and not single.ridge_ambiguous
    assert single.summary()["crater_ridge_ambiguous"] is False
    assert single.summary()["crater_second_ridge_diameter_mm"] is None
    # a higher inner ridge (0.8 mm at r = 0.5 mm) inside the lip (0.5 mm at r = 1.4 mm): the
    # ridge-to-ridge diameter is the inner one's, and the lip's is reported beside it
    inner = particles(*rim_layers(0.5e-3, 0.8e-3, 0.3e-3, -DX, +1))
    result = measure_crater(_case(tmp_path, join(crater_plate(1.4e-3), inner), "dump.two"))
    assert result.found and result.ridge_ambiguous
    assert abs(result.diameter - 1.0e-3) <= DX
    summary = result.summary()
    assert summary["crater_ridge_ambiguous"] is True
    assert abs(summary["crater_second_ridge_diameter_mm"] - 2.8) <= DX * 1e3


def test_second_ridge_rules():
    r = np.arange(10) * 1.0
    dx, z_front = 1.0, 0.0

    def second(z):
        profile = Profile(r, np.array(z, float), np.ones(10))
        return second_ridge(profile, find_ridge(profile, dx), z_front, dx)
    # a distinct lower ridge outside the main one: found, its radius refined like the ridge's
    found = second([-5, -3, 4, 1, -1, 2, 0.5, 0, 0, 0])
    assert found.found and found.radius == pytest.approx(5 + (-1 - 0.5) / (2 * (-1 - 4 + 0.5)))
    assert found.height == 2
    # a bump less than dx/2 above the original surface is not a ridge
    assert not second([-5, -3, 4, 1, -1, 0.4, 0, 0, 0, 0]).found
    # a shoulder on the ridge's flank (no valley dx/2 below it) is not a second ridge
    assert not second([-5, -3, 4, 2.0, 1.7, 1.8, 0, 0, 0, 0]).found
    # the ridge's own plateau is not a second ridge
    assert not second([-5, -3, 4, 4, 1, 0, 0, 0, 0, 0]).found


def test_crater_plot_is_written(tmp_path):
    case = _case(tmp_path, crater_plate(1.3e-3))
    path = plot_crater(case, measure_crater(case), tmp_path / "out" / "crater.png")
    assert path.is_file() and path.stat().st_size > 1000


def test_crater_plot_title_fits_the_figure(tmp_path, monkeypatch):
    # the perforated case has the longest title (doc/images/demo_v3_t1_crater.png was cut off)
    import analysis.plotting as plotting
    saved = {}
    original = plotting.save

    def keep(figure, path):
        saved["figure"] = figure
        return original(figure, path)

    monkeypatch.setattr(plotting, "save", keep)
    case = _case(tmp_path, crater_plate(1.3e-3, hole_radius=0.45e-3), name="v10_t4_long_name")
    result = measure_crater(case)
    assert result.perforated
    plot_crater(case, result, tmp_path / "crater.png")
    figure = saved["figure"]
    renderer = figure.canvas.get_renderer()
    frame = figure.bbox
    title = figure.axes[0].title
    assert "hole" in title.get_text()
    box = title.get_window_extent(renderer)
    assert box.x0 >= frame.x0 and box.x1 <= frame.x1, (box, frame)


def test_a_bowl_without_a_lip_is_flagged_and_a_crater_with_one_is_not(tmp_path):
    """A bowl machined into a flat plate with no rim above it: the highest point beyond the bottom
    is the flat surface itself (0 above it), so the ridge-to-ridge diameter is that of the plate
    around the bowl, and the warning says so; the same bowl with a 0.5 mm rim is not flagged."""
    from analysis.crater import ridge_warning
    x, y, z = lattice_plate()
    r = np.hypot(x, y)
    bowl = (r < 1.0e-3) & (z > -DX - 0.45e-3 * (1 - r ** 2 / 1.0e-3 ** 2))
    bare = _case(tmp_path, particles(x[~bowl], y[~bowl], z[~bowl]), "dump.bare")
    result = measure_crater(bare)
    assert result.found and result.ridge_height == pytest.approx(0.0, abs=1e-12)
    assert result.lipless
    warning = ridge_warning(bare, result)
    assert warning is not None and "the front crater has no lip" in warning
    rimmed = _case(tmp_path, crater_plate(1.27e-3), "dump.rimmed")
    result = measure_crater(rimmed)
    assert result.found and not result.lipless
    assert ridge_warning(rimmed, result) is None

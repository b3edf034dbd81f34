"""analysis.witness and analysis.aggregate: straight-line landing points, fragments, scars."""
import math

import numpy as np
import pytest

from analysis.aggregate import aggregate, default_rank
from analysis.case import load_case
from analysis.witness import landing_points, plot_scar_map, witness_plate, write_fragments_csv
from synth_dumps import DX, M1, M2, RHO, first_frame, join, lattice_plate, particles, write_dump

Z_FRONT, Z_REAR = -DX, -3 * DX          # plate of 3 layers
D = 0.05


def _towards(start, land, z_plane, flight=1e-5):
    """Velocity that takes `start` to the point `land` (x, y) of the plane in `flight` s."""
    start = np.asarray(start, float)
    return (np.array([land[0], land[1], z_plane]) - start) / flight


def _case(tmp_path, ejecta, order=None):
    x, y, z = lattice_plate(10, 3)
    last = join(particles(x, y, z), *ejecta)
    dump = write_dump(tmp_path / "dump.w", [(0, 0.0, first_frame(10, 3)), (100, 1e-6, last)],
                      order=order)
    return load_case(dump, densities=RHO)          # a bare dump: no log, no run record


def test_landing_points_of_straight_lines():
    X, Y = landing_points([0.0, 1.0], [0.0, 2.0], [0.0, 1.0], [1.0, 0.5], [2.0, -1.0],
                          [4.0, -2.0], 5.0)
    # t = (5 - 0)/4 and (5 - 1)/(-2): the second one is behind (t < 0), the line still crosses
    assert X == pytest.approx([1.25, 0.0]) and Y == pytest.approx([2.5, 4.0])


def test_particles_land_where_their_lines_cross_the_planes(tmp_path):
    zf, zr = Z_FRONT + D, Z_REAR - D
    a = particles([1e-3], [0.0], [1e-3], cls=1, v=_towards([1e-3, 0, 1e-3], (10e-3, -5e-3), zf))
    away = particles([0.0], [0.0], [1e-3], cls=1, v=(100.0, 0.0, -50.0))     # back to the plate
    c = particles([0.0], [1e-3], [-2e-3], cls=2, v=_towards([0, 1e-3, -2e-3], (-20e-3, 7e-3), zr))
    up = particles([0.0], [0.0], [-2e-3], cls=2, v=(0.0, 0.0, 10.0))
    case = _case(tmp_path, [a, away, c, up])
    front = witness_plate(case, "front", distance=D)
    rear = witness_plate(case, "rear", distance=D)
    assert front.z_plane == pytest.approx(zf) and rear.z_plane == pytest.approx(zr)
    assert (front.n_ejecta, front.n_towards, front.n_landed) == (2, 1, 1)
    assert front.landing[0] == pytest.approx([10e-3, -5e-3], abs=1e-12)
    assert rear.landing[0] == pytest.approx([-20e-3, 7e-3], abs=1e-12)
    assert (rear.n_ejecta, rear.n_towards) == (2, 1)
    small = witness_plate(case, "front", distance=D, plate_size=0.015)   # |X| <= 7.5 mm: off
    assert small.n_towards == 1 and small.n_landed == 0 and small.largest is None


def _group(centre, n, spread=0.02e-3):
    angles = np.arange(n) * 2 * math.pi / n
    return np.column_stack([centre[0] + spread * np.cos(angles), centre[1] + spread * np.sin(angles)])


@pytest.mark.parametrize("method", ["disk", "fof"])
@pytest.mark.parametrize("gap, fragments", [(4.9e-3, 1), (5.1e-3, 2)])
def test_two_groups_around_the_aggregation_radius(method, gap, fragments):
    points = np.vstack([_group((0, 0), 8), _group((gap, 0), 5)])
    labels = aggregate(points, 5e-3, method)
    assert len(set(labels)) == fragments
    if fragments == 2:
        assert len(set(labels[:8])) == 1 and len(set(labels[8:])) == 1


def test_chain_disk_versus_friends_of_friends():
    sizes = [5, 10, 30, 10, 5]                 # groups 4.9 mm apart on a line
    points = np.vstack([_group((4.9e-3 * k, 0), n) for k, n in enumerate(sizes)])
    fof = aggregate(points, 5e-3, "fof")
    assert len(set(fof)) == 1                  # a chain of friends: one fragment
    disk = aggregate(points, 5e-3, "disk")
    # densest: the middle group sees 10 + 30 + 10; it takes its two neighbours; the ends remain
    assert sorted(np.bincount(disk).tolist()) == [5, 5, 50]
    assert disk[0] != disk[-1]


@pytest.mark.parametrize("method", ["disk", "fof"])
def test_aggregation_does_not_depend_on_the_input_order(method):
    rng = np.random.default_rng(7)
    points = rng.uniform(0, 30e-3, (300, 2))
    ids = rng.permutation(300) + 1
    labels = aggregate(points, 5e-3, method, default_rank(points, ids))
    perm = rng.permutation(300)
    again = aggregate(points[perm], 5e-3, method, default_rank(points[perm], ids[perm]))
    # same fragments with the same labels
    assert np.array_equal(labels[perm], again)


def test_fragments_scars_and_the_largest(tmp_path):
    zf = Z_FRONT + D
    # fragment A: 27 particles landing within 1 mm around (12, 3) mm; B: 8 particles at (-15, 0)
    land_a = _group((12e-3, 3e-3), 27, spread=0.8e-3)
    land_b = _group((-15e-3, 0.0), 8, spread=0.3e-3)
    groups = []
    for land, type_ in ((land_a, 1), (land_b, 2)):
        starts = np.column_stack([np.zeros(len(land)), np.zeros(len(land)),
                                  1e-3 + DX * np.arange(len(land))])
        v = np.array([_towards(s, p, zf) for s, p in zip(starts, land)])
        groups.append(particles(starts[:, 0], starts[:, 1], starts[:, 2], type_=type_, cls=1, v=v))
    reverse = lambda n: np.arange(n)[::-1]   # noqa: E731 (input order must not matter)
    for order in (None, reverse):
        case = _case(tmp_path, groups, order)
        result = witness_plate(case, "front", distance=D, radius=5e-3, scar_factor=2.0)
        assert len(result.fragments) == 2
        big, small = result.fragments
        d_a = (6 * 27 * DX ** 3 / math.pi) ** (1 / 3)
        d_b = (6 * 8 * DX ** 3 / math.pi) ** (1 / 3)
        assert big.n == 27 and big.diameter == pytest.approx(d_a) and big.scar == pytest.approx(2 * d_a)
        assert small.n == 8 and small.scar == pytest.approx(2 * d_b)
        assert (big.x, big.y) == pytest.approx(tuple(land_a.mean(axis=0)), abs=1e-12)
        assert (small.x, small.y) == pytest.approx(tuple(land_b.mean(axis=0)), abs=1e-12)
        assert big.mass == pytest.approx(27 * M1) and small.mass == pytest.approx(8 * M2)
        assert result.largest is big
        summary = result.summary()
        assert summary["front_wp_largest_scar_mm"] == pytest.approx(2e3 * d_a)
        assert summary["front_wp_fragments"] == 2
    triple = witness_plate(case, "front", distance=D, scar_factor=3.0)
    assert triple.largest.scar == pytest.approx(3 * d_a)
    png = plot_scar_map([result, witness_plate(case, "rear")], tmp_path / "scars.png")
    csv = write_fragments_csv(result, tmp_path / "front.csv")
    assert png.stat().st_size > 1000 and len(csv.read_text().splitlines()) == 3

"""analysis.cloud: leading edge (P99 of -vz), fastest particle, mass-weighted means; the picture."""
import math

import numpy as np
import pytest

from analysis.case import load_case
from analysis.cloud import debris_cloud, momentum_direction, plot_cloud
from synth_dumps import DX, M1, M2, RHO, first_frame, join, lattice_plate, particles, write_dump


def test_rear_cloud_velocities(tmp_path):
    n = 1000
    speeds = np.arange(1, n + 1) * 1.0              # -vz = 1 ... 1000 m/s
    types = np.where(np.arange(n) % 2 == 0, 1, 2)  # alternate materials: masses M1, M2
    v = np.column_stack([np.full(n, 3.0), np.zeros(n), -speeds])
    rear = [particles(np.arange(n)[types == t] * DX, np.zeros((types == t).sum()),
                      np.full((types == t).sum(), -5e-3), type_=t, cls=2, v=v[types == t])
            for t in (1, 2)]
    front = particles([0.0, DX], [0.0, 0.0], [1e-3, 1e-3], cls=1, v=np.array([[0, 0, 10.0],
                                                                            [0, 0, 30.0]]))
    x, y, z = lattice_plate(6, 3)
    dump = write_dump(tmp_path / "dump.c", [(0, 0.0, first_frame(6, 3)),
                                            (10, 1e-6, join(particles(x, y, z), *rear, front))])
    result = debris_cloud(load_case(dump, densities=RHO))
    # P99 of 1..1000 with linear interpolation: position 0.99 (n - 1) = 989.01 -> 990.01
    assert result.rear.lead == pytest.approx(990.01)
    assert result.rear.fastest == 1000.0
    m = np.where(types == 1, M1, M2)
    assert result.rear.mean_axial == pytest.approx((m * speeds).sum() / m.sum())
    assert result.rear.mean_speed == pytest.approx((m * np.hypot(speeds, 3.0)).sum() / m.sum())
    assert result.rear.n == n
    assert result.front.fastest == 30.0 and result.front.mean_axial == pytest.approx(20.0)
    assert result.front.lead == pytest.approx(10 + 0.99 * 20)
    # the momentum (3 sum m, 0, -sum m |vz|): leaning downrange (+x) from -z
    assert result.rear.direction == pytest.approx(
        math.degrees(math.atan2(3.0 * m.sum(), (m * speeds).sum())))
    assert result.rear.azimuth == pytest.approx(0.0)
    # straight out of the front face: no in-plane direction
    assert result.front.direction == pytest.approx(0.0) and math.isnan(result.front.azimuth)
    summary = result.summary()
    assert summary["rear_leading_edge_velocity_km_s"] == pytest.approx(0.99001)
    assert summary["rear_direction_deg"] == pytest.approx(result.rear.direction)
    path = plot_cloud(load_case(dump, densities=RHO), tmp_path / "cloud.png", max_points=500, result=result)
    assert path.stat().st_size > 1000


def test_empty_cloud_is_nan(tmp_path):
    x, y, z = lattice_plate(6, 3)
    dump = write_dump(tmp_path / "dump.c", [(0, 0.0, first_frame(6, 3)),
                                            (10, 1e-6, particles(x, y, z))])
    result = debris_cloud(load_case(dump, densities=RHO))
    assert result.rear.n == 0 and math.isnan(result.rear.lead)


def test_momentum_direction_by_hand():
    """theta from the outward normal and the azimuth from +x of sum m v, worked out by hand."""
    mass = np.array([1.0, 3.0])
    # rear (outward -z): p = (4, 0, -4): 45 degrees, downrange
    theta, azimuth = momentum_direction(np.array([[1.0, 0, -1], [1.0, 0, -1]]), mass, -1.0)
    assert theta == pytest.approx(45.0) and azimuth == pytest.approx(0.0)
    # front (outward +z): p = (-4, 4, 4): atan(sqrt 2) = 54.7356 degrees, azimuth 135
    theta, azimuth = momentum_direction(np.array([[-1.0, 1, 1], [-1.0, 1, 1]]), mass, 1.0)
    assert theta == pytest.approx(54.735610317) and azimuth == pytest.approx(135.0)
    # moving back into the face: more than 90 degrees from the outward normal
    theta, _ = momentum_direction(np.array([[1.0, 0, 1]]), np.array([1.0]), -1.0)
    assert theta == pytest.approx(135.0)
    # a mirrored pair cancels in-plane: no azimuth; no particles: NaN
    theta, azimuth = momentum_direction(np.array([[2.0, 0, -1], [-2.0, 0, -1]]), np.ones(2), -1.0)
    assert theta == pytest.approx(0.0) and math.isnan(azimuth)
    assert all(math.isnan(a) for a in momentum_direction(np.zeros((0, 3)), np.zeros(0), 1.0))

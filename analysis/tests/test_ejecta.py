"""analysis.ejecta: masses by class and the cross-check against compute sph/ejecta's thermo."""
import numpy as np
import pytest

from analysis.case import AnalysisError, load_case
from analysis.ejecta import cross_check, ejecta_masses
from synth_dumps import DX, M1, M2, first_frame, join, lattice_plate, particles, write_dump, write_log

STEP = 800


def _last():
    x, y, z = lattice_plate(10, 4)
    target = particles(x, y, z - 6 * DX)
    stuck = particles(np.zeros(3), np.zeros(3), np.full(3, 0.0), type_=2)
    # front: 7 plate + 2 projectile particles in 3 fragments; rear: 5 plate + 4 projectile in 2
    front = join(particles(np.arange(7) * DX, np.zeros(7), np.full(7, 1e-3), cls=1,
                           fragment=np.array([11, 11, 11, 12, 12, 13, 13])),
                 particles(np.zeros(2), np.ones(2) * DX, np.full(2, 1e-3), type_=2, cls=1,
                           fragment=13))
    rear = join(particles(np.arange(5) * DX, np.zeros(5), np.full(5, -3e-3), cls=2, fragment=21),
                particles(np.zeros(4), np.ones(4) * DX, np.full(4, -3e-3), type_=2, cls=2,
                          fragment=22))
    return join(target, stuck, front, rear), len(x)


def _write(tmp_path, log_values=None, step=STEP):
    last, n_plate = _last()
    write_dump(tmp_path / "dump.sphere_plate", [(0, 0.0, first_frame(10, 4)), (STEP, 1e-6, last)])
    front = 7 * M1 + 2 * M2
    rear = 5 * M1 + 4 * M2
    target = n_plate * M1 + 3 * M2
    values = {"c_ej[2]": front, "c_ej[4]": rear, "c_ej[5]": 6, "c_ej[10]": 0.0,
              "c_ej[11]": target}
    values.update(log_values or {})
    write_log(tmp_path / "log.lammps", step, values, surfaces=(-10 * DX, -7 * DX),
              initial_mass=front + rear + target)
    return front, rear, target


def test_masses_by_class_and_type(tmp_path):
    front, rear, target = _write(tmp_path)
    case = load_case(tmp_path)
    assert case.geometry.masses == {1: pytest.approx(M1), 2: pytest.approx(M2)}
    assert case.geometry.z_front == pytest.approx(-7 * DX)     # from the compute's log line
    result = ejecta_masses(case)
    assert result.front == pytest.approx(front, rel=1e-12)
    assert result.rear == pytest.approx(rear, rel=1e-12)
    assert result.target == pytest.approx(target, rel=1e-12)
    assert (result.n_front, result.n_rear) == (9, 9)
    assert (result.fragments_front, result.fragments_rear, result.fragments_all) == (3, 2, 6)


def test_lodged_debris_is_in_no_answer_but_in_the_bookkeeping(tmp_path):
    """Class 3 (lodged debris of compute sph/ejecta lodged_speed): neither front nor rear ejecta,
    nor target; the sum against the initial mass includes it, and its mass is cross-checked
    against the log's lodged_mass (c_ej[14])."""
    last, n_plate = _last()
    lodged = particles(np.arange(3) * DX, np.full(3, 2 * DX), np.full(3, -8 * DX), cls=3,
                       fragment=31)
    write_dump(tmp_path / "dump.sphere_plate", [(0, 0.0, first_frame(10, 4)),
                                                (STEP, 1e-6, join(last, lodged))])
    front, rear, target = 7 * M1 + 2 * M2, 5 * M1 + 4 * M2, n_plate * M1 + 3 * M2
    values = {"c_ej[2]": front, "c_ej[4]": rear, "c_ej[5]": 7, "c_ej[10]": 0.0,
              "c_ej[11]": target, "c_ej[14]": 3 * M1}
    write_log(tmp_path / "log.lammps", STEP, values, surfaces=(-10 * DX, -7 * DX),
              initial_mass=front + rear + target + 3 * M1)
    case = load_case(tmp_path)
    result = ejecta_masses(case)
    assert result.front == pytest.approx(front, rel=1e-12)
    assert result.rear == pytest.approx(rear, rel=1e-12)
    assert result.target == pytest.approx(target, rel=1e-12)
    assert result.lodged == pytest.approx(3 * M1, rel=1e-12)
    assert result.summary()["lodged_mass_mg"] == pytest.approx(3 * M1 * 1e6, rel=1e-12)
    rows = {r.quantity: r for r in cross_check(case, result)}
    assert "lodged mass (kg)" in rows
    assert all(abs(r.relative) < 1e-9 for r in rows.values()), rows
    # a dump without its lodged particles would not balance: the check sees the difference
    write_dump(tmp_path / "dump.sphere_plate", [(0, 0.0, first_frame(10, 4)), (STEP, 1e-6, last)])
    rows = {r.quantity: r for r in cross_check(load_case(tmp_path))}
    assert abs(rows["target + ejecta + lodged + lost mass (kg) vs initial mass"].relative) > 1e-3


def test_masses_without_log_from_density(tmp_path):
    front, _, _ = _write(tmp_path)
    (tmp_path / "log.lammps").unlink()
    case = load_case(tmp_path, densities={1: 2703.0, 2: 2785.0})
    assert case.log is None
    assert ejecta_masses(case).front == pytest.approx(front, rel=1e-9)


def test_cross_check_agrees_with_the_log(tmp_path):
    _write(tmp_path)
    rows = {r.quantity: r for r in cross_check(load_case(tmp_path))}
    assert set(rows) == {"front ejecta mass (kg)", "rear ejecta mass (kg)", "target mass (kg)",
                         "fragments (target included)",
                         "target + ejecta + lodged + lost mass (kg) vs initial mass"}
    assert all(abs(r.relative) < 1e-9 for r in rows.values())


def test_cross_check_reports_a_difference(tmp_path):
    front, _, _ = _write(tmp_path, {"c_ej[2]": 0.0})        # log says no front ejecta
    rows = {r.quantity: r for r in cross_check(load_case(tmp_path))}
    row = rows["front ejecta mass (kg)"]
    assert row.dump == pytest.approx(front) and row.log == 0.0
    assert row.difference == pytest.approx(front)
    # a log mass off by one particle
    _write(tmp_path, {"c_ej[4]": 5 * M1 + 5 * M2})
    row = {r.quantity: r for r in cross_check(load_case(tmp_path))}["rear ejecta mass (kg)"]
    assert row.relative == pytest.approx(-M2 / (5 * M1 + 5 * M2))


def test_cross_check_needs_the_frame_step_in_the_log(tmp_path):
    _write(tmp_path, step=STEP + 1)
    with pytest.raises(AnalysisError, match=r"log.lammps: no thermo row at timestep 800"):
        cross_check(load_case(tmp_path))


def test_fast_part_counts_only_ejecta_faster_than_a_tenth_of_a_km_per_s(tmp_path):
    x, y, z = lattice_plate(10, 4)
    target = particles(x, y, z - 6 * DX, v=(0.0, 0.0, 150.0))       # a fast plate is not ejecta
    # front: 3 plate particles at 0.3 km/s, 4 at 0.06 km/s (|v| of (0.05, 0, 0.0332) km/s)
    front = join(particles(np.arange(3) * DX, np.zeros(3), np.full(3, 1e-3), cls=1,
                           v=(0.0, 0.0, 300.0)),
                 particles(np.arange(4) * DX, np.ones(4) * DX, np.full(4, 1e-3), cls=1,
                           v=(50.0, 0.0, 33.2)))
    # rear: 2 projectile particles at 0.101 km/s (just above), 5 plate particles at rest
    rear = join(particles(np.zeros(2), np.zeros(2), np.full(2, -3e-3), type_=2, cls=2,
                          v=(0.0, 0.0, -101.0)),
                particles(np.arange(5) * DX, np.zeros(5), np.full(5, -3e-3), cls=2))
    write_dump(tmp_path / "dump.sphere_plate",
               [(0, 0.0, first_frame(10, 4)), (STEP, 1e-6, join(target, front, rear))])
    result = ejecta_masses(load_case(tmp_path, densities={1: 2703.0, 2: 2785.0}))
    m1, m2 = 2703.0 * DX ** 3, 2785.0 * DX ** 3
    assert result.front == pytest.approx(7 * m1, rel=1e-9)
    assert result.front_fast == pytest.approx(3 * m1, rel=1e-9)
    assert result.rear_fast == pytest.approx(2 * m2, rel=1e-9)
    summary = result.summary()
    assert summary["front_fast_ejecta_mass_mg"] == pytest.approx(3 * m1 * 1e6, rel=1e-9)
    assert summary["fast_ejecta_speed_km_s"] == 0.1


def test_fast_speed_is_a_choice_of_the_command_line(tmp_path, capsys):
    import json
    from analysis.cli import main
    _write(tmp_path)
    # every ejecta particle of _last() is at rest: none is faster than 0 km/s either
    assert main(["ejecta", str(tmp_path), "--fast-speed", "0", "--json"]) == 0
    got = json.loads(capsys.readouterr().out)
    assert got["front_fast_ejecta_mass_mg"] == 0.0 and got["fast_ejecta_speed_km_s"] == 0.0
    with pytest.raises(SystemExit):
        main(["ejecta", str(tmp_path), "--fast-speed", "-0.1"])
    assert "expected a speed >= 0 (km/s)" in capsys.readouterr().err

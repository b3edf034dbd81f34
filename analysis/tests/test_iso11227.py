"""analysis.iso11227: ejecta over projectile mass and the fragments' cumulative size distribution,
against values computed by hand from the synthetic dumps' construction."""
import json
import math

import numpy as np
import pytest

from analysis.case import load_case
from analysis.cli import main
from analysis.iso11227 import fit_slope, iso11227, size_distribution
from synth_dumps import (DX, M1, M2, first_frame, join, lattice_plate, particles, rz_first_frame,
                         sphere, write_dump, write_log, write_rz_case)

STEP = 800


def _fragments(sizes_and_counts, cls, first_id, z):
    """Fragments of class cls, each a row of n plate particles along x at height z, with its own
    fragment ID: sizes_and_counts = [(n particles, how many such fragments), ...]."""
    groups, fid, y = [], first_id, 0
    for n, copies in sizes_and_counts:
        for _ in range(copies):
            groups.append(particles(np.arange(n) * DX, np.full(n, y * DX), np.full(n, z), cls=cls,
                                    fragment=fid))
            fid += 1
            y += 2
    return groups


def _write(tmp_path, front_spec, rear_spec):
    x, y, z = lattice_plate(10, 4)
    target = particles(x, y, z - 6 * DX)
    front = _fragments(front_spec, 1, 100, 1e-3)
    rear = _fragments(rear_spec, 2, 10000, -3e-3)
    last = join(target, *front, *rear)
    write_dump(tmp_path / "dump.sphere_plate", [(0, 0.0, first_frame(10, 4)), (STEP, 1e-6, last)])
    write_log(tmp_path / "log.lammps", STEP, {}, surfaces=(-10 * DX, -7 * DX))
    return sum(n * k for n, k in front_spec), sum(n * k for n, k in rear_spec)


def test_ejecta_over_the_projectile_mass(tmp_path):
    n_front, n_rear = _write(tmp_path, [(3, 2)], [(5, 1), (2, 3)])
    case = load_case(tmp_path)
    projectile = len(sphere()[0]) * M2       # the first frame's sphere: 123 particles of type 2
    assert case.projectile_mass == pytest.approx(projectile, rel=1e-12)
    result = iso11227(case)
    assert result.front_ratio == pytest.approx(n_front * M1 / projectile, rel=1e-12)
    assert result.rear_ratio == pytest.approx(n_rear * M1 / projectile, rel=1e-12)


def test_sizes_are_equivalent_sphere_diameters_of_the_particle_count(tmp_path):
    _write(tmp_path, [(1, 1)], [(27, 1), (8, 2), (1, 4)])
    d = size_distribution(load_case(tmp_path), "rear")
    # L = (6 n dx^3 / pi)^(1/3), largest first; N(>= L) counts 1, 2, 3, ...
    expected = [(6 * n / math.pi) ** (1 / 3) * DX for n in (27, 8, 8, 1, 1, 1, 1)]
    assert d.sizes == pytest.approx(expected, rel=1e-12)
    assert list(d.particles) == [27, 8, 8, 1, 1, 1, 1]
    assert list(d.cumulative) == [1, 2, 3, 4, 5, 6, 7]


def test_a_power_law_population_gives_its_exponent(tmp_path):
    """Fragments of 8, 64, 512 and 4096 particles (sizes L0, 2 L0, 4 L0, 8 L0) numbering 48, 12,
    3 and 1: N(>= L) = 64, 16, 4, 1 = 64 (L/L0)^-2 exactly, slope -2."""
    _write(tmp_path, [(1, 5)], [(4096, 1), (512, 3), (64, 12), (8, 48)])
    d = size_distribution(load_case(tmp_path), "rear")
    assert d.slope == pytest.approx(-2.0, abs=1e-12)
    assert (d.fitted_fragments, d.fitted_sizes) == (64, 4)
    # fragments below the minimum size are not fitted, and too few sizes give no slope
    front = size_distribution(load_case(tmp_path), "front")
    assert math.isnan(front.slope) and "no fragment of 8" in front.reason


def test_slope_needs_enough_distinct_sizes():
    sizes = np.array([4.0, 2.0, 2.0, 1.0])
    slope, fitted, distinct, reason = fit_slope(sizes, np.array([64, 8, 8, 1]), min_particles=8)
    assert math.isnan(slope) and (fitted, distinct) == (3, 2)
    assert "2 distinct fragment size(s)" in reason


def test_command_line_writes_the_distribution(tmp_path, capsys):
    _write(tmp_path, [(1, 5)], [(4096, 1), (512, 3), (64, 12), (8, 48)])
    out = tmp_path / "out"
    out.mkdir()
    assert main(["iso11227", str(tmp_path), "--json", "--out", str(out)]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["rear_size_slope"] == pytest.approx(-2.0, abs=1e-12)
    assert result["front_size_slope"] is None
    assert result["front_size_slope_note"] == "no fragment of 8 or more particles"
    assert result["nasa_breakup_slope"] == -1.71
    rows = (out / f"{tmp_path.name}_size_distribution.csv").read_text().splitlines()
    assert rows[0] == "side,size_mm,particles,cumulative_count"
    assert len(rows) == 1 + 5 + 64
    assert main(["iso11227", str(tmp_path), "--min-particles", "0"]) == 2


def test_axisymmetric_model_gives_ratios_but_no_size_distribution(tmp_path):
    from synth_dumps import rings
    first = rz_first_frame()
    last = join(first, rings(np.array([0.5, 1.5]) * DX, np.full(2, 2e-3), cls=1, fragment=7))
    last = {k: v for k, v in last.items()}
    last["c_ej[2]"] = np.where(np.arange(len(last["c_ej[2]"])) < len(first["c_ej[2]"]), 0,
                               last["c_ej[2]"])
    case = load_case(write_rz_case(tmp_path / "rz", first, last))
    result = iso11227(case)
    front = last["mass"][last["c_ej[2]"] == 1].sum()
    projectile = first["mass"][first["type"] == 2].sum()
    assert result.front_ratio == pytest.approx(front / projectile, rel=1e-12)
    assert result.distributions == {}
    summary = result.summary()
    assert math.isnan(summary["front_size_slope"]) and "rings" in summary["front_size_slope"].reason


def test_all_analyses_a_dump_without_fragment_column(tmp_path):
    """An older dump without compute sph/ejecta's fragment_id: `all` gives the mass ratios and no
    size slope, with the reason, instead of failing."""
    from analysis.pipeline import Options, analyse
    from synth_dumps import COLUMNS
    frames = [(0, 0.0, first_frame(10, 4)), (STEP, 1e-6, join(particles(*lattice_plate(10, 4))))]
    old = tmp_path / "old"
    old.mkdir()
    write_dump(old / "dump.sphere_plate", frames, columns=[c for c in COLUMNS if c != "c_ej[1]"])
    write_log(old / "log.lammps", STEP, {}, surfaces=(-10 * DX, -7 * DX))
    summary = analyse(load_case(old), Options(check=False, plots=False))
    assert math.isnan(summary["front_size_slope"])
    assert "no fragment column" in summary["front_size_slope_note"]
    assert summary["front_ejecta_over_projectile"] == 0.0

"""analysis.readout: the read-out rule on hand-made series and on synthetic dumps whose crater and
ejecta are machined to known sizes at each frame."""
import numpy as np
import pytest

from analysis.readout import judge, readout
from synth_dumps import (DX, crater_plate, first_frame, join, particles, write_dump,
                         write_run_record)


# --- the rule on series ------------------------------------------------------------------

def test_quantity_within_tolerance_is_converged():
    q = judge("front_ejecta_mass_mg", [3.0, 3.5, 4.0], [2.96, 2.99, 3.0], relative=0.02, floor=0.02)
    assert q.converged
    assert q.change == pytest.approx(0.04)
    assert q.tolerance == pytest.approx(0.06)
    assert q.trend_per_us == pytest.approx(0.04, rel=0.2)   # (3.0 - 2.96) over 1 us, least squares


def test_quantity_that_moves_is_not_converged_and_reports_its_trend():
    q = judge("rear_ejecta_mass_mg", [3.0, 3.5, 4.0], [4.0, 5.0, 6.0], relative=0.02, floor=0.02)
    assert not q.converged
    assert q.change == pytest.approx(2.0)
    assert q.trend_per_us == pytest.approx(2.0)
    assert "changes by 2" in q.reason


def test_floor_decides_for_small_values():
    # 0.010 -> 0.020 mg is 50 %, but within four plate particles (0.021 mg at the quick spacing)
    q = judge("rear_ejecta_mass_mg", [3.0, 4.0], [0.010, 0.020], relative=0.02, floor=0.0211)
    assert q.converged
    q = judge("rear_ejecta_mass_mg", [3.0, 4.0], [0.010, 0.040], relative=0.02, floor=0.0211)
    assert not q.converged


def test_a_series_that_cannot_be_judged_is_not_converged():
    assert not judge("hole_diameter_mm", [4.0], [2.0], 0.02, 0.03).converged
    q = judge("crater_diameter_mm", [3.0, 4.0], [None, 2.8], 0.02, 0.03)
    assert not q.converged and "not measured" in q.reason
    q = judge("crater_diameter_mm", [3.0, 4.0], [float("nan"), 2.8], 0.02, 0.03)
    assert not q.converged


# --- the rule on dumps -------------------------------------------------------------------

def _ejecta(n):
    # n front ejecta particles (class 1) well above the plate
    i = np.arange(n)
    return particles(1.0e-3 * np.cos(i), 1.0e-3 * np.sin(i), 2.0e-3 + DX * i, cls=1)


def _case_dump(tmp_path, ridge_radii_mm, ejecta_counts, times_us):
    frames = [(0, 0.0, first_frame())]
    for k, (radius, count, t) in enumerate(zip(ridge_radii_mm, ejecta_counts, times_us), 1):
        frames.append((100 * k, t * 1e-6, join(crater_plate(radius * 1e-3), _ejecta(count))))
    folder = tmp_path / "case"
    folder.mkdir()
    write_dump(folder / "dump.case", frames)
    write_run_record(folder)                     # the densities (2703, 2785 kg/m^3) are its
    return folder


def test_steady_crater_and_ejecta_are_converged(tmp_path):
    # frames at 2.5 .. 4 us; the window [3, 4] us holds the last three, all alike
    folder = _case_dump(tmp_path, [1.0, 1.27, 1.27, 1.27], [40, 80, 80, 80], [2.5, 3.0, 3.5, 4.0])
    result = readout(folder, window=0.25, relative=0.02)
    assert result.frames == 3
    crater = result.quantities["crater_diameter_mm"]
    assert crater.converged, crater.reason
    assert abs(crater.values[-1] - 2.54) <= DX * 1e3
    assert result.quantities["front_ejecta_mass_mg"].converged
    # no log: the largest fragment cannot be judged, so the case as a whole is not converged
    assert not result.quantities["largest_fragment_mass_mg"].converged
    assert not result.converged


def test_growing_crater_and_ejecta_are_not_converged(tmp_path):
    folder = _case_dump(tmp_path, [1.0, 1.1, 1.2, 1.4], [40, 60, 80, 100], [2.5, 3.0, 3.5, 4.0])
    result = readout(folder, window=0.25, relative=0.02)
    crater = result.quantities["crater_diameter_mm"]
    assert not crater.converged
    # machined: the diameter grew by 2 x 0.3 mm over the window
    assert crater.change == pytest.approx(0.6, abs=2 * DX * 1e3)
    assert crater.trend_per_us > 0
    ejecta = result.quantities["front_ejecta_mass_mg"]
    mass = 2703 * DX ** 3 * 1e6                  # mg per particle of the synthetic dump
    assert not ejecta.converged
    assert ejecta.change == pytest.approx(40 * mass, rel=1e-6)    # 60 -> 100 particles in [3, 4] us
    assert "front_ejecta_mass_mg" in result.summary()["not_converged"]


def test_frames_that_cover_too_little_of_the_window_cannot_show_convergence(tmp_path):
    # only the last two frames (3.9 and 4.0 us) in the window [3, 4] us
    folder = _case_dump(tmp_path, [1.27, 1.27, 1.27], [80, 80, 80], [2.0, 3.9, 4.0])
    crater = readout(folder, window=0.25, relative=0.02).quantities["crater_diameter_mm"]
    assert not crater.converged
    assert "dumpevery" in crater.reason


def test_window_outside_zero_one_is_refused(tmp_path):
    folder = _case_dump(tmp_path, [1.27, 1.27], [80, 80], [3.0, 4.0])
    with pytest.raises(ValueError, match="window"):
        readout(folder, window=1.5)


def test_analysis_at_a_time_reads_the_frame_nearest_it(tmp_path, capsys):
    import json
    from analysis.cli import main
    # 40, 60, 80 front ejecta particles at 2.5, 3.0 and 4.0 us
    folder = _case_dump(tmp_path, [1.0, 1.1, 1.2], [40, 60, 80], [2.5, 3.0, 4.0])
    mass = 2703 * DX ** 3 * 1e6
    assert main(["ejecta", str(folder), "--at", "3.02", "--json"]) == 0
    got = json.loads(capsys.readouterr().out)
    assert got["front_ejecta_mass_mg"] == pytest.approx(60 * mass, rel=1e-9)
    # 3.5 us is 0.5 us from the nearest frame: refused, naming it
    assert main(["ejecta", str(folder), "--at", "3.5", "--json"]) == 1
    err = capsys.readouterr().err
    assert "no frame at 3.5 us: the nearest is at 3 us" in err
    assert main(["ejecta", str(folder), "--at", "3", "--frame", "1"]) == 1
    assert "give one of them" in capsys.readouterr().err

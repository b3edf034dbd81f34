"""`python3 -m analysis`: help, subcommands on a synthetic case, clear errors with exit code 1."""
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import analysis
from analysis.cli import main
from synth_dumps import DX, M1, crater_plate, first_frame, join, particles, write_dump, write_log

REPO = Path(analysis.__file__).resolve().parent.parent
SUBCOMMANDS = ("crater", "ejecta", "witness", "cloud", "all", "matrix")


@pytest.fixture(scope="module")
def case(tmp_path_factory):
    folder = tmp_path_factory.mktemp("cases") / "v5_t1"
    folder.mkdir()
    last = crater_plate(1.2e-3, half=20, layers=5, bowl_radius=0.8e-3, bowl_depth=0.3e-3)
    front = particles(np.arange(6) * DX, np.zeros(6), np.full(6, 1e-3), cls=1, v=(0, 0, 800.0))
    write_dump(folder / "dump.sphere_plate", [(0, 0.0, first_frame(20, 5)),
                                              (200, 1e-6, join(last, front))])
    write_log(folder / "log.lammps", 200, {"c_ej[2]": 6 * M1, "c_ej[4]": 0.0},
              surfaces=(-5 * DX, -DX))
    return folder


def test_module_help_in_a_subprocess():
    env = dict(os.environ, PYTHONPATH=str(REPO))
    done = subprocess.run([sys.executable, "-m", "analysis", "--help"], capture_output=True,
                          text=True, env=env, timeout=60)
    assert done.returncode == 0
    for name in SUBCOMMANDS:
        assert name in done.stdout


@pytest.mark.parametrize("name", SUBCOMMANDS)
def test_subcommand_help(name, capsys):
    with pytest.raises(SystemExit) as stop:
        main([name, "--help"])
    assert stop.value.code == 0
    assert "usage: python3 -m analysis " + name in capsys.readouterr().out


def test_crater_json(case, tmp_path, capsys):
    assert main(["crater", str(case), "--out", str(tmp_path), "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert abs(result["crater_diameter_mm"] - 2.4) <= 1e3 * DX
    assert (tmp_path / "v5_t1_crater.png").stat().st_size > 1000


def test_ejecta_with_check(case, tmp_path, capsys):
    assert main(["ejecta", str(case / "dump.sphere_plate"), "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "front_ejecta_mass_mg" in out and "relative difference 0" in out


def test_witness_and_cloud_and_all(case, tmp_path, capsys):
    assert main(["witness", str(case), "--out", str(tmp_path), "--radius", "4",
                 "--clustering", "fof", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["front_wp_fragments"] == 1 and result["front_wp_particles"] == 6
    assert main(["cloud", str(case), "--out", str(tmp_path), "--no-plot"]) == 0
    assert "front_leading_edge_velocity_km_s" in capsys.readouterr().out
    assert main(["all", str(case), "--out", str(tmp_path / "all"), "--no-plot"]) == 0
    assert (tmp_path / "all" / "v5_t1_summary.md").is_file()
    assert (tmp_path / "all" / "v5_t1_front_fragments.csv").is_file()


def test_matrix_command(case, tmp_path, capsys):
    assert main(["matrix", str(case.parent / "v*"), "--out", str(tmp_path), "--no-plot"]) == 0
    assert "1 case(s), 0 failed" in capsys.readouterr().out
    assert (tmp_path / "matrix.csv").is_file() and (tmp_path / "front_scar.png").is_file()


def test_missing_dump_exit_1_names_the_file(tmp_path, capsys):
    assert main(["crater", str(tmp_path / "nothing.dump")]) == 1
    err = capsys.readouterr().err
    assert "nothing.dump" in err and "does not exist" in err


def test_malformed_dump_exit_1_names_file_and_problem(case, tmp_path, capsys):
    bad = tmp_path / "dump.bad"
    lines = (case / "dump.sphere_plate").read_text().splitlines(keepends=True)
    lines[20] = "1 1 0.0 oops 0.0 0 0 0 2700 1 0\n"
    bad.write_text("".join(lines))
    assert main(["ejecta", str(bad), "--no-check"]) == 1
    err = capsys.readouterr().err
    assert "analysis ejecta: error:" in err and "dump.bad: line 21" in err and "oops" in err


def test_dump_without_class_column(tmp_path, capsys):
    data = first_frame(6, 3)
    columns = ["id", "type", "x", "y", "z", "vx", "vy", "vz"]
    dump = write_dump(tmp_path / "dump.noclass", [(0, 0.0, data), (5, 1e-8, data)], columns)
    # a bare dump (no log, no run record): the densities must be given
    assert main(["witness", str(dump)]) == 1
    assert "give --mass 1=KG or --density 1=KG_M3" in capsys.readouterr().err
    density = ["--density", "1=2703", "--density", "2=2785"]
    assert main(["witness", str(dump), *density]) == 1
    assert "no ejecta class column" in capsys.readouterr().err
    assert main(["crater", str(dump), "--no-plot", *density]) == 0        # crater works on type 1


# --- units: lengths in mm, converted to SI once ----------------------------------------------

@pytest.fixture(scope="module")
def oblique(tmp_path_factory):
    """The crater case with front ejecta flying off at 200 m/s sideways and 800 m/s up: where
    they land on a witness plate moves with its distance (x = 0.25 D)."""
    folder = tmp_path_factory.mktemp("oblique") / "v5_t1"
    folder.mkdir()
    last = crater_plate(1.2e-3, half=20, layers=5, bowl_radius=0.8e-3, bowl_depth=0.3e-3)
    front = particles(np.arange(6) * DX, np.zeros(6), np.full(6, 1e-3), cls=1,
                      v=(200.0, 0, 800.0))
    write_dump(folder / "dump.sphere_plate", [(0, 0.0, first_frame(20, 5)),
                                              (200, 1e-6, join(last, front))])
    write_log(folder / "log.lammps", 200, {"c_ej[2]": 6 * M1, "c_ej[4]": 0.0},
              surfaces=(-5 * DX, -DX))
    return folder


def test_witness_lengths_are_mm(oblique, tmp_path, capsys):
    """--distance 30 --radius 4 (mm) is the Python API's distance=0.03, radius=0.004 (m); the
    default --distance is the study's 50 mm."""
    from analysis.case import load_case
    from analysis.witness import witness_plate
    case = load_case(oblique)
    for argv, distance, radius in ((["--distance", "30", "--radius", "4"], 0.03, 0.004),
                                   ([], 0.05, 0.005)):
        assert main(["witness", str(oblique), "--out", str(tmp_path), "--no-plot", "--json",
                     *argv]) == 0
        result = json.loads(capsys.readouterr().out)
        expected = witness_plate(case, "front", distance=distance, radius=radius).summary()
        assert result["front_wp_largest_scar_x_mm"] == pytest.approx(
            expected["front_wp_largest_scar_x_mm"], rel=1e-12)
        assert result["front_wp_largest_scar_x_mm"] == pytest.approx(0.25 * distance * 1e3,
                                                                     abs=1.0)


def test_crater_lengths_are_mm(case, capsys):
    """--dx 0.1 and --ring-width 0.1 (mm) are the case's own spacing (the log's 1e-4 m)."""
    assert main(["crater", str(case), "--no-plot", "--json"]) == 0
    default = json.loads(capsys.readouterr().out)
    assert main(["crater", str(case), "--no-plot", "--json", "--dx", "0.1", "--ring-width", "0.1",
                 "--slab", "0.1"]) == 0
    given = json.loads(capsys.readouterr().out)
    assert given["crater_diameter_mm"] == pytest.approx(default["crater_diameter_mm"], rel=1e-12)


@pytest.mark.parametrize("argv, flag", [
    (["witness", "--distance", "0.05"], "--distance 0.05 mm"),
    (["witness", "--plate-size", "0.2"], "--plate-size 0.2 mm"),
    (["crater", "--dx", "0.0001"], "--dx 0.0001 mm"),
    (["crater", "--slab", "1e-4"], "--slab 0.0001 mm"),
    (["cloud", "--cloud-slab", "1e-4"], "--cloud-slab 0.0001 mm"),
    (["crater", "--z-rear", "-0.0005"], "--z-front, --z-rear"),
])
def test_a_metre_value_is_a_usage_error_that_says_mm(case, tmp_path, capsys, argv, flag):
    command, *flags = argv
    assert main([command, str(case), "--out", str(tmp_path), "--no-plot", *flags]) == 2
    err = capsys.readouterr().err
    assert f"analysis {command}: error:" in err and flag in err
    assert "lengths on the command line are in mm" in err


def test_matrix_checks_the_lengths_before_it_runs(case, tmp_path, capsys):
    assert main(["matrix", str(case.parent / "v*"), "--out", str(tmp_path / "m"), "--no-plot",
                 "--distance", "0.05"]) == 2
    assert "--distance 0.05 mm" in capsys.readouterr().err
    assert not (tmp_path / "m" / "matrix.csv").exists()


# --- one flag name per concept: the old spellings are usage errors naming the new flag -------

@pytest.mark.parametrize("argv, use", [
    (["crater", "CASE", "--time", "4"], "use --at US"),
    (["all", "CASE", "--time", "4"], "use --at US"),
    (["uncertainty", "CASE", "--time", "none"], "use --time-study DIR"),
    (["uncertainty", "CASE", "--resolution", "doc/data/resolution"], "use --resolution-study DIR"),
    (["uncertainty", "CASE", "--plate", "doc/data/plate"], "use --plate-study DIR"),
    (["validate", "CASE", "--late", "none"], "use --time-study DIR"),
])
def test_an_old_flag_spelling_names_the_new_flag(case, capsys, argv, use):
    with pytest.raises(SystemExit) as stop:
        main([str(case) if a == "CASE" else a for a in argv])
    assert stop.value.code == 2
    err = capsys.readouterr().err
    assert f"{argv[2]} has been renamed: {use}" in err

"""Bad-input checks: every wrong deck or material file stops LAMMPS (non-zero exit) with an ERROR
line that names the command, the bad value and what is expected -- never a crash, never LAMMPS'
'Unrecognized ...' and never a silent run.

Material-file errors are written into tmp_path, each derived from GOOD_RECORD (the study's A2024-T3
record with S1 repaired, i.e. Al_study.sphimpact) by changing one line."""
from __future__ import annotations

from pathlib import Path

import pytest

from deckrun import LITERATURE, STUDY, LammpsResult, block_deck, run_deck

HEADER = "# DATE: 2026-12-13 UNITS: si CONTRIBUTOR: sph-impact tests\n"
GOOD_RECORD = """\
material Al2024-T3
  density           2780.0
  shear_modulus     27.48e9
  specific_heat     875.0
  room_temperature  293.15
  melt_temperature  843.15
  eos gruneisen     5240.0 1.4 0.0 0.0 1.97 0.48
  strength johnson_cook  167.0e6 684.0e6 0.551 0.0 0.859 1.0
  failure  johnson_cook  0.112 0.123 1.5 0.007 0.0 1.0
end
"""
MATERIAL = "Al2024-T3"


# ----------------------------------------------------------------------------- helpers

def assert_clear_error(result: LammpsResult, *expected: str) -> str:
    """LAMMPS failed, with ERROR line(s) holding every string of `expected`; returns those lines."""
    tail = result.output[-3000:]
    assert result.returncode != 0, f"LAMMPS exited 0 on a bad input:\n{tail}"
    assert "Segmentation" not in result.output, f"LAMMPS crashed:\n{tail}"
    assert "Unrecognized" not in result.output, f"style not recognised:\n{tail}"
    errors = "\n".join(result.error_lines())
    assert errors, f"no ERROR line:\n{tail}"
    for text in expected:
        assert text in errors, f"{text!r} not in the ERROR line(s):\n{errors}\n--- output:\n{tail}"
    return errors


def replace_line(text: str, start: str, new: str | None) -> str:
    """`text` with the one line starting with `start` replaced by `new` (or removed if None)."""
    lines = text.splitlines(keepends=True)
    hits = [i for i, line in enumerate(lines) if line.lstrip().startswith(start)]
    assert len(hits) == 1, f"{start!r} found {len(hits)} times in:\n{text}"
    if new is None:
        del lines[hits[0]]
    else:
        lines[hits[0]] = new + "\n"
    return "".join(lines)


def material_file(tmp_path: Path, start: str | None = None, new: str | None = None,
                  header: str = HEADER) -> Path:
    """GOOD_RECORD (with one line changed) written to tmp_path/material.sphimpact."""
    record = GOOD_RECORD if start is None else replace_line(GOOD_RECORD, start, new)
    path = tmp_path / "material.sphimpact"
    path.write_text(header + record)
    return path


def run_material(tmp_path: Path, file: Path, material: str = MATERIAL, nprocs: int = 1):
    deck = block_deck(material=material, file=file, extent=(3, 3, 3), density=2780.0)
    return run_deck(deck + "run 0\n", tmp_path / "run", nprocs=nprocs)


def run_changed_deck(tmp_path: Path, start: str, new: str | None, **block) -> LammpsResult:
    deck = replace_line(block_deck(extent=(3, 3, 3), **block), start, new)
    return run_deck(deck + "run 0\n", tmp_path)


# ----------------------------------------------------------------------------- sanity

def test_good_record_runs(tmp_path):
    # the base every material-file case below is derived from must itself be accepted
    result = run_material(tmp_path, material_file(tmp_path))
    assert result.returncode == 0, result.output[-3000:]
    assert not result.error_lines()


# ----------------------------------------------------------------------------- file access

def test_missing_material_file(tmp_path):
    missing = tmp_path / "no_such.sphimpact"
    result = run_material(tmp_path, missing)
    assert_clear_error(result, "Cannot open sph/impact material file", str(missing), "no such file")


def test_missing_material_file_two_ranks(tmp_path):
    # read by rank 0 only: the error must still stop all ranks (no hang) and be printed
    missing = tmp_path / "no_such.sphimpact"
    result = run_material(tmp_path, missing, nprocs=2)
    assert_clear_error(result, "Cannot open sph/impact material file", str(missing))


def test_unreadable_material_file(tmp_path):
    path = material_file(tmp_path)
    path.chmod(0)
    try:
        readable = True
        try:
            path.read_text()
        except PermissionError:
            readable = False
        if readable:
            pytest.skip("running as root: a chmod 000 file is still readable "
                        "(see test_material_file_is_a_directory)")
        result = run_material(tmp_path, path)
        assert_clear_error(result, "Cannot open sph/impact material file", str(path))
    finally:
        path.chmod(0o644)


def test_material_file_is_a_directory(tmp_path):
    directory = tmp_path / "dir.sphimpact"
    directory.mkdir()
    result = run_material(tmp_path, directory)
    errors = assert_clear_error(result, "sph/impact material file", str(directory))
    assert "UNITS" not in errors
    assert "directory" in errors or "Cannot open" in errors


# ----------------------------------------------------------------------------- pair_coeff

def test_unknown_material_name(tmp_path):
    result = run_changed_deck(tmp_path, "pair_coeff", f"pair_coeff * * {LITERATURE} Al7075-T6")
    assert_clear_error(result, "Pair_coeff sph/impact", "material Al7075-T6 for atom type 1",
                       f"is not in file {LITERATURE}", "Al6061-T6", "Al2024-T3")


def test_pair_coeff_too_few_args(tmp_path):
    result = run_changed_deck(tmp_path, "pair_coeff", f"pair_coeff * * {LITERATURE}")
    assert_clear_error(result, "pair_coeff sph/impact",
                       "one material name for each of the 1 atom types", "got 3 arguments")


def test_pair_coeff_too_many_args(tmp_path):
    result = run_changed_deck(tmp_path, "pair_coeff",
                              f"pair_coeff * * {LITERATURE} Al6061-T6 Al2024-T3")
    assert_clear_error(result, "pair_coeff sph/impact",
                       "one material name for each of the 1 atom types", "got 5 arguments")


def test_pair_coeff_not_star_star(tmp_path):
    result = run_changed_deck(tmp_path, "pair_coeff", f"pair_coeff 1 1 {LITERATURE} Al6061-T6")
    # caught by LAMMPS itself (one_coeff), before the style sees it; the caret marks "1 1"
    assert_clear_error(result, "Pair_coeff must start with * * for pair style sph/impact")
    assert f"Last input line: pair_coeff 1 1 {LITERATURE}" in result.output


# ----------------------------------------------------------------------------- material file

def test_density_not_positive(tmp_path):
    path = material_file(tmp_path, "density", "  density -2780.0")
    assert_clear_error(run_material(tmp_path, path), "Sph/impact material file", str(path),
                       "material Al2024-T3: density = -2780.0 must be > 0 (kg/m^3)")


def test_density_zero(tmp_path):
    path = material_file(tmp_path, "density", "  density 0")
    assert_clear_error(run_material(tmp_path, path), "material Al2024-T3: density = 0 must be > 0")


def test_gruneisen_sound_speed_not_positive(tmp_path):
    path = material_file(tmp_path, "eos", "  eos gruneisen 0.0 1.4 0.0 0.0 1.97 0.48")
    assert_clear_error(run_material(tmp_path, path), str(path),
                       "material Al2024-T3: eos gruneisen C = 0.0 must be > 0 (bulk sound speed, m/s)")


def test_gruneisen_s1_study_misprint(tmp_path):
    path = material_file(tmp_path, "eos", "  eos gruneisen 5240.0 1400 0.0 0.0 1.97 0.48")
    errors = assert_clear_error(run_material(tmp_path, path), str(path),
                                "material Al2024-T3: eos gruneisen S1 = 1400 must be <= 10",
                                "misprint", "use S1 = 1.4")
    assert "must be <= 10" in errors


def test_negative_shear_modulus(tmp_path):
    path = material_file(tmp_path, "shear_modulus", "  shear_modulus -27.48e9")
    assert_clear_error(run_material(tmp_path, path), str(path),
                       "material Al2024-T3: shear_modulus = -27.48e9 must be >= 0 (Pa)")


def test_melt_below_room_temperature(tmp_path):
    # the study's Table 1 in deg C: 570 < 293.15 K is what a forgotten conversion gives
    path = material_file(tmp_path, "melt_temperature", "  melt_temperature 200.0")
    assert_clear_error(run_material(tmp_path, path), str(path),
                       "material Al2024-T3: melt_temperature = 200.0 must be > room_temperature = "
                       "293.15")


def test_melt_equal_room_temperature(tmp_path):
    path = material_file(tmp_path, "melt_temperature", "  melt_temperature 293.15")
    assert_clear_error(run_material(tmp_path, path),
                       "melt_temperature = 293.15 must be > room_temperature = 293.15")


def test_missing_eos(tmp_path):
    path = material_file(tmp_path, "eos", None)
    assert_clear_error(run_material(tmp_path, path), str(path),
                       "material Al2024-T3: missing required keyword(s) 'eos'",
                       "every record needs")


def test_unknown_keyword(tmp_path):
    path = material_file(tmp_path, "specific_heat", "  specifc_heat 875.0")
    errors = assert_clear_error(run_material(tmp_path, path), str(path),
                                "material Al2024-T3: unknown keyword 'specifc_heat'",
                                "expected one of", "specific_heat")
    assert "specifc_heat 875.0" in errors


def test_value_not_a_number(tmp_path):
    path = material_file(tmp_path, "density", "  density 2.78g/cm3")
    assert_clear_error(run_material(tmp_path, path), str(path),
                       "material Al2024-T3: density = '2.78g/cm3' is not a number",
                       "kg/m^3")


def test_parameter_not_a_number(tmp_path):
    path = material_file(tmp_path, "strength", "  strength johnson_cook 167.0e6 684.0e6 0.551 0.0 "
                         "m=0.859 1.0")
    assert_clear_error(run_material(tmp_path, path),
                       "strength johnson_cook m = 'm=0.859' is not a number")


def test_wrong_number_of_eos_values(tmp_path):
    path = material_file(tmp_path, "eos", "  eos gruneisen 5240.0 1.4 1.97 0.48")
    assert_clear_error(run_material(tmp_path, path),
                       "eos gruneisen expects 6 values", "got 4", "5240.0 1.4 1.97 0.48")


def test_missing_end(tmp_path):
    path = tmp_path / "material.sphimpact"
    path.write_text(HEADER + GOOD_RECORD.replace("end\n", ""))
    assert_clear_error(run_material(tmp_path, path), str(path),
                       "material Al2024-T3: 'end' missing", "end of the file")


def test_missing_end_before_next_record(tmp_path):
    path = tmp_path / "material.sphimpact"
    second = GOOD_RECORD.replace("Al2024-T3", "Other")
    path.write_text(HEADER + GOOD_RECORD.replace("end\n", "") + second)
    assert_clear_error(run_material(tmp_path, path),
                       "material Al2024-T3: 'end' missing", "material Other")


def test_no_units_tag(tmp_path):
    path = material_file(tmp_path, header="# DATE: 2026-12-13 CONTRIBUTOR: sph-impact tests\n")
    assert_clear_error(run_material(tmp_path, path), str(path), "has no UNITS: tag",
                       "UNITS: si")


def test_material_file_error_two_ranks(tmp_path):
    # every rank parses the same lines: one clean error, no hang, no crash
    path = material_file(tmp_path, "density", "  density -2780.0")
    assert_clear_error(run_material(tmp_path, path, nprocs=2),
                       "material Al2024-T3: density = -2780.0 must be > 0")


# ----------------------------------------------------------------------------- units

def test_units_mismatch(tmp_path):
    result = run_changed_deck(tmp_path, "units", "units metal")
    assert_clear_error(result, str(LITERATURE), "requires si units but metal units are in use")


def test_units_mismatch_study_file(tmp_path):
    result = run_changed_deck(tmp_path, "units", "units cgs", file=STUDY)
    assert_clear_error(result, str(STUDY), "requires si units but cgs units are in use")


# ----------------------------------------------------------------------------- pair and fix

def test_pair_without_fix(tmp_path):
    result = run_changed_deck(tmp_path, "fix sph", None)
    assert_clear_error(result, "Pair style sph/impact requires fix sph/impact")


def test_fix_with_pair_style_zero(tmp_path):
    deck = replace_line(block_deck(extent=(3, 3, 3)), "pair_style", "pair_style zero 1.0e-4")
    deck = replace_line(deck, "pair_coeff", "pair_coeff * *")
    result = run_deck(deck + "run 0\n", tmp_path)
    assert_clear_error(result, "Fix sph/impact requires pair_style sph/impact")


def test_fix_without_any_pair_style(tmp_path):
    deck = replace_line(block_deck(extent=(3, 3, 3)), "pair_style", None)
    deck = replace_line(deck, "pair_coeff", None)
    result = run_deck(deck + "run 0\n", tmp_path)
    assert_clear_error(result, "Fix sph/impact requires pair_style sph/impact")


def test_two_fixes(tmp_path):
    deck = block_deck(extent=(3, 3, 3)) + "fix sph2 all sph/impact h0 1.2e-4\nrun 0\n"
    assert_clear_error(run_deck(deck, tmp_path),
                       "exactly one fix sph/impact, found 2")


def test_newton_off(tmp_path):
    result = run_changed_deck(tmp_path, "newton", "newton off")
    assert_clear_error(result, "Pair style sph/impact requires newton pair on",
                       "got newton pair off")


def test_two_dimensional_system(tmp_path):
    deck = block_deck(extent=(3, 3, 1), boundary="s s p")
    deck = deck.replace("units si\n", "units si\ndimension 2\n")
    deck = replace_line(deck, "region box", "region box block 0 3 0 3 -0.5 0.5 units lattice")
    deck = replace_line(deck, "lattice", "lattice sq 1.0e-4")
    result = run_deck(deck + "run 0\n", tmp_path)
    # a 2d system is the axisymmetric model's only: plane strain is refused, naming what is needed
    assert_clear_error(result, "Fix sph/impact in a 2d system (dimension 2) needs geometry rz",
                       "plane strain is not supported")


def test_newton_pair_off_bond_on(tmp_path):
    result = run_changed_deck(tmp_path, "newton", "newton off on")
    assert_clear_error(result, "Pair style sph/impact requires newton pair on")


# ----------------------------------------------------------------------------- pair_style values

def test_unknown_pair_style_keyword(tmp_path):
    result = run_changed_deck(tmp_path, "pair_style", "pair_style sph/impact smoothing 2")
    assert_clear_error(result, "Unknown pair_style sph/impact keyword smoothing",
                       "expected kernel, viscosity, artificial_stress, correction, temperature, melt or xsph")


def test_pair_viscosity_negative(tmp_path):
    result = run_changed_deck(tmp_path, "pair_style", "pair_style sph/impact viscosity -1 1")
    assert_clear_error(result, "Pair_style sph/impact viscosity -1 1",
                       "alpha and beta must be >= 0")


def test_pair_viscosity_missing_value(tmp_path):
    result = run_changed_deck(tmp_path, "pair_style", "pair_style sph/impact viscosity 1")
    assert_clear_error(result, "pair_style sph/impact", "viscosity needs 2 value(s)")


def test_pair_kernel_unknown(tmp_path):
    result = run_changed_deck(tmp_path, "pair_style", "pair_style sph/impact kernel foo")
    assert_clear_error(result, "Pair_style sph/impact kernel foo is unknown",
                       "expected cubic or wendland")


def test_pair_artificial_stress_out_of_range(tmp_path):
    result = run_changed_deck(tmp_path, "pair_style",
                              "pair_style sph/impact artificial_stress 2 4")
    assert_clear_error(result, "Pair_style sph/impact artificial_stress epsilon 2",
                       "must be in [0, 1]")


def test_pair_artificial_stress_exponent(tmp_path):
    result = run_changed_deck(tmp_path, "pair_style",
                              "pair_style sph/impact artificial_stress 0.3 0")
    assert_clear_error(result, "Pair_style sph/impact artificial_stress exponent 0",
                       "must be >= 1")


def test_pair_value_not_a_number(tmp_path):
    # LAMMPS' own utils::numeric message; the command is in its "Last input line"
    result = run_changed_deck(tmp_path, "pair_style", "pair_style sph/impact xsph half")
    assert_clear_error(result, "Expected floating point parameter instead of 'half'")
    assert "Last input line: pair_style sph/impact xsph half" in result.output


# ----------------------------------------------------------------------------- fix values

def test_unknown_fix_keyword(tmp_path):
    result = run_changed_deck(tmp_path, "fix sph", "fix sph all sph/impact h0 1.2e-4 hmaxx 2")
    assert_clear_error(result, "Unknown fix sph/impact keyword hmaxx",
                       "expected h0, hmin, hmax, cfl, dtmax, symmetry or geometry")


def test_fix_without_h0(tmp_path):
    result = run_changed_deck(tmp_path, "fix sph", "fix sph all sph/impact")
    assert_clear_error(result, "Fix sph/impact needs the initial smoothing length", "h0 <length>")


def test_fix_h0_zero(tmp_path):
    result = run_changed_deck(tmp_path, "fix sph", "fix sph all sph/impact h0 0")
    assert_clear_error(result, "Fix sph/impact h0 0 must be > 0")


def test_fix_h0_negative(tmp_path):
    result = run_changed_deck(tmp_path, "fix sph", "fix sph all sph/impact h0 -1.2e-4")
    assert_clear_error(result, "Fix sph/impact h0 -0.00012 must be > 0")


def test_fix_hmax_below_one(tmp_path):
    result = run_changed_deck(tmp_path, "fix sph", "fix sph all sph/impact h0 1.2e-4 hmax 0.5")
    assert_clear_error(result, "Fix sph/impact hmax 0.5 must be >= 1")


def test_fix_cfl_zero(tmp_path):
    result = run_changed_deck(tmp_path, "fix sph", "fix sph all sph/impact h0 1.2e-4 cfl 0")
    assert_clear_error(result, "Fix sph/impact cfl 0 must be in (0, 1]")


def test_fix_value_not_a_number(tmp_path):
    result = run_changed_deck(tmp_path, "fix sph", "fix sph all sph/impact h0 abc")
    assert_clear_error(result, "Expected floating point parameter instead of 'abc'")
    assert "Last input line: fix sph all sph/impact h0 abc" in result.output


def test_fix_keyword_without_value(tmp_path):
    result = run_changed_deck(tmp_path, "fix sph", "fix sph all sph/impact h0 1.2e-4 cfl")
    assert_clear_error(result, "fix sph/impact", "keyword cfl needs a value")


# (No test of an atom style without masses: every atom style of the LAMMPS build, atomic body
# charge ellipsoid hybrid line smd sphere tri, sets a per-type mass or rmass, so the plugin's check
# cannot be reached from a deck.)

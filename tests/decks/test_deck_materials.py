"""The impact deck's materials come from its material file: -var material_file, target_material
and projectile_material name the file and the records of pair_coeff, and the particle masses are
the records' density x dx^3 (the sph_material command), never a density typed in the deck. The
run record carries the file, its SHA-256 and the densities actually used; the runner names a case
of another material file in its folder and does not reuse a finished case for another file.
The sph_material command's errors name the command, the bad value and what is expected."""
# ctest: mpi
from __future__ import annotations

import hashlib
import json
import re
import shutil

import numpy as np
import pytest

from analysis.case import parse_log
from analysis.dumpio import iter_dump
from deckrun import LITERATURE, run_deck
from test_bad_input import assert_clear_error
from test_impact_deck import DECK, POTENTIALS, TINY, deck_error, lmp, runner

# a few steps of a coarse case: 0.25 mm spacing, 2 mm plate (324 plate + 28 sphere particles)
SHORT = dict(TINY, dx=0.25, time=0.01, every=5, dumpevery=5, restartevery=1000)
A = 0.25e-3                      # m, the spacing of SHORT
RHO_TARGET = 3000.0              # kg/m^3: no shipped material's density
RHO_PROJECTILE = 2900.0


def record_text(text: str, name: str) -> str:
    """The `material <name> ... end` record of a material file's text."""
    match = re.search(rf"^material {re.escape(name)}\n.*?^end\n", text, re.M | re.S)
    assert match, name
    return match.group(0)


def with_density(record: str, density: float) -> str:
    new, n = re.subn(r"^(  density\s+)\S+", rf"\g<1>{density!r}", record, count=1, flags=re.M)
    assert n == 1
    return new


def dense_file(folder, name="Al_dense.sphimpact", target=RHO_TARGET):
    """The literature file with the target record's (Al6061-T6) density changed."""
    text = LITERATURE.read_text()
    old = record_text(text, "Al6061-T6")
    path = folder / name
    path.write_text(text.replace(old, with_density(old, target)))
    return path


def first_frame(folder):
    return next(iter(iter_dump(folder / "dump.impact")))


def logged_masses(folder) -> dict[int, float]:
    """The per-type masses of the log's echoed mass commands (after substitution)."""
    return parse_log(folder / "log.lammps").masses


# ----------------------------------------------------------------------------- masses

def test_particle_masses_are_the_records_density(tmp_path):
    """A material file whose target density is 3000 kg/m^3: the plate's particles have the mass
    3000 dx^3 (and start at that density), the sphere's the unchanged 2785 dx^3, compute
    sph/ejecta's initial mass is their sum, the record names the file and the densities."""
    path = dense_file(tmp_path)
    run = tmp_path / "run"
    lmp(run, dict(SHORT, material_file=path))
    masses = logged_masses(run)
    assert masses[1] == pytest.approx(RHO_TARGET * A ** 3, rel=1e-15)
    assert masses[2] == pytest.approx(2785.0 * A ** 3, rel=1e-15)
    record = json.loads((run / "run.json").read_text())
    case = record["case"]
    assert case["material_file"] == str(path)
    assert (case["rho1_kg_m3"], case["rho2_kg_m3"]) == (RHO_TARGET, 2785.0)
    assert (case["plate_material"], case["projectile_material"]) == ("Al6061-T6", "Al2024-T3")
    # the pair's record is the same as the masses': every particle starts at its rho0
    frame = first_frame(run)
    plate = frame["type"] == 1
    np.testing.assert_allclose(frame["f_sph[1]"][plate], RHO_TARGET, rtol=1e-12)
    np.testing.assert_allclose(frame["f_sph[1]"][~plate], 2785.0, rtol=1e-12)
    n_plate, n_sphere = record["particles"]["plate"], record["particles"]["sphere"]
    assert (n_plate, n_sphere) == (324, 28)
    # compute sph/ejecta's initial mass (its log line), and c_ej[12] of the thermo rows
    info = parse_log(run / "log.lammps")
    assert (info.thermo[-1]["c_ej[12]"] == info.initial_mass).all()
    assert info.initial_mass == pytest.approx((n_plate * RHO_TARGET + n_sphere * 2785.0) * A ** 3,
                                    rel=1e-12)
    # a restart of this run is not resumed with the default file: other particle masses
    shutil.copy(run / "restart.final", tmp_path / "restart.final")
    rc, out = deck_error(tmp_path, dict(SHORT, resume="yes", restart_file="restart.final"))
    assert rc != 0 and "other particle masses" in out
    assert "2703, 2785 kg/m^3 of Al6061-T6, Al2024-T3" in out


def test_axisymmetric_ring_masses_are_the_records_density(tmp_path):
    """The r-z model's plate rings weigh 2 pi r rho0 dx^2 with the file's 3000 kg/m^3."""
    path = dense_file(tmp_path)
    run = tmp_path / "rz"
    lmp(run, dict(SHORT, symmetry="axisymmetric", material_file=path))
    frame = first_frame(run)
    plate = frame["type"] == 1
    np.testing.assert_allclose(frame["mass"][plate],
                               2 * np.pi * frame["x"][plate] * RHO_TARGET * A ** 2, rtol=1e-12)
    record = json.loads((run / "run.json").read_text())
    assert record["case"]["rho1_kg_m3"] == RHO_TARGET


def test_another_projectile_material_from_the_file(tmp_path):
    """A renamed copy of the 2024 record (density 2900 kg/m^3) added to the file and named by
    -var projectile_material: the pair uses it, the sphere's masses are its density's."""
    text = LITERATURE.read_text()
    copy = with_density(record_text(text, "Al2024-T3"), RHO_PROJECTILE).replace(
        "material Al2024-T3", "material Al2024-T3-dense", 1)
    path = tmp_path / "Al_more.sphimpact"
    path.write_text(text + "\n" + copy)
    run = tmp_path / "run"
    out = lmp(run, dict(SHORT, material_file=path, projectile_material="Al2024-T3-dense"))
    assert f"pair_coeff      * * {path} Al6061-T6 Al2024-T3-dense" in (run / "log.lammps").read_text()
    assert logged_masses(run)[2] == pytest.approx(RHO_PROJECTILE * A ** 3, rel=1e-15)
    frame = first_frame(run)
    np.testing.assert_allclose(frame["f_sph[1]"][frame["type"] == 2], RHO_PROJECTILE, rtol=1e-12)
    case = json.loads((run / "run.json").read_text())["case"]
    assert case["projectile_material"] == "Al2024-T3-dense" and case["rho2_kg_m3"] == RHO_PROJECTILE
    assert "impact: reached t = " in out


# ----------------------------------------------------------------------------- errors

@pytest.mark.parametrize("variables, expected", [
    (dict(target_material="Al7075-T6"),
     ["Sph_material: material Al7075-T6 is not in file", "(it has: Al6061-T6 Al2024-T3)"]),
    (dict(material_file="/no/such/Al_x.sphimpact"),
     ["Sph_material: cannot open sph/impact material file /no/such/Al_x.sphimpact: no such file"]),
    (dict(materials="nonesuch"), ["Al_nonesuch.sphimpact: no such file"]),
    (dict(rho1=3000), ["Sph_material: variable rho1 is already defined, not as an internal-style "
                       "variable", "from the material file"]),
])
def test_bad_materials_of_the_deck(tmp_path, variables, expected):
    rc, out = deck_error(tmp_path, dict(SHORT, check="yes", **variables))
    assert rc != 0 and "Unrecognized" not in out
    errors = "\n".join(l for l in out.splitlines() if "ERROR" in l)
    for text in expected:
        assert text in errors, out[-2000:]


def command_deck(line: str) -> str:
    return f"units si\n{line}\nprint \"rho = ${{rho}}\"\n"


def test_command_sets_the_records_property(tmp_path):
    result = run_deck(command_deck(f"sph_material rho {LITERATURE} Al2024-T3 density")
                      + f"sph_material tm {LITERATURE} Al2024-T3 melt_temperature\n"
                      + "print \"tm = ${tm}\"\n", tmp_path)
    assert result.returncode == 0, result.output[-2000:]
    # Steinberg's 2024 rho0 and the solidus of the literature record
    assert "rho = 2785\n" in result.output and "tm = 775\n" in result.output
    assert f"sph_material: rho = 2785 kg/m^3, the density of Al2024-T3 in {LITERATURE}" in result.output


@pytest.mark.parametrize("line, expected", [
    (f"sph_material rho {LITERATURE} Al7075-T6 density",
     ["Sph_material: material Al7075-T6 is not in file", "Al6061-T6 Al2024-T3"]),
    ("sph_material rho {missing} Al2024-T3 density",
     ["Sph_material: cannot open sph/impact material file", "no such file"]),
    ("sph_material rho {directory} Al2024-T3 density", ["Sph_material:", "it is a directory"]),
    ("sph_material rho {bad} Al2024-T3 density",
     ["Sph_material: sph/impact material file", "density = -2785.0 must be > 0 (kg/m^3)"]),
    (f"sph_material rho {LITERATURE} Al2024-T3",
     ["Sph_material: expected 4 arguments (<variable> <material file> <material> <property>), "
      "got 3"]),
    (f"sph_material rho {LITERATURE} Al2024-T3 density extra",
     ["Sph_material: expected 4 arguments", "got 5"]),
    (f"sph_material rho {LITERATURE} Al2024-T3 rho0",
     ["Sph_material: unknown property rho0 (expected one of density, shear_modulus, "
      "specific_heat, room_temperature, melt_temperature)"]),
    (f"sph_material rho-1 {LITERATURE} Al2024-T3 density",
     ["Sph_material: variable name 'rho-1' must have only letters, numbers or underscores"]),
])
def test_command_errors(tmp_path, line, expected):
    bad = tmp_path / "bad.sphimpact"
    text = LITERATURE.read_text()
    old = record_text(text, "Al2024-T3")
    bad.write_text(text.replace(old, with_density(old, -2785.0)))
    (tmp_path / "dir.sphimpact").mkdir()
    line = line.format(missing=tmp_path / "missing.sphimpact", directory=tmp_path / "dir.sphimpact",
                       bad=bad)
    assert_clear_error(run_deck(command_deck(line), tmp_path / "run"), *expected)


def test_command_error_two_ranks(tmp_path):
    # rank 0 reads the file: a missing one still stops both ranks with the message
    missing = tmp_path / "missing.sphimpact"
    result = run_deck(command_deck(f"sph_material rho {missing} Al2024-T3 density"), tmp_path,
                      nprocs=2)
    assert_clear_error(result, "Sph_material: cannot open sph/impact material file", str(missing))


# ----------------------------------------------------------------------------- the runner

def test_runner_records_the_file_used_and_does_not_reuse_a_case_of_another(tmp_path):
    """--var material_file=...: the case runs in a folder named after the file, its record has
    the file and its SHA-256; the same file changed, or the case's folder asked for with the
    default file, is refused, not reused; a copy of the default file is the default case."""
    path = dense_file(tmp_path)
    out = tmp_path / "runs"
    common = ("--out", out, "--speeds", 5, "--thicknesses", 1, "--var", "dx=0.25",
              "--var", "side=2", "--time", 0.01, "--every", 5)
    rc, text = runner(*common, "--var", f"material_file={path}", timeout=300)
    assert rc == 0, text
    folder = out / "quick" / "v5_t1_dx0.25_side2_material_fileAl-dense"
    record = json.loads((folder / "run.json").read_text())
    assert record["state"] == "done"
    assert record["case"]["material_file"] == str(path)
    assert record["case"]["material_sha256"] == hashlib.sha256(path.read_bytes()).hexdigest()
    assert record["case"]["rho1_kg_m3"] == RHO_TARGET
    rc, text = runner("--dry-run", *common, "--var", f"material_file={path}")
    assert rc == 0 and "skipped (done" in text, text
    # the default file: another folder, to be run
    default = out / "quick" / "v5_t1_dx0.25_side2"
    rc, text = runner("--dry-run", *common)
    assert rc == 0 and "would run" in text and f"-> {default}\n" in text
    # a copy of the default file under another name is the default case
    copy = tmp_path / "copy.sphimpact"
    shutil.copy(POTENTIALS / "Al_literature.sphimpact", copy)
    rc, text = runner("--dry-run", *common, "--var", f"material_file={copy}")
    assert "would run" in text and f"-> {default}\n" in text
    # the file changed since: same folder name, other content -> refused, naming the SHA-256s
    dense_file(tmp_path, target=3100.0)
    rc, text = runner("--dry-run", *common, "--var", f"material_file={path}")
    assert rc == 1 and "refused" in text and "holds a done run of another case" in text, text
    assert f"material file {path} of SHA-256" in text
    # the finished case moved into the default case's folder: refused for the default file
    folder.rename(default)
    rc, text = runner("--dry-run", *common)
    assert rc == 1 and "refused" in text and "of SHA-256" in text, text
    # the densities are not settings: the deck takes them from the file
    rc, text = runner("--dry-run", *common, "--var", "rho1=3000")
    assert rc != 0 and "--var rho1=...: the deck takes the densities from the material file" in text


def test_plugin_registers_the_command(tmp_path):
    result = run_deck("plugin list\n", tmp_path)
    assert result.returncode == 0 and "command style plugin sph_material" in result.output, \
        result.output[-2000:]

"""The reference densities of a case come from its run record (the deck takes them from the
material file's records), never from a density typed into the analysis: particle masses, the
read-out rule's mass floor, the answers without a record (the material file of the reference
geometry) and the axisymmetric plate's ring masses. Synthetic dumps, no LAMMPS run."""
import warnings
from pathlib import Path

import numpy as np
import pytest

import analysis
from analysis.case import AnalysisError, load_case
from analysis.material_file import MaterialFileError, material_density, read_densities
from analysis.readout import MASS_FLOOR_PARTICLES, readout
from analysis.record import legacy_density, record_densities
from analysis.uncertainty import _time_floor
from synth_dumps import (DX, RHO, RZ_COLUMNS, crater_plate, first_frame, join, particles,
                         rz_bowl_frames, write_dump, write_run_record, write_rz_case)

REPO = Path(analysis.__file__).resolve().parents[1]
# densities other than any shipped material's: a wrong default cannot pass for them
DENSE = {1: 3000.0, 2: 2500.0}


def _frames(times_us=(3.0, 3.5, 4.0)):
    front = particles(np.arange(8) * DX, np.zeros(8), np.full(8, 2e-3), cls=1, v=(0, 0, 900.0))
    last = join(crater_plate(1.27e-3), front)
    return [(0, 0.0, first_frame())] + [(100 * (k + 1), t * 1e-6, last)
                                         for k, t in enumerate(times_us)]


def test_masses_come_from_the_run_record(tmp_path):
    folder = tmp_path / "v5_t1"
    folder.mkdir()
    write_dump(folder / "dump.impact", _frames())
    write_run_record(folder, rho1_kg_m3=DENSE[1], rho2_kg_m3=DENSE[2])
    case = load_case(folder)
    g = case.geometry
    assert g.masses[1] == pytest.approx(3000.0 * DX ** 3, rel=1e-12)
    assert g.masses[2] == pytest.approx(2500.0 * DX ** 3, rel=1e-12)
    assert g.densities == {1: 3000.0, 2: 2500.0}
    assert "run.json (rho1_kg_m3)" in g.sources["mass 1"]
    # the option wins over the record
    assert load_case(folder, densities={1: 2000.0}).geometry.masses[1] == pytest.approx(
        2000.0 * DX ** 3, rel=1e-12)


def test_a_bare_dump_without_masses_is_an_error_that_asks_for_the_density(tmp_path):
    dump = write_dump(tmp_path / "dump.bare", _frames())
    with pytest.raises(AnalysisError, match=r"give --mass 1=KG or --density 1=KG_M3"):
        load_case(dump)


def test_readout_mass_floor_is_four_plate_particles_of_the_records_density(tmp_path):
    folder = tmp_path / "v5_t1"
    folder.mkdir()
    write_dump(folder / "dump.impact", _frames())
    write_run_record(folder, rho1_kg_m3=DENSE[1], rho2_kg_m3=DENSE[2])
    rear = readout(folder, window=0.25).quantities["rear_ejecta_mass_mg"]
    # no rear ejecta: the allowed change is the floor, 4 x 3000 kg/m^3 x dx^3 (mg)
    assert rear.values[-1] == 0.0
    assert rear.tolerance == pytest.approx(MASS_FLOOR_PARTICLES * 3000.0 * DX ** 3 * 1e6,
                                           rel=1e-12)


def test_rz_plate_density_from_its_ring_masses_or_its_record(tmp_path):
    first, last = rz_bowl_frames(10.5 * DX)
    write_rz_case(tmp_path / "rz", first, last, surfaces=(-10 * DX, -DX))
    assert load_case(tmp_path / "rz").geometry.densities[1] == pytest.approx(RHO[1], rel=1e-12)
    write_run_record(tmp_path / "rz", symmetry="axisymmetric", rho1_kg_m3=DENSE[1])
    assert load_case(tmp_path / "rz").geometry.densities[1] == DENSE[1]


def test_answers_without_a_record_take_the_reference_materials_file(tmp_path):
    with pytest.warns(UserWarning, match="without a run record"):
        # Steinberg's rho0 of 6061-T6 and 2024 (the literature file's sources)
        assert legacy_density(1) == 2703.0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        assert legacy_density(2) == 2785.0
    floor = _time_floor("rear_ejecta_mass_mg", {"dx_mm": 0.1, "run_record": {
        "case": {"rho1_kg_m3": 3000.0}}})
    assert floor == pytest.approx(MASS_FLOOR_PARTICLES * 3000.0 * DX ** 3 * 1e6, rel=1e-12)
    assert record_densities({"case": {"rho1_kg_m3": 3000.0, "rho2_kg_m3": "x"}}) == {1: 3000.0}
    assert record_densities(None) == {}


def test_material_file_reader(tmp_path):
    assert read_densities(f"{REPO}/potentials/Al_study.sphimpact") == {"Al6061-T6": 2700.0,
                                                                       "Al2024-T3": 2780.0}
    path = tmp_path / "m.sphimpact"
    path.write_text("# UNITS: si\nmaterial A   # the plate\n  density 3.0e3  # kg/m^3\nend\n"
                    "material B\n  density -1\nend\n")
    with pytest.raises(MaterialFileError, match=r"line 6: density '-1' of B is not a number > 0"):
        read_densities(path)
    path.write_text("material A\n  density 3.0e3\nend\n")
    assert material_density(path, "A") == 3000.0
    with pytest.raises(MaterialFileError, match=r"no record C \(it has: A\)"):
        material_density(path, "C")
    with pytest.raises(MaterialFileError, match="cannot be read"):
        read_densities(tmp_path / "missing.sphimpact")

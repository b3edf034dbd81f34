"""scripts/compare_runs.py on hand-made case folders: what it calls the same, different or partial."""
import json
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
SCRIPT = REPO / "scripts" / "compare_runs.py"

LOG = """LAMMPS (4 Jul 2026)
   Step          Time            Dt          Atoms         CPU       total_energy front_ejecta_mass
         0   0              1.29e-09       100   0   0.5   0
       100   1.39e-07       1.70e-09       100   {cpu}   0.5   {front}
Loop time of 11.5735 on 1 procs for 100 steps with 100 atoms
"""


def make_case(folder: Path, *, front=1.5e-6, crater=2.5, perforated=True, cpu=1.25,
              dump=b"ITEM: TIMESTEP\n100\n", plugin="0.1.0") -> Path:
    (folder / "analysis").mkdir(parents=True)
    answers = {"case": folder.name, "crater_diameter_mm": crater, "perforated": perforated,
               "front_ejecta_mass_mg": front * 1e6,
               "run_record": {"case": {"speed_km_s": 3}, "software": {"plugin_version": plugin}}}
    (folder / "analysis" / "answers.json").write_text(json.dumps(answers))
    (folder / "log.lammps").write_text(LOG.format(cpu=cpu, front=front))
    (folder / "dump.impact").write_bytes(dump)
    return folder


def compare(a: Path, b: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(SCRIPT), str(a), str(b)], capture_output=True,
                          text=True)


def test_runs_that_differ_only_in_wall_time_and_build_are_the_same(tmp_path):
    make_case(tmp_path / "a" / "v3_t1", cpu=1.25, plugin="0.1.0 (built at 46ca4c0)")
    make_case(tmp_path / "b" / "v3_t1", cpu=9.75, plugin="0.1.0")
    done = compare(tmp_path / "a", tmp_path / "b")
    assert done.returncode == 0, done.stdout + done.stderr
    assert "dump files identical to the byte: 1, different: 0" in done.stdout
    assert "non-numeric answers that differ: 0" in done.stdout


def test_a_changed_answer_thermo_value_dump_or_verdict_is_reported(tmp_path):
    make_case(tmp_path / "a" / "v3_t1")
    make_case(tmp_path / "b" / "v3_t1", crater=2.0, front=1.2e-6, perforated=False,
              dump=b"ITEM: TIMESTEP\n101\n")
    done = compare(tmp_path / "a", tmp_path / "b")
    assert done.returncode == 1, done.stdout + done.stderr
    # |2.5 - 2.0| / 2.5 and |1.5 - 1.2| / 1.5, worked by hand
    assert "crater_diameter_mm                            0.2 (v3_t1)" in done.stdout
    assert "front_ejecta_mass_mg                          0.2 (v3_t1)" in done.stdout
    assert "(CPU column left out): 0.2" in done.stdout
    assert "v3_t1 perforated: True against False" in done.stdout
    assert "dump files identical to the byte: 0, different: 1" in done.stdout


def test_a_case_missing_on_one_side_is_not_taken_for_the_same(tmp_path):
    make_case(tmp_path / "a" / "v3_t1")
    make_case(tmp_path / "a" / "v5_t2")
    make_case(tmp_path / "b" / "v3_t1")
    done = compare(tmp_path / "a", tmp_path / "b")
    assert done.returncode == 2
    assert "v5_t2: only in" in done.stderr

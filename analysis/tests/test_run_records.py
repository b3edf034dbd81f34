"""scripts/run_matrix.py decides from the deck's run record (run.json) which case a folder holds:
a finished case is not reused for one asked with other settings, a folder whose record differs
from the case asked for is refused with the difference named, and a partial run rebuilds the
summary rows of the other cases from their own records. Synthetic folders, no LAMMPS run."""
import csv
import importlib.util
import re
import sys
from pathlib import Path

import pytest

import analysis
from synth_dumps import RECORD_CASE, RECORD_PHYSICS, write_run_record

REPO = Path(analysis.__file__).resolve().parents[1]
DECK = REPO / "examples" / "impact" / "in.impact"
spec = importlib.util.spec_from_file_location("run_matrix", REPO / "scripts" / "run_matrix.py")
run_matrix = importlib.util.module_from_spec(spec)
sys.modules["run_matrix"] = run_matrix          # its dataclasses look themselves up there
spec.loader.exec_module(run_matrix)


def runner(capsys, *args):
    rc = run_matrix.main([str(a) for a in args])
    return rc, capsys.readouterr().out


def case_lines(text: str) -> dict:
    """The runner's per-case lines by case name."""
    return {re.search(r"\] (\S+)", l).group(1): l for l in text.splitlines() if l.startswith("[")}


def legacy_done(folder: Path, speed, thickness, dx=0.125, side=8, edges="held"):
    """A finished case of the time before run.json: impact.done and restart.final only."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "impact.done").write_text(
        f"step 400 time_us 4.0001 target_us 4 particles 34056 speed_km_s {speed:g} thickness_mm "
        f"{thickness:g} dx_mm {dx:g} side_mm {side:g} materials literature symmetry none "
        f"edges {edges}\n")
    (folder / "restart.final").write_bytes(b"")


def test_finished_case_asked_with_another_diameter_is_not_reused(tmp_path, capsys):
    out = tmp_path / "runs"
    write_run_record(out / "quick" / "v3_t1", speed_km_s=3.0)
    rc, text = runner(capsys, "--dry-run", "--out", out, "--speeds", 3, "--thicknesses", 1)
    assert rc == 0 and "skipped (done" in case_lines(text)["v3_t1"]
    rc, text = runner(capsys, "--dry-run", "--out", out, "--speeds", 3, "--thicknesses", 1,
                      "--var", "diameter=2")
    assert rc == 0, text
    line = case_lines(text)["v3_t1_diameter2"]
    assert "would run" in line and str(out / "quick" / "v3_t1_diameter2") in line
    # an old folder (impact.done only, which records no diameter) is not taken for it either,
    # nor for its own case: it was made with the physics of its time (instant failure by default)
    legacy_done(out / "quick" / "v7_t1", 7, 1)
    rc, text = runner(capsys, "--dry-run", "--out", out, "--speeds", 7, "--thicknesses", 1,
                      "--var", "diameter=2")
    assert "would run" in case_lines(text)["v7_t1_diameter2"]
    rc, text = runner(capsys, "--dry-run", "--out", out, "--speeds", 7, "--thicknesses", 1)
    line = case_lines(text)["v7_t1"]
    assert rc != 0 and "refused" in line and "made before the run record" in line, text


def test_old_folder_of_a_spacing_study_is_not_reused(tmp_path, capsys):
    # before the suffixes, --var dx=0.08 ran in v3_t1; its impact.done records the dx, but not
    # the physics: the case runs anew in its own folder
    out = tmp_path / "runs_dx0.08"
    legacy_done(out / "quick" / "v3_t1", 3, 1, dx=0.08)
    rc, text = runner(capsys, "--dry-run", "--out", out, "--speeds", 3, "--thicknesses", 1,
                      "--var", "dx=0.08")
    assert rc == 0 and "would run" in case_lines(text)["v3_t1_dx0.08"], text


@pytest.mark.parametrize("record, asked, why", [
    # a deck run by hand in the default case's folder with -var diameter 2
    (dict(diameter_mm=2.0), [], "diameter_mm 2 instead of 1"),
    (dict(edges="free", softening="off"), ["--var", "edges=free"], "softening off instead of crack_band"),
    (dict(symmetry="quarter", xshift=0.5, yshift=0.5, zshift=-0.5), [],
     "symmetry quarter instead of none"),
    (dict(material_sha256="0" * 64), [], "material file /repo/potentials/Al_literature.sphimpact "
                                         "of SHA-256 000000000000... instead of"),
    # a record of the deck before compute sph/ejecta's slab_speed and lodged_speed: the sign rule
    (dict(slab_speed_m_s=None, lodged_speed_m_s=None), [],
     "lodged_speed_m_s 0 (not in the record: a run of the deck before it set it) instead of 100"),
    # a record of the deck with slab_speed 1 (lodged debris by its position)
    (dict(slab_speed_m_s=1.0, lodged_speed_m_s=None), [], "slab_speed_m_s 1 instead of 0"),
    (dict(lodged_speed_m_s=50.0), [], "lodged_speed_m_s 50 instead of 100"),
])
def test_folder_whose_record_differs_is_refused(tmp_path, capsys, record, asked, why):
    out = tmp_path / "runs"
    name = "v5_t1" if not asked else "v5_t1_edgesfree"
    write_run_record(out / "quick" / name, **record)
    rc, text = runner(capsys, "--dry-run", "--out", out, "--speeds", 5, "--thicknesses", 1, *asked)
    assert rc == 1, text
    line = case_lines(text)[name]
    assert "refused" in line and "holds a done run of another case" in line and why in line


def test_stopped_run_of_other_settings_is_not_resumed(tmp_path, capsys):
    folder = tmp_path / "runs" / "quick" / "v5_t1"
    write_run_record(folder, state="started", spall="off")
    (folder / "restart.1000").write_bytes(b"")
    rc, text = runner(capsys, "--dry-run", "--out", tmp_path / "runs", "--speeds", 5,
                      "--thicknesses", 1)
    assert rc == 1 and "would resume" not in text
    assert "holds a run of another case (spall off instead of material)" in case_lines(text)["v5_t1"]
    # the same stopped run asked for with its own settings resumes (from its own folder)
    rc, text = runner(capsys, "--dry-run", "--out", tmp_path / "runs", "--speeds", 5,
                      "--thicknesses", 1, "--var", "spall=off")
    assert "would run" in case_lines(text)["v5_t1_spalloff"]


def test_partial_run_keeps_the_other_cases_settings_in_the_summary(tmp_path, capsys):
    """A run of v5_t1 alone rebuilds the rows of the other cases of the folder from their own
    records: their edges, symmetry and diameter, judged done at their own target time."""
    root = tmp_path / "runs" / "quick"
    write_run_record(root / "v5_t1")                                   # selected: done, skipped
    write_run_record(root / "v3_t1", speed_km_s=3.0, time_us=6.0)
    write_run_record(root / "v3_t1_edgesfree", speed_km_s=3.0, edges="free")
    write_run_record(root / "v3_t1_diameter2", speed_km_s=3.0, diameter_mm=2.0)
    # a quarter model run by hand into this folder: its own symmetry, not the folder's
    write_run_record(root / "v7_t2", speed_km_s=7.0, thickness_mm=2.0, symmetry="quarter",
                     xshift=0.5, yshift=0.5, zshift=-0.5)
    legacy_done(root / "v10_t1", 10, 1, edges="free")                 # older than run.json
    rc, text = runner(capsys, "--out", tmp_path / "runs", "--speeds", 5, "--thicknesses", 1)
    assert rc == 0, text
    rows = {r["case"]: r for r in csv.DictReader((root / "summary.csv").open())}
    assert set(rows) == {"v5_t1", "v3_t1", "v3_t1_edgesfree", "v3_t1_diameter2", "v7_t2", "v10_t1"}
    assert all(r["status"] == "done" for c, r in rows.items() if c != "v10_t1"), rows
    # the old folder keeps its row, with its own edges, but is not called done: its physics is
    # not known (made before the run record)
    assert rows["v10_t1"]["status"] != "done"
    assert rows["v3_t1_edgesfree"]["edges"] == "free" and rows["v10_t1"]["edges"] == "free"
    assert rows["v3_t1"]["edges"] == "held" and rows["v3_t1"]["sim_time_us"] == "6.0001"
    assert rows["v3_t1_diameter2"]["diameter_mm"] == "2"
    assert rows["v7_t2"]["symmetry"] == "quarter" and rows["v5_t1"]["symmetry"] == "none"


def test_runner_variables_are_refused_in_var(capsys):
    with pytest.raises(SystemExit):
        run_matrix.parse_args(["--var", "time=3"])
    assert "--var time=...: use --time" in capsys.readouterr().err


def deck_defaults() -> dict:
    """variable -> default of the deck's top-level `variable NAME index VALUE` lines."""
    return dict(re.findall(r"^variable\s+(\w+)\s+index\s+(\S+)", DECK.read_text(), re.M))


def test_runner_settings_are_the_decks_and_its_record_has_them_all():
    defaults = deck_defaults()
    for key, var, default in run_matrix.SETTINGS:
        if default is not None:
            assert run_matrix.setting_value(key, defaults[var]) == default, var
    # the record block of the deck writes every setting the runner compares
    record = DECK.read_text().split("label           record", 1)[1].split("jump", 1)[0]
    for key in [k for k, _, _ in run_matrix.SETTINGS] + ["material_sha256", "target_time_us"]:
        assert f'"{key}":' in record, key
    # and the synthetic records of the tests have the deck's fields
    assert {k for k, _, _ in run_matrix.SETTINGS} <= set(RECORD_CASE) | set(RECORD_PHYSICS)
    # the settings the deck fixes: its compute line's value, which its record writes
    compute = re.findall(r"^compute\s+ej\s+all\s+sph/ejecta\s.*$", DECK.read_text(), re.M)
    assert len(compute) == 1, compute
    for key, value, _ in run_matrix.DECK_FIXED:
        keyword = key.rsplit("_m_s", 1)[0]
        given = re.search(rf"\b{keyword}\s+(\S+)", compute[0])
        # a keyword the line does not give has the compute's default, 0
        assert (float(given.group(1)) if given else 0.0) == value, key
        assert float(re.search(rf'"{key}":\s*([^,\s]+)', record).group(1)) == value, key
        assert RECORD_PHYSICS[key] == value, key


def test_an_extension_asks_for_a_time_the_deck_can_reach():
    """The read-out rule's next time is the one the deck is given (6 digits): v3_t1 reached
    9.00162 us, x 1.5 = 13.50243 us, and the deck given 13.5024 stopped at 13.5024211 us, short of
    the unrounded target, so the runner called the finished extension a failure."""
    target = run_matrix.next_target(9.0013, 9.00162, 1.5, 30.0)
    assert target == float(run_matrix.fmt(target)) == 13.5024
    assert run_matrix.next_target(20.25, 20.3, 1.5, 30.0) == 30.0

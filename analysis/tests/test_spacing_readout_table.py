"""scripts/spacing_readout_table.py: each case's two spacings at their own read-out times."""
import importlib.util
import json
from pathlib import Path

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "spacing_readout_table.py"
spec = importlib.util.spec_from_file_location("spacing_readout_table", SCRIPT)
spacing_readout_table = importlib.util.module_from_spec(spec)
spec.loader.exec_module(spacing_readout_table)


def keep(folder: Path, answers_at: dict, readout: dict | None) -> None:
    folder.mkdir(parents=True)
    for t, answers in answers_at.items():
        (folder / f"t{t:g}us.json").write_text(json.dumps({"time_us": t, **answers}))
    if readout is not None:
        (folder / "readout.json").write_text(json.dumps(readout))


def test_the_last_time_of_each_spacing_with_its_verdict(tmp_path):
    coarse, fine = tmp_path / "coarse", tmp_path / "fine"
    keep(coarse / "v3_t1", {4: {"crater_diameter_mm": 9.0}, 9: {"crater_diameter_mm": 2.0,
                                                                 "perforated": True}},
         {"converged": True})
    keep(fine / "v3_t1_dx0.025", {4: {"crater_diameter_mm": 2.5, "perforated": True}},
         {"converged": False})
    keep(coarse / "v5_t2", {30: {"crater_diameter_mm": 4.0}}, {"converged": False})
    keep(fine / "v5_t2_dx0.025", {9: {"crater_diameter_mm": 5.0}}, None)
    keep(coarse / "v1_t1", {4: {"crater_diameter_mm": 1.0}}, {"converged": True})   # no fine run
    lines = spacing_readout_table.table(coarse, fine, "_dx0.025", cap=30.0)
    assert len(lines) == 4                      # head, rule, v3_t1, v5_t2 (v1_t1 left out)
    v3, v5 = lines[2], lines[3]
    assert v3.startswith("| v3_t1 | 9 (conv.) -> 4 (stopped) | yes/yes | 2 -> 2.5 (+25 %) |")
    assert v5.startswith("| v5_t2 | 30 (cap) -> 9 (not judged) | no/no | 4 -> 5 (+25 %) |")


def test_a_case_folder_without_answers_is_an_error(tmp_path):
    coarse, fine = tmp_path / "coarse", tmp_path / "fine"
    keep(coarse / "v3_t1", {4: {}}, None)
    (fine / "v3_t1_dx0.025").mkdir(parents=True)
    assert spacing_readout_table.main([str(coarse), str(fine)]) == 2

"""analysis/answers.py is the one list of the answers: every table, study and script reports the
answers of its group, under the registry's names, and nothing else spells out an answer's label."""
import ast
import json
import sys
from pathlib import Path

import pytest

from analysis import answers as registry
from analysis.answers import ANSWERS, MATRIX, READOUT, STUDY, SUMMARY, answer
from analysis.cli import main

REPO = Path(__file__).resolve().parents[2]


def _titles() -> set[str]:
    return {a.title(width) for a in ANSWERS.values() for width in ("label", "row", "column")
            if a.unit}


def _sources():
    files = [p for p in sorted((REPO / "analysis").glob("*.py")) if p.name != "answers.py"]
    files += sorted((REPO / "analysis" / "references").glob("*.py"))
    return files + sorted((REPO / "scripts").glob("*.py"))


def test_no_other_module_spells_out_an_answers_label():
    """An answer's label with its unit ('front ejecta (mg)') is written only in analysis/answers.py:
    the other modules and scripts take it from there."""
    titles = _titles()
    found = []
    for path in _sources():
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Constant) and isinstance(node.value, str) and node.value in titles:
                found.append(f"{path.relative_to(REPO)}:{node.lineno}: {node.value!r}")
    assert not found, "labels of answers outside analysis/answers.py:\n" + "\n".join(found)


def test_demo_prints_from_the_registry():
    demo = (REPO / "scripts" / "demo.sh").read_text()
    assert "-m analysis answers" in demo
    assert not [key for key in ANSWERS if key in demo]


def test_groups_name_registered_answers_once():
    for name in ("SUMMARY", "STUDY", "READOUT", "TIME_STUDY", "RZ_VS_3D", "MATRIX"):
        group = getattr(registry, name)
        assert len(set(group)) == len(group) and set(group) <= set(ANSWERS), name
    with pytest.raises(KeyError):
        answer("crater_diameter_m")


def test_the_modules_report_exactly_their_groups(tmp_path):
    from analysis import matrix, readout, resolution, uncertainty
    # readout judges READOUT, the matrix table has MATRIX's answer columns in its order
    assert tuple(readout.QUANTITIES) == READOUT
    assert matrix.TABLE_COLUMNS == ["case", "speed_km_s", "thickness_mm", *MATRIX, "error"]
    # resolution and uncertainty: STUDY, under the registry's row and column titles
    study = tmp_path / "resolution" / "v3_t1"
    study.mkdir(parents=True)
    for dx in (0.125, 0.1, 0.083333):
        (study / f"dx{dx:g}.json").write_text(json.dumps(
            {"case": "v3_t1", "dx_mm": dx, "thickness_mm": 1.0, "perforated": True,
             **{key: 1.0 + dx for key in STUDY}}))
    result = resolution.resolution(sorted(study.glob("*.json")))
    assert tuple(result["quantities"]) == STUDY
    rows = [line.split("|")[1].strip() for line in resolution.markdown(result).splitlines()[2:]]
    assert rows == [answer(k).title("row") for k in STUDY]
    case = tmp_path / "v3_t1.json"
    case.write_text((study / "dx0.125.json").read_text())
    result = uncertainty.uncertainty([case], tmp_path / "resolution")
    assert tuple(result["cases"]["v3_t1"]["answers"]) == STUDY
    head = uncertainty.markdown(result).splitlines()[0]
    assert [c.strip() for c in head.strip("|").split("|")][2:] == [answer(k).title("column")
                                                                  for k in STUDY]


def test_the_scripts_tables_use_the_registry():
    sys.path.insert(0, str(REPO / "scripts"))
    try:
        import compare_rz_3d
        import time_study_table
    finally:
        sys.path.remove(str(REPO / "scripts"))
    assert [k for k, _, _ in compare_rz_3d.ANSWERS] == list(registry.RZ_VS_3D)
    assert [t for _, t, _ in compare_rz_3d.ANSWERS] == [answer(k).title("row")
                                                        for k in registry.RZ_VS_3D]
    assert time_study_table.COLUMNS == [(k, answer(k).title("column"))
                                        for k in registry.TIME_STUDY]


def test_answers_command_prints_the_summary_as_the_readme_quotes_it(tmp_path, capsys):
    values = {"case": "v3_t1", "impact_speed_km_s": 3.0, "thickness_mm": 1.0, "time_us": 4.0,
              "crater_diameter_mm": 3.1327, "perforated": True, "hole_diameter_mm": 1.98,
              "front_ejecta_mass_mg": 3.7, "rear_ejecta_mass_mg": 10.17,
              "front_wp_largest_scar_mm": 0.8131, "rear_wp_largest_scar_mm": None,
              "rear_leading_edge_velocity_km_s": 1.25, "rear_mean_axial_velocity_km_s": 0.52}
    (tmp_path / "v3_t1" / "analysis").mkdir(parents=True)
    (tmp_path / "v3_t1" / "analysis" / "answers.json").write_text(json.dumps(values))
    assert main(["answers", str(tmp_path / "v3_t1")]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == len(SUMMARY)
    assert lines[0] == "  impact speed (km/s)                     3"
    assert "  perforated                              yes" in lines
    assert "  front crater diameter (mm)              3.13" in lines
    assert "  largest front witness-plate scar (mm)   0.813" in lines
    assert "  largest rear witness-plate scar (mm)    -" in lines
    assert lines[-1] == "  rear debris mean axial velocity (km/s)  0.52"


def test_answers_command_says_needs_3d_for_what_the_axisymmetric_model_cannot_give(tmp_path,
                                                                                    capsys):
    """An axisymmetric case's scars are null in answers.json with a reason under needs_3d: the
    summary says "needs 3D", not "-" (which reads as "none reached the plate")."""
    reason = "the ejecta of the axisymmetric model are rings: the scars need the 3D model"
    values = {"case": "v5_t2", "impact_speed_km_s": 5.0, "thickness_mm": 2.0, "time_us": 10.0,
              "front_wp_largest_scar_mm": None, "rear_wp_largest_scar_mm": None,
              "needs_3d": {"front_wp_largest_scar_mm": reason, "rear_wp_largest_scar_mm": reason}}
    (tmp_path / "v5_t2" / "analysis").mkdir(parents=True)
    (tmp_path / "v5_t2" / "analysis" / "answers.json").write_text(json.dumps(values))
    assert main(["answers", str(tmp_path / "v5_t2")]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert "  largest front witness-plate scar (mm)   needs 3D (axisymmetric model)" in lines
    assert "  largest rear witness-plate scar (mm)    needs 3D (axisymmetric model)" in lines
    assert "  rear debris leading edge (km/s)         -" in lines

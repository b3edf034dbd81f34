"""Tests of analysis/uncertainty.py on machined studies: a resolution study of two cases whose
answers follow f = f0 + k dx exactly (so the estimate and each preset bias are known), a plate-size
study with a known edge bias, and the regression's tolerances."""
import json
import math

import pytest

from analysis.case import AnalysisError
from analysis.cli import main
from analysis.uncertainty import uncertainty

DX = [0.125, 0.1, 0.083333]
# case -> (thickness, {answer: (limit f0, slope k)}): every answer linear in dx
STUDIED = {
    "v3_t1": (1.0, {"crater_diameter_mm": (3.0, 4.0), "front_ejecta_mass_mg": (2.0, 16.0)}),
    "v7_t1": (1.0, {"crater_diameter_mm": (5.0, -4.0), "front_ejecta_mass_mg": (7.0, 8.0),
                    "hole_diameter_mm": (4.0, -2.0)}),
}


def answers(case, thickness, dx, values, perforated=True):
    a = {"case": case, "thickness_mm": thickness, "dx_mm": dx, "perforated": perforated}
    a.update(values)
    return a


def transferred_ends(q, f0, k):
    """The two ends a studied case with the law f = f0 + k dx transfers to a preset value q: its
    first-order extrapolation recovers f0 with the uncertainty |k| dx_finest, its preset value is
    f0 + k 0.125, so its converged value lies in q (f0 -+ |k| dx_finest) / (f0 + k 0.125)."""
    u, preset = abs(k) * DX[-1], f0 + k * 0.125
    return q * max(f0 - u, 0.0) / preset, q * (f0 + u) / preset


def interval(*ends):
    """(middle, half-width) of the smallest interval holding all ends."""
    return (max(ends) + min(ends)) / 2, (max(ends) - min(ends)) / 2


@pytest.fixture
def studies(tmp_path):
    resolution = tmp_path / "resolution"
    for case, (thickness, laws) in STUDIED.items():
        (resolution / case).mkdir(parents=True)
        for dx in DX:
            values = {name: f0 + k * dx for name, (f0, k) in laws.items()}
            (resolution / case / f"dx{dx:g}.json").write_text(
                json.dumps(answers(case, thickness, dx, values)))
    plate = tmp_path / "plate"
    (plate / "v3_t1").mkdir(parents=True)
    # the 8 mm plate 10 % above the 20 mm one in the crater, 20 % below in the front ejecta
    (plate / "v3_t1" / "side8_held.json").write_text(json.dumps(answers(
        "v3_t1", 1.0, 0.125, {"crater_diameter_mm": 3.3, "front_ejecta_mass_mg": 2.4})))
    (plate / "v3_t1" / "side20_held.json").write_text(json.dumps(answers(
        "v3_t1", 1.0, 0.125, {"crater_diameter_mm": 3.0, "front_ejecta_mass_mg": 3.0})))
    (plate / "v3_t1" / "side12_free.json").write_text("{}")       # other plates are ignored
    reference = tmp_path / "reference.json"
    reference.write_text(json.dumps({"tolerances": {
        "crater_diameter_mm": {"abs": 0.12}, "front_ejecta_mass_mg": {"rel": 0.06, "abs": 0.03}}}))
    return tmp_path


def preset_file(root, case, thickness, values, perforated=True, readout=None):
    path = root / f"{case}.json"
    path.write_text(json.dumps(answers(case, thickness, 0.125, values, perforated)))
    if readout is not None:
        (root / f"{case}.readout.json").write_text(json.dumps(readout))
    return path


def preset_at_4us(root, case, thickness, values, perforated=True):
    """preset_file read at the preset's 4 us (what a time study is carried from)."""
    path = preset_file(root, case, thickness, values, perforated)
    a = json.loads(path.read_text())
    a["time_us"] = 4.0
    path.write_text(json.dumps(a))
    return path


def cli(root, case, *extra) -> int:
    """`analysis uncertainty` on one case with the machined studies under root."""
    return main(["uncertainty", str(case), "--resolution-study", str(root / "resolution"),
                 "--plate-study", str(root / "plate"), "--reference", str(root / "reference.json"),
                 *extra])


def run(root, cases):
    return uncertainty(cases, root / "resolution", root / "plate", root / "reference.json")


def test_studied_case_combines_its_own_estimate_edges_and_roundoff(studies):
    case = preset_file(studies, "v3_t1", 1.0, {"crater_diameter_mm": 3.5,
                                               "front_ejecta_mass_mg": 4.0})
    a = run(studies, [case])["cases"]["v3_t1"]["answers"]["crater_diameter_mm"]
    assert a["spacing_method"] == "studied"
    # f = 3 + 4 dx is first order: the extrapolation recovers 3 and is 4 x 0.083333 from the finest
    assert a["estimate"] == pytest.approx(3.0, rel=1e-6)
    assert a["spacing_uncertainty"] == pytest.approx(4 * 0.083333, rel=1e-5)
    assert a["edge_bias"] == pytest.approx(0.1) and a["edge_from"] == "v3_t1"
    assert a["roundoff"] == pytest.approx(0.04)
    expected = math.sqrt((4 * 0.083333) ** 2 + (0.1 * 3.0) ** 2 + 0.04 ** 2)
    assert a["uncertainty"] == pytest.approx(expected, rel=1e-5)
    assert a["low"] == pytest.approx(3.0 - expected, rel=1e-5)
    assert a["high"] == pytest.approx(3.0 + expected, rel=1e-5)


def test_other_case_gets_the_studied_biases_transferred(studies):
    case = preset_file(studies, "v5_t1", 1.0, {"front_ejecta_mass_mg": 6.0})
    a = run(studies, [case])["cases"]["v5_t1"]["answers"]["front_ejecta_mass_mg"]
    assert a["spacing_method"] == "transferred"
    assert a["transferred_from"] == ["v3_t1", "v7_t1"]
    # preset biases: v3_t1 (2 + 16 x 0.125 - 2) / 2 = 1.0, v7_t1 (8 / 7 - 1) = 1 / 7, each
    # widened by its own uncertainty (16 and 8 x 0.083333): v3_t1 gives 6 (2 -+ 1.33) / 4, i.e.
    # 1.0 to 5.0, v7_t1 6 (7 -+ 0.67) / 8, i.e. 4.75 to 5.75; with the preset's 6 itself the
    # interval runs from 1.0 to 6.0
    middle, half = interval(6.0, *transferred_ends(6.0, 2.0, 16.0),
                            *transferred_ends(6.0, 7.0, 8.0))
    assert (middle, half) == pytest.approx((3.5, 2.5), rel=1e-4)
    assert a["estimate"] == pytest.approx(middle, rel=1e-9)
    assert a["spacing_uncertainty"] == pytest.approx(half, rel=1e-9)
    assert a["edge_bias"] == pytest.approx(-0.2)
    assert a["roundoff"] == pytest.approx(0.02 * 6.0)


def test_biases_come_from_cases_alike_in_perforation(studies):
    # v7_t1 is not perforated at the preset spacing: a plate that is not takes its bias only
    folder = studies / "resolution" / "v7_t1"
    for path in folder.glob("dx*.json"):
        a = json.loads(path.read_text())
        a["perforated"] = False
        path.write_text(json.dumps(a))
    case = preset_file(studies, "v5_t4", 4.0, {"front_ejecta_mass_mg": 6.0}, perforated=False)
    a = run(studies, [case])["cases"]["v5_t4"]["answers"]["front_ejecta_mass_mg"]
    assert a["transferred_from"] == ["v7_t1"]
    middle, half = interval(6.0, *transferred_ends(6.0, 7.0, 8.0))
    assert a["estimate"] == pytest.approx(middle, rel=1e-9)
    assert a["spacing_uncertainty"] == pytest.approx(half, rel=1e-9)
    # a perforated case keeps v3_t1's, the only perforated one
    case = preset_file(studies, "v5_t1", 1.0, {"front_ejecta_mass_mg": 6.0})
    assert run(studies, [case])["cases"]["v5_t1"]["answers"]["front_ejecta_mass_mg"][
        "transferred_from"] == ["v3_t1"]


def test_thickness_without_an_edge_study_takes_the_largest_measured_bias(studies):
    case = preset_file(studies, "v5_t4", 4.0, {"crater_diameter_mm": 4.0,
                                               "front_ejecta_mass_mg": 6.0})
    got = run(studies, [case])["cases"]["v5_t4"]["answers"]
    assert got["crater_diameter_mm"]["edge_bias"] == pytest.approx(0.1)
    assert got["front_ejecta_mass_mg"]["edge_bias"] == pytest.approx(-0.2)


def test_no_hole_stays_zero_and_unmeasured_answers_are_reported_as_such(studies):
    case = preset_file(studies, "v1_t1", 1.0, {"crater_diameter_mm": 2.0,
                                               "hole_diameter_mm": None}, perforated=False)
    got = run(studies, [case])["cases"]["v1_t1"]["answers"]
    assert got["hole_diameter_mm"]["preset"] == 0.0
    # v7_t1's hole has a bias, but a relative bias cannot move a hole of 0
    assert got["hole_diameter_mm"]["spacing_method"] == "none"
    assert got["hole_diameter_mm"]["estimate"] == 0.0
    assert got["rear_ejecta_mass_mg"]["preset"] is None
    assert got["rear_ejecta_mass_mg"]["uncertainty"] is None


def test_low_end_is_cut_at_zero(studies):
    # the round-off floor (0.04 mm) is larger than a crater of 0.02 mm
    case = preset_file(studies, "v9_t2", 2.0, {"crater_diameter_mm": 0.02})
    a = run(studies, [case])["cases"]["v9_t2"]["answers"]["crater_diameter_mm"]
    assert a["uncertainty"] > a["estimate"] and a["low"] == 0.0


def test_readout_trend_is_reported_and_marked(studies, capsys):
    readout = {"quantities": {"front_ejecta_mass_mg": {"converged": False, "trend_per_us": 1.5},
                              "crater_diameter_mm": {"converged": True, "trend_per_us": 0.01}}}
    case = preset_file(studies, "v5_t1", 1.0, {"crater_diameter_mm": 4.0,
                                               "front_ejecta_mass_mg": 6.0}, readout=readout)
    got = run(studies, [case])["cases"]["v5_t1"]["answers"]
    # the kept form: a folder with answers.json and readout.json
    (studies / "kept").mkdir()
    (studies / "kept" / "answers.json").write_text(case.read_text())
    (studies / "kept" / "readout.json").write_text(json.dumps(readout))
    assert run(studies, [studies / "kept"])["cases"]["v5_t1"]["answers"] == got
    assert got["front_ejecta_mass_mg"]["trend_per_us"] == 1.5
    assert got["front_ejecta_mass_mg"]["time_converged"] is False
    assert got["crater_diameter_mm"]["time_converged"] is True
    # --time-study none: without the repository's time study (it holds a v5_t1)
    assert cli(studies, case, "--time-study", "none") == 0
    table = capsys.readouterr().out
    row = next(line for line in table.splitlines() if line.startswith("| v5_t1"))
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert cells[4].startswith("6 -> ") and cells[4].endswith("t* (+1.5/us)")   # front ejecta
    assert not cells[2].endswith("*")                                     # crater


def test_bad_input_is_refused_with_the_file(studies, capsys):
    case = preset_file(studies, "v5_t1", 1.0, {"crater_diameter_mm": 4.0})
    with pytest.raises(AnalysisError, match="given twice"):
        run(studies, [case, case])
    assert main(["uncertainty", str(studies / "missing.json"), "--resolution-study",
                 str(studies / "resolution"), "--plate-study", str(studies / "plate")]) == 1
    assert "missing.json: no answers" in capsys.readouterr().err
    with pytest.raises(AnalysisError, match="no such resolution"):
        uncertainty([case], studies / "nowhere")


def time_study(root, case, thickness, series, readout=None):
    """A machined read-out time study: {time_us: {answer: value}} of one run of the case."""
    folder = root / "time" / case
    folder.mkdir(parents=True)
    for t, values in series.items():
        a = answers(case, thickness, 0.125, values, perforated=values.get("hole_diameter_mm", 0) > 0)
        a["time_us"] = t
        (folder / f"t{t:g}us.json").write_text(json.dumps(a))
    if readout is not None:
        (folder / "readout.json").write_text(json.dumps(readout))
    return root / "time"


def test_time_study_carries_the_estimate_to_its_last_time(studies):
    case = preset_file(studies, "v3_t1", 1.0, {"crater_diameter_mm": 3.5,
                                               "front_wp_largest_scar_mm": 0.8})
    json_case = json.loads(case.read_text())
    json_case["time_us"] = 4.001
    case.write_text(json.dumps(json_case))
    at_preset = run(studies, [case])["cases"]["v3_t1"]["answers"]["crater_diameter_mm"]
    # the crater grows 3.4 -> 4.0 mm from 4 to 12 us; the rule saw it move by 0.15 mm over
    # 9-12 us (its frames), more than the answers files at 9 and 12 us show (0.1 mm)
    root = time_study(studies, "v3_t1", 1.0, {
        4.0: {"crater_diameter_mm": 3.4, "front_wp_largest_scar_mm": 1.0},
        9.0: {"crater_diameter_mm": 3.9, "front_wp_largest_scar_mm": 1.2},
        12.0: {"crater_diameter_mm": 4.0, "front_wp_largest_scar_mm": 1.21}},
        readout={"window": 0.25, "relative_tolerance": 0.02, "quantities": {
            "crater_diameter_mm": {"converged": False, "change": 0.15, "trend_per_us": 0.05}}})
    got = uncertainty([case], studies / "resolution", studies / "plate",
                      studies / "reference.json", time_root=root)
    row = got["cases"]["v3_t1"]
    assert got["studied_time"] == ["v3_t1"] and row["time_late_us"] == 12.0
    a = row["answers"]["crater_diameter_mm"]
    # the growth from the preset's 3.5 mm (not the run's own 3.4 mm at 4 us) to the run's 4.0
    r, f = 4.0 / 3.5, at_preset["estimate"]
    assert a["time_factor"] == pytest.approx(r) and a["time_early"] == 3.4
    assert a["estimate_at_preset_time"] == pytest.approx(f)
    # between the scaled (r f) and the shifted (f + 0.5 mm) carry
    f_t = 0.5 * (r * f + f + 0.5)
    assert a["estimate"] == pytest.approx(f_t)
    expected = math.sqrt((at_preset["uncertainty"] / f * f_t) ** 2
                         + (0.5 * abs(r * f - f - 0.5)) ** 2 + (0.15 * f_t / 4.0) ** 2)
    assert a["uncertainty"] == pytest.approx(expected)
    assert a["time_change"] == 0.15 and a["trend_per_us"] == 0.05
    assert a["time_converged"] is False          # 0.15 > 2 % of 4.0
    # an answer the rule does not judge: its change over the window from the answers files
    scar = row["answers"]["front_wp_largest_scar_mm"]
    assert scar["time_change"] == pytest.approx(0.01)
    assert scar["time_converged"] is True        # 0.01 <= 2 % of 1.21
    assert scar["trend_per_us"] == pytest.approx(0.01 / 3.0)
    f = scar["estimate_at_preset_time"]
    assert scar["estimate"] == pytest.approx(0.5 * (f * 1.21 / 0.8 + f + 0.41))


def test_the_carry_is_based_on_the_study_plate_not_on_its_early_value(studies):
    """Where the preset's plate and the study's disagree at the preset's time (v10_t4: rear
    ejecta 2.3 mg on the 8 mm plate, 0.24 on the 20 mm one, 46.5 at 12 us), the carried answer is
    the study's plate's late value with the preset's spacing correction, not the preset's value
    times the study plate's growth (x 198: 400 mg)."""
    case = preset_at_4us(studies, "v3_t1", 1.0, {"rear_ejecta_mass_mg": 2.3})
    f = run(studies, [case])["cases"]["v3_t1"]["answers"]["rear_ejecta_mass_mg"]["estimate"]
    root = time_study(studies, "v3_t1", 1.0, {4.0: {"rear_ejecta_mass_mg": 0.235},
                                              9.0: {"rear_ejecta_mass_mg": 40.0},
                                              12.0: {"rear_ejecta_mass_mg": 46.5}})
    rear = uncertainty([case], studies / "resolution", studies / "plate",
                       studies / "reference.json", time_root=root)["cases"]["v3_t1"]["answers"][
        "rear_ejecta_mass_mg"]
    assert rear["estimate"] == pytest.approx(0.5 * (46.5 * f / 2.3 + 46.5 + f - 2.3))
    assert 40.0 < rear["estimate"] < 50.0


def test_a_hole_that_opens_later_takes_the_time_study_value(studies, capsys):
    case = preset_at_4us(studies, "v3_t2", 2.0, {"crater_diameter_mm": 3.0,
                                                 "hole_diameter_mm": None}, perforated=False)
    root = time_study(studies, "v3_t2", 2.0, {
        4.0: {"crater_diameter_mm": 3.0, "hole_diameter_mm": 0.0},
        9.0: {"crater_diameter_mm": 3.0, "hole_diameter_mm": 1.0},
        12.0: {"crater_diameter_mm": 3.0, "hole_diameter_mm": 1.02}})
    got = uncertainty([case], studies / "resolution", studies / "plate",
                      studies / "reference.json", time_root=root)
    hole = got["cases"]["v3_t2"]["answers"]["hole_diameter_mm"]
    assert hole["estimate"] == 1.02 and hole["spacing_method"] == "none"
    assert hole["time_factor"] is None and hole["uncertainty"] == pytest.approx(0.02)
    assert got["cases"]["v3_t2"]["perforated_late"] is True
    assert cli(studies, case, "--time-study", str(root), "--time-edges", "none") == 0
    row = next(line for line in capsys.readouterr().out.splitlines()
               if line.startswith("| v3_t2"))
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert cells[1] == "no (yes @12)"
    assert cells[3] == "0 -> 1.02 +- 0.02q @12"        # no hole at the preset's 4 us


def test_time_study_without_the_preset_time_is_refused(studies):
    case = preset_at_4us(studies, "v3_t1", 1.0, {"crater_diameter_mm": 3.5})
    root = time_study(studies, "v3_t1", 1.0, {6.0: {"crater_diameter_mm": 3.4},
                                              12.0: {"crater_diameter_mm": 4.0}})
    with pytest.raises(AnalysisError, match="no answers at the preset's read-out time 4 us"):
        uncertainty([case], studies / "resolution", studies / "plate", time_root=root)


def test_an_answer_the_spacing_study_sets_to_zero_keeps_its_spread_in_time(studies):
    # v7_t1's own study: its hole is 4 - 2 dx; machine one whose finest spacing closes it
    folder = studies / "resolution" / "v7_t1"
    for path, hole in zip(sorted(folder.glob("dx*.json"), reverse=True), (1.0, 0.6, 0.0)):
        a = json.loads(path.read_text())
        a["hole_diameter_mm"] = hole
        path.write_text(json.dumps(a))
    case = preset_at_4us(studies, "v7_t1", 1.0, {"hole_diameter_mm": 1.0})
    at_preset = run(studies, [case])["cases"]["v7_t1"]["answers"]["hole_diameter_mm"]
    assert at_preset["estimate"] == 0.0 and at_preset["uncertainty"] > 0.5
    root = time_study(studies, "v7_t1", 1.0, {
        4.0: {"hole_diameter_mm": 1.0}, 9.0: {"hole_diameter_mm": 0.95},
        12.0: {"hole_diameter_mm": 0.85}})
    hole = uncertainty([case], studies / "resolution", studies / "plate",
                       studies / "reference.json", time_root=root)["cases"]["v7_t1"]["answers"][
        "hole_diameter_mm"]
    # shifted by -0.15 mm and cut at 0; the spacing spread and the 0.1 mm change stay
    assert hole["estimate"] == 0.0 and hole["time_factor"] is None
    assert hole["uncertainty"] == pytest.approx(math.hypot(at_preset["uncertainty"], 0.1))
    assert hole["spacing_method"] == "studied"


def test_a_late_crater_with_two_ridges_is_marked_with_the_other_ridge(studies, capsys):
    case = preset_at_4us(studies, "v3_t2", 2.0, {"crater_diameter_mm": 4.0,
                                                 "hole_diameter_mm": None}, perforated=False)
    root = time_study(studies, "v3_t2", 2.0, {
        4.0: {"crater_diameter_mm": 4.0, "hole_diameter_mm": 0.0},
        9.0: {"crater_diameter_mm": 4.1, "hole_diameter_mm": 0.0},
        12.0: {"crater_diameter_mm": 1.5, "hole_diameter_mm": 0.0, "crater_ridge_ambiguous": True,
               "crater_second_ridge_diameter_mm": 4.1}})
    got = uncertainty([case], studies / "resolution", studies / "plate",
                      studies / "reference.json", time_root=root)
    assert got["cases"]["v3_t2"]["answers"]["crater_diameter_mm"]["time_second_ridge"] == 4.1
    assert got["cases"]["v3_t2"]["answers"]["hole_diameter_mm"]["time_second_ridge"] is None
    assert cli(studies, case, "--time-study", str(root), "--time-edges", "none") == 0
    out = capsys.readouterr().out
    row = next(line for line in out.splitlines() if line.startswith("| v3_t2"))
    assert "@12 (2 ridges: 4.1)" in row.split("|")[3]
    assert "(2 ridges: D): the crater at T has a second ridge" in out


def test_the_study_plates_own_edges_at_the_late_time_add_their_bias(studies):
    """A free-edge run of a time-study case (doc/data/time20_free) gives the study plate's edge
    bias at t_end, e_t = (free - held) / held; it adds |e_t| f_t to U_t, for the cases of the same
    thickness, and the largest |e_t| for the other thicknesses."""
    cases = [preset_at_4us(studies, c, t, {"front_ejecta_mass_mg": 4.0})
             for c, t in (("v3_t4", 4.0), ("v5_t4", 4.0), ("v3_t2", 2.0))]
    held = {4.0: {"front_ejecta_mass_mg": 4.0}, 12.0: {"front_ejecta_mass_mg": 6.0}}
    for c, t in (("v3_t4", 4.0), ("v5_t4", 4.0), ("v3_t2", 2.0)):
        root = time_study(studies, c, t, held)
    without = uncertainty(cases, studies / "resolution", studies / "plate",
                          studies / "reference.json", time_root=root)
    free_root = time_study(studies / "free", "v3_t4", 4.0, {
        4.0: {"front_ejecta_mass_mg": 4.0}, 12.0: {"front_ejecta_mass_mg": 5.7}})
    got = uncertainty(cases, studies / "resolution", studies / "plate", studies / "reference.json",
                      time_root=root, time_edge_root=free_root)
    assert got["studied_time_edges"] == ["v3_t4"]
    for case in ("v3_t4", "v5_t4", "v3_t2"):
        a = got["cases"][case]["answers"]["front_ejecta_mass_mg"]
        b = without["cases"][case]["answers"]["front_ejecta_mass_mg"]
        assert a["time_edge_bias"] == pytest.approx(-0.05) and a["time_edge_from"] == "v3_t4"
        assert a["estimate"] == b["estimate"]
        assert a["uncertainty"] == pytest.approx(math.hypot(b["uncertainty"], 0.05 * a["estimate"]))
        assert b["time_edge_bias"] is None
    # not counted for an answer the free run does not measure, nor at the preset's time
    assert got["cases"]["v3_t4"]["answers"]["hole_diameter_mm"]["time_edge_bias"] is None
    at_4us = uncertainty(cases, studies / "resolution", studies / "plate",
                         studies / "reference.json", time_edge_root=free_root)
    assert at_4us["studied_time_edges"] == []


def test_biases_come_from_the_studied_cases_nearest_in_speed(studies):
    # a third perforated studied case at 10 km/s with a bias of its own: f = 9 + 24 dx, preset
    # bias 3 / 9 = 1/3
    (studies / "resolution" / "v10_t2").mkdir()
    for dx in DX:
        (studies / "resolution" / "v10_t2" / f"dx{dx:g}.json").write_text(json.dumps(answers(
            "v10_t2", 2.0, dx, {"front_ejecta_mass_mg": 9.0 + 24.0 * dx})))
    got = {}
    for case in ("v5_t1", "v7_t2", "v10_t1", "v1_t1", "v12_t1"):
        path = preset_file(studies, case, 1.0, {"front_ejecta_mass_mg": 6.0})
        got[case] = run(studies, [path])["cases"][case]["answers"]["front_ejecta_mass_mg"]
    # bracketed by the studied speeds below and above it
    assert got["v5_t1"]["transferred_from"] == ["v3_t1", "v7_t1"]
    # a studied speed: that case alone (v7_t1's bias 1/7, not v10_t2's 1/3 nor v3_t1's 1)
    assert got["v7_t2"]["transferred_from"] == ["v7_t1"]
    assert got["v7_t2"]["estimate"] == pytest.approx(
        interval(6.0, *transferred_ends(6.0, 7.0, 8.0))[0], rel=1e-9)
    assert got["v10_t1"]["transferred_from"] == ["v10_t2"]
    assert got["v10_t1"]["estimate"] == pytest.approx(
        interval(6.0, *transferred_ends(6.0, 9.0, 24.0))[0], rel=1e-9)
    # outside the studied speeds: the nearest one
    assert got["v1_t1"]["transferred_from"] == ["v3_t1"]
    assert got["v12_t1"]["transferred_from"] == ["v10_t2"]


def test_several_time_studies_a_case_takes_the_longest_and_edges_at_the_common_time(studies):
    """--time-study DIR,DIR: a case in both studies takes the one that ran longest; a free-edge run
    that stops before the held one gives the bias at its own last time, carried."""
    case = preset_at_4us(studies, "v3_t1", 1.0, {"front_ejecta_mass_mg": 4.0})
    short = time_study(studies / "short", "v3_t1", 1.0, {
        4.0: {"front_ejecta_mass_mg": 4.0}, 12.0: {"front_ejecta_mass_mg": 6.0}})
    long = time_study(studies / "long", "v3_t1", 1.0, {
        4.0: {"front_ejecta_mass_mg": 4.0}, 12.0: {"front_ejecta_mass_mg": 6.0},
        18.0: {"front_ejecta_mass_mg": 8.0}})
    free = time_study(studies / "free", "v3_t1", 1.0, {
        4.0: {"front_ejecta_mass_mg": 4.0}, 12.0: {"front_ejecta_mass_mg": 6.6}})
    for roots in ([short, long], f"{long},{short}"):
        got = uncertainty([case], studies / "resolution", studies / "plate",
                          studies / "reference.json", time_root=roots, time_edge_root=free)
        a = got["cases"]["v3_t1"]["answers"]["front_ejecta_mass_mg"]
        assert got["cases"]["v3_t1"]["time_late_us"] == 18.0
        assert a["time_late"] == pytest.approx(8.0)
        # e_t from 12 us, the latest time both runs reach: (6.6 - 6) / 6
        assert a["time_edge_bias"] == pytest.approx(0.1)
    # a free run with no time in common with the held one is refused
    odd = time_study(studies / "odd", "v3_t1", 1.0, {5.0: {"front_ejecta_mass_mg": 4.0},
                                                      7.0: {"front_ejecta_mass_mg": 4.0}})
    with pytest.raises(AnalysisError, match="no answers at the same time"):
        uncertainty([case], studies / "resolution", studies / "plate", studies / "reference.json",
                    time_root=long, time_edge_root=odd)


def test_of_two_edge_studies_of_one_thickness_the_larger_bias_counts(studies):
    cases = [preset_at_4us(studies, "v3_t2", 2.0, {"front_ejecta_mass_mg": 4.0})]
    held = {4.0: {"front_ejecta_mass_mg": 4.0}, 12.0: {"front_ejecta_mass_mg": 6.0}}
    for c in ("v3_t2", "v5_t2", "v10_t2"):
        root = time_study(studies, c, 2.0, held)
    time_study(studies / "free", "v5_t2", 2.0, {4.0: {"front_ejecta_mass_mg": 4.0},
                                                12.0: {"front_ejecta_mass_mg": 6.6}})
    free_root = time_study(studies / "free", "v10_t2", 2.0, {4.0: {"front_ejecta_mass_mg": 4.0},
                                                             12.0: {"front_ejecta_mass_mg": 5.88}})
    got = uncertainty(cases, studies / "resolution", studies / "plate", studies / "reference.json",
                      time_root=root, time_edge_root=free_root)
    a = got["cases"]["v3_t2"]["answers"]["front_ejecta_mass_mg"]
    # v5_t2's +10 % beats v10_t2's -2 %, whatever the order of the folders
    assert a["time_edge_bias"] == pytest.approx(0.1) and a["time_edge_from"] == "v5_t2"


def with_record(path, **settings):
    """The answers file at path with a run record of its case (speed and thickness from its
    name, the rest the deck's defaults but `settings`)."""
    from analysis.record import speed_and_thickness
    from synth_dumps import run_record
    a = json.loads(path.read_text())
    speed, thickness = speed_and_thickness(a["case"])
    a["run_record"] = run_record(speed_km_s=speed, thickness_mm=thickness, **settings)
    path.write_text(json.dumps(a))
    return path


@pytest.mark.parametrize("settings, why", [
    (dict(diameter_mm=2.0), "diameter_mm 2 mm here, 1 mm there"),
    (dict(materials="study", rho1_kg_m3=2700.0, rho2_kg_m3=2780.0),
     "materials study here, literature there"),
])
def test_a_study_is_not_applied_to_a_case_of_another_diameter_or_material(studies, capsys,
                                                                         settings, why):
    """A user's 2 mm (or study-materials) v3_t1 does not get the studied v3_t1's estimate, nor
    the other studied cases' biases: no estimate, and the reason."""
    values = {"crater_diameter_mm": 3.5, "front_ejecta_mass_mg": 4.0}
    case = with_record(preset_file(studies, "v3_t1", 1.0, values), **settings)
    row = run(studies, [case])["cases"]["v3_t1"]
    for a in row["answers"].values():
        assert a["spacing_method"] == "no alike study" and a["estimate"] is None
        assert a["uncertainty"] is None and a["edge_bias"] is None
    assert row["answers"]["crater_diameter_mm"]["preset"] == 3.5
    assert why in row["no_estimate"] and "resolution studies v3_t1, v7_t1" in row["no_estimate"]
    assert "(no run record there: taken as the reference geometry)" in row["no_estimate"]
    assert cli(studies, case, "--time-study", "none") == 0
    out = capsys.readouterr().out
    cells = [c.strip() for c in next(l for l in out.splitlines()
                                     if l.startswith("| v3_t1")).strip("|").split("|")]
    assert cells[2] == "3.5 (no estimate)"
    assert f"* v3_t1: no estimate: resolution studies v3_t1, v7_t1: {why}" in out
    # the case of the studies' own geometry, with its record, gets what it got without one
    alike_case = with_record(preset_file(studies, "v3_t1", 1.0, values))
    old = run(studies, [preset_file(studies, "v3_t1", 1.0, values)])["cases"]["v3_t1"]
    assert run(studies, [alike_case])["cases"]["v3_t1"]["answers"] == old["answers"]


def test_biases_are_transferred_only_at_the_preset_spacing(studies):
    case = preset_file(studies, "v5_t1", 1.0, {"front_ejecta_mass_mg": 6.0})
    a = json.loads(case.read_text())
    a["dx_mm"] = 0.1
    case.write_text(json.dumps(a))
    row = run(studies, [with_record(case, dx_mm=0.1)])["cases"]["v5_t1"]
    assert row["answers"]["front_ejecta_mass_mg"]["estimate"] is None
    assert "the transferred biases are those of the preset spacing, 0.125 mm" in row["no_estimate"]


def test_a_plate_size_study_of_another_plate_is_left_out_and_said(studies):
    # on the study's 20 mm plate the 8 mm plate's edge bias is not this case's
    case = with_record(preset_file(studies, "v5_t1", 1.0, {"front_ejecta_mass_mg": 6.0}),
                       side_mm=20.0)
    row = run(studies, [case])["cases"]["v5_t1"]
    a = row["answers"]["front_ejecta_mass_mg"]
    assert a["spacing_method"] == "transferred" and a["edge_bias"] is None
    assert row["studies_not_used"] == ["plate-size studies v3_t1: side_mm 20 mm here, 8 mm there "
                                       "(no plate-edge part in U)"]


def test_a_time_study_of_other_physics_is_not_carried(studies):
    case = with_record(preset_at_4us(studies, "v3_t1", 1.0, {"crater_diameter_mm": 3.5}))
    root = time_study(studies, "v3_t1", 1.0, {4.0: {"crater_diameter_mm": 3.4},
                                              12.0: {"crater_diameter_mm": 4.0}})
    for path in (root / "v3_t1").glob("t*us.json"):
        with_record(path, side_mm=20.0, softening="off")
    row = uncertainty([case], studies / "resolution", studies / "plate",
                      studies / "reference.json", time_root=root)["cases"]["v3_t1"]
    assert row["time_late_us"] is None
    assert row["answers"]["crater_diameter_mm"]["spacing_method"] == "studied"
    assert row["studies_not_used"] == ["read-out time study v3_t1: softening crack_band here, off "
                                       "there (the answers stay at the preset's time)"]
    # of the same physics it is carried
    for path in (root / "v3_t1").glob("t*us.json"):
        with_record(path, side_mm=20.0)
    row = uncertainty([case], studies / "resolution", studies / "plate",
                      studies / "reference.json", time_root=root)["cases"]["v3_t1"]
    assert row["time_late_us"] == 12.0 and "studies_not_used" not in row

"""The axisymmetric (RZ) model's cases (in.impact -var symmetry axisymmetric): detected from the
log or impact.done, ring masses read per atom and summed, the crater, hole, ejecta and cloud of
synthetic r-z cases whose answers follow from their geometry by hand, the witness-plate and
fragment answers refused ("needs 3D", JSON null with a reason), and a 3D case left as it was."""
import csv
import json
import math

import numpy as np
import pytest

from analysis.case import AnalysisError, load_case, parse_log, symmetry_of
from analysis.cli import main
from analysis.cloud import debris_cloud, weighted_percentile
from analysis.crater import measure_crater
from analysis.ejecta import cross_check, ejecta_masses
from analysis.matrix import run_matrix
from analysis.pipeline import Options, analyse
from analysis.readout import readout
from analysis.summary import summarise
from analysis.table import NEEDS_3D, NotMeasured, key_values, markdown, to_json
from analysis.witness import witness_plate
from synth_dumps import (DX, RHO, RZ_COLUMNS, crater_plate, first_frame, join, particles, rings,
                         rz_bowl_frames, rz_first_frame, rz_plate, rz_sphere, write_dump,
                         write_log, write_rz_case)

N, LAYERS, SPEED = 24, 8, 5000.0          # 24 rings (r < 2.4 mm), 8 layers (0.8 mm), 5 km/s
RING = 2 * math.pi * DX ** 2               # ring mass / (r rho0)
WP_KEYS = [f"{side}_wp_{k}" for side in ("front", "rear")
           for k in ("particles", "fragments", "largest_scar_mm", "largest_fragment_diameter_mm",
                     "largest_fragment_particles", "largest_scar_x_mm", "largest_scar_y_mm")]


def ejecta_case(folder):
    """The intact plate, front ejecta rings (one of them slow) and rear ejecta rings."""
    front = rings(np.array([0.5, 3.5, 10.5]) * DX, np.full(3, 2e-3), cls=1,
                  v=np.array([[100.0, 2000.0], [0.0, 1500.0], [30.0, 40.0]]), fragment=7)
    rear = rings(np.array([0.5, 1.5, 2.5, 7.5]) * DX, np.full(4, -3e-3), type_=2, cls=2,
                 v=np.array([[0.0, -3000.0], [0.0, -2000.0], [0.0, -1500.0], [0.0, -1000.0]]),
                 fragment=8)
    last = join(rings(*rz_plate(N, LAYERS)), front, rear)
    return write_rz_case(folder, rz_first_frame(N, LAYERS, SPEED), last)


def bowl_case(folder, ridge_radius, **options):
    """A case folder of synth_dumps.rz_bowl_frames()."""
    return write_rz_case(folder, *rz_bowl_frames(ridge_radius, **options),
                         surfaces=(-10 * DX, -DX))


# ----------------------------------------------------------------------------- reading the case

def test_ring_masses_are_read_and_summed(tmp_path):
    case = load_case(ejecta_case(tmp_path / "v5_t1"))
    info = parse_log(case.log)
    assert info.geometry == "rz" and info.symmetry == "axisymmetric"
    assert case.axisymmetric and symmetry_of(case) == ("axisymmetric", 1)
    assert case.geometry.dx == pytest.approx(DX)                 # from `lattice sq`
    assert case.geometry.axis == (0.0, 0.0)
    assert case.geometry.r_edge == pytest.approx((N - 0.5) * DX)  # the outermost ring
    assert (case.geometry.z_front, case.geometry.z_rear) == pytest.approx((-DX, -8 * DX))
    assert case.impact_speed == pytest.approx(SPEED)
    # the r-z plane as x = r, y = 0, z = axial
    assert np.all(case.frame["y"] == 0) and case.frame["z"].min() == pytest.approx(-3e-3)
    masses = ejecta_masses(case)
    # the plate: layers x sum over i < N of 2 pi (i + 1/2) dx rho dx^2 = pi rho dx^3 layers N^2
    # (the odd numbers 1, 3, ..., 2N - 1 sum to N^2)
    assert masses.target == pytest.approx(math.pi * RHO[1] * DX ** 3 * LAYERS * N ** 2, rel=1e-12)
    # the first frame's sphere of radius 3 dx: in row k (k = -3..3) the columns (i + 1/2) dx
    # with (i + 1/2)^2 + k^2 <= 9 are m_k = 0, 2, 3, 3, 3, 2, 0 rings, of radii summing to
    # m_k^2 / 2 dx: mass pi rho2 dx^3 (4 + 9 + 9 + 9 + 4) = 35 pi rho2 dx^3
    first = load_case(ejecta_case(tmp_path / "again"), index=0)
    assert ejecta_masses(first).front == pytest.approx(35 * math.pi * RHO[2] * DX ** 3, rel=1e-12)
    assert len(rz_sphere()[0]) == 0 + 2 + 3 + 3 + 3 + 2 + 0


def test_front_and_rear_ejecta_masses_of_rings(tmp_path):
    case = load_case(ejecta_case(tmp_path / "v5_t1"))
    m = ejecta_masses(case)
    # front: plate rings at 0.5, 3.5 and 10.5 dx; rear: projectile rings at 0.5 ... 7.5 dx
    assert m.front == pytest.approx(RING * RHO[1] * (0.5 + 3.5 + 10.5) * DX, rel=1e-12)
    assert m.rear == pytest.approx(RING * RHO[2] * (0.5 + 1.5 + 2.5 + 7.5) * DX, rel=1e-12)
    # the fast part leaves out the ring at 10.5 dx (50 m/s)
    assert m.front_fast == pytest.approx(RING * RHO[1] * (0.5 + 3.5) * DX, rel=1e-12)
    assert m.rear_fast == pytest.approx(m.rear, rel=1e-12)
    summary = m.summary()
    assert summary["front_ejecta_particles"] == 3 and summary["rear_ejecta_particles"] == 4
    assert isinstance(summary["front_fragments"], NotMeasured)
    # the log's whole-body masses agree; the fragment counts (sets of rings) are not compared
    rows = cross_check(case, m)
    assert {r.quantity for r in rows} == {"front ejecta mass (kg)", "rear ejecta mass (kg)",
                                          "target mass (kg)",
                                          "target + ejecta + lodged + lost mass (kg) vs initial mass"}
    assert max(abs(r.relative) for r in rows) < 1e-9


def test_rz_cloud_is_mass_weighted(tmp_path):
    case = load_case(ejecta_case(tmp_path / "v5_t1"))
    cloud = debris_cloud(case, percentile=90.0)
    r = np.array([0.5, 1.5, 2.5, 7.5])
    v = np.array([3000.0, 2000.0, 1500.0, 1000.0])
    assert cloud.rear.mean_axial == pytest.approx((r * v).sum() / r.sum())
    assert cloud.rear.fastest == 3000.0
    # by hand: weights r / 12 sorted by speed 1000 (0.625), 1500 (0.2083), 2000 (0.125), 3000
    # (0.0417) stand at the middles of their shares, 0.3125, 0.7292, 0.8958, 0.9792; 0.90 lies
    # 1/20 of the way from 2000 to 3000
    assert cloud.rear.lead == pytest.approx(2050.0)
    assert cloud.rear.lead != pytest.approx(np.percentile(v, 90.0))   # not the rings' percentile
    assert cloud.front.mean_axial == pytest.approx((0.5 * 2000 + 3.5 * 1500 + 10.5 * 40) / 14.5)
    # rings move along the axis as a whole (their radial velocities carry no momentum)
    assert cloud.rear.direction == 0.0 and math.isnan(cloud.rear.azimuth)


def test_weighted_percentile():
    values = np.random.default_rng(3).normal(size=41)
    for q in (0.0, 1.0, 37.0, 99.0, 100.0):
        # equal weights: numpy's 'hazen' (each value at the middle of its 1/n share)
        assert weighted_percentile(values, np.full(41, 0.3), q) == pytest.approx(
            np.percentile(values, q, method="hazen"))
    # a fastest value holding half the weight is the P99; here 1 + (0.5 - 0.125) / 0.5
    assert weighted_percentile([1.0, 2.0], [1.0, 1.0], 99.0) == 2.0
    assert weighted_percentile([1.0, 2.0], [1.0, 3.0], 50.0) == pytest.approx(1.75)


def test_rz_detected_from_impact_done_without_the_log_line(tmp_path):
    folder = ejecta_case(tmp_path / "v5_t1")
    text = (folder / "log.lammps").read_text().replace("compute ej sph/ejecta: geometry rz", "#")
    (folder / "log.lammps").write_text(text)
    with pytest.raises(AnalysisError, match="axisymmetric model"):
        load_case(folder)       # varying masses per type, and nothing says RZ
    (folder / "impact.done").write_text("step 500 time_us 1 target_us 1 particles 9 speed_km_s 5 "
                                        "symmetry axisymmetric edges held\n")
    case = load_case(folder)
    assert case.axisymmetric and "impact.done" in case.geometry.sources["symmetry"]
    with pytest.raises(AnalysisError, match="--mass and --density do not apply"):
        load_case(folder, masses={1: 1.0})


# ----------------------------------------------------------------------------- crater

def test_rz_crater_diameter_depth_and_floor(tmp_path):
    ridge = 10.5 * DX                       # on a column: its neighbours are equally high
    crater = measure_crater(load_case(bowl_case(tmp_path / "a", ridge)))
    assert crater.found and crater.diameter == pytest.approx(2 * ridge, abs=1e-6 * DX)
    assert crater.diameter_x == crater.diameter_y == crater.diameter
    assert crater.ridge_height == pytest.approx(5 * DX)
    # by hand: the bowl reaches z_f - 4.5 dx (1 - r^2 / 64 dx^2) = -5.34 dx at the column
    # r = 1.5 dx, whose highest remaining layer is -6 dx, as at r = 0.5 and 2.5 dx
    # (-5.48 and -5.06 dx): the floor is at -6 dx, 5 dx below z_f
    assert crater.depth_status == "measured" and crater.depth == pytest.approx(5 * DX)
    assert crater.intact_depth == pytest.approx(5 * DX)      # no damage anywhere
    assert not crater.perforated and crater.hole_diameter == 0
    # the axis column driven 2 layers deeper (ring 0) does not set the floor
    deeper = measure_crater(load_case(bowl_case(tmp_path / "b", ridge, deeper_axis=2)))
    assert deeper.depth == pytest.approx(5 * DX)
    assert np.nanmin(deeper.floor.z) == pytest.approx(-8 * DX)
    # a ridge between two columns: within one spacing
    between = measure_crater(load_case(bowl_case(tmp_path / "c", 12.0 * DX)))
    assert abs(between.diameter - 24.0 * DX) <= DX
    # at the original surface: the bowl leaves the column r = 7.5 dx at -2 dx (its z_f layer is
    # removed) and the column at 8.5 dx carries the rim's first layer (0); z_f = -dx lies halfway,
    # r_s = 8 dx, the bowl's radius R_b at z_f
    assert crater.surface_diameter == pytest.approx(16 * DX)
    assert crater.summary()["crater_surface_diameter_mm"] == pytest.approx(16 * DX * 1e3)


def test_rz_hole(tmp_path):
    # the rings of the first 4 columns removed: the open channel is r < 4 dx (the rings'
    # cross-sections span [i, i + 1] dx), 8 dx across
    crater = measure_crater(load_case(bowl_case(tmp_path / "h", 10.5 * DX, hole_columns=4)))
    assert crater.perforated and crater.hole_diameter == pytest.approx(8 * DX)
    assert crater.depth_status == "perforated"
    assert crater.surface_diameter == pytest.approx(16 * DX)


# ----------------------------------------------------------------------------- refused answers

def test_scars_and_fragments_are_refused(tmp_path, capsys):
    folder = ejecta_case(tmp_path / "v5_t1")
    case = load_case(folder)
    summary = analyse(case, Options(), tmp_path / "out")
    for key in WP_KEYS + ["front_fragments", "rear_fragments"]:
        assert isinstance(summary[key], NotMeasured), key
        assert key in summary["needs_3d"] and "3D model" in summary["needs_3d"][key]
    assert summary["symmetry"] == "axisymmetric" and summary["model_particles"] == summary["particles"]
    answers = json.loads(to_json(summary))
    assert all(answers[k] is None for k in WP_KEYS) and answers["front_fragments"] is None
    assert answers["front_ejecta_mass_mg"] > 0 and answers["crater_found"] is not None
    assert f"front_wp_largest_scar_mm  {NEEDS_3D}" in key_values(
        {"front_wp_largest_scar_mm": summary["front_wp_largest_scar_mm"]})
    # plots of the crater and the cloud; no scar map, no fragment tables
    names = sorted(p.name for p in (tmp_path / "out").iterdir())
    assert names == ["v5_t1_cloud.png", "v5_t1_crater.png"]
    with pytest.raises(AnalysisError, match="no witness plates for the axisymmetric model"):
        witness_plate(case, "front")
    # the command line: the table says so, the JSON has null and the reasons
    assert main(["all", str(folder), "--out", str(tmp_path / "cli"), "--no-plot"]) == 0
    text = capsys.readouterr().out
    assert "rear_wp_largest_scar_mm" in text and NEEDS_3D in text
    assert main(["witness", str(folder), "--out", str(tmp_path / "cli"), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["front_wp_largest_scar_mm"] is None and "front_wp_largest_scar_mm" in out["needs_3d"]
    assert not list((tmp_path / "cli").glob("*fragments.csv"))


def test_rz_readout_does_not_judge_the_largest_fragment(tmp_path):
    folder = tmp_path / "v5_t1"
    folder.mkdir()
    first, last = rz_bowl_frames(10.5 * DX)
    frames = [(0, 0.0, first)] + [(100 * k, k * 1e-6, last) for k in range(1, 5)]
    write_dump(folder / "dump.impact", frames, columns=RZ_COLUMNS)
    write_rz_case(tmp_path / "log", first, last, surfaces=(-10 * DX, -DX))   # its log
    (folder / "log.lammps").write_text((tmp_path / "log" / "log.lammps").read_text())
    result = readout(folder, window=0.5).summary()
    assert "largest_fragment_mass_mg" not in result["quantities"]
    assert "3D model" in result["needs_3d"]["largest_fragment_mass_mg"]
    assert result["converged"]                            # nothing moves


def test_rz_matrix_table_says_needs_3d(tmp_path):
    ejecta_case(tmp_path / "runs" / "v5_t1")
    bowl_case(tmp_path / "runs" / "v3_t1", 10.5 * DX)
    rows, failures = run_matrix([str(tmp_path / "runs" / "v*_t*")], tmp_path / "m",
                                options=Options(plots=False))
    assert failures == 0 and len(rows) == 2
    text = (tmp_path / "m" / "matrix.md").read_text()
    assert text.count(NEEDS_3D) == 2 * 4          # 2 cases x (front, rear) x (scar, fragments)
    table = list(csv.DictReader((tmp_path / "m" / "matrix.csv").open()))
    assert {r["front_wp_largest_scar_mm"] for r in table} == {NEEDS_3D}
    crater = {r["case"]: r["crater_diameter_mm"] for r in table}
    assert float(crater["v3_t1"]) == pytest.approx(2.1) and crater["v5_t1"] == ""   # no crater
    assert "needs_3d" not in table[0]


def test_rz_summary_module_uses_the_axial_coordinate(tmp_path):
    folder = ejecta_case(tmp_path / "v5_t1")
    rows = dict(summarise(str(folder / "log.lammps"), str(folder / "dump.impact")))
    # the projectile (type 2) is the rear ring set: mass-weighted axial velocity
    r = np.array([0.5, 1.5, 2.5, 7.5])
    v = -np.array([3000.0, 2000.0, 1500.0, 1000.0])
    assert float(rows["projectile mean vz (km/s)"]) == pytest.approx((r * v).sum() / r.sum() / 1e3,
                                                                      abs=1e-3)
    assert float(rows["projectile mean z (mm)"]) == pytest.approx(-3.0)


# ----------------------------------------------------------------------------- 3D unchanged

def test_a_3d_case_is_unaffected(tmp_path):
    folder = tmp_path / "v5_t1"
    folder.mkdir()
    target = crater_plate(0.9e-3, half=20)
    ejecta = particles(np.array([0.0, 5 * DX]), np.zeros(2), np.full(2, 2e-3), cls=1,
                       v=(100.0, 0.0, 1500.0), fragment=5)
    write_dump(folder / "dump.impact", [(0, 0.0, first_frame(20)), (500, 1e-6, join(target, ejecta))])
    write_log(folder / "log.lammps", 500, {})
    (folder / "impact.done").write_text("step 500 time_us 1 symmetry none\n")
    case = load_case(folder)
    assert not case.axisymmetric and symmetry_of(case) == ("none", 1)
    summary = analyse(case, Options(plots=False))
    assert "needs_3d" not in summary
    assert not any(isinstance(v, NotMeasured) for v in summary.values())
    assert summary["front_wp_fragments"] == 1 and summary["front_wp_largest_scar_mm"] > 0
    assert summary["front_fragments"] == 1
    # the particle percentile (numpy's linear), unweighted
    assert summary["front_leading_edge_velocity_km_s"] == pytest.approx(1.5)
    assert NEEDS_3D not in markdown([summary])


def test_not_measured_value():
    value = NotMeasured(reason="why")
    assert math.isnan(value) and str(value) == NEEDS_3D and value.reason == "why"
    assert json.loads(to_json({"a": value})) == {"a": None}
    assert NEEDS_3D in markdown([{"a": value}])


# ----------------------------------------------------------------------------- uncertainty

def test_uncertainty_of_rz_answers_uses_only_rz_studies(tmp_path):
    """A 3D resolution study (f = 3 + 4 dx) and plate study of v3_t1 give the 3D case an
    estimate; the axisymmetric case of the same name gets none from them, and its scars are
    refused."""
    from analysis.uncertainty import markdown as uncertainty_table, uncertainty

    def answers(dx, crater, symmetry, **more):
        return dict({"case": "v3_t1", "thickness_mm": 1.0, "dx_mm": dx, "perforated": True,
                     "symmetry": symmetry, "crater_diameter_mm": crater}, **more)

    study = tmp_path / "resolution" / "v3_t1"
    study.mkdir(parents=True)
    for dx in (0.125, 0.1, 0.083333):
        (study / f"dx{dx:g}.json").write_text(json.dumps(answers(dx, 3 + 4 * dx, "quarter")))
    plate = tmp_path / "plate" / "v3_t1"
    plate.mkdir(parents=True)
    (plate / "side8_held.json").write_text(json.dumps(answers(0.125, 3.3, "quarter")))
    (plate / "side20_held.json").write_text(json.dumps(answers(0.125, 3.0, "quarter")))
    full = tmp_path / "full.json"
    full.write_text(json.dumps(answers(0.125, 3.5, "quarter")))
    rz = tmp_path / "rz.json"
    rz.write_text(json.dumps(answers(0.125, 3.1, "axisymmetric", front_wp_largest_scar_mm=None,
                                     needs_3d={"front_wp_largest_scar_mm": "rings"})))
    kw = dict(resolution_root=tmp_path / "resolution", plate_root=tmp_path / "plate")
    a = uncertainty([full], **kw)["cases"]["v3_t1"]["answers"]["crater_diameter_mm"]
    assert a["spacing_method"] == "studied" and a["estimate"] == pytest.approx(3.0, abs=0.01)
    result = uncertainty([rz], **kw)
    b = result["cases"]["v3_t1"]["answers"]["crater_diameter_mm"]
    assert b["spacing_method"] == "no alike study" and b["preset"] == 3.1
    assert b["estimate"] is None and b["uncertainty"] is None and b["edge_bias"] is None
    assert "model rz here, 3d there" in result["cases"]["v3_t1"]["no_estimate"]
    assert "3.1 (no estimate)" in uncertainty_table(result)
    assert result["cases"]["v3_t1"]["needs_3d"] == {"front_wp_largest_scar_mm": "rings"}
    assert NEEDS_3D in uncertainty_table(result)
    # a resolution study of one model only
    (study / "dx0.0625.json").write_text(json.dumps(answers(0.0625, 3.2, "axisymmetric")))
    from analysis.resolution import resolution
    with pytest.raises(AnalysisError, match="mix the axisymmetric"):
        resolution(sorted(study.glob("dx*.json")))


def test_validation_does_not_judge_scars_it_does_not_have():
    from analysis.validation import NOT_CHECKED, Case, study_rows
    cases = [Case(f"v{v}_t{t}", v, t, {"symmetry": "axisymmetric", "perforated": v > 3,
                                       "front_wp_largest_scar_mm": None})
             for v in (1, 3, 5, 7, 10) for t in (1, 2, 4)]
    row = [r for r in study_rows(cases) if "witness-plate scar" in r["finding"]][0]
    assert row["verdict"] == NOT_CHECKED and NEEDS_3D in row["ours"]

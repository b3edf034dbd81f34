"""analysis.matrix: table and trend plots of a few synthetic case folders."""
import csv
import math

import numpy as np
import pytest

from analysis.matrix import run_matrix, speed_and_thickness
from synth_dumps import DX, M1, crater_plate, first_frame, join, particles, write_dump, write_log

CASES = {"v1_t1": (1.0e-3, 4), "v5_t1": (1.2e-3, 10), "v5_t2": (1.3e-3, 20)}  # ridge r, ejecta


def _make(folder, ridge, n_front, step=300):
    folder.mkdir()
    last = crater_plate(ridge, half=20, layers=5, bowl_radius=0.8e-3, bowl_depth=0.3e-3)
    front = particles(np.arange(n_front) * DX, np.zeros(n_front), np.full(n_front, 1e-3), cls=1,
                      v=(0.0, 0.0, 1000.0))
    rear = particles([0.0, DX], [0.0, 0.0], [-2e-3, -2e-3], cls=2, v=(0.0, 0.0, -2000.0))
    write_dump(folder / "dump.sphere_plate",
               [(0, 0.0, first_frame(20, 5)), (step, 1e-6, join(last, front, rear))])
    write_log(folder / "log.lammps", step, {"c_ej[2]": n_front * M1, "c_ej[4]": 2 * M1},
              surfaces=(-5 * DX, -DX))


def test_speed_and_thickness_from_folder_names():
    assert speed_and_thickness("v5_t1") == (5.0, 1.0)
    assert speed_and_thickness("run_v3.5_t2") == (3.5, 2.0)
    s, t = speed_and_thickness("impact")
    assert math.isnan(s) and math.isnan(t)


def test_matrix_table_and_plots(tmp_path):
    (tmp_path / "runs").mkdir()
    for name, (ridge, n) in CASES.items():
        _make(tmp_path / "runs" / name, ridge, n)
    _make(tmp_path / "runs" / "other", 1.1e-3, 3)          # no speed in the name: measured
    out = tmp_path / "out"
    rows, failures = run_matrix([str(tmp_path / "runs" / "v*_t*"), str(tmp_path / "runs" / "oth*")],
                                out)
    assert failures == 0 and len(rows) == 4
    table = list(csv.DictReader((out / "matrix.csv").open()))
    by_name = {r["case"]: r for r in table}
    assert [r["case"] for r in table] == ["other", "v1_t1", "v5_t1", "v5_t2"]  # by t, then v
    for name, (ridge, n) in CASES.items():
        row = by_name[name]
        assert abs(float(row["crater_diameter_mm"]) - 2e3 * ridge) <= 1e3 * DX
        # bowl 0.3 mm deep on the axis: the floor is the first layer at or below it (0.3 mm)
        assert row["crater_depth_status"] == "measured"
        assert float(row["crater_depth_mm"]) == pytest.approx(0.3, abs=1e-6)
        assert row["rear_crater_diameter_mm"] == ""                  # not perforated: empty cell
        assert float(row["rear_bulge_diameter_mm"]) == 0.0
        assert float(row["front_ejecta_mass_mg"]) == pytest.approx(n * M1 * 1e6)
        assert float(row["rear_ejecta_mass_mg"]) == pytest.approx(2 * M1 * 1e6)
        assert float(row["log_check_max_rel_diff"]) < 1e-9
        assert float(row["front_wp_largest_scar_mm"]) == pytest.approx(
            2e3 * (6 * n * DX ** 3 / math.pi) ** (1 / 3))
    assert float(by_name["v5_t2"]["speed_km_s"]) == 5.0
    assert float(by_name["other"]["speed_km_s"]) == pytest.approx(5.0)     # -vz of the sphere
    assert float(by_name["other"]["thickness_mm"]) == pytest.approx(0.5)   # 5 layers of 0.1 mm
    markdown = (out / "matrix.md").read_text()
    assert markdown.count("\n| v") == 3 and "crater_diameter_mm" in markdown
    header = markdown.splitlines()[2]
    for column in ("crater_depth_mm", "crater_depth_status", "rear_crater_diameter_mm",
                   "rear_bulge_diameter_mm"):
        assert f" {column} " in header, column
    for name in ("crater_diameter.png", "ejecta_mass.png", "front_scar.png",
                 "cases/v5_t1_crater.png", "cases/v5_t1_scars.png", "cases/v5_t1_cloud.png"):
        assert (out / name).stat().st_size > 1000, name


def test_a_broken_case_is_reported_and_the_others_still_run(tmp_path):
    _make(tmp_path / "v1_t1", 1.0e-3, 2)
    broken = tmp_path / "v3_t1"
    broken.mkdir()
    (broken / "dump.sphere_plate").write_text("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\nmany\n")
    messages = []

    class Log:
        def write(self, text):
            messages.append(text)

    rows, failures = run_matrix([str(tmp_path / "v*")], tmp_path / "out", log=Log())
    assert failures == 1 and len(rows) == 2
    bad = [r for r in rows if r["case"] == "v3_t1"][0]
    assert "v3_t1/dump.sphere_plate" in bad["error"] and "number of atoms" in bad["error"]
    assert any("v3_t1" in m for m in messages)

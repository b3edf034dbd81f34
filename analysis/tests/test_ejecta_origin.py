"""scripts/ejecta_origin.py: the ejecta's mass by the place it started at."""
import importlib.util
from pathlib import Path

import numpy as np
import pytest

from analysis.tests.synth_dumps import DX, RHO, join, rings, rz_plate, rz_sphere, write_rz_case

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "ejecta_origin.py"
spec = importlib.util.spec_from_file_location("ejecta_origin", SCRIPT)
ejecta_origin = importlib.util.module_from_spec(spec)
spec.loader.exec_module(ejecta_origin)


def test_front_ejecta_by_starting_radius(tmp_path):
    r, axial = rz_plate()                     # 24 rings out, 8 layers, top layer at -DX
    r_s, axial_s = rz_sphere()
    first = join(rings(r, axial), rings(r_s, axial_s, type_=2, cls=1, v=(0.0, -5000.0),
                                        fragment=2))
    # the top two layers at r < 10 DX leave to the front at 800 m/s; the sphere stays lodged
    leaving = (r < 10 * DX) & (axial > -2.5 * DX)
    # (moved out by 2 mm as well, so that binning by where they are now would put them all
    # in the outer bin; each ring keeps its mass)
    last = join(rings(np.where(leaving, r + 2e-3, r), np.where(leaving, axial + 3e-3, axial),
                      cls=np.where(leaving, 1, 0),
                      v=np.column_stack([np.zeros_like(r), np.where(leaving, 800.0, 0.0)])),
                rings(r_s, axial_s - 2 * DX, type_=2, cls=3, fragment=2))
    last["mass"] = first["mass"].copy()
    folder = write_rz_case(tmp_path / "v5_t1", first, last)
    rows = ejecta_origin.origin_rows(folder, "front", [0.0, 0.5, 100.0])
    # independently: each ring's mass 2 pi r rho0 dx^2 over the leaving rings' radii
    def ring_mass_mg(radii):
        return float(np.sum(2 * np.pi * radii * RHO[1] * DX ** 2)) * 1e6
    inner = leaving & (r < 0.5e-3)
    outer = leaving & (r >= 0.5e-3)
    assert [(row["type"], row["from_mm"], row["to_mm"]) for row in rows] == [(1, 0.0, 0.5),
                                                                              (1, 0.5, 100.0)]
    assert rows[0]["mass_mg"] == pytest.approx(ring_mass_mg(r[inner]), rel=1e-9)
    assert rows[1]["mass_mg"] == pytest.approx(ring_mass_mg(r[outer]), rel=1e-9)
    assert rows[0]["particles"] == inner.sum() == 10 and rows[1]["particles"] == outer.sum() == 10
    assert rows[0]["depth_mm"] == pytest.approx((0.0, DX * 1e3))     # the top two layers
    assert rows[0]["median_speed_km_s"] == pytest.approx(0.8)
    lodged = ejecta_origin.origin_rows(folder, "lodged", [0.0])
    assert [row["type"] for row in lodged] == [2] and lodged[0]["depth_mm"][1] < 0   # above


def test_bins_must_ascend(capsys):
    with pytest.raises(SystemExit):
        ejecta_origin.main(["nowhere", "--bins", "1,0.5"])
    assert "--bins 1,0.5: expected ascending distances" in capsys.readouterr().err

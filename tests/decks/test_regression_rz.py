"""Regression of the axisymmetric (RZ) impact model at the study's spacing, 2 ranks against 1.

v3_t1 and v7_t4 are rerun on 2 ranks and their answers compared with
tests/regression/rz_reference.json. The cases are examples/impact/in.impact with -var symmetry
axisymmetric at dx 0.05 mm on the 20 mm plate, read at 4 us (scripts/run_matrix.py --resolution
paper --time 4 --symmetry axisymmetric). The reference values are a run on 1 rank, this test runs
on 2, so it checks a code change and the rank-count independence at once. Compared
(tests/regression/collect.py, rz_answers): front crater diameter, hole diameter, crater and
intact-floor depth, the rear debris cloud's leading-edge and mean axial velocity, front and rear
ejecta mass, failed rings, within the tolerances stored in the reference per case and answer
(collect.py, tolerance: 3 x the spread measured under a +1e-4 relative change of the impact speed
and between 1 and 2 ranks, with floors of 0.02 mm for lengths, 4 plate rings at the axis for
masses and failed rings, 0.01 km/s for speeds); perforation must agree, no mass may be lost.
Fragment and witness-plate answers are left out: a fragment of the RZ model is a set of rings.

Cost: v3_t1 has 4158 rings (5792 steps), v7_t4 16 158 (8162 steps); the 1-rank reference runs
used 27 s and 170 s of CPU time, so about 2 minutes on 2 idle cores (131 s in the full suite;
measured 12.6 min with two other runs sharing the 2 cores, hence the ctest timeout of 1800 s).

To compare cases already run (e.g. after editing the reference by hand) without rerunning them:

    SPH_IMPACT_REGRESSION_RZ_FOLDER=<out>/paper_axisymmetric ctest --test-dir build -R regression_rz
"""
# ctest: mpi timeout 1800
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from analysis.matrix import speed_and_thickness
from deckrun import REPO

sys.path.insert(0, str(REPO / "tests" / "regression"))
from collect import rz_answers, spreads_of, tolerance, within  # noqa: E402

REFERENCE = json.loads((REPO / "tests" / "regression" / "rz_reference.json").read_text())
RUNNER = REPO / "scripts" / "run_matrix.py"
CASES = sorted(REFERENCE["cases"])
RANKS = int(os.environ.get("SPH_IMPACT_REGRESSION_RANKS", "2"))
FOLDER = os.environ.get("SPH_IMPACT_REGRESSION_RZ_FOLDER", "")
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


@pytest.fixture(scope="module")
def rerun(tmp_path_factory):
    """The reference's cases, one runner call per plate thickness, all into one new folder."""
    if FOLDER:
        return Path(FOLDER), f"cases of {FOLDER} (SPH_IMPACT_REGRESSION_RZ_FOLDER), not rerun"
    out = tmp_path_factory.mktemp("regression_rz")
    outputs = []
    for thickness in sorted({speed_and_thickness(c)[1] for c in CASES}):
        speeds = sorted(v for v, t in map(speed_and_thickness, CASES) if t == thickness)
        command = [sys.executable, str(RUNNER), "--resolution", REFERENCE["resolution"],
                   "--time", f"{REFERENCE['time_us']:g}", "--symmetry", REFERENCE["symmetry"],
                   "--ranks", str(RANKS), "--out", str(out), "--analyse",
                   "--speeds", ",".join(f"{v:g}" for v in speeds), "--thicknesses", f"{thickness:g}"]
        proc = subprocess.run(command, env=ENV, capture_output=True, text=True, timeout=3600)
        assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
        outputs.append(proc.stdout)
    return out / f"{REFERENCE['resolution']}_{REFERENCE['symmetry']}", "\n".join(outputs)


def test_reference_is_complete():
    """Every case has a tolerance for every compared answer and a value for it; the fragments and
    witness plates are out; every tolerance is at least the rule's (collect.tolerance of one case:
    3 x the spreads measured for it, at least the floor), to its rounding to 4 digits."""
    names = set(REFERENCE["tolerances"][CASES[0]])
    floors = REFERENCE["measured_spread"]["floors"]
    assert floors["mg"] == pytest.approx(4 * REFERENCE["axis_ring_mass_mg"])
    for case, ref in REFERENCE["cases"].items():
        assert "largest_fragment_mass_mg" not in ref, case
        assert "front_wp_largest_scar_mm" not in ref, case
        assert set(REFERENCE["tolerances"][case]) == names, case
        for name in names:
            assert name in ref, f"{case}: {name}"
            assert name in REFERENCE["measured_spread"]["cases"][case], f"{case}: {name}"
            allowed = REFERENCE["tolerances"][case][name]["abs"]
            rule = tolerance(name, spreads_of(REFERENCE, name, case), floors, relative=())["abs"]
            assert allowed >= rule * (1 - 1e-3), f"{case}: {name} {allowed} < {rule}"


@pytest.mark.parametrize("case", CASES)
def test_case_matches_reference(rerun, case):
    root, output = rerun
    assert (root / case / "impact.done").is_file(), output[-2000:]
    got = rz_answers(root / case)
    ref = REFERENCE["cases"][case]
    analysed = json.loads((root / case / "analysis" / "answers.json").read_text())
    assert analysed["symmetry"] == "axisymmetric"
    assert analysed["dx_mm"] == pytest.approx(0.05)
    # nothing is lost (initial - target - ejecta, round-off only) and the run reached the read-out
    assert abs(got["lost_mass_mg"]) < 1e-6
    assert got["time_us"] >= REFERENCE["time_us"]
    # the dump's ring masses match the compute's thermo columns to round-off
    assert analysed["log_check_max_rel_diff"] < 1e-8, analysed["log_check_worst"]
    assert analysed["crater_found"] and analysed["crater_diameter_mm"] > 1.0
    problems = []
    if got["perforated"] != ref["perforated"]:
        problems.append(f"perforated: {got['perforated']} (reference {ref['perforated']})")
    for name in REFERENCE["tolerances"][case]:
        ok, text = within(REFERENCE["tolerances"][case][name], name, got[name], ref[name])
        if not ok:
            problems.append(text)
    assert not problems, f"{case}: " + "; ".join(problems)

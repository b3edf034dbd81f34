"""Regression of the `quick` matrix (examples/impact, scripts/run_matrix.py): rerun cases and compare
their answers with tests/regression/quick_reference.json, within the tolerances stored there: front
crater diameter, perforated, hole diameter, crater depth, the largest scar on the front and on the
rear witness plate, the rear debris cloud's leading-edge and mean axial velocity, front and rear
ejecta mass, largest fragment, failed particles, no lost mass (tests/regression/collect.py,
answers). The tolerances are 3 x the spread measured under a +1e-4 relative change of the impact
speed and between 1 and 2 ranks (measured_spread.cases), at least a floor, or the earlier physics'
where larger; a case whose spread is beyond the matrix's tolerance has its own (case_tolerances;
collect.py, matrix_tolerances; doc/impact_decks.md, "Regression"). The reference values are the
matrix run on 1 rank, this test runs on 2, so it checks a code change and the rank-count
independence at once.

The references are the quarter model (the reference's "symmetry", scripts/run_matrix.py --symmetry):
the quick preset's model (doc/results_3d.md, "The quick matrix, quarter model"). CI runs the
thinnest plate at 1, 3, 5, 7 and 10 km/s, the 2 mm plate at 5 km/s (at the ballistic limit) and
the 4 mm plate at 7 km/s (cratered, not perforated: the crater depth): about 4 minutes on 2 idle
cores (the five cases before v7_t1 and v7_t4 took 103 s in the full suite; the seven took 12.2
minutes under a load that made each case 3.2 x slower). The whole matrix on demand, about 11
minutes on 2 idle cores (estimated from the cases' 1-rank times, 1585 s in all, as the CI cases'
2-rank time is 0.42 of theirs), within the test's ctest timeout of 3600 s (this file's "ctest:"
line) also on a loaded machine:

    SPH_IMPACT_REGRESSION=full ctest --test-dir build -R regression_quick --output-on-failure

To compare cases already run (e.g. after adding answers to the reference) without rerunning them:

    SPH_IMPACT_REGRESSION_FOLDER=<out>/quick_quarter ctest --test-dir build -R regression_quick
"""
# ctest: mpi timeout 3600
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
from collect import allowed_of, answers, matrix_tolerances, within  # noqa: E402

REFERENCE = json.loads((REPO / "tests" / "regression" / "quick_reference.json").read_text())
RUNNER = REPO / "scripts" / "run_matrix.py"
SUBSET = ["v1_t1", "v3_t1", "v5_t1", "v7_t1", "v10_t1", "v5_t2", "v7_t4"]
SYMMETRY = REFERENCE.get("symmetry", "none")
FULL = os.environ.get("SPH_IMPACT_REGRESSION", "") == "full"
CASES = sorted(REFERENCE["cases"]) if FULL else SUBSET
RANKS = int(os.environ.get("SPH_IMPACT_REGRESSION_RANKS", "2"))
FOLDER = os.environ.get("SPH_IMPACT_REGRESSION_FOLDER", "")
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


@pytest.fixture(scope="module")
def rerun(tmp_path_factory):
    """The cases in one runner call per plate thickness (each call runs its speeds on that plate:
    the cases asked for, no others), all into one new folder."""
    if FOLDER:
        return Path(FOLDER), f"cases of {FOLDER} (SPH_IMPACT_REGRESSION_FOLDER), not rerun"
    out = tmp_path_factory.mktemp("regression")
    outputs = []
    for thickness in sorted({speed_and_thickness(c)[1] for c in CASES}):
        speeds = sorted(v for v, t in map(speed_and_thickness, CASES) if t == thickness)
        command = [sys.executable, str(RUNNER), "--resolution", "quick", "--ranks", str(RANKS),
                   "--out", str(out), "--analyse", "--symmetry", SYMMETRY,
                   "--speeds", ",".join(f"{v:g}" for v in speeds), "--thicknesses", f"{thickness:g}"]
        proc = subprocess.run(command, env=ENV, capture_output=True, text=True, timeout=6 * 3600)
        assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
        outputs.append(proc.stdout)
    return out / ("quick" if SYMMETRY == "none" else f"quick_{SYMMETRY}"), "\n".join(outputs)


def test_reference_is_complete():
    """Every case has a value (None where the case has no such answer) for every compared answer,
    every CI case a measured spread, and every tolerance is at least the rule's (collect.py,
    matrix_tolerances: 3 x the spreads stored in measured_spread.cases, at least the floors; a
    case's own where it has one), to the rule's rounding to 4 digits."""
    for case, ref in REFERENCE["cases"].items():
        missing = [name for name in REFERENCE["tolerances"] if name not in ref]
        assert not missing, f"{case}: {missing}"
    for case in SUBSET:
        assert case in REFERENCE["measured_spread"]["cases"], f"{case}: no measured spread"
    matrix, cases = matrix_tolerances(REFERENCE)
    stored = {(None, n): t for n, t in REFERENCE["tolerances"].items()}
    stored.update({(c, n): t for c, own in REFERENCE.get("case_tolerances", {}).items()
                   for n, t in own.items()})
    rules = {(None, n): t for n, t in matrix.items()}
    rules.update({(c, n): t for c, own in cases.items() for n, t in own.items()})
    for key, rule in rules.items():
        assert key in stored, f"{key}: no tolerance stored"
        for part, value in rule.items():
            assert stored[key].get(part, 0.0) >= value * (1 - 1e-3), f"{key}: {stored[key]} < {rule}"


@pytest.mark.parametrize("case", CASES)
def test_case_matches_reference(rerun, case):
    root, output = rerun
    assert (root / case / "impact.done").is_file(), output[-2000:]
    got = answers(root / case)
    ref = REFERENCE["cases"][case]
    # nothing is lost: the compute's lost mass (initial - target - ejecta) is round-off only
    assert abs(got["lost_mass_mg"]) < 1e-6
    assert got["time_us"] >= REFERENCE["time_us"]
    # the analysis of a real run makes physical sense: the crater is wider than the 1 mm projectile
    # and the dump's mass bookkeeping matches the compute's thermo columns to round-off
    analysed = json.loads((root / case / "analysis" / "answers.json").read_text())
    assert analysed["crater_found"] and analysed["crater_diameter_mm"] > 1.0
    assert analysed["log_check_max_rel_diff"] < 1e-8, analysed["log_check_worst"]
    problems = []
    for name in REFERENCE["tolerances"]:
        ok, text = within(allowed_of(REFERENCE, case, name), name, got[name], ref[name])
        if not ok:
            problems.append(text)
    # perforation is a yes/no answer: it must agree unless the reference marks it borderline
    if got["perforated"] != ref["perforated"] and not ref.get("perforation_borderline", False):
        problems.append(f"perforated: {got['perforated']} (reference {ref['perforated']})")
    assert not problems, f"{case}: " + "; ".join(problems)

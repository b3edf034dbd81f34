"""Regression of the `quick` matrix (examples/impact, scripts/run_matrix.py): rerun cases and compare
their answers (front crater diameter, perforated, front and rear ejecta mass, largest fragment, no
lost mass) with tests/regression/quick_reference.json, within the tolerances stored there. Those
come from the measured spread between rank counts (doc/impact_decks.md, "Regression"); the
reference values are the matrix run on 1 rank, this test runs on 2, so it checks a code change and
the rank-count independence at once.

The references are the quarter model (the reference's "symmetry", scripts/run_matrix.py --symmetry):
the quick preset's model (doc/results_3d.md, "The quick matrix, quarter model"). CI runs the
thinnest plate at 1, 3, 5 and 10 km/s and the 2 mm plate at 5 km/s, at the ballistic limit (about
4 minutes on 2 cores). The whole matrix on demand (about 20 minutes on 2 cores):

    SPH_IMPACT_REGRESSION=full ctest --test-dir build -R regression --output-on-failure
"""
# ctest: mpi
from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from analysis.matrix import speed_and_thickness
from deckrun import REPO

sys.path.insert(0, str(REPO / "tests" / "regression"))
from collect import answers, within  # noqa: E402

REFERENCE = json.loads((REPO / "tests" / "regression" / "quick_reference.json").read_text())
RUNNER = REPO / "scripts" / "run_matrix.py"
SUBSET = ["v1_t1", "v3_t1", "v5_t1", "v10_t1", "v5_t2"]
SYMMETRY = REFERENCE.get("symmetry", "none")
FULL = os.environ.get("SPH_IMPACT_REGRESSION", "") == "full"
CASES = sorted(REFERENCE["cases"]) if FULL else SUBSET
RANKS = int(os.environ.get("SPH_IMPACT_REGRESSION_RANKS", "2"))
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


@pytest.fixture(scope="module")
def rerun(tmp_path_factory):
    """The cases in one runner call per plate thickness (each call runs its speeds on that plate:
    the cases asked for, no others), all into one new folder."""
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
        ok, text = within(REFERENCE["tolerances"][name], name, got[name], ref[name])
        if not ok:
            problems.append(text)
    # perforation is a yes/no answer: it must agree unless the reference marks it borderline
    if got["perforated"] != ref["perforated"] and not ref.get("perforation_borderline", False):
        problems.append(f"perforated: {got['perforated']} (reference {ref['perforated']})")
    assert not problems, f"{case}: " + "; ".join(problems)

"""The regression answers of one finished case folder of scripts/run_matrix.py (--analyse).

    answers(folder) -> dict of the regression quantities

From the analysis (<folder>/analysis/answers.json, `python3 -m analysis all`): front crater
diameter, perforated, hole diameter. From the compute's last thermo row of log.lammps (compute
sph/ejecta `ej`): front and rear ejecta mass and the largest fragment mass
(front_ejecta_mass, rear_ejecta_mass, largest_fragment_mass, kg -> mg), the lost mass
(lost_mass) and the number of failed particles (failed_particles); a log of an older run has them
as c_ej[2], c_ej[4], c_ej[6], c_ej[10] and f_damage, which the thermo table finds under the same
names (analysis/columns.py).

    rz_answers(folder) -> the same for an axisymmetric case (tests/regression/rz_reference.json)

rz_answers leaves out the largest fragment (in the axisymmetric model a fragment is a set of
rings: its mass is not a fragment's) and adds the crater depth and the intact-floor depth of the
analysis (None when perforated).

Run as a script it writes the cases of the reference file from a matrix folder:

    /usr/bin/python3 tests/regression/collect.py <matrix out>/quick_quarter > cases.json
    /usr/bin/python3 tests/regression/collect.py --rz <matrix out>/paper_axisymmetric > cases.json

(only the cases: quick_reference.json keeps its other fields, "about", "symmetry", the measured
spreads and the tolerances, which are written by hand; merge the cases into it)
"""
from __future__ import annotations

import json
import math
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO))

from analysis.lammps_log import read_thermo  # noqa: E402

MG = 1.0e6      # kg -> mg
QUANTITIES = ("crater_diameter_mm", "perforated", "hole_diameter_mm", "front_ejecta_mass_mg",
              "rear_ejecta_mass_mg", "largest_fragment_mass_mg", "lost_mass_mg", "failed_particles",
              "time_us")


def answers(folder: str | Path) -> dict[str, object]:
    folder = Path(folder)
    analysed = json.loads((folder / "analysis" / "answers.json").read_text())
    last = read_thermo(folder / "log.lammps")[-1]
    result = {
        "crater_diameter_mm": analysed.get("crater_diameter_mm"),
        "perforated": bool(analysed.get("perforated")),
        "hole_diameter_mm": analysed.get("hole_diameter_mm"),
        "front_ejecta_mass_mg": last.last("front_ejecta_mass") * MG,
        "rear_ejecta_mass_mg": last.last("rear_ejecta_mass") * MG,
        "largest_fragment_mass_mg": last.last("largest_fragment_mass") * MG,
        "lost_mass_mg": last.last("lost_mass") * MG,
        "failed_particles": int(last.last("failed_particles")),
        "time_us": last.last("Time") * 1e6,
    }
    for key, value in result.items():
        if isinstance(value, float) and math.isnan(value):
            result[key] = None
    return result


RZ_DEPTHS = ("crater_depth_mm", "crater_intact_depth_mm")


def rz_answers(folder: str | Path) -> dict[str, object]:
    folder = Path(folder)
    analysed = json.loads((folder / "analysis" / "answers.json").read_text())
    if analysed.get("symmetry") != "axisymmetric":
        raise ValueError(f"{folder}: symmetry {analysed.get('symmetry')!r}, not axisymmetric")
    result = answers(folder)
    del result["largest_fragment_mass_mg"]
    for key in RZ_DEPTHS:
        result[key] = analysed.get(key)
    return result


def within(tolerance: dict, name: str, value, reference) -> tuple[bool, str]:
    """Is a rerun's answer within its tolerance ({"abs": ..., "rel": ...}: the larger allowance)
    of the reference's? With a message for the test's report. None (no such answer) matches None
    only."""
    if reference is None or value is None:
        return value is reference, f"{name}: {value} (reference {reference})"
    allowed = max(tolerance.get("abs", 0.0), tolerance.get("rel", 0.0) * abs(reference))
    return abs(value - reference) <= allowed, (
        f"{name}: {value:.6g} vs reference {reference:.6g} (allowed +-{allowed:.3g})")


def main(argv: list[str]) -> int:
    rz = bool(argv) and argv[0] == "--rz"
    if rz:
        argv = argv[1:]
    if len(argv) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    root = Path(argv[0])
    cases = {}
    for folder in sorted(root.glob("v*_t*")):
        if (folder / "impact.done").is_file() and (folder / "analysis" / "answers.json").is_file():
            cases[folder.name] = rz_answers(folder) if rz else answers(folder)
    json.dump({"cases": cases}, sys.stdout, indent=1, sort_keys=True)
    print()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

"""The regression answers of one finished case folder of scripts/run_matrix.py (--analyse).

    answers(folder) -> dict of the regression quantities

From the analysis (<folder>/analysis/answers.json, `python3 -m analysis all`): front crater
diameter, perforated, hole diameter, crater depth (None when perforated), the largest scar on the
front and the rear witness plate (None without a fragment there) and the rear debris cloud's
leading-edge and mean axial velocity (None without rear debris). From the compute's last thermo
row of log.lammps (compute sph/ejecta `ej`): front and rear ejecta mass and the largest fragment
mass (front_ejecta_mass, rear_ejecta_mass, largest_fragment_mass, kg -> mg), the lost mass
(lost_mass) and the number of failed particles (failed_particles); a log of an older run has them
as c_ej[2], c_ej[4], c_ej[6], c_ej[10] and f_damage, which the thermo table finds under the same
names (analysis/columns.py).

    rz_answers(folder) -> the same for an axisymmetric case (tests/regression/rz_reference.json)

rz_answers leaves out the largest fragment (in the axisymmetric model a fragment is a set of
rings: its mass is not a fragment's) and the witness plates (the RZ analysis has none), and adds
the intact-floor depth of the analysis (None when perforated).

    within(tolerance, name, value, reference)      is a rerun's answer within its tolerance?
    tolerance(name, spreads, floors)               the tolerance rule: 3 x the measured spread
    matrix_tolerances(reference)                   the rule for every answer of a quick reference

Run as a script:

    /usr/bin/python3 tests/regression/collect.py <matrix out>/quick_quarter > cases.json
    /usr/bin/python3 tests/regression/collect.py --rz <matrix out>/paper_axisymmetric > cases.json

writes the cases of a reference file from a matrix folder (only the cases: the reference keeps its
other fields, "about", "symmetry", the measured spreads and the tolerances; merge the cases into
it);

    /usr/bin/python3 tests/regression/collect.py --add tests/regression/quick_reference.json <matrix out>/quick_quarter

adds to the reference's cases the answers they lack, from the finished cases of the folder (the
runs the reference was made from, or reruns with the same plugin): an answer the reference has is
kept and must equal the folder's (else nothing is written);

    /usr/bin/python3 tests/regression/collect.py --spread [--rz] [--ranks] <matrix out>/quick_quarter <rerun out>/quick_quarter

prints each rerun's answers minus the reference run's (lengths mm, masses mg, speeds km/s, failed
particles) as measured_spread.cases keeps them: case -> answer -> {"speed_1e-4": difference}, the
rerun matched to its case by its name without the perturbed digits of the speed (v7.0007_t4 ->
v7_t4: the runs of `scripts/run_matrix.py --speeds 7.0007 --thicknesses 4`; the runner refuses
`--var speed=...`); with --ranks {"two_ranks": difference}, reruns of the same cases on another
rank count (e.g. the folders the regression test ran);

    /usr/bin/python3 tests/regression/collect.py --tolerances tests/regression/quick_reference.json

prints the tolerances the rule (`tolerance`) gives from the reference's measured_spread.cases and
measured_spread.floors: for the quick matrix one per answer and those of the cases with their own
(`matrix_tolerances`), for the RZ reference one per case and answer. The stored tolerances are at
least these (the reference tests check it); the quick matrix keeps the earlier physics' where
larger.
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
QUANTITIES = ("crater_diameter_mm", "perforated", "hole_diameter_mm", "crater_depth_mm",
              "front_wp_largest_scar_mm", "rear_wp_largest_scar_mm",
              "rear_leading_edge_velocity_km_s", "rear_mean_axial_velocity_km_s",
              "front_ejecta_mass_mg", "rear_ejecta_mass_mg", "largest_fragment_mass_mg",
              "lost_mass_mg", "failed_particles", "time_us")
WITNESS = ("front_wp_largest_scar_mm", "rear_wp_largest_scar_mm")


def answers(folder: str | Path) -> dict[str, object]:
    folder = Path(folder)
    analysed = json.loads((folder / "analysis" / "answers.json").read_text())
    last = read_thermo(folder / "log.lammps")[-1]
    result = {
        "crater_diameter_mm": analysed.get("crater_diameter_mm"),
        "perforated": bool(analysed.get("perforated")),
        "hole_diameter_mm": analysed.get("hole_diameter_mm"),
        "crater_depth_mm": analysed.get("crater_depth_mm"),
        "front_wp_largest_scar_mm": analysed.get("front_wp_largest_scar_mm"),
        "rear_wp_largest_scar_mm": analysed.get("rear_wp_largest_scar_mm"),
        "rear_leading_edge_velocity_km_s": analysed.get("rear_leading_edge_velocity_km_s"),
        "rear_mean_axial_velocity_km_s": analysed.get("rear_mean_axial_velocity_km_s"),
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
    for key in ("largest_fragment_mass_mg", *WITNESS):
        del result[key]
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


# answers whose tolerance is relative to the reference value (with the floor as its absolute
# part): masses, counts, speeds; lengths are absolute
RELATIVE = ("mg", "particles", "km_s")
SPREAD_FACTOR = 3.0


def unit(name: str) -> str:
    """The unit an answer's name ends in: mm, mg, km_s, particles."""
    return "km_s" if name.endswith("_km_s") else name.rsplit("_", 1)[1]


def tolerance(name: str, spreads: list[tuple[float, float]], floors: dict[str, float],
              relative: tuple[str, ...] = RELATIVE) -> dict:
    """The tolerance of one answer from its measured spreads, [(rerun - reference, reference)]
    (a +1e-4 relative change of the impact speed, another rank count; None where the answer has
    no value): 3 x the largest spread, at least the floor of its unit. Lengths absolute
    ({"abs": max(floor, 3 x |spread|)}); masses, counts and speeds relative ({"rel": 3 x
    |spread| / |reference| of the spreads beyond the floor, "abs": floor}), so that one tolerance
    fits every case of a matrix;
    relative=() for a tolerance of one case (all absolute, as in rz_reference.json). `within`
    applies it (the larger of the two parts)."""
    floor = floors[unit(name)]
    measured = [(abs(d), abs(r)) for d, r in spreads if d is not None and r is not None]
    if unit(name) in relative:      # (a spread of a zero reference goes to the absolute part;
        # one that the floor covers does not widen the relative part)
        rel = max((SPREAD_FACTOR * d / r for d, r in measured
                   if r > 0 and SPREAD_FACTOR * d > floor), default=0.0)
        allowed = max([floor] + [SPREAD_FACTOR * d for d, r in measured if r == 0])
        return {"rel": _up(rel), "abs": _up(allowed)}
    return {"abs": _up(max([floor] + [SPREAD_FACTOR * d for d, _ in measured]))}


def _up(value: float) -> float:
    """Rounded up to 4 significant digits (never below the rule's value)."""
    if value <= 0:
        return 0.0
    digits = 3 - math.floor(math.log10(value))
    return math.ceil(value * 10.0 ** digits - 1e-6) / 10.0 ** digits


def spreads_of(reference: dict, name: str, cases=None) -> list[tuple[float, float]]:
    """The measured spreads of one answer stored in a reference (measured_spread.cases: case ->
    answer -> how ("speed_1e-4", "two_ranks") -> rerun - reference), of the cases named (a name
    or a collection; all when None), each with the case's reference value."""
    if isinstance(cases, str):
        cases = (cases,)
    found = []
    for case, by_answer in reference["measured_spread"].get("cases", {}).items():
        if cases is None or case in cases:
            for value in by_answer.get(name, {}).values():
                if value is not None:
                    found.append((value, reference["cases"][case][name]))
    return found


def matrix_tolerances(reference: dict) -> tuple[dict, dict]:
    """The tolerances the rule gives for a matrix reference (quick_reference.json), returned as
    (per answer, per case and answer). An answer with a kept tolerance (measured_spread.
    kept_tolerances: those of the earlier physics and earlier spreads) keeps it, widened where
    the rule over the measured cases it covers asks for more; a measured case whose spread it
    does not cover (3 x the spread beyond its allowance for that case's value, past the rounding)
    gets its own tolerance of that answer (the rule for that case alone, all absolute), so that a
    case that reacts to round-off by a jump (a piece of plate at the hole's edge that detaches or
    not) does not widen every case's. An answer without a kept tolerance takes the rule over all
    measured cases."""
    floors = reference["measured_spread"]["floors"]
    kept = reference["measured_spread"].get("kept_tolerances", {})
    spread_cases = reference["measured_spread"]["cases"]
    names = sorted({n for by_answer in spread_cases.values() for n in by_answer})
    matrix, own = {}, {}
    for name in names:
        covered = list(spread_cases)
        if name in kept:
            for case in spread_cases:
                value = reference["cases"][case][name]
                allowance = max(kept[name].get("abs", 0.0),
                                kept[name].get("rel", 0.0) * abs(value or 0.0))
                needed = max([SPREAD_FACTOR * abs(d) for d, _ in spreads_of(reference, name, case)],
                             default=0.0)
                if needed > allowance * (1 + 1e-3):
                    covered.remove(case)
                    own.setdefault(case, {})[name] = tolerance(
                        name, spreads_of(reference, name, case), floors, relative=())
        rule = tolerance(name, spreads_of(reference, name, covered), floors)
        matrix[name] = {part: max(value, kept.get(name, {}).get(part, 0.0))
                        for part, value in rule.items()}
    return matrix, own


def allowed_of(reference: dict, case: str, name: str) -> dict:
    """The stored tolerance of one answer of one case: the case's own if it has one, else the
    matrix's."""
    return reference.get("case_tolerances", {}).get(case, {}).get(name,
                                                                  reference["tolerances"][name])


def nominal_case(name: str) -> str:
    """v7.0007_t4 -> v7_t4: the case a perturbed-speed rerun belongs to."""
    speed, thickness = name[1:].split("_t", 1)
    return f"v{float(speed):.3g}_t{thickness}"


def differences(got: dict, ref: dict) -> dict:
    """rerun - reference of every numeric answer both have (None where either has none)."""
    result = {}
    for key in got:
        if key in ("perforated", "time_us", "lost_mass_mg") or key not in ref:
            continue
        a, b = got[key], ref[key]
        result[key] = None if a is None or b is None else round(a - b, 10)
    return result


def finished(root: Path, rz: bool) -> dict[str, dict]:
    """The answers of the finished and analysed cases of a matrix folder, by folder name."""
    cases = {}
    for folder in sorted(root.glob("v*_t*")):
        if (folder / "impact.done").is_file() and (folder / "analysis" / "answers.json").is_file():
            cases[folder.name] = rz_answers(folder) if rz else answers(folder)
    return cases


def add(reference_file: Path, root: Path) -> int:
    """Add the answers the reference's cases lack from the folder's (see the module doc)."""
    reference = json.loads(reference_file.read_text())
    rz = reference.get("symmetry") == "axisymmetric"
    found = finished(root, rz)
    conflicts, added = [], []
    for case, got in found.items():
        ref = reference["cases"].setdefault(case, {})
        for key, value in got.items():
            if key not in ref:
                ref[key] = value
                added.append(f"{case}.{key}")
            elif ref[key] != value:
                conflicts.append(f"{case}.{key}: reference {ref[key]!r}, folder {value!r}")
    if conflicts:
        print("collect: not written, the folder's runs are not the reference's:\n  "
              + "\n  ".join(conflicts), file=sys.stderr)
        return 1
    reference_file.write_text(json.dumps(reference, indent=1) + "\n")
    print(f"collect: {len(added)} answers added to {reference_file} from {len(found)} cases: "
          + ", ".join(added))
    return 0


def main(argv: list[str]) -> int:
    mode = argv[0] if argv and argv[0].startswith("--") else ""
    args = argv[1:] if mode else argv
    if mode == "--add" and len(args) == 2:
        return add(Path(args[0]), Path(args[1]))
    if mode == "--spread" and 2 <= len(args) <= 4:
        rz = "--rz" in args
        how = "two_ranks" if "--ranks" in args else "speed_1e-4"
        args = [a for a in args if a not in ("--rz", "--ranks")]
        refs = finished(Path(args[0]), rz)
        spread = {}
        for name, got in finished(Path(args[1]), rz).items():
            case = name if how == "two_ranks" else nominal_case(name)
            if case in refs and (case == name) == (how == "two_ranks"):
                spread[case] = {k: {how: d} for k, d in differences(got, refs[case]).items()}
        json.dump(spread, sys.stdout, indent=1)
        print()
        return 0
    if mode == "--tolerances" and len(args) == 1:
        reference = json.loads(Path(args[0]).read_text())
        floors = reference["measured_spread"]["floors"]
        spread_cases = reference["measured_spread"]["cases"]
        names = sorted({n for by_answer in spread_cases.values() for n in by_answer})
        if reference.get("symmetry") == "axisymmetric":     # one tolerance per case and answer
            result = {case: {n: tolerance(n, spreads_of(reference, n, case), floors, relative=())
                             for n in names} for case in spread_cases}
        else:                                                # one per answer for the matrix
            matrix, cases = matrix_tolerances(reference)
            result = {"tolerances": matrix, "case_tolerances": cases}
        json.dump(result, sys.stdout, indent=1)
        print()
        return 0
    if mode in ("", "--rz") and len(args) == 1:
        json.dump({"cases": finished(Path(args[0]), mode == "--rz")}, sys.stdout, indent=1,
                  sort_keys=True)
        print()
        return 0
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

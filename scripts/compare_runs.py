#!/usr/bin/env python3
"""Compare two folders of run_matrix cases made with two builds: are the answers the same?

    /usr/bin/python3 scripts/compare_runs.py <before>/quick_quarter <after>/quick_quarter

For every case folder present in both (with analysis/answers.json, as `run_matrix.py --analyse`
writes it), compares
  - every answer of analysis/answers.json key by key (nested records as dotted keys): the
    largest relative difference of each numeric answer over the cases, |a - b| / max(|a|, |b|),
    and the non-numeric ones (verdicts, statuses) that differ; the run record's software
    section (plugin version and build) is left out, as it names the two builds;
  - every value of every thermo row of log.lammps but the CPU column (wall time);
  - the dump files (dump.impact*) byte for byte.
Prints the table of the largest differences. Exit status as diff's: 0 when everything compared is
the same (every answer, every thermo value, every dump), 1 when something differs, 2 when a case
of one folder is missing in the other or a log has another number of rows or columns, so that a
partial run is not taken for an identical one.
This is the check behind "answers unchanged" when a change is meant not to change results
(doc/benchmarks.md).
"""
from __future__ import annotations

import argparse
import filecmp
import json
import math
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from analysis.lammps_log import read_thermo  # noqa: E402

WALL_TIME_COLUMNS = {"CPU", "Cpu", "cpu", "CPULeft", "Elapsed", "Elaplong"}


def relative(a: float, b: float) -> float:
    if math.isnan(a) and math.isnan(b):
        return 0.0
    scale = max(abs(a), abs(b))
    return 0.0 if scale == 0 else abs(a - b) / scale


# the run record's description of the build that made the run: differs by construction
BUILD_KEYS = ("run_record.software.",)


def flatten(answers: dict, prefix: str = "") -> dict:
    flat = {}
    for key, value in answers.items():
        if isinstance(value, dict):
            flat.update(flatten(value, f"{prefix}{key}."))
        else:
            flat[f"{prefix}{key}"] = value
    return flat


def numeric(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def compare_thermo(a: Path, b: Path, problems: list[str]) -> float:
    runs_a, runs_b = read_thermo(a), read_thermo(b)
    if len(runs_a) != len(runs_b):
        problems.append(f"{a.parent.name}: {len(runs_a)} thermo tables against {len(runs_b)}")
    worst = 0.0
    for ta, tb in zip(runs_a, runs_b):
        if ta.columns != tb.columns:
            problems.append(f"{a.parent.name}: thermo columns differ")
            continue
        for name in ta.columns:
            if name in WALL_TIME_COLUMNS:
                continue
            ca, cb = ta.data[name], tb.data[name]
            if len(ca) != len(cb):
                problems.append(f"{a.parent.name}: {len(ca)} thermo rows against {len(cb)}")
                break
            for x, y in zip(ca, cb):
                worst = max(worst, relative(float(x), float(y)))
    return worst


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("before", type=Path)
    parser.add_argument("after", type=Path)
    args = parser.parse_args(argv)

    def cases(folder: Path) -> set[str]:
        return {p.name for p in folder.iterdir() if (p / "analysis" / "answers.json").is_file()}

    in_a, in_b = cases(args.before), cases(args.after)
    problems = [f"{c}: only in {args.before}" for c in sorted(in_a - in_b)]
    problems += [f"{c}: only in {args.after}" for c in sorted(in_b - in_a)]
    common = sorted(in_a & in_b)
    if not common:
        print("compare_runs: no case with analysis/answers.json in both folders", file=sys.stderr)
        return 2
    worst: dict[str, tuple[float, str]] = {}
    differing: list[str] = []
    thermo_worst, dumps_same, dumps_differ = 0.0, 0, 0
    for case in common:
        a, b = args.before / case, args.after / case
        answers_a = flatten(json.loads((a / "analysis" / "answers.json").read_text()))
        answers_b = flatten(json.loads((b / "analysis" / "answers.json").read_text()))
        for key in sorted(set(answers_a) | set(answers_b)):
            if key.startswith(BUILD_KEYS):
                continue
            va, vb = answers_a.get(key), answers_b.get(key)
            if numeric(va) and numeric(vb):
                rel = relative(float(va), float(vb))
                if key not in worst or rel > worst[key][0]:
                    worst[key] = (rel, case)
            elif va != vb:
                differing.append(f"{case} {key}: {va!r} against {vb!r}")
        if (a / "log.lammps").is_file() and (b / "log.lammps").is_file():
            thermo_worst = max(thermo_worst, compare_thermo(a / "log.lammps", b / "log.lammps",
                                                            problems))
        else:
            problems.append(f"{case}: log.lammps missing")
        for dump in sorted(a.glob("dump.impact*")):
            other = b / dump.name
            if not other.is_file():
                problems.append(f"{case}: {dump.name} only in {args.before}")
            elif filecmp.cmp(dump, other, shallow=False):
                dumps_same += 1
            else:
                dumps_differ += 1
    print(f"cases compared: {len(common)}")
    print(f"dump files identical to the byte: {dumps_same}, different: {dumps_differ}")
    print(f"largest relative difference of a thermo value (CPU column left out): {thermo_worst:.3g}")
    print(f"non-numeric answers that differ: {len(differing)}")
    for line in differing:
        print(f"  {line}")
    print("largest relative difference of each numeric answer (case):")
    for key, (rel, case) in sorted(worst.items()):
        print(f"  {key:45s} {rel:.3g} ({case})")
    for line in problems:
        print(f"compare_runs: {line}", file=sys.stderr)
    if problems:
        return 2
    same = (dumps_differ == 0 and thermo_worst == 0.0 and not differing
            and all(rel == 0.0 for rel, _ in worst.values()))
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())

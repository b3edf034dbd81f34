#!/usr/bin/env python3
"""Compare axisymmetric (RZ) answers with the stored quarter-model (3D) answers at equal spacing.

    scripts/compare_rz_3d.py [RZ ...] [--side 8|20] [--spread DIR]

Each RZ argument is a finished case folder of scripts/run_matrix.py --symmetry axisymmetric
--analyse (its analysis/answers.json is read) or such an answers.json itself; without arguments
the kept copies are read: doc/data/rz_vs_3d/dx<dx>/<case>.json (8 mm plate) or
doc/data/rz_vs_3d/side20/dx<dx>/<case>.json (--side 20). The 3D answer of the same case and
spacing is looked up, for the 8 mm plate, in doc/data/quick_quarter/<case>/answers.json and
doc/data/resolution/<case>/dx<dx>.json, for the 20 mm plate in
doc/data/study_plate/<case>/dx<dx>.json and doc/data/plate/<case>/side20_held.json (quarter
models only). An answer missing from all is "not stored", a case or spacing missing from all is
"no 3D run". Both models must be read at the same simulated time (within 0.01 us) on the same
plate thickness; a case folder's plate side (its impact.done) must be --side.

Prints one markdown table per case: RZ value, 3D value and (RZ - 3D) / 3D for every spacing found,
|difference| > 10 % in bold (doc/results_rz.md).

--spread DIR adds, per spacing, the change of every RZ answer when the case is rerun with the
impact speed changed a little: DIR/dx<dx>/*.json (or case folders) are those reruns
(doc/data/rz_vs_3d/speed_1e-4: scripts/run_matrix.py --speeds 3.0003 ...), paired with the RZ
answers by plate thickness and speed to 3 significant digits.
"""
from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
DATA = REPO / "doc" / "data"
sys.path.insert(0, str(REPO))
from analysis.answers import RZ_VS_3D, answer  # noqa: E402

# (key, row label, format): the answers of analysis.answers.RZ_VS_3D, two decimals each (the
# differences are in per cent beside them)
ANSWERS = [(key, answer(key).title("row"), "{:.2f}") for key in RZ_VS_3D]
STATUS = {"crater_depth_mm": "crater_depth_status", "crater_intact_depth_mm": "crater_intact_depth_status"}
FLAG = 0.10          # |relative difference| printed in bold above this
NOT_STORED = object()


SIDE = 8.0           # plate side (mm) of the comparison, --side


def read_rz(path: Path) -> dict:
    file = path / "analysis" / "answers.json" if path.is_dir() else path
    answers = json.loads(file.read_text())
    if answers.get("symmetry") != "axisymmetric":
        raise SystemExit(f"{file}: symmetry {answers.get('symmetry')!r}, not axisymmetric")
    done = path / "impact.done"
    if path.is_dir() and done.is_file():
        words = done.read_text().split()
        side = float(dict(zip(words[::2], words[1::2])).get("side_mm", "nan"))
        if not math.isclose(side, SIDE):
            raise SystemExit(f"{path}: plate side {side:g} mm, not --side {SIDE:g}")
    return answers


def sources_3d(case: str) -> list[Path]:
    if SIDE == 8.0:
        return [DATA / "quick_quarter" / case / "answers.json",
                *sorted((DATA / "resolution" / case).glob("dx*.json"))]
    if SIDE == 20.0:
        return [*sorted((DATA / "study_plate" / case).glob("dx*.json")),
                DATA / "plate" / case / "side20_held.json"]
    raise SystemExit(f"no stored 3D answers for a {SIDE:g} mm plate (8 or 20)")


def read_3d(case: str, dx: float) -> list[tuple[Path, dict]]:
    """The stored quarter-model answers of a case at a spacing (all files found, first preferred)."""
    found = []
    for file in sources_3d(case):
        if not file.is_file():
            continue
        answers = json.loads(file.read_text())
        if answers.get("symmetry") == "quarter" and abs(answers.get("dx_mm", -1) - dx) < 1e-6 * dx:
            found.append((file, answers))
    return found


def value_3d(found: list[tuple[Path, dict]], key: str):
    """The first stored value of key; the files that hold it must agree."""
    values = [(file, answers[key]) for file, answers in found if key in answers]
    if not values:
        return NOT_STORED, None
    first = values[0][1]
    for file, value in values[1:]:
        same = (value is None and first is None) or (
            value is not None and first is not None and math.isclose(value, first, rel_tol=1e-9, abs_tol=1e-12))
        if not same:
            raise SystemExit(f"{key}: {values[0][0]} has {first}, {file} has {value}")
    return first, values[0][0]


def shown(value, fmt: str, status: str | None, key: str = "") -> str:
    if value is NOT_STORED:
        return "not stored"
    if value is None:
        if status:
            return status
        if key.startswith("rear_"):
            return "no debris"
        return "no ridge" if "ridge" in key else "none"
    return fmt.format(value)


def relative(rz, ref) -> str:
    if rz is None or ref is None or rz is NOT_STORED or ref is NOT_STORED:
        return "—"
    if ref == 0.0:
        return "both 0" if rz == 0.0 else "3D 0"
    diff = (rz - ref) / abs(ref)
    text = f"{100 * diff:+.0f} %"
    return f"**{text}**" if abs(diff) > FLAG else text


def table(case: str, by_dx: dict[float, dict]) -> tuple[list[str], set[Path]]:
    spacings = sorted(by_dx, reverse=True)
    sources: set[Path] = set()
    head = "| answer |" + "".join(f" RZ {dx:g} | 3D {dx:g} | diff |" for dx in spacings)
    lines = [head, "| --- |" + " ---: | ---: | ---: |" * len(spacings)]
    found = {}
    for dx in spacings:
        rz = by_dx[dx]
        found[dx] = read_3d(case, dx)
        for file, answers in found[dx]:
            if abs(answers.get("time_us", 0) - rz.get("time_us", -1)) > 0.01:
                raise SystemExit(f"{case}: {file} read at {answers.get('time_us')} us, RZ at {rz.get('time_us')} us")
            if answers.get("thickness_mm") != rz.get("thickness_mm"):
                raise SystemExit(f"{case}: {file} plate {answers.get('thickness_mm')} mm, RZ {rz.get('thickness_mm')} mm")
    for key, label, fmt in ANSWERS:
        row = f"| {label} |"
        for dx in spacings:
            rz = by_dx[dx]
            rz_value = rz.get(key, NOT_STORED)
            rz_status = rz.get(STATUS.get(key, ""))
            if not found[dx]:
                row += f" {shown(rz_value, fmt, rz_status, key)} | no 3D run | — |"
                continue
            ref, source = value_3d(found[dx], key)
            if source is not None:
                sources.add(source)
            ref_status = next((a.get(STATUS.get(key, "")) for _, a in found[dx] if STATUS.get(key, "") in a), None)
            row += (f" {shown(rz_value, fmt, rz_status, key)} | {shown(ref, fmt, ref_status, key)} |"
                    f" {relative(rz_value, ref)} |")
        lines.append(row)
    return lines, sources


def key_of(answers: dict) -> tuple[float, float, float]:
    return (float(f"{answers['impact_speed_km_s']:.3g}"), answers["thickness_mm"], answers["dx_mm"])


def spread_tables(cases: dict[str, dict[float, dict]], folder: Path) -> list[str]:
    """Per spacing: the relative change of each RZ answer in the perturbed reruns of folder."""
    reruns = {}
    for path in sorted(folder.glob("dx*/*")):
        answers = read_rz(path)
        reruns[key_of(answers)] = answers
    lines = []
    names = sorted(cases, key=order)
    for dx in sorted({dx for by_dx in cases.values() for dx in by_dx}, reverse=True):
        pairs = [(c, cases[c][dx], reruns.get(key_of(cases[c][dx]))) for c in names if dx in cases[c]]
        pairs = [p for p in pairs if p[2] is not None]
        if not pairs:
            continue
        speeds = ", ".join(f"{c} at {b['impact_speed_km_s']:g}" for c, _, b in pairs)
        lines += [f"### RZ rerun with the speed changed, dx {dx:g} mm ({speeds} km/s)", "",
                  "| answer |" + "".join(f" {c} |" for c, _, _ in pairs),
                  "| --- |" + " ---: |" * len(pairs)]
        for key, label, fmt in ANSWERS:
            row = f"| {label} |"
            for _, a, b in pairs:
                va, vb = a.get(key, NOT_STORED), b.get(key, NOT_STORED)
                sa, sb = a.get(STATUS.get(key, "")), b.get(STATUS.get(key, ""))
                if va is None or vb is None or va is NOT_STORED or vb is NOT_STORED:
                    same = (va is None) == (vb is None)
                    row += f" {'—' if same else shown(va, fmt, sa, key) + ' → ' + shown(vb, fmt, sb, key)} |"
                elif va == 0.0:
                    row += " both 0 |" if vb == 0.0 else f" 0 → {fmt.format(vb)} |"
                elif va == vb:
                    row += " same |"
                else:
                    change = 100 * (vb - va) / abs(va)
                    row += f" {change:+.1f} % |" if abs(change) >= 0.05 else f" {change:+.0e} % |"
            lines.append(row)
        lines.append("")
    return lines


def order(name: str) -> tuple[float, float]:
    v, t = name[1:].split("_t")
    return float(v), float(t)


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("rz", nargs="*", type=Path, help="RZ case folders or answers.json files "
                   "(default doc/data/rz_vs_3d/dx*/*.json)")
    p.add_argument("--side", type=float, default=8.0, help="plate side, mm: 8 (default) or 20")
    p.add_argument("--spread", type=Path, metavar="DIR", help="RZ reruns with a changed speed "
                   "(DIR/dx<dx>/*.json), e.g. doc/data/rz_vs_3d/speed_1e-4")
    args = p.parse_args(argv)
    global SIDE
    SIDE = args.side
    kept = DATA / "rz_vs_3d" if SIDE == 8.0 else DATA / "rz_vs_3d" / f"side{SIDE:g}"
    paths = args.rz or sorted(kept.glob("dx*/v*_t*.json"))
    if not paths:
        raise SystemExit("no RZ answers given or found")
    cases: dict[str, dict[float, dict]] = {}
    for path in paths:
        answers = read_rz(path)
        cases.setdefault(answers["case"], {})[answers["dx_mm"]] = answers

    used: set[Path] = set()
    for case in sorted(cases, key=order):
        speed, thickness = order(case)
        print(f"### {case} ({speed:g} km/s, {thickness:g} mm plate, side {SIDE:g} mm)\n")
        lines, sources = table(case, cases[case])
        used |= sources
        print("\n".join(lines))
        print()
    print("3D answers from: " + ", ".join(sorted(str(s.relative_to(REPO)) for s in used)))
    if args.spread:
        print()
        print("\n".join(spread_tables(cases, args.spread)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

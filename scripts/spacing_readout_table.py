#!/usr/bin/env python3
"""Each case at two spacings, each read out by the read-out rule: a Markdown table of the answers
of the coarse run at its read-out time beside those of the fine run at its own.

    /usr/bin/python3 scripts/spacing_readout_table.py <coarse folder> <fine folder> [--suffix _dx0.025]
    /usr/bin/python3 scripts/spacing_readout_table.py doc/data/rz20_lodged doc/data/rz20_lodged_resolution

The folders are kept time studies (scripts/keep_time_study.py): one folder per case with
t<T>us.json (`python3 -m analysis all <case> --at T --json`) and readout.json (the read-out
rule's judgment at the last time). A case v<speed>_t<thickness> of the coarse folder is set
beside the fine folder's <case><suffix>; cases without a fine run are left out. Each run's
answers are those of its last kept time, with the rule's verdict there: `conv.` (converged),
`cap` (not converged at the cap, --cap us), `stopped` (not converged, stopped before the cap: the
run is not read out yet) or `not judged` (no readout.json). Each cell is `coarse -> fine` and,
where both are non-zero, the fine run's change relative to the coarse one.
"""
from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))
from analysis.answers import answer  # noqa: E402
from analysis.table import format_value  # noqa: E402
from analysis.uncertainty import _case_key  # noqa: E402

ANSWERS = [(key, answer(key).title("column")) for key in (
    "crater_diameter_mm", "hole_diameter_mm", "crater_depth_mm", "front_ejecta_mass_mg",
    "rear_ejecta_mass_mg", "rear_fast_ejecta_mass_mg", "lodged_mass_mg")]
CASE = re.compile(r"v([0-9.]+)_t([0-9.]+)")


def read_out(folder: Path, cap: float) -> tuple[dict, str]:
    """The answers at the last kept time of a case folder, and the rule's verdict there."""
    series = [json.loads(f.read_text()) for f in folder.glob("t*us.json")]
    if not series:
        raise ValueError(f"{folder}: no t<T>us.json")
    last = max(series, key=lambda a: a.get("time_us", float("-inf")))
    judged = folder / "readout.json"
    if not judged.is_file():
        return last, "not judged"
    readout = json.loads(judged.read_text())
    if readout.get("converged"):
        return last, "conv."
    return last, "cap" if last.get("time_us", 0.0) >= 0.98 * cap else "stopped"


def cell(coarse, fine) -> str:
    text = f"{format_value(coarse, 3)} -> {format_value(fine, 3)}"
    if coarse and fine and coarse == coarse and fine == fine:
        text += f" ({(fine - coarse) / coarse * 100:+.0f} %)"
    return text


def table(coarse_root: Path, fine_root: Path, suffix: str, cap: float) -> list[str]:
    head = ["case", "t (us)", "perforated"] + [title for _, title in ANSWERS]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    cases = sorted((f for f in coarse_root.iterdir() if f.is_dir() and CASE.fullmatch(f.name)),
                   key=lambda f: _case_key(f.name))
    for folder in cases:
        fine_folder = fine_root / (folder.name + suffix)
        if not fine_folder.is_dir():
            continue
        (a, verdict_a), (b, verdict_b) = read_out(folder, cap), read_out(fine_folder, cap)
        times = (f"{format_value(a.get('time_us'), 3)} ({verdict_a}) -> "
                 f"{format_value(b.get('time_us'), 3)} ({verdict_b})")
        perforated = "/".join("yes" if x.get("perforated") else "no" for x in (a, b))
        cells = [folder.name, times, perforated] + [cell(a.get(k), b.get(k)) for k, _ in ANSWERS]
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("coarse", type=Path)
    parser.add_argument("fine", type=Path)
    parser.add_argument("--suffix", default="_dx0.025", help="the fine run's folder: <case><suffix>")
    parser.add_argument("--cap", type=float, default=30.0, help="the rule's cap, us (default 30)")
    args = parser.parse_args(argv)
    try:
        print("\n".join(table(args.coarse, args.fine, args.suffix, args.cap)))
    except ValueError as err:
        print(f"spacing_readout_table: {err}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())

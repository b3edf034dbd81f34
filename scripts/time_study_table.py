#!/usr/bin/env python3
"""The read-out time study as a Markdown table (doc/results_3d.md, section Read-out time).

    /usr/bin/python3 scripts/time_study_table.py [doc/data/time20] [--lodged]

Reads, per case folder, the answers at several times (`<name>.json` from `python3 -m analysis all
<case> --at T --json`) and the read-out rule's judgment at the last time (`readout.json`, from
`python3 -m analysis readout <case> --json`). Each cell is `value at the first time -> value at
the last`, with `*` where the rule finds the quantity still moving over its window at the last
time (its trend per us in brackets); for the answers the rule does not judge (the scars), the
same test on the answers files inside the window (analysis.uncertainty.time_judgment).
`--lodged` adds the lodged debris (compute sph/ejecta lodged_speed: loose inside the plate's slab,
in neither front nor rear ejecta) after the ejecta columns, for runs of the deck that counts it.
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from analysis.answers import TIME_STUDY, answer  # noqa: E402
from analysis.uncertainty import _case_key, time_judgment, time_studies  # noqa: E402

COLUMNS = [(name, answer(name).title("column")) for name in TIME_STUDY]


def number(value) -> str:
    return "-" if value is None or value != value else f"{value:.3g}"


def row(case: str, study: dict, columns=COLUMNS) -> str:
    first, last = study["answers"][0], study["answers"][-1]
    perforated = "/".join("yes" if a.get("perforated") else "no" for a in (first, last))
    cells = [case, f"{first['time_us']:.3g} -> {last['time_us']:.3g}", perforated]
    for name, _ in columns:
        cell = f"{number(first.get(name))} -> {number(last.get(name))}"
        change, trend, converged = time_judgment(study, name)
        if converged is False:
            cell += f"* ({trend:+.2g}/us)" if trend is not None else "*"
        cells.append(cell)
    return "| " + " | ".join(cells) + " |"


def main(root: str, lodged: bool = False) -> None:
    columns = COLUMNS
    if lodged:
        at = [name for name, _ in COLUMNS].index("rear_fast_ejecta_mass_mg") + 1
        columns = COLUMNS[:at] + [("lodged_mass_mg", answer("lodged_mass_mg").title("column"))] \
            + COLUMNS[at:]
    head = ["case", "t (us)", "perforated"] + [title for _, title in columns]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    studies = time_studies(root)
    for case in sorted(studies, key=_case_key):
        print(row(case, studies[case], columns))


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a != "--lodged"]
    main(args[0] if args else str(Path(__file__).resolve().parents[1] / "doc" / "data" / "time20"),
         lodged="--lodged" in sys.argv[1:])

#!/usr/bin/env python3
"""Regenerate the tables of doc/results_3d.md that are computed from doc/data, or check them.

    /usr/bin/python3 scripts/doc_tables.py            # rewrite the tables in place
    /usr/bin/python3 scripts/doc_tables.py --check    # exit 1 if a table differs from the data

Each table sits between a marker `<!-- table: NAME -->` and the next `<!-- end table -->`:

* `time study`: `scripts/time_study_table.py` (the read-out time study on the 20 mm plate,
  doc/data/time20);
* `time`: `python3 -m analysis uncertainty doc/data/quick_quarter/v*_t* --time-study
  doc/data/time20,doc/data/time20_cap18` (the 15 cases carried to the time study's read-out
  time: 12 us, or 18 us where the longer run was made);
* `4us`: the same with `--time-study none` (every case at the preset's 4 us).

The table rows come first, then the legend lines of the command's output, one paragraph each.
Run it after adding cases to doc/data/time20, time20_cap18 or quick_quarter, or after changing
analysis/uncertainty.py; `analysis/tests/test_doc_tables.py` runs `--check`.
"""
import argparse
import os
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
DOC = REPO / "doc" / "results_3d.md"
END = "<!-- end table -->"


def _run(args: list[str]) -> str:
    return subprocess.run([sys.executable] + args, cwd=REPO, capture_output=True, text=True,
                          check=True, env={**os.environ, "PYTHONPATH": str(REPO)}).stdout


def uncertainty_table(extra: list[str]) -> str:
    """The 15-case table with its legend, as doc/results_3d.md holds it."""
    cases = sorted(str(p.relative_to(REPO)) for p in (REPO / "doc/data/quick_quarter").glob("v*_t*"))
    lines = _run(["-m", "analysis", "uncertainty"] + cases + extra).splitlines()
    table = [line for line in lines if line.startswith("|")]
    legend = [line for line in lines if line and not line.startswith("|")]
    return "\n".join(table) + "\n\n" + "\n\n".join(legend) + "\n"


def tables() -> dict[str, str]:
    return {"time study": _run(["scripts/time_study_table.py"]),
            "time": uncertainty_table(["--time-study", "doc/data/time20,doc/data/time20_cap18"]),
            "4us": uncertainty_table(["--time-study", "none"])}


def replace(text: str, name: str, body: str) -> str:
    marker = f"<!-- table: {name} -->"
    if text.count(marker) != 1:
        raise SystemExit(f"doc_tables: {DOC.name} has {text.count(marker)} markers "
                         f"'{marker}', expected exactly one")
    start = text.index(marker) + len(marker) + 1
    end = text.find(END, start)
    if end < 0:
        raise SystemExit(f"doc_tables: no '{END}' after '{marker}' in {DOC.name}")
    return text[:start] + body + text[end:]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--check", action="store_true",
                        help="do not write; exit 1 and name the stale tables if any differs")
    args = parser.parse_args()
    old = DOC.read_text()
    new, stale = old, []
    for name, body in tables().items():
        updated = replace(new, name, body)
        if updated != new:
            stale.append(name)
        new = updated
    if args.check:
        if stale:
            print(f"doc_tables: stale tables in {DOC.relative_to(REPO)}: {', '.join(stale)}; "
                  "run scripts/doc_tables.py")
            return 1
        print("doc_tables: all tables match doc/data")
        return 0
    DOC.write_text(new)
    print(f"doc_tables: rewrote {', '.join(stale) if stale else 'nothing (all current)'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Keep the answers of finished cases at several read-out times, for the repository's time studies.

    /usr/bin/python3 scripts/keep_time_study.py <matrix folder> <kept folder> [--times 4,6,9,...]
    /usr/bin/python3 scripts/keep_time_study.py runs/paper_axisymmetric doc/data/rz20
    /usr/bin/python3 scripts/keep_time_study.py runs/paper_axisymmetric doc/data/rz20 --cases v5_t4,v10_t2

For every finished case folder v*_t* of the matrix folder, or only those that --cases names (an
impact.done, and the runner's last read-out converged or at --cap: a case still being extended is
left alone), writes
<kept folder>/<case>/t<T>us.json (`python3 -m analysis all <case> --at T --json --no-plot`) for
each time T the case reached (default: the read-out rule's steps 4, 6, 9, 13.5, 20.25, 30 us and
the case's last time), and readout.json (`python3 -m analysis readout <case> --json`), the layout
that scripts/time_study_table.py and `python3 -m analysis uncertainty --time-study` read.
"""
from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
PYTHON = "/usr/bin/python3"
DEFAULT_TIMES = (4.0, 6.0, 9.0, 13.5, 20.25, 30.0)


def analysis(*args: str) -> dict:
    proc = subprocess.run([PYTHON, "-m", "analysis", *args], cwd=REPO, capture_output=True,
                          text=True, env={"PYTHONPATH": str(REPO), "PATH": "/usr/bin:/bin"})
    if proc.returncode != 0:
        raise RuntimeError(f"analysis {' '.join(args)} failed:\n{proc.stderr[-2000:]}")
    return json.loads(proc.stdout)


def last_time_us(case: Path) -> float:
    words = (case / "impact.done").read_text().split()
    return float(dict(zip(words[::2], words[1::2]))["time_us"])


def finished(case: Path, cap: float) -> bool:
    record = case / "run_matrix.json"
    if not record.is_file():
        return True     # a case not run by the read-out rule: its impact.done is its end
    readouts = json.loads(record.read_text()).get("readouts") or []
    if not readouts:
        return True
    last = readouts[-1]
    return bool(last.get("converged")) or last["time_us"] >= cap * (1 - 1e-6)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("matrix", type=Path)
    parser.add_argument("kept", type=Path)
    parser.add_argument("--times", default=",".join(f"{t:g}" for t in DEFAULT_TIMES),
                        help="read-out times, us (those the case reached, and its last)")
    parser.add_argument("--cap", type=float, default=30.0,
                        help="the runner's --cap, us: a case that reached it is finished")
    parser.add_argument("--cases", default="",
                        help="comma-separated case folder names to keep (default: every case)")
    args = parser.parse_args()
    times = [float(t) for t in args.times.split(",")]
    cases = sorted(p for p in args.matrix.glob("v*_t*") if (p / "impact.done").is_file())
    if args.cases:
        wanted = [name.strip() for name in args.cases.split(",") if name.strip()]
        missing = sorted(set(wanted) - {case.name for case in cases})
        if missing:
            parser.error(f"--cases: no finished case {', '.join(missing)} in {args.matrix} "
                         f"(expected folder names such as v5_t4_dx0.025 with an impact.done)")
        cases = [case for case in cases if case.name in wanted]
    for case in cases:
        if not finished(case, args.cap):
            print(f"{case.name}: not finished, skipped", file=sys.stderr)
            continue
        out = args.kept / case.name
        out.mkdir(parents=True, exist_ok=True)
        end = last_time_us(case)
        kept = out / "readout.json"
        if kept.is_file() and abs(json.loads(kept.read_text())["time_us"] - end) < 1e-6 * end:
            print(f"{case.name}: kept already at {end:g} us", file=sys.stderr)
            continue
        for t in sorted({t for t in times if t <= end * 1.02} | {round(end, 2)}):
            answers = analysis("all", str(case), "--at", f"{t:g}", "--json", "--no-plot",
                               "--out", str(case / "analysis" / f"t{t:g}"))
            (out / f"t{t:g}us.json").write_text(json.dumps(answers, indent=1) + "\n")
        readout = analysis("readout", str(case), "--json")
        (out / "readout.json").write_text(json.dumps(readout, indent=1) + "\n")
        print(f"{case.name}: {len(list(out.glob('t*us.json')))} times to {end:g} us -> {out}",
              file=sys.stderr)


if __name__ == "__main__":
    main()

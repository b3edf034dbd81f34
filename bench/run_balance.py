#!/usr/bin/python3
"""Load-balance benchmark: one impact case of the study on several MPI ranks, with and without
`fix balance`, side by side in one invocation.

    /usr/bin/python3 bench/run_balance.py [--speed 3] [--thickness 1] [--side 20] [--time 4]
                                          [--ranks 2] [--balance none,shift] [--repeat 1]
                                          [--var NAME=VALUE ...] [--out bench/results]

Runs examples/impact/in.impact (quarter model, quick spacing unless --var dx=...) once per value of
its `balance` variable, the variants interleaved when repeated, and reports per run the loop time
(the sum of LAMMPS' "Loop time" over the deck's `run` chunks), the ranks' particle counts at the end
of each chunk (max / mean: 1 is even), and the largest relative difference of the final thermo row
from the first variant's (the answers must not depend on the decomposition beyond round-off).
Writes <out>/<date>-<host>-balance.md and keeps the logs. The ejecta of the study's cases widen the
shrink-wrapped box sideways while the plate stays put, so a fixed cut of the box drifts away from
the particles: doc/benchmarks.md, "Load balance on several ranks".
"""
from __future__ import annotations

import argparse
import datetime
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

sys.dont_write_bytecode = True
sys.path.insert(0, str(Path(__file__).resolve().parent))
from run_bench import MPI_ENV, REPO, SPH_LMP, machine_info, unique_stem  # noqa: E402

sys.path.insert(0, str(REPO))
from analysis.lammps_log import read_thermo  # noqa: E402

DECK = REPO / "examples" / "impact" / "in.impact"
_LOOP = re.compile(r"^Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps")
_NLOCAL = re.compile(r"^Nlocal:\s+([0-9.eE+-]+) ave\s+([0-9.eE+-]+) max\s+([0-9.eE+-]+) min")
# thermo columns compared between the variants: energies, failed particles, ejecta
# (the impact deck's names, analysis/columns.py; a log of an older run has them as f_sph[1..3],
# f_damage, c_ej[2], [4], [5], [6], [7], which the thermo table finds under these names)
ANSWERS = ("internal_energy", "kinetic_energy", "total_energy", "failed_particles",
           "front_ejecta_mass", "rear_ejecta_mass", "all_fragments", "largest_fragment_mass",
           "largest_fragment_diameter")


@dataclass
class BalanceRun:
    balance: str
    repeat: int
    loop_time_s: float = 0.0
    wall_s: float = 0.0
    steps: int = 0
    imbalance: list[float] = field(default_factory=list)   # max / mean particles per rank, per chunk
    final: dict[str, float] = field(default_factory=dict)
    log: str = ""
    error: str = ""


def run_case(balance: str, repeat: int, args, logdir: Path) -> BalanceRun:
    result = BalanceRun(balance, repeat)
    work = Path(tempfile.mkdtemp(prefix=f"sph-balance-{balance}-", dir="/tmp"))
    variables = dict(speed=args.speed, thickness=args.thickness, side=args.side, time=args.time,
                     symmetry="quarter", potentials=REPO / "potentials", dumpevery=0,
                     restartevery=args.chunk, balance=balance, **dict(args.var))
    cmd = ["mpirun", "-np", str(args.ranks), "--oversubscribe", str(SPH_LMP), "-in", str(DECK),
           "-log", "log.lammps", "-screen", "none"]
    for name, value in variables.items():
        cmd += ["-var", name, str(value)]
    start = time.monotonic()
    proc = subprocess.run(cmd, cwd=work, env=dict(os.environ, **MPI_ENV), capture_output=True,
                          text=True)
    result.wall_s = time.monotonic() - start
    log = work / "log.lammps"
    if log.exists():
        kept = logdir / f"{balance}-r{repeat}.log"
        shutil.copyfile(log, kept)
        result.log = str(kept)
    if proc.returncode != 0 or not log.exists():
        result.error = f"exit status {proc.returncode} (run folder kept: {work})"
        return result
    for line in log.read_text(errors="replace").splitlines():
        if m := _LOOP.match(line):
            result.loop_time_s += float(m.group(1))
            result.steps += int(m.group(3))
        elif (m := _NLOCAL.match(line)) and float(m.group(1)) > 0:
            result.imbalance.append(float(m.group(2)) / float(m.group(1)))
    last = read_thermo(log)[-1]
    result.final = {c: float(last.last(c)) for c in ANSWERS if c in last}
    shutil.rmtree(work)
    return result


def relative_difference(a: dict[str, float], b: dict[str, float]) -> float:
    return max((abs(a[c] - b[c]) / max(abs(b[c]), 1e-300) for c in b if c in a), default=0.0)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--speed", type=float, default=3.0, help="km/s (3)")
    p.add_argument("--thickness", type=float, default=1.0, help="mm (1)")
    p.add_argument("--side", type=float, default=20.0, help="plate side, mm (20: the study's)")
    p.add_argument("--time", type=float, default=4.0, help="simulated time, us (4)")
    p.add_argument("--ranks", type=int, default=2, help="MPI ranks (2)")
    p.add_argument("--balance", default="none,shift",
                   help="comma-separated values of the deck's balance variable (none,shift)")
    p.add_argument("--chunk", type=int, default=200,
                   help="steps per run chunk (the deck's restartevery): the particle counts per "
                        "rank are read at the end of each (200)")
    p.add_argument("--repeat", type=int, default=1, help="rounds of all variants, interleaved (1)")
    p.add_argument("--var", action="append", default=[], type=lambda s: tuple(s.split("=", 1)),
                   metavar="NAME=VALUE", help="other deck variables, e.g. dx=0.0625")
    p.add_argument("--out", type=Path, default=REPO / "bench" / "results")
    args = p.parse_args(argv)
    variants = [v for v in args.balance.split(",") if v]
    if args.ranks < 2 or not variants or args.repeat < 1 or args.chunk < 1:
        p.error("need --ranks >= 2 (one rank has nothing to balance), a variant, --repeat >= 1")
    if any(len(v) != 2 for v in args.var):
        p.error("--var takes NAME=VALUE")

    started = datetime.datetime.now()
    info = machine_info()
    args.out.mkdir(parents=True, exist_ok=True)
    host = re.sub(r"[^A-Za-z0-9_.-]", "_", info["host"])
    stem = unique_stem(args.out, f"{started:%Y-%m-%d}-{host}-balance")
    logdir = args.out / f"{stem}-logs"
    logdir.mkdir()
    runs: list[BalanceRun] = []
    for repeat in range(1, args.repeat + 1):
        for balance in variants:
            print(f"run_balance: balance {balance}, {args.ranks} ranks, "
                  f"round {repeat}/{args.repeat} ...", flush=True)
            r = run_case(balance, repeat, args, logdir)
            print(f"run_balance:   {r.error or f'loop time {r.loop_time_s:.1f} s, {r.steps} steps'}",
                  flush=True)
            runs.append(r)
    good = [r for r in runs if not r.error]
    reference = next((r for r in good if r.balance == variants[0]), None)
    base = min((r.loop_time_s for r in good if r.balance == variants[0]), default=float("nan"))
    rows = ["| balance | round | steps | loop time (s) | wall (s) | speed-up vs "
            f"{variants[0]} (fastest) | max/mean particles per rank: last chunk, worst chunk | "
            f"final thermo row, largest relative difference from {variants[0]} |",
            "|---|---:|---:|---:|---:|---:|---|---:|"]
    for r in runs:
        if r.error:
            rows.append(f"| {r.balance} | {r.repeat} | failed: {r.error} | | | | | |")
            continue
        diff = relative_difference(r.final, reference.final) if reference else float("nan")
        imb = (f"{r.imbalance[-1]:.3f}, {max(r.imbalance):.3f}" if r.imbalance else "?")
        rows.append(f"| {r.balance} | {r.repeat} | {r.steps} | {r.loop_time_s:.1f} | {r.wall_s:.1f} "
                    f"| {base / r.loop_time_s:.3f} | {imb} | {diff:.2e} |")
    table = "\n".join(rows)
    chunks = {r.balance: " ".join(f"{x:.2f}" for x in r.imbalance) for r in good if r.repeat == 1}
    text = (f"# sph-impact load-balance benchmark, {started:%Y-%m-%d %H:%M}, {info['host']}\n\n"
            f"Command: `{shlex.join(sys.argv)}`\n\n| | |\n|---|---|\n"
            + "".join(f"| {k} | {v} |\n" for k, v in info.items())
            + f"\nCase: examples/impact/in.impact, {args.speed:g} km/s, {args.thickness:g} mm plate, "
            f"side {args.side:g} mm, quarter model, to {args.time:g} us, {args.ranks} ranks, "
            f"chunks of {args.chunk} steps, no dump frames but the first and last; other "
            f"variables: {dict(args.var) or 'none'}.\n\n{table}\n\n"
            "max/mean particles per rank at the end of each chunk (round 1):\n\n"
            + "".join(f"* {b}: {c}\n" for b, c in chunks.items()))
    path = args.out / f"{stem}.md"
    path.write_text(text)
    print("\n" + table + f"\n\nrun_balance: wrote {path}")
    return 1 if len(good) < len(runs) else 0


if __name__ == "__main__":
    sys.exit(main())

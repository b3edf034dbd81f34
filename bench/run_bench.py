#!/usr/bin/python3
"""Benchmark of the sph-impact plugin on the sphere-on-plate impact deck.

    /usr/bin/python3 bench/run_bench.py [--sizes small,medium] [--ranks 1,2] [--steps N]
                                        [--warmup N] [--repeat N] [--out bench/results]
                                        [--no-peer] [--baseline PLUGIN]

Runs examples/sphere_plate/in.sphere_plate (through bench/in.bench: the deck's own run is a short
warm-up, then a measured run of --steps steps) at each named size on each MPI rank count, one run
after the other, and right after each of them the same problem in LAMMPS' MACHDYN package
(bench/in.peer_tlsph, pair smd/tlsph; --no-peer skips it), and writes a Markdown table and a CSV
to <out>/<date>-<host>.{md,csv}, with the LAMMPS logs in <out>/<date>-<host>-logs/. With
--baseline, another build of the plugin (e.g. that of an earlier commit) runs the same problem
right after each of ours, and the report gives the speed-up of this build over it. See
bench/README.md for what the columns mean.
"""
from __future__ import annotations

import argparse
import csv
import datetime
import os
import platform
import re
import shlex
import shutil
import socket
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.dont_write_bytecode = True    # no __pycache__ in analysis/ from a benchmark run
sys.path.insert(0, str(REPO))
from analysis.lammps_log import read_thermo  # noqa: E402

DECK = REPO / "examples" / "sphere_plate" / "in.sphere_plate"
WRAPPER = REPO / "bench" / "in.bench"
PEER_DECK = REPO / "bench" / "in.peer_tlsph"
POTENTIALS = REPO / "potentials"
SPH_LMP = REPO / "bin" / "sph-lmp"
BUILD_ENV = REPO / "build" / "sph-impact.env"

# Named sizes: the same physical problem (1 mm sphere at 5 km/s on a 1 mm thick plate of 5.5 mm
# side, edges held, damage on: the deck's defaults except the side), resolved ever finer. The
# particle counts are exact (LAMMPS' create_atoms on the deck's sc lattice: plate + sphere).
SIZES = {
    "small": dict(dx=0.1, side=5.5, particles=30_748),        # 30 250 plate +    498 sphere
    "medium": dict(dx=0.05, side=5.5, particles=250_560),     # 246 420 plate +  4 140 sphere
    "large": dict(dx=0.031, side=5.5, particles=1_020_084),   # 1 002 528 plate + 17 556 sphere
}
FIXED_VARS = dict(diameter=1, thickness=1, speed=5, damage="yes", hold="yes")

MPI_ENV = dict(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")

# ---------------------------------------------------------------------------------------------
# PEER COMPARISON: MACHDYN (pair smd/tlsph, built into the same LAMMPS host, run with that lmp
# directly, no plugin) on the same geometry and particle counts: bench/in.peer_tlsph (its header
# documents every choice). run_machdyn() below is registered in CODES as "machdyn" and returns the
# same RunResult, so its rows land in the same table/CSV (column "code"); the report section
# "Peer comparison: MACHDYN" pairs each sph-impact run with the peer run of the same size, rank
# count and repeat and gives the ratios. The peer's simulated time is its own: fix smd/adjust_dt's
# elapsed time (thermo column f_dtfix), as that fix changes dt behind LAMMPS' `time` keyword.
# ---------------------------------------------------------------------------------------------


@dataclass
class RunResult:
    code: str
    size: str
    ranks: int
    repeat: int
    dx_mm: float
    side_mm: float
    log: str = ""
    error: str = ""
    particles: int = 0
    steps: int = 0
    loop_time_s: float = float("nan")
    cpu_use_pct: float = float("nan")
    sim_time_per_step_s: float = float("nan")
    neigh_half: float = float("nan")
    lammps_ave_neighs_atom: float = float("nan")
    neighbor_builds: int = 0
    dangerous_builds: int = 0
    lammps_mem_max_rank_mb: float = float("nan")
    rss_ranks_kb: list[int] = field(default_factory=list)
    best: bool = False
    parallel_eff: float = float("nan")
    tlsph_partners: float = float("nan")     # peer only: tlsph reference neighbours per particle
    failed_particles: int = 0                # peer only: particles tlsph gave up on (mol < 0)

    # derived quantities
    @property
    def particle_steps_per_s_per_core(self) -> float:
        return self.particles * self.steps / (self.loop_time_s * self.ranks)

    @property
    def wall_s_per_sim_us(self) -> float:
        return self.loop_time_s / (self.steps * self.sim_time_per_step_s * 1e6)

    @property
    def neigh_full(self) -> float:
        return 2.0 * self.neigh_half

    @property
    def lammps_mem_bytes_per_particle(self) -> float:
        return self.lammps_mem_max_rank_mb * 1024 * 1024 * self.ranks / self.particles

    @property
    def rss_bytes_per_particle(self) -> float:
        if not self.rss_ranks_kb:
            return float("nan")
        return sum(self.rss_ranks_kb) * 1024 / self.particles

    @property
    def rss_max_rank_mb(self) -> float:
        return max(self.rss_ranks_kb) / 1024 if self.rss_ranks_kb else float("nan")


_LOOP = re.compile(r"^Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms")
_CPU = re.compile(r"^(\S+)% CPU use with")
_NEIGHS = re.compile(r"^Neighs:\s+(\S+) ave")          # half list, per-rank average
_AVE_NEIGHS = re.compile(r"^Ave neighs/atom = (\S+)")
_BUILDS = re.compile(r"^Neighbor list builds = (\d+)")
_DANGER = re.compile(r"^Dangerous builds = (\d+)")
_MEM = re.compile(r"^Per MPI rank memory allocation \(min/avg/max\) = \S+ \| \S+ \| (\S+) Mbytes")
_RSS = re.compile(r"Maximum resident set size \(kbytes\): (\d+)")
_PARTNERS = re.compile(r"^\s*average # of neighbors/particle in group tlsph = (\S+)")


def parse_log(result: RunResult, log: Path, time_column: str = "Time") -> None:
    """Fill `result` from the LAMMPS log: the last run's figures (the measured run).

    `time_column` is the thermo column of the simulated time: LAMMPS' `Time` for our deck, the
    elapsed time of fix smd/adjust_dt (`f_dtfix`) for the MACHDYN peer."""
    text = log.read_text(errors="replace")
    last = lambda rx: [m for m in (rx.match(line) for line in text.splitlines()) if m]  # noqa: E731
    loops = last(_LOOP)
    if not loops:
        raise ValueError(f"{log}: no 'Loop time' line (the run did not finish)")
    loop = loops[-1]
    result.loop_time_s = float(loop.group(1))
    if int(loop.group(2)) != result.ranks:
        raise ValueError(f"{log}: ran on {loop.group(2)} procs, expected {result.ranks}")
    result.steps = int(loop.group(3))
    result.particles = int(loop.group(4))
    # LAMMPS' "Ave neighs/atom" is max(half, full list total) / atoms: the deck's compute sph/ejecta
    # has an occasional full list, so it is the full count there. The half list of the pair style
    # is "Neighs: <per-rank average>": x ranks / atoms = pairs per particle, each pair once.
    neighs = last(_NEIGHS)
    if neighs:
        result.neigh_half = float(neighs[-1].group(1)) * result.ranks / result.particles
    for rx, name, conv in ((_CPU, "cpu_use_pct", float),
                           (_AVE_NEIGHS, "lammps_ave_neighs_atom", float),
                           (_BUILDS, "neighbor_builds", int), (_DANGER, "dangerous_builds", int)):
        found = last(rx)
        if found:
            setattr(result, name, conv(found[-1].group(1)))
    mems = last(_MEM)
    if mems:    # peak over the log (warm-up and measured run)
        result.lammps_mem_max_rank_mb = max(float(m.group(1)) for m in mems)
    thermo = read_thermo(log)[-1]
    if time_column not in thermo.columns:
        raise ValueError(f"{log}: the measured run has no thermo column {time_column}")
    time = thermo[time_column]
    if len(time) < 2 or result.steps == 0:
        raise ValueError(f"{log}: the measured run has fewer than two thermo rows")
    result.sim_time_per_step_s = float(time[-1] - time[0]) / result.steps
    partners = last(_PARTNERS)
    if partners:
        result.tlsph_partners = float(partners[-1].group(1))
    if "v_nfailed" in thermo.columns:
        result.failed_particles = int(round(thermo.last("v_nfailed")))


def run_lammps(result: RunResult, name: str, exe: Path, deck: Path, lmp_vars: dict, args,
               logdir: Path, time_column: str, extra_env: dict | None = None) -> RunResult:
    """One LAMMPS run of `deck` on result.ranks ranks; peak RSS per rank from GNU time -v."""
    work = Path(tempfile.mkdtemp(prefix=f"sph-bench-{name}-", dir="/tmp"))
    log = work / "log.lammps"
    lmp_args = [str(exe), "-in", str(deck), "-log", str(log), "-screen", "none"]
    for key, value in lmp_vars.items():
        lmp_args += ["-var", key, str(value)]
    # each rank under GNU time: $0 is the output prefix, the rank comes from Open MPI's env
    timed = ["/bin/sh", "-c",
             'exec /usr/bin/time -v -o "$0.$OMPI_COMM_WORLD_RANK" "$@"', str(work / "time")]
    cmd = (["mpirun", "-np", str(result.ranks), "--oversubscribe"] + shlex.split(args.mpirun_args)
           + timed + lmp_args)
    env = dict(os.environ, **MPI_ENV, **(extra_env or {}))
    (work / "command").write_text(shlex.join(cmd) + "\n")
    proc = subprocess.run(cmd, cwd=work, env=env, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True)
    (work / "output").write_text(proc.stdout)
    if log.exists():
        kept = logdir / f"{name}.log"
        shutil.copyfile(log, kept)
        result.log = str(kept)
    try:
        if proc.returncode != 0:
            tail = [line for line in proc.stdout.splitlines() if line.strip()][-1:] or [""]
            raise RuntimeError(f"exit status {proc.returncode}: {tail[0].strip()}")
        parse_log(result, log, time_column)
        for rank in range(result.ranks):
            found = _RSS.search((work / f"time.{rank}").read_text())
            if found:
                result.rss_ranks_kb.append(int(found.group(1)))
        shutil.rmtree(work)
    except (RuntimeError, ValueError, OSError) as err:
        result.error = f"{err} (run folder with its output kept: {work})".replace("\n", " ")
    return result


def run_name(size: str, ranks: int, repeat: int, args) -> str:
    return f"{size}-np{ranks}" + (f"-r{repeat}" if args.repeat > 1 else "")


def run_sph_impact(size: str, ranks: int, repeat: int, args, logdir: Path,
                   plugin: str | None = None) -> RunResult:
    """One run of the impact deck with the plugin (bin/sph-lmp): the build's, or `plugin`."""
    spec = SIZES[size]
    code = "sph-impact" if plugin is None else BASELINE
    result = RunResult(code, size, ranks, repeat, spec["dx"], spec["side"])
    lmp_vars = dict(deck=DECK, potentials=POTENTIALS, steps=args.warmup, measure=args.steps,
                    every=args.warmup + args.steps, dx=spec["dx"], side=spec["side"],
                    **FIXED_VARS)
    name = run_name(size, ranks, repeat, args)
    return run_lammps(result, name if plugin is None else f"{BASELINE}-{name}", SPH_LMP, WRAPPER,
                      lmp_vars, args, logdir, "Time",
                      None if plugin is None else {"SPH_IMPACT_PLUGIN": plugin})


def run_baseline(size: str, ranks: int, repeat: int, args, logdir: Path) -> RunResult:
    """The same run with the --baseline plugin (bin/sph-lmp's SPH_IMPACT_PLUGIN)."""
    return run_sph_impact(size, ranks, repeat, args, logdir, plugin=args.baseline)


def build_env_value(name: str) -> str:
    """A value of build/sph-impact.env (written by CMake: NAME="value" lines); "" if absent."""
    env_file = BUILD_ENV.read_text() if BUILD_ENV.is_file() else ""
    found = re.search(rf'^{name}="([^"]*)"', env_file, re.M)
    return found.group(1) if found else ""


def peer_lmp() -> Path:
    """The host lmp the plugin build was configured with (it has MACHDYN): the peer runs on it
    directly, without the plugin. SPH_IMPACT_LMP overrides it, as for bin/sph-lmp."""
    if os.environ.get("SPH_IMPACT_LMP"):
        return Path(os.environ["SPH_IMPACT_LMP"])
    lmp = build_env_value("SPH_IMPACT_BUILT_LMP")
    if not lmp:
        raise RuntimeError(f"no SPH_IMPACT_BUILT_LMP in {BUILD_ENV}: run scripts/setup.sh first")
    return Path(lmp)


def run_machdyn(size: str, ranks: int, repeat: int, args, logdir: Path) -> RunResult:
    """One run of the same problem in MACHDYN smd/tlsph (bench/in.peer_tlsph) on the host lmp."""
    spec = SIZES[size]
    result = RunResult("machdyn", size, ranks, repeat, spec["dx"], spec["side"])
    try:
        exe = peer_lmp()
    except (RuntimeError, OSError) as err:
        result.error = str(err)
        return result
    lmp_vars = dict(steps=args.warmup, measure=args.steps, every=args.warmup + args.steps,
                    dx=spec["dx"], side=spec["side"], thickness=FIXED_VARS["thickness"],
                    diameter=FIXED_VARS["diameter"], speed=FIXED_VARS["speed"])
    return run_lammps(result, "machdyn-" + run_name(size, ranks, repeat, args), exe, PEER_DECK,
                      lmp_vars, args, logdir, "f_dtfix")


CODES = {"sph-impact": run_sph_impact, "baseline": run_baseline,    # see PEER COMPARISON above
         "machdyn": run_machdyn}
OURS, BASELINE, PEER = "sph-impact", "baseline", "machdyn"


# ---------------------------------------------------------------------------------------------
# report
COLUMNS = [  # (CSV name, Markdown header, value, format)
    ("code", "code", lambda r: r.code, "{}"),
    ("size", "size", lambda r: r.size, "{}"),
    ("ranks", "ranks", lambda r: r.ranks, "{}"),
    ("particles", "particles", lambda r: r.particles, "{}"),
    ("steps", "steps", lambda r: r.steps, "{}"),
    ("loop_time_s", "wall (Loop time) s", lambda r: r.loop_time_s, "{:.2f}"),
    ("particle_steps_per_s_per_core", "particle-steps/s/core",
     lambda r: r.particle_steps_per_s_per_core, "{:.3g}"),
    ("parallel_eff", "parallel eff.", lambda r: r.parallel_eff, "{:.2f}"),
    ("sim_time_per_step_ns", "sim. time/step ns", lambda r: r.sim_time_per_step_s * 1e9, "{:.3f}"),
    ("wall_s_per_sim_us", "wall s per sim. us", lambda r: r.wall_s_per_sim_us, "{:.1f}"),
    ("neigh_half", "neighbours/particle (half list)", lambda r: r.neigh_half, "{:.1f}"),
    ("neigh_full", "x2 (full)", lambda r: r.neigh_full, "{:.1f}"),
    ("lammps_mem_bytes_per_particle", "LAMMPS mem B/particle",
     lambda r: r.lammps_mem_bytes_per_particle, "{:.0f}"),
    ("rss_bytes_per_particle", "peak RSS B/particle", lambda r: r.rss_bytes_per_particle, "{:.0f}"),
    ("rss_max_rank_mb", "peak RSS max rank MB", lambda r: r.rss_max_rank_mb, "{:.0f}"),
    ("cpu_use_pct", "CPU use %", lambda r: r.cpu_use_pct, "{:.1f}"),
    ("neighbor_builds", "neigh. builds", lambda r: r.neighbor_builds, "{}"),
]
CSV_EXTRA = ["repeat", "best", "dx_mm", "side_mm", "dangerous_builds", "lammps_ave_neighs_atom",
             "rss_ranks_kb", "log", "error"]
# peer comparison, on the sph-impact rows: the MACHDYN run of the same size, ranks and repeat (run
# right after it); on machdyn rows: its tlsph reference neighbours and given-up particles
PEER_CSV = [  # (CSV name, value of the peer run)
    ("peer_particle_steps_per_s_per_core", lambda p: p.particle_steps_per_s_per_core),
    ("peer_wall_s_per_sim_us", lambda p: p.wall_s_per_sim_us),
    ("peer_neigh_half", lambda p: p.neigh_half),
    ("peer_lammps_mem_bytes_per_particle", lambda p: p.lammps_mem_bytes_per_particle),
    ("peer_rss_bytes_per_particle", lambda p: p.rss_bytes_per_particle),
]
RATIO_CSV = ["throughput_ratio_ours_over_peer", "time_to_solution_ratio_peer_over_ours"]
PEER_EXTRA = ["tlsph_partners", "failed_particles"]


def fmt(value, spec: str) -> str:
    if isinstance(value, float) and value != value:
        return "-"
    return spec.format(value)


def markdown_table(rows: list[RunResult]) -> str:
    lines = ["| " + " | ".join(c[1] for c in COLUMNS) + " |",
             "|" + "|".join("---" if c[3] == "{}" and c[0] in ("code", "size") else "---:"
                            for c in COLUMNS) + "|"]
    for r in rows:
        if r.error:
            cells = [r.code, r.size, str(r.ranks), "FAILED: " + r.error.replace("|", "/")]
            cells += [""] * (len(COLUMNS) - len(cells))
        else:
            cells = [fmt(c[2](r), c[3]) for c in COLUMNS]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def ratios(ours: RunResult, peer: RunResult | None) -> tuple[float, float]:
    """(throughput ours/peer, time to solution peer/ours): > 1 means we are faster."""
    if peer is None or ours.error or peer.error:
        return float("nan"), float("nan")
    return (ours.particle_steps_per_s_per_core / peer.particle_steps_per_s_per_core,
            peer.wall_s_per_sim_us / ours.wall_s_per_sim_us)


def write_csv(path: Path, results: list[RunResult]) -> None:
    peers = {(r.size, r.ranks, r.repeat): r for r in results if r.code == PEER}
    with path.open("w", newline="") as handle:
        out = csv.writer(handle)
        out.writerow([c[0] for c in COLUMNS] + CSV_EXTRA + [c[0] for c in PEER_CSV] + RATIO_CSV
                     + PEER_EXTRA)
        for r in results:
            if r.error:
                values = [r.code, r.size, r.ranks] + [""] * (len(COLUMNS) - 3)
            else:
                values = [c[2](r) for c in COLUMNS]
            values += [r.repeat, int(r.best), r.dx_mm, r.side_mm, r.dangerous_builds,
                       r.lammps_ave_neighs_atom, " ".join(map(str, r.rss_ranks_kb)), r.log, r.error]
            peer = peers.get((r.size, r.ranks, r.repeat)) if r.code == OURS else None
            if peer is not None and not peer.error:
                values += [c[1](peer) for c in PEER_CSV]
            else:
                values += [""] * len(PEER_CSV)
            values += list(ratios(r, peer)) if r.code == OURS else [""] * len(RATIO_CSV)
            values += ([r.tlsph_partners, r.failed_particles] if r.code == PEER
                       else [""] * len(PEER_EXTRA))
            out.writerow(["" if isinstance(v, float) and v != v else v for v in values])


COMPARISON = [  # (Markdown header, value of (ours, peer), format)
    ("size", lambda o, p: o.size, "{}"),
    ("ranks", lambda o, p: o.ranks, "{}"),
    ("particles", lambda o, p: o.particles, "{}"),
    ("ours particle-steps/s/core", lambda o, p: o.particle_steps_per_s_per_core, "{:.3g}"),
    ("peer particle-steps/s/core", lambda o, p: p.particle_steps_per_s_per_core, "{:.3g}"),
    ("throughput ours/peer", lambda o, p: ratios(o, p)[0], "{:.2f}"),
    ("ours sim. time/step ns", lambda o, p: o.sim_time_per_step_s * 1e9, "{:.3f}"),
    ("peer sim. time/step ns", lambda o, p: p.sim_time_per_step_s * 1e9, "{:.3f}"),
    ("ours wall s per sim. us", lambda o, p: o.wall_s_per_sim_us, "{:.1f}"),
    ("peer wall s per sim. us", lambda o, p: p.wall_s_per_sim_us, "{:.1f}"),
    ("time to solution peer/ours", lambda o, p: ratios(o, p)[1], "{:.2f}"),
    ("ours neighbours/particle (half list)", lambda o, p: o.neigh_half, "{:.1f}"),
    ("peer neighbours/particle (half list)", lambda o, p: p.neigh_half, "{:.1f}"),
    ("peer tlsph partners/particle", lambda o, p: p.tlsph_partners, "{:.1f}"),
    ("ours LAMMPS mem B/particle", lambda o, p: o.lammps_mem_bytes_per_particle, "{:.0f}"),
    ("peer LAMMPS mem B/particle", lambda o, p: p.lammps_mem_bytes_per_particle, "{:.0f}"),
    ("ours peak RSS B/particle", lambda o, p: o.rss_bytes_per_particle, "{:.0f}"),
    ("peer peak RSS B/particle", lambda o, p: p.rss_bytes_per_particle, "{:.0f}"),
    ("peer given-up particles", lambda o, p: p.failed_particles, "{}"),
]


def comparison_table(results: list[RunResult]) -> str:
    """Best sph-impact run of each size/ranks beside the peer run of the same repeat."""
    peers = {(r.size, r.ranks, r.repeat): r for r in results if r.code == PEER}
    lines = ["| " + " | ".join(c[0] for c in COMPARISON) + " |",
             "|" + "|".join("---" if c[0] == "size" else "---:" for c in COMPARISON) + "|"]
    shown = set()
    for o in results:
        if o.code != OURS or (o.size, o.ranks) in shown or not (o.best or o.error):
            continue
        shown.add((o.size, o.ranks))
        p = peers.get((o.size, o.ranks, o.repeat))
        if o.error or p is None or p.error:
            why = ("ours FAILED" if o.error else "peer FAILED: " + p.error if p is not None
                   else "no peer run")
            cells = [o.size, str(o.ranks), why.replace("|", "/")]
            cells += [""] * (len(COMPARISON) - len(cells))
        else:
            cells = [fmt(c[1](o, p), c[2]) for c in COMPARISON]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


BASELINE_COLUMNS = [  # (Markdown header, value of (ours, baseline), format)
    ("size", lambda o, b: o.size, "{}"),
    ("ranks", lambda o, b: o.ranks, "{}"),
    ("particle-steps/s/core", lambda o, b: o.particle_steps_per_s_per_core, "{:.3g}"),
    ("baseline particle-steps/s/core", lambda o, b: b.particle_steps_per_s_per_core, "{:.3g}"),
    ("speed-up over the baseline", lambda o, b: b.loop_time_s / o.loop_time_s, "{:.3f}"),
    ("LAMMPS mem B/particle", lambda o, b: o.lammps_mem_bytes_per_particle, "{:.0f}"),
    ("baseline LAMMPS mem B/particle", lambda o, b: b.lammps_mem_bytes_per_particle, "{:.0f}"),
    ("peak RSS B/particle", lambda o, b: o.rss_bytes_per_particle, "{:.0f}"),
    ("baseline peak RSS B/particle", lambda o, b: b.rss_bytes_per_particle, "{:.0f}"),
]


def baseline_table(results: list[RunResult]) -> str:
    """Best run of this build against the best run of the baseline plugin, per size and ranks."""
    best = {(r.code, r.size, r.ranks): r for r in results if r.best}
    lines = ["| " + " | ".join(c[0] for c in BASELINE_COLUMNS) + " |",
             "|" + "|".join("---" if c[0] == "size" else "---:" for c in BASELINE_COLUMNS) + "|"]
    for (code, size, ranks), o in best.items():
        if code != OURS:
            continue
        b = best.get((BASELINE, size, ranks))
        if b is None:
            cells = [size, str(ranks), "no baseline run"] + [""] * (len(BASELINE_COLUMNS) - 3)
        else:
            cells = [fmt(c[1](o, b), c[2]) for c in BASELINE_COLUMNS]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def machine_info() -> dict[str, str]:
    def cmd(*argv: str) -> str:
        try:
            return subprocess.run(argv, capture_output=True, text=True, cwd=REPO,
                                  env=dict(os.environ, **MPI_ENV)).stdout.strip()
        except OSError:
            return "?"
    cpu = "?"
    for line in Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("model name"):
            cpu = line.split(":", 1)[1].strip()
            break
    commit = cmd("git", "rev-parse", "--short", "HEAD")
    if cmd("git", "status", "--porcelain", "--untracked-files=no"):
        commit += " (with uncommitted changes)"
    version = build_env_value("SPH_IMPACT_BUILT_LAMMPS_VERSION")
    mpi = cmd("mpirun", "--version")
    return {
        "host": socket.gethostname(),
        "CPU": f"{cpu}, {os.cpu_count()} logical cores",
        "OS": platform.platform(),
        "LAMMPS": version or "?",
        "MPI": mpi.splitlines()[0] if mpi else "?",
        "commit": commit,
        "load average at start (1/5/15 min)":
            " ".join(Path("/proc/loadavg").read_text().split()[:3]),
    }


def write_report(path: Path, results: list[RunResult], args, info: dict[str, str],
                 started: datetime.datetime) -> str:
    best = [r for r in results if r.best or r.error]
    table = markdown_table(best)
    peer_table = comparison_table(results) if args.peer else ""
    base_table = baseline_table(results) if args.baseline else ""
    base_section = (f"""
## This build against the baseline plugin

The same runs with the plugin `{args.baseline}` (rows code = baseline above), each right
after ours; best run of each against the best of the other (speed-up = baseline Loop time / ours):

{base_table}
""" if args.baseline else "")
    peer_line = ("Peer: the same problem in MACHDYN smd/tlsph (`bench/in.peer_tlsph`, host lmp "
                 "without the plugin),\nright after each sph-impact run, same warm-up and "
                 "measured steps (rows code = machdyn).\n" if args.peer else "")
    repeats = (f"Best (shortest Loop time) of {args.repeat} repeats; every run is in the CSV."
               if args.repeat > 1 else "")
    sizes = ", ".join(f"{s} = dx {SIZES[s]['dx']} mm, side {SIZES[s]['side']} mm"
                      for s in args.sizes)
    text = f"""# sph-impact benchmark, {started:%Y-%m-%d %H:%M}, {info['host']}

Command: `{shlex.join(sys.argv)}`

| | |
|---|---|
""" + "".join(f"| {k} | {v} |\n" for k, v in info.items()) + f"""
Deck: `examples/sphere_plate/in.sphere_plate` via `bench/in.bench`: {args.warmup} warm-up steps,
then {args.steps} measured steps (Loop time of the measured run only); sphere diameter 1 mm, plate
thickness 1 mm, 5 km/s, damage on, edges held; ranks run one after the other.
{peer_line}Sizes: {sizes}.
{repeats}

Only the ratios within this table are meaningful (same machine, same invocation), and only if the
machine was otherwise idle: check "CPU use %" (LAMMPS' own figure; below ~95 % means the ranks
were not getting a full core). See bench/README.md.

## sph-impact{" and MACHDYN" if args.peer else ""}

{table}

Parallel efficiency = t(1 rank) / (P x t(P ranks)) at the same size. Neighbours: the pair style's
half list (newton on, each pair once) at its last build in the measured run: LAMMPS' "Neighs:"
per-rank average x ranks / particles, pairs within the list cutoff (master list cutoff incl. skin);
x2 is the full neighbourhood. (LAMMPS' own "Ave neighs/atom" is in the CSV: it is the larger of the
half and full list totals, here the full list of compute sph/ejecta.) LAMMPS mem = max "Per MPI
rank memory allocation" x ranks / particles; peak RSS = sum over ranks of "Maximum resident set
size" of GNU `/usr/bin/time -v` around each rank / particles (includes the libraries and MPI).

## Peer comparison: MACHDYN (smd/tlsph)

""" + (f"""The same problem in LAMMPS' MACHDYN package, `bench/in.peer_tlsph` (pair smd/tlsph plus
smd/hertz contact between sphere and plate, kernel diameter 3 dx, fix smd/adjust_dt 0.1, no
failure model), run on the plain host lmp right after each sph-impact run with the same size,
ranks, warm-up and measured steps (rows code = machdyn above). Each code advances its own
simulated time: ours LAMMPS' `Time`, the peer fix smd/adjust_dt's elapsed time (`f_dtfix`).
Best sph-impact run (per size and ranks) against the peer run of the same repeat:

{peer_table}

throughput ours/peer = particle-steps/s/core of ours / of the peer; time to solution peer/ours =
the peer's wall s per simulated us / ours. Both > 1 mean sph-impact is faster. Neighbours: both
LAMMPS "Neighs:" x ranks / particles; the peer runs newton off (tlsph requires it), so on more
than one rank its pairs across the rank boundary are counted on both ranks. "tlsph partners" =
tlsph's own reference neighbours within its kernel (full count, from the log), which its pair
loops use instead of the LAMMPS list. "given-up particles" = particles with det F out of tlsph's
range (molecule ID set to -1, no longer interacting by SPH; they stay in the run).
""" if args.peer else "Not run in this invocation (--no-peer).\n") + base_section
    path.write_text(text)
    return (table + ("\n\nPeer comparison (MACHDYN smd/tlsph):\n\n" + peer_table if args.peer
                     else "")
            + ("\n\nAgainst the baseline plugin:\n\n" + base_table if args.baseline else ""))


def unique_stem(out: Path, stem: str) -> str:
    candidate, n = stem, 1
    while (out / f"{candidate}.md").exists() or (out / f"{candidate}.csv").exists():
        n += 1
        candidate = f"{stem}-{n}"
    return candidate


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="small",
                        help=f"comma-separated, of {','.join(SIZES)} (default: small)")
    parser.add_argument("--ranks", default="1,2", help="comma-separated MPI rank counts (1,2)")
    parser.add_argument("--steps", type=int, default=100, help="measured steps per run (100)")
    parser.add_argument("--warmup", type=int, default=10,
                        help="warm-up steps before the measured run, same LAMMPS process (10)")
    parser.add_argument("--repeat", type=int, default=1,
                        help="runs of each size/ranks; the table keeps the fastest (1)")
    parser.add_argument("--out", default=str(REPO / "bench" / "results"),
                        help="folder for the report, CSV and logs (bench/results)")
    parser.add_argument("--mpirun-args", default="",
                        help="extra mpirun arguments, e.g. '--bind-to none'")
    parser.add_argument("--peer", action=argparse.BooleanOptionalAction, default=True,
                        help="also run the MACHDYN smd/tlsph peer (bench/in.peer_tlsph) right "
                             "after each of our runs (default: on; --no-peer skips it)")
    parser.add_argument("--baseline", metavar="PLUGIN", default=None,
                        help="another build of the plugin (a *plugin.so file, e.g. of an earlier "
                             "commit) to run the same problem with right after each of our runs, "
                             "for the speed-up of this build over it")
    args = parser.parse_args(argv)
    if args.baseline is not None:
        args.baseline = str(Path(args.baseline).resolve())
        if not Path(args.baseline).is_file() or not args.baseline.endswith("plugin.so"):
            parser.error(f"--baseline {args.baseline}: expected an existing *plugin.so file")
    args.sizes = [s for s in args.sizes.split(",") if s]
    unknown = [s for s in args.sizes if s not in SIZES]
    if unknown:
        parser.error(f"unknown size(s) {','.join(unknown)}; known: {','.join(SIZES)}")
    try:
        args.ranks = [int(p) for p in args.ranks.split(",") if p]
    except ValueError:
        parser.error("--ranks takes comma-separated integers")
    if not args.ranks or min(args.ranks) < 1 or args.steps < 1 or args.warmup < 0 \
            or args.repeat < 1:
        parser.error("need ranks >= 1, steps >= 1, warmup >= 0, repeat >= 1")

    started = datetime.datetime.now()
    info = machine_info()
    host = re.sub(r"[^A-Za-z0-9_.-]", "_", info["host"])
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    stem = unique_stem(out, f"{started:%Y-%m-%d}-{host}")
    logdir = out / f"{stem}-logs"
    logdir.mkdir(exist_ok=True)
    load1 = float(Path("/proc/loadavg").read_text().split()[0])
    if load1 > 0.5:
        print(f"run_bench: WARNING: load average {load1:.2f}: the machine is not idle, the "
              "timings will be disturbed", file=sys.stderr)

    codes = {c: f for c, f in CODES.items()
             if (args.peer or c != PEER) and (args.baseline or c != BASELINE)}
    results: list[RunResult] = []
    for repeat in range(1, args.repeat + 1):
        for size in args.sizes:
            for ranks in args.ranks:
                for code, runner in codes.items():
                    print(f"run_bench: {code} {size} ({SIZES[size]['particles']} particles) on "
                          f"{ranks} rank(s), repeat {repeat}/{args.repeat} ...", flush=True)
                    r = runner(size, ranks, repeat, args, logdir)
                    if r.error:
                        print(f"run_bench: FAILED: {r.error}", file=sys.stderr)
                    else:
                        if r.particles != SIZES[size]["particles"]:
                            print(f"run_bench: WARNING: {r.particles} particles, SIZES says "
                                  f"{SIZES[size]['particles']}", file=sys.stderr)
                        print(f"run_bench:   Loop time {r.loop_time_s:.2f} s for {r.steps} "
                              f"steps with {r.particles} atoms", flush=True)
                        if r.failed_particles:
                            print(f"run_bench: NOTE: {code} gave up on {r.failed_particles} "
                                  "particle(s) (det F out of range; they stay in the run)",
                                  file=sys.stderr)
                    results.append(r)

    # best repeat of each (code, size, ranks), then parallel efficiency against 1 rank
    groups: dict[tuple, list[RunResult]] = {}
    for r in results:
        if not r.error:
            groups.setdefault((r.code, r.size, r.ranks), []).append(r)
    for members in groups.values():
        min(members, key=lambda r: r.loop_time_s).best = True
    for (code, size, ranks), members in groups.items():
        serial = groups.get((code, size, 1))
        if serial:
            t1 = next(r for r in serial if r.best).loop_time_s
            for r in members:
                r.parallel_eff = t1 / (ranks * r.loop_time_s)
    order = {s: k for k, s in enumerate(args.sizes)}
    results.sort(key=lambda r: (list(CODES).index(r.code), order[r.size], r.ranks, r.repeat))

    md, csv_path = out / f"{stem}.md", out / f"{stem}.csv"
    table = write_report(md, results, args, info, started)
    write_csv(csv_path, results)
    print()
    print(table)
    print(f"\nrun_bench: wrote {md}, {csv_path} and the logs in {logdir}")
    return 1 if any(r.error for r in results) else 0


if __name__ == "__main__":
    sys.exit(main())

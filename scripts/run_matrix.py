#!/usr/bin/env python3
"""Run the study's impact matrix (speeds 1, 3, 5, 7, 10 km/s x plate thicknesses 1, 2, 4 mm) with
examples/impact/in.impact, one LAMMPS run per case in <out>/<resolution>/v<speed>_t<thickness>/.

Resumable: a case that is done (its run record run.json in state done, and restart.final, written
by the deck at the target time) is skipped; a stopped case (killed, job limit, --chunks) continues from its newest
restart.<step>; a done case asked for a longer --time continues from restart.final. While a case
runs, shows its simulated time, steps per second and an ETA from LAMMPS' thermo rows (redrawn on
a terminal, a line a minute otherwise); prints one line per case with the measured wall time and
writes <out>/<resolution>/summary.csv.

    scripts/run_matrix.py --resolution quick --ranks 2                 # all 15 cases
    scripts/run_matrix.py --speeds 5,7 --thicknesses 1 --time 5 --analyse
    scripts/run_matrix.py --resolution paper --dry-run                 # what would run, counts
    scripts/run_matrix.py --symmetry quarter                           # quarter models, 4x fewer particles
    scripts/run_matrix.py --symmetry axisymmetric --analyse            # 2D r-z models: seconds per case

A symmetric model (--symmetry half, quarter or axisymmetric; default none, the full model) runs in
<out>/<resolution>_<symmetry>/ so that it never mixes with the full model's cases. The
axisymmetric model is the r-z plane of the normal impact (every particle a ring): its analysis
gives the crater, hole, ejecta masses and cloud speeds, not the witness-plate scars nor the
fragments (doc/analysis.md).

Case folders and run records. The folder of a case is named v<speed>_t<thickness>, followed by
_<variable><value> for every setting given with --var (or --materials study) that is not the
default of its preset and symmetry: v3_t1_diameter2, v3_t1_dx0.08_side10, v3_t1_edgesfree,
v3_t1_materialsstudy_softeningoff, v3_t1_projectile_materialAl7075-T6; a material file
(--var material_file=...) whose content is not the default file's by its name without folder
and extension: v3_t1_material_fileAl-dense. So two cases of other settings never share a
folder, and a case asked for with other settings runs in its own fresh folder. The deck writes
every setting into the folder's run.json (the run record), with the SHA-256 of the material file
the runner gives it; the runner compares it with the case asked for before it skips, resumes or
extends anything: a folder whose record differs (a folder renamed by hand, a deck run by hand
with other -var values, a changed or other material file of the same name) is refused with the
differences named, never reused; move it away or use another --out. A finished folder older
than the record (impact.done only) is refused too, whatever its marker says: it was made with the
physics of its time (instant failure was the deck's default, no Johnson-Cook hand-over), which
impact.done does not record. So is a record of another rule for slow debris inside the plate's
slab (compute sph/ejecta's slab_speed and lodged_speed, which the deck fixes, DECK_FIXED): its
front and rear ejecta differ from the deck's for such debris.

See doc/impact_decks.md.
"""
from __future__ import annotations

import argparse
import copy
import csv
import hashlib
import json
import os
import re
import shlex
import signal
import socket
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
# the run record is read as the analysis reads it (analysis/record.py: standard library only, so
# any python3 runs this script)
sys.path.insert(0, str(REPO))
from analysis.record import RECORD as RECORD_FILE, RecordError, read_record  # noqa: E402

DECK = REPO / "examples" / "impact" / "in.impact"
LAUNCHER = REPO / "bin" / "sph-lmp"
POTENTIALS = REPO / "potentials"
PYTHON = "/usr/bin/python3"

SPEEDS = (1.0, 3.0, 5.0, 7.0, 10.0)          # km/s
THICKNESSES = (1.0, 2.0, 4.0)                # mm
# the deck's presets: spacing (mm), plate side (mm) and default simulated time (us)
PRESETS = {"quick": {"dx": 0.125, "side": 8.0, "time": 4.0},
           "paper": {"dx": 0.05, "side": 20.0, "time": 10.0}}
DIAMETER = 1.0                               # mm, the deck's default sphere

DONE = "impact.done"
FINAL = "restart.final"
DUMP = "dump.impact"
LOG = "log.lammps"
SCREEN = "screen.out"
RECORD = "run_matrix.json"       # the runner's record of its invocations of the case
LOCK = "running.pid"
RESTART = re.compile(r"^restart\.(\d+)$")


# ----------------------------------------------------------------------------- geometry

SYMMETRIES = ("none", "half", "quarter", "axisymmetric")
# lattice offsets (spacings) of x and y in the deck: sites at half-spacings from a symmetry plane
# and of the sphere's centre in z (the quarter's sphere then has about its exact volume); the
# axisymmetric model's rings at r = dx/2, 3 dx/2, ... (its y, the axial coordinate, unshifted)
SHIFTS = {"none": (0.0, 0.0, 0.0), "half": (0.0, 0.5, 0.0), "quarter": (0.5, 0.5, -0.5),
          "axisymmetric": (0.5, 0.0, 0.0)}


def particle_counts(dx: float, side: float, thickness: float, diameter: float = DIAMETER,
                    symmetry: str = "none"):
    """(plate, sphere) particle counts of the deck's simple cubic lattice (checked against
    LAMMPS' create_atoms, doc/impact_decks.md) for the full model, or the half (y >= 0) or quarter
    (x, y >= 0) model, whose sites are at half-spacing offsets from the planes, or the
    axisymmetric model's square lattice of the r-z plane (rings at r = (i + 1/2) dx, i = 0 ..
    half - 1, the plate a disc of radius side/2; the sphere's rings inside its circle)."""
    half = round(0.5 * side / dx)                 # full: lattice sites -half..half in x and y
    layers = round(thickness / dx)                # z = -layers .. -1 spacings
    sx, sy, sz = SHIFTS[symmetry]
    if symmetry == "axisymmetric":
        r = 0.5 * diameter / dx                   # sphere centre (0, r + 1/2) spacings in (r, z)
        zc = r + 0.5 + sz
        sphere = sum(1 for k in range(int(zc - r) - 1, int(zc + r) + 2)
                     for i in range(int(r) + 2) if (i + sx) ** 2 + (k - zc) ** 2 <= r * r)
        return half * layers, sphere
    nx = half if sx else 2 * half + 1             # shifted: 0.5 .. half - 0.5 (one side)
    ny = half if sy else 2 * half + 1
    plate = nx * ny * layers
    r = 0.5 * diameter / dx                       # sphere centre (0, 0, r + 1/2 + sz) spacings
    zc = r + 0.5 + sz
    n = int(r) + 2
    sphere = 0
    for k in range(int(zc - r) - 1, int(zc + r) + 2):
        for j in range(-n, n + 1):
            y = j + sy
            if sy and y < 0:
                continue
            for i in range(-n, n + 1):
                x = i + sx
                if sx and x < 0:
                    continue
                if x * x + y * y + (k - zc) ** 2 <= r * r:
                    sphere += 1
    return plate, sphere


def fmt(x: float) -> str:
    return f"{x:g}"


# ----------------------------------------------------------------------------- case identity

# The deck's settings that make a case, in the order of the folder name's suffixes: the key of
# the run record (run.json, "case" and "physics"), the deck variable, and the deck's default
# (None: from the preset, dx and side, from the materials, the material file, or from the
# symmetry, the lattice shifts). tests/decks/test_impact_deck.py checks these defaults against
# the deck's. The material file is compared by its content (MATERIAL_FILE), not its path.
SETTINGS = (("speed_km_s", "speed", None), ("thickness_mm", "thickness", None),
            ("diameter_mm", "diameter", 1.0), ("dx_mm", "dx", None), ("side_mm", "side", None),
            ("plate", "plate", "square"), ("edges", "edges", "held"),
            ("symmetry", "symmetry", "none"), ("x0_mm", "x0", 0.0), ("y0_mm", "y0", 0.0),
            ("angle_deg", "angle", 0.0),
            ("xshift", "xshift", None), ("yshift", "yshift", None), ("zshift", "zshift", None),
            ("materials", "materials", "literature"), ("material_file", "material_file", None),
            ("plate_material", "target_material", "Al6061-T6"),
            ("projectile_material", "projectile_material", "Al2024-T3"),
            ("temperature", "temperature", "thermal"),
            ("melt", "melt", "lindemann"), ("spall", "spall", "material"),
            ("softening", "softening", "crack_band"), ("friction", "friction", 0.0))
NUMBERS = {"speed_km_s", "thickness_mm", "diameter_mm", "dx_mm", "side_mm", "x0_mm", "y0_mm",
           "angle_deg", "xshift", "yshift", "zshift", "friction"}
MATERIAL_FILE = "material_file"
# deck variables the runner sets itself (its own options, or the resume machinery)
RUNNER_VARIABLES = {"speed": "--speeds", "thickness": "--thicknesses", "time": "--time",
                    "resolution": "--resolution", "materials": "--materials",
                    "symmetry": "--symmetry", "resume": None, "restart_file": None,
                    "logfile": None, "check": None}
# deck variables that are no settings: the deck takes them from the material file
FROM_MATERIAL_FILE = ("rho1", "rho2")
# Settings the deck fixes (no deck variable) that decide a case's answers: the key of the run
# record's "physics", the deck's value, and the value of a record without the key (written by the
# deck before it set it). compute sph/ejecta's slab_speed and lodged_speed (m/s) decide the class
# of slow fragments inside the plate's slab: the deck gives lodged_speed 100 (slower: lodged
# debris, not ejecta) and no slab_speed. A record of an earlier deck (slab_speed 1, or neither:
# the sign rule) holds the classes of its rule in its dump and thermo, which a resumed or extended
# run would continue with the deck's, so such a folder is refused like any other difference.
# analysis/tests/test_run_records.py checks the deck's values.
DECK_FIXED = (("slab_speed_m_s", 0.0, 0.0), ("lodged_speed_m_s", 100.0, 0.0))


def setting_value(key: str, text):
    """A setting as the record holds it: a number for the numeric ones (when it is one)."""
    if key in NUMBERS:
        try:
            return float(text)
        except (TypeError, ValueError):
            return text
    return str(text)


def same_setting(a, b) -> bool:
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return abs(a - b) <= 1e-9 * max(1.0, abs(b))
    return str(a) == str(b)


def same_material_file(a, b) -> bool:
    """Two material files are the same when their contents are (SHA-256): a copy elsewhere, or
    the repository's file seen from another checkout, is the same file; where either cannot be
    read, when they are the same path."""
    sha_a, sha_b = file_sha256(Path(str(a))), file_sha256(Path(str(b)))
    if "unknown" in (sha_a, sha_b):
        return os.path.abspath(str(a)) == os.path.abspath(str(b))
    return sha_a == sha_b


def same_value(key: str, a, b) -> bool:
    """Whether two values of the setting `key` are the same (same_setting, same_material_file)."""
    return same_material_file(a, b) if key == MATERIAL_FILE else same_setting(a, b)


def default_material_file(materials: str, potentials: Path = POTENTIALS) -> str:
    """The deck's default material_file: ${potentials}/Al_${materials}.sphimpact."""
    return str(Path(potentials) / f"Al_{materials}.sphimpact")


def potentials_of(args) -> Path:
    """The folder of the default material files the deck is given (--var potentials=...)."""
    return Path(os.path.abspath(args.var.get("potentials", POTENTIALS)))


def default_settings(speed: float, thickness: float, resolution: str, symmetry: str,
                     materials: str, potentials: Path = POTENTIALS) -> dict:
    """The deck's settings of a case given only its speed, thickness, preset, symmetry and
    materials (the derived defaults: the preset's dx and side, the materials' file, the
    symmetry's lattice shifts)."""
    preset = PRESETS[resolution]
    derived = {"speed_km_s": speed, "thickness_mm": thickness, "dx_mm": preset["dx"],
               "side_mm": preset["side"], "symmetry": symmetry, "materials": materials,
               MATERIAL_FILE: default_material_file(materials, potentials)}
    settings = {key: derived.get(key, default) for key, _, default in SETTINGS}
    settings["xshift"], settings["yshift"], settings["zshift"] = SHIFTS.get(symmetry, (0.0,) * 3)
    if symmetry == "axisymmetric":
        settings["plate"] = "disc"            # the deck builds no other plate in the r-z plane
    return settings


def asked_settings(speed: float, thickness: float, args) -> dict:
    """The settings of a case as this invocation asks for it: the defaults, then --var."""
    given = {key: setting_value(key, args.var[var]) for key, var, _ in SETTINGS if var in args.var}
    settings = default_settings(speed, thickness, args.resolution,
                                given.get("symmetry", args.symmetry),
                                given.get("materials", args.materials), potentials_of(args))
    settings.update(given)
    return settings


def shown(value) -> str:
    """A setting's value in a message or summary.csv: numbers without trailing digits."""
    return f"{value:.10g}" if isinstance(value, float) else str(value)


def name_value(value) -> str:
    """A setting's value in a folder name: no characters a shell would mind, and no '_', the
    separator of the suffixes."""
    return re.sub(r"[^A-Za-z0-9.+-]", "-", shown(value))


def case_name(settings: dict, defaults: dict) -> str:
    """v<speed>_t<thickness>, then _<variable><value> for every setting that is not the default
    of its folder's preset and symmetry (e.g. v3_t1_diameter2_edgesfree; a material file by its
    name without folder and extension, v3_t1_material_fileAl-dense): two cases of other settings
    never share a folder (two material files of the same name and other contents are told apart
    by the record's SHA-256, record_mismatch)."""
    name = f"v{fmt(settings['speed_km_s'])}_t{fmt(settings['thickness_mm'])}"
    for key, var, _ in SETTINGS:
        if key not in ("speed_km_s", "thickness_mm") and not same_value(key, settings[key],
                                                                         defaults[key]):
            value = Path(str(settings[key])).stem if key == MATERIAL_FILE else settings[key]
            name += f"_{var}{name_value(value)}"
    return name


@dataclass
class Case:
    settings: dict                 # record key -> value (SETTINGS)
    folder: Path
    name: str = ""
    material_sha256: str = "unknown"

    def __post_init__(self):
        self.name = self.name or self.folder.name

    @property
    def speed(self) -> float:
        return self.settings["speed_km_s"]

    @property
    def thickness(self) -> float:
        return self.settings["thickness_mm"]

    @property
    def dx(self) -> float:
        return self.settings["dx_mm"]

    @property
    def side(self) -> float:
        return self.settings["side_mm"]

    @property
    def diameter(self) -> float:
        return self.settings["diameter_mm"]

    @property
    def symmetry(self) -> str:
        return self.settings["symmetry"]

    @property
    def edges(self) -> str:
        return self.settings["edges"]

    @property
    def particles(self) -> int:
        try:
            return sum(particle_counts(self.dx, self.side, self.thickness, self.diameter,
                                       self.symmetry))
        except (KeyError, TypeError):
            return 0                      # settings the lattice formula does not know


@dataclass
class State:
    kind: str                      # done, new, resume, extend, busy, conflict
    restart: str | None = None     # file the deck reads (resume, extend)
    step: int | None = None        # step of that file, or of the done marker
    done: dict = field(default_factory=dict)


# ----------------------------------------------------------------------------- case state

def read_done(path: Path) -> dict:
    """The deck's marker: 'step N time_us T target_us T0 particles N speed_km_s V ... materials M'."""
    words = path.read_text().split()
    info = {}
    for key, value in zip(words[::2], words[1::2]):
        try:
            info[key] = float(value)
        except ValueError:
            info[key] = value
    return info


def recorded_settings(record: dict) -> dict:
    """The SETTINGS values of a run record (those it has)."""
    sections = dict(record.get("case", {}), **record.get("physics", {}))
    return {key: setting_value(key, sections[key]) for key, _, _ in SETTINGS if key in sections}


def record_mismatch(case: Case, record: dict) -> str | None:
    """Every setting of the record that differs from the case asked for (None: none), e.g.
    'diameter_mm 2 instead of 1'; the material file by its content (SHA-256) where both know it,
    else by its name (its folder is not compared: the repository's potentials/ moves with the
    checkout)."""
    have = recorded_settings(record)
    why = [f"{key} {shown(have[key])} instead of {shown(want)}"
           for key, want in case.settings.items()
           if key in have and key != MATERIAL_FILE and not same_setting(have[key], want)]
    physics = record.get("physics", {})
    for key, deck, missing in DECK_FIXED:
        value = physics.get(key, missing)
        if not same_setting(value, deck):
            why.append(f"{key} {shown(value)}"
                       + ("" if key in physics else " (not in the record: a run of the deck before "
                          "it set it)") + f" instead of {shown(deck)}")
    recorded_sha = record.get("case", {}).get("material_sha256", "unknown")
    if "unknown" not in (recorded_sha, case.material_sha256):
        if recorded_sha != case.material_sha256:
            why.append(f"material file {record['case'].get('material_file')} of SHA-256 "
                       f"{recorded_sha[:12]}... instead of {case.material_sha256[:12]}..."
                       + (f" ({case.settings[MATERIAL_FILE]})" if MATERIAL_FILE in case.settings
                          else ""))
    elif MATERIAL_FILE in have and MATERIAL_FILE in case.settings \
            and Path(str(have[MATERIAL_FILE])).name != Path(str(case.settings[MATERIAL_FILE])).name:
        why.append(f"material_file {have[MATERIAL_FILE]} instead of "
                   f"{case.settings[MATERIAL_FILE]}")
    return "; ".join(why) or None


# impact.done (the marker of folders older than run.json) records these settings only
MARKER_KEYS = ("speed_km_s", "thickness_mm", "dx_mm", "side_mm", "materials", "symmetry", "edges")


# why a folder older than the run record is not the case asked for even where its marker matches
LEGACY_PHYSICS = ("made before the run record (impact.done, no run.json), with the physics of that "
                  "time, which impact.done does not record (instant failure was the deck's "
                  "default; no Johnson-Cook hand-over, the earlier rule of failed pairs): rerun the "
                  "case in another --out")


def mismatch(case: Case, info: dict) -> str | None:
    """What differs between a done case of an old folder (impact.done, no run.json) and the case
    asked for (None: nothing). What the marker does not record must be the deck's default:
    markers written before a keyword are of its default (full model, held edges); a case asked
    with another diameter, plate, physics ... is not the marker's."""
    for key in ("dx_mm", "side_mm", "speed_km_s", "thickness_mm"):
        have, want = info.get(key), case.settings[key]
        if isinstance(have, float) and not same_setting(have, want):
            return f"{key} {fmt(have)} instead of {fmt(want)}"
    if isinstance(info.get("materials"), str) and info["materials"] != case.settings["materials"]:
        return f"materials {info['materials']} instead of {case.settings['materials']}"
    have = info.get("symmetry", "none")
    if have != case.symmetry:
        return f"symmetry {have} instead of {case.symmetry}"
    have = info.get("edges", "held")
    if have != case.edges:
        return f"edges {have} instead of {case.edges}"
    # the defaults of what the marker does not record (its dx and side it does: any preset)
    defaults = default_settings(case.speed, case.thickness, "quick", case.symmetry,
                                case.settings["materials"])
    for key, _, _ in SETTINGS:
        if key not in MARKER_KEYS and not same_value(key, case.settings[key], defaults[key]):
            return (f"{key} {shown(case.settings[key])} asked, and impact.done (an old "
                    f"folder without run.json) does not record {key}")
    return None


def restart_steps(folder: Path) -> list[int]:
    if not folder.is_dir():
        return []
    return sorted(int(m.group(1)) for p in folder.iterdir() if (m := RESTART.match(p.name)))


def lock_owner(folder: Path) -> str | None:
    """'host pid' of a live runner working on the case, None if none (a stale lock is removed)."""
    lock = folder / LOCK
    if not lock.is_file():
        return None
    try:
        host, pid = lock.read_text().split()[:2]
        pid = int(pid)
    except (ValueError, OSError):
        return None
    if host == socket.gethostname():
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            lock.unlink(missing_ok=True)
            return None
        except PermissionError:
            pass
    return f"{host} {pid}"


def record_done_info(record: dict) -> dict:
    """The done-marker fields (step, time_us, target_us, particles) of a run record."""
    reached = record.get("time", {})
    return {"step": float(reached.get("step", 0)), "time_us": float(reached.get("time_us", 0.0)),
            "target_us": float(reached.get("target_time_us", 0.0)),
            "particles": float(record.get("particles", {}).get("total", 0))}


def case_state(case: Case, time_us: float) -> State:
    """What the folder holds for the case asked for. The run record (run.json) decides: a folder
    whose record is of other settings is a conflict, whatever state it is in; a finished folder
    without one (older than the record) is a conflict too (LEGACY_PHYSICS, with what its
    impact.done shows to differ, if anything)."""
    folder = case.folder
    owner = lock_owner(folder)
    if owner:
        return State("busy", done={"owner": owner})
    try:
        record = read_record(folder)
    except RecordError as err:
        return State("conflict", done={"why": str(err), "what": "a run"})
    steps = restart_steps(folder)
    if record is not None:
        why = record_mismatch(case, record)
        finished = record.get("state") == "done" and (folder / FINAL).is_file()
        info = record_done_info(record) if finished else {}
        if why:
            return State("conflict", step=int(info["step"]) if info else None,
                         done=dict(info, why=why, what="a done run" if finished else "a run"))
        if finished:
            return finished_state(folder, info, time_us, steps)
        if steps:
            return State("resume", restart=f"restart.{steps[-1]}", step=steps[-1])
        return State("new")
    done = folder / DONE
    if done.is_file() and (folder / FINAL).is_file():
        # an old folder is refused even where its marker matches: it was made with the physics of
        # its time, which the runner cannot check (LEGACY_PHYSICS)
        info = read_done(done)
        why = mismatch(case, info) or LEGACY_PHYSICS
        return State("conflict", step=int(info.get("step", 0)),
                     done=dict(info, why=why, what="a done run"))
    if steps:
        return State("resume", restart=f"restart.{steps[-1]}", step=steps[-1])
    return State("new")


def finished_state(folder: Path, info: dict, time_us: float, steps: list[int]) -> State:
    """done, or (asked for a longer time) extend from restart.final or resume a stopped extension."""
    step = int(info.get("step", 0))
    if info.get("target_us", 0.0) >= time_us * (1 - 1e-12) or info.get("time_us", 0.0) >= time_us:
        return State("done", step=step, done=info)
    if steps and steps[-1] > step:           # an extension that stopped: continue it
        return State("resume", restart=f"restart.{steps[-1]}", step=steps[-1], done=info)
    return State("extend", restart=FINAL, step=step, done=info)


def case_folder(root: Path, settings: dict, args) -> tuple[Path, str]:
    """(folder, name) of a case in root: root/<name> (case_name). An old folder of a case with
    non-default settings, made before the names had suffixes, is not looked for: it was made with
    the physics of its time (LEGACY_PHYSICS)."""
    # the material file's default follows the materials asked for, the materials' is the deck's
    defaults = default_settings(settings["speed_km_s"], settings["thickness_mm"], args.resolution,
                                args.symmetry, settings["materials"], potentials_of(args))
    defaults["materials"] = dict((k, d) for k, _, d in SETTINGS)["materials"]
    name = case_name(settings, defaults)
    return root / name, name


def folder_case(folder: Path, args) -> tuple[Case, float] | None:
    """The case a folder of the matrix holds and its target time (us), from its run record, else
    from its impact.done, else (a stopped old run) from its name v<speed>_t<thickness> with this
    invocation's settings; None for a folder that is none of these."""
    try:
        record = read_record(folder)
    except RecordError:
        # unreadable: the case of its name, which case_state then finds in conflict with it
        record, unreadable = None, True
    else:
        unreadable = False
    if record is not None:
        have = recorded_settings(record)
        settings = default_settings(have.get("speed_km_s", 0.0), have.get("thickness_mm", 0.0),
                                    args.resolution, have.get("symmetry", args.symmetry),
                                    have.get("materials", args.materials), potentials_of(args))
        settings.update(have)
        case = Case(settings, folder, material_sha256=record["case"].get("material_sha256",
                                                                           "unknown"))
        return case, float(record.get("time", {}).get("target_time_us", args.time))
    if (folder / DONE).is_file() and not unreadable:
        info = read_done(folder / DONE)
        if not all(isinstance(info.get(k), float) for k in ("speed_km_s", "thickness_mm")):
            return None
        settings = default_settings(info["speed_km_s"], info["thickness_mm"], args.resolution,
                                    str(info.get("symmetry", "none")),
                                    str(info.get("materials", "literature")))
        for key in ("dx_mm", "side_mm", "edges"):
            if key in info:
                settings[key] = setting_value(key, info[key])
        return Case(settings, folder), float(info.get("target_us", args.time))
    m = re.fullmatch(r"v([0-9.]+)_t([0-9.]+)", folder.name)
    if not m:
        return None
    return Case(asked_settings(float(m.group(1)), float(m.group(2)), args), folder), args.time


def source_commit(folder: Path) -> str:
    """The short commit of the git checkout at folder, '-dirty' when it has changes; 'unknown'
    when it is none (an unpacked release)."""
    try:
        head = subprocess.run(["git", "-C", str(folder), "rev-parse", "--short", "HEAD"],
                              capture_output=True, text=True, timeout=30)
        if head.returncode != 0:
            return "unknown"
        status = subprocess.run(["git", "-C", str(folder), "status", "--porcelain",
                                 "--untracked-files=no"], capture_output=True, text=True,
                                timeout=30)
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return head.stdout.strip() + ("-dirty" if status.stdout.strip() else "")


def plugin_version() -> str:
    """The plugin build's project version (its CMakeCache.txt) and, when it was configured from
    another checkout than this one, that checkout's commit: the deck cannot learn either."""
    build = Path(os.environ.get("SPH_IMPACT_BUILD_DIR", REPO / "build"))
    try:
        cache = (build / "CMakeCache.txt").read_text(errors="replace")
    except OSError:
        return "unknown"
    version = re.search(r"^CMAKE_PROJECT_VERSION:STATIC=(\S+)", cache, re.M)
    source = re.search(r"^CMAKE_HOME_DIRECTORY:INTERNAL=(.+)$", cache, re.M)
    text = version.group(1) if version else "unknown"
    if source and Path(source.group(1)).resolve() != REPO.resolve():
        text += f" (built from {source.group(1)} at {source_commit(Path(source.group(1)))})"
    return text


def file_sha256(path: Path) -> str:
    try:
        return hashlib.sha256(path.read_bytes()).hexdigest()
    except OSError:
        return "unknown"


# ----------------------------------------------------------------------------- dump surgery

def truncate_dump(path: Path, last_step: int) -> int:
    """Cut the dump after its frames with timestep <= last_step (frames a stopped run wrote after
    its last restart file, and a frame cut short). Returns the number of bytes removed."""
    if not path.is_file():
        return 0
    size = path.stat().st_size
    cut = None
    with open(path, "rb") as f:
        offset, tail = 0, b""
        while cut is None:
            block = f.read(1 << 26)
            if not block:
                break
            data = tail + block
            base = offset - len(tail)
            start = 0
            while True:
                k = data.find(b"ITEM: TIMESTEP\n", start)
                if k < 0:
                    break
                end = data.find(b"\n", k + 15)
                if end < 0:                      # step number in the next block
                    break
                step = int(data[k + 15:end])
                frame = k
                t = data.rfind(b"ITEM: TIME\n", max(0, k - 64), k)
                if t >= 0:
                    frame = t
                if step > last_step:
                    cut = base + frame
                    break
                start = end
            keep = 64 + 15 + 24
            tail = data[-keep:] if len(data) > keep else data
            offset += len(block)
    if cut is None:
        return 0
    with open(path, "r+b") as f:
        f.truncate(cut)
    return size - cut


# ----------------------------------------------------------------------------- running

def deck_variables(case: Case, args) -> list[str]:
    values = {"speed": fmt(case.speed), "thickness": fmt(case.thickness),
              "resolution": args.resolution, "potentials": str(POTENTIALS),
              "time": fmt(args.time), "materials": args.materials, "symmetry": case.symmetry,
              # the file whose SHA-256 the record gets (the deck's default, or --var's)
              "material_file": str(case.settings[MATERIAL_FILE]),
              # for the run record: what the deck cannot learn itself
              "commit": source_commit(REPO), "plugin_version": plugin_version(),
              "material_sha256": case.material_sha256}
    for name in ("every", "dumpevery", "restartevery", "chunks"):
        if getattr(args, name) is not None:
            values[name] = str(getattr(args, name))
    values.update(args.var)
    out = []
    for name, value in values.items():
        out += ["-var", name, value]
    return out


def command_for(case: Case, state: State, args) -> list[str]:
    command = [str(LAUNCHER), "-in", str(DECK)]
    if state.kind in ("resume", "extend"):
        # the deck appends to log.lammps itself: LAMMPS would truncate the -log file at start
        command += ["-log", "none", "-var", "resume", "yes", "-var", "restart_file", state.restart]
    else:
        command += ["-log", LOG]
    command += deck_variables(case, args)
    if args.ranks > 1:
        command = shlex.split(args.mpirun.format(ranks=args.ranks)) + command
    return command


def load_record(folder: Path) -> dict:
    try:
        return json.loads((folder / RECORD).read_text())
    except (OSError, ValueError):
        return {"runs": []}


def last_error(folder: Path) -> str:
    for name in (SCREEN, LOG):
        path = folder / name
        if path.is_file():
            lines = [l for l in path.read_text(errors="replace").splitlines() if "ERROR" in l]
            if lines:
                return lines[-1].strip()
    return "no ERROR line in the output"


def prepare(case: Case, state: State) -> None:
    folder = case.folder
    folder.mkdir(parents=True, exist_ok=True)
    if state.kind == "new":
        # a run killed before its first restart file: start again from nothing
        for name in (DUMP, LOG, DONE, FINAL, RECORD_FILE, "tmp.restart"):
            (folder / name).unlink(missing_ok=True)
    elif state.kind == "resume":
        truncate_dump(folder / DUMP, state.step)
        (folder / "tmp.restart").unlink(missing_ok=True)
    elif state.kind == "extend":
        # impact.done stays until the deck writes the new one at the longer time
        truncate_dump(folder / DUMP, state.step)


def progress_text(screen: str, target_us: float, wall_s: float) -> str | None:
    """`t = 1.23 of 4 us (31 %), step 400, 6.8 steps/s, ETA 2 min 10 s` from the thermo rows that
    LAMMPS printed (`screen`: this invocation's screen output); None before the first row."""
    rows, width = [], 0       # (step, time) of the thermo rows; width: columns of the table
    for line in screen.splitlines():
        words = line.split()
        if words[:2] == ["Step", "Time"]:
            width = len(words)
        elif line.startswith("Loop time of"):
            width = 0
        elif width and len(words) == width:
            try:
                rows.append((int(words[0]), float(words[1])))
            except ValueError:
                pass
    if not rows:
        return None
    (step0, t0), (step, t) = rows[0], rows[-1]
    t_us, t0_us = t * 1e6, t0 * 1e6
    text = f"t = {t_us:.3g} of {target_us:g} us ({100 * min(t_us / target_us, 1):.0f} %), step {step}"
    if wall_s > 0 and step > step0:
        text += f", {(step - step0) / wall_s:.3g} steps/s"
    if wall_s > 0 and t_us > t0_us:
        left = max(target_us - t_us, 0.0) / ((t_us - t0_us) / wall_s)
        text += f", ETA {_duration(left)}"
    return text


def _duration(seconds: float) -> str:
    seconds = int(round(seconds))
    if seconds < 60:
        return f"{seconds} s"
    if seconds < 3600:
        return f"{seconds // 60} min {seconds % 60:02d} s"
    return f"{seconds // 3600} h {seconds % 3600 // 60:02d} min"


def watch(proc, screen_path: Path, offset: int, target_us: float, label: str, out=None,
          interval: float = 2.0, every: float = 60.0) -> int:
    """Wait for `proc`, showing its progress: redrawn in place on a terminal (every `interval`
    s), else one line every `every` s. Returns the exit code."""
    out = out if out is not None else sys.stdout
    tty = bool(getattr(out, "isatty", lambda: False)())
    start = time.monotonic()
    last_line, last_time, drawn = None, start, False
    while True:
        try:
            rc = proc.wait(timeout=interval)
            break
        except subprocess.TimeoutExpired:
            pass
        now = time.monotonic()
        try:
            with open(screen_path, "rb") as stream:
                stream.seek(offset)
                text = stream.read().decode("ascii", errors="replace")
        except OSError:
            continue
        line = progress_text(text, target_us, now - start)
        if line is None or line == last_line:
            continue
        if tty:
            out.write(f"\r{label} {line}\033[K")
            out.flush()
            drawn = True
        elif now - last_time >= every:
            out.write(f"{label} {line}\n")
            out.flush()
            last_time = now
        last_line = line
    if drawn:
        out.write("\n")
        out.flush()
    return rc


def run_case(case: Case, state: State, args) -> dict:
    """Run (or continue) one case; returns this invocation's record."""
    prepare(case, state)
    folder = case.folder
    command = command_for(case, state, args)
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    (folder / LOCK).write_text(f"{socket.gethostname()} {os.getpid()}\n")
    started = time.time()
    t0 = time.monotonic()
    interrupted = False
    try:
        with open(folder / SCREEN, "a") as screen:
            screen.write(f"\n# run_matrix {time.strftime('%Y-%m-%d %H:%M:%S')}: {shlex.join(command)}\n")
            screen.flush()
            offset = screen.tell()
            proc = subprocess.Popen(command, cwd=folder, env=env, stdout=screen,
                                    stderr=subprocess.STDOUT, start_new_session=True)
            try:
                rc = watch(proc, folder / SCREEN, offset, args.time, f"  {case.name}:")
            except KeyboardInterrupt:
                interrupted = True
                os.killpg(proc.pid, signal.SIGTERM)
                try:
                    rc = proc.wait(timeout=30)
                except subprocess.TimeoutExpired:
                    os.killpg(proc.pid, signal.SIGKILL)
                    rc = proc.wait()
    finally:
        (folder / LOCK).unlink(missing_ok=True)
    wall = time.monotonic() - t0
    after = case_state(case, args.time)
    if interrupted:
        status = "interrupted"
    elif rc == 0 and after.kind == "done":
        status = "done"
    elif rc == 0 and after.kind == "resume":
        status = "stopped"
    else:
        status = "failed"
    entry = {"started": time.strftime("%Y-%m-%dT%H:%M:%S", time.localtime(started)),
             "host": socket.gethostname(), "ranks": args.ranks, "wall_s": wall, "returncode": rc,
             "kind": state.kind, "from_step": state.step or 0, "status": status,
             "to_step": after.step, "command": command}
    if status == "failed":
        entry["error"] = last_error(folder)
    record = load_record(folder)
    record["runs"].append(entry)
    (folder / RECORD).write_text(json.dumps(record, indent=1) + "\n")
    if interrupted:
        raise KeyboardInterrupt
    return entry


def finished_at(folder: Path) -> float:
    """When the case was last finished: its run record's time, else its impact.done's."""
    for name in (RECORD_FILE, DONE):
        if (folder / name).is_file():
            return (folder / name).stat().st_mtime
    return 0.0


def analyse(case: Case, dry_run: bool) -> str:
    folder = case.folder
    out = folder / "analysis"
    answers = out / "answers.json"
    if answers.is_file() and answers.stat().st_mtime >= finished_at(folder):
        return "analysis up to date"
    if dry_run:
        return "would analyse"
    text, error = run_analysis(folder, ["all", str(folder), "--out", str(out), "--json"])
    if text is None:
        return f"analysis FAILED ({error}; {out / 'error.txt'})"
    answers.write_text(text)
    return f"analysed -> {answers}"


def run_analysis(folder: Path, argv: list[str]) -> tuple[str | None, str]:
    """`python3 -m analysis <argv>` with the repository on PYTHONPATH: (its stdout, "") on
    success, else (None, its last stderr line), with its whole output in <folder>/analysis/error.txt."""
    out = folder / "analysis"
    out.mkdir(exist_ok=True)
    env = dict(os.environ, PYTHONPATH=str(REPO) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    proc = subprocess.run([PYTHON, "-m", "analysis", *argv], env=env, capture_output=True, text=True)
    if proc.returncode != 0:
        (out / "error.txt").write_text(proc.stdout + proc.stderr)
        return None, (proc.stderr.strip().splitlines() or ["?"])[-1]
    return proc.stdout, ""


READOUT = "readout.json"


def readout(case: Case, args) -> dict | None:
    """The read-out judgment of a done case (`python3 -m analysis readout`, the read-out rule):
    cached in <case>/analysis/readout.json while the case and the rule's settings are the same.
    None when the analysis failed (its error is in analysis/error.txt)."""
    folder = case.folder
    out = folder / "analysis"
    path = out / READOUT
    if path.is_file() and path.stat().st_mtime >= finished_at(folder):
        try:
            cached = json.loads(path.read_text())
            if (cached.get("window") == args.window
                    and cached.get("relative_tolerance") == args.converge):
                return cached
        except ValueError:
            pass
    text, _ = run_analysis(folder, ["readout", str(folder), "--json", "--window", repr(args.window),
                                    "--tolerance", repr(args.converge)])
    if text is None:
        return None
    path.write_text(text)
    result = json.loads(text)
    record = load_record(folder)
    brief = {k: v for k, v in result.items() if k != "quantities"}
    brief["trends_per_us"] = {n: q["trend_per_us"] for n, q in result["quantities"].items()}
    record.setdefault("readouts", []).append(brief)
    (folder / RECORD).write_text(json.dumps(record, indent=1) + "\n")
    return result


def readout_text(result: dict | None) -> str:
    if result is None:
        return "read-out FAILED (see analysis/error.txt)"
    if result["converged"]:
        return f"converged at {result['time_us']:.3g} us"
    return f"not converged at {result['time_us']:.3g} us ({', '.join(result['not_converged'])})"


# ----------------------------------------------------------------------------- summary

SUMMARY_COLUMNS = ["case", "resolution", "speed_km_s", "thickness_mm", "dx_mm", "side_mm",
                   "diameter_mm", "materials", "symmetry", "plate", "edges", "particles", "status", "step", "sim_time_us", "runs", "ranks", "wall_s",
                   "core_s", "core_s_per_sim_us", "wall_s_this_invocation", "converged",
                   "readout_us", "folder"]


def summary_row(case: Case, args, this_wall: float | None, time_us: float | None = None) -> dict:
    """The case's row of summary.csv; time_us: the simulated time it is judged done at (default
    --time; a case outside the selection is judged at its own target)."""
    state = case_state(case, args.time if time_us is None else time_us)
    record = load_record(case.folder)
    runs = record["runs"]
    wall = sum(r["wall_s"] for r in runs)
    core = sum(r["wall_s"] * r["ranks"] for r in runs)
    sim = state.done.get("time_us") if state.kind == "done" else None
    status = {"done": "done", "new": "not run", "resume": "stopped", "extend": "shorter",
              "busy": "running", "conflict": "other case"}[state.kind]
    if runs and runs[-1]["status"] == "failed" and state.kind != "done":
        status = "failed"
    particles = (int(state.done["particles"]) if isinstance(state.done.get("particles"), float)
                 else case.particles)
    return {"case": case.name, "resolution": args.resolution, "speed_km_s": fmt(case.speed),
            "thickness_mm": fmt(case.thickness), "dx_mm": shown(case.dx),
            "side_mm": shown(case.side), "diameter_mm": shown(case.diameter),
            "materials": case.settings["materials"], "symmetry": case.symmetry,
            "plate": case.settings["plate"], "edges": case.edges, "particles": particles, "status": status,
            "step": state.step if state.step is not None else "",
            "sim_time_us": f"{sim:.6g}" if sim else "", "runs": len(runs),
            "ranks": ";".join(sorted({str(r["ranks"]) for r in runs})),
            "wall_s": f"{wall:.1f}" if runs else "", "core_s": f"{core:.1f}" if runs else "",
            "core_s_per_sim_us": f"{core / sim:.1f}" if (sim and runs) else "",
            "wall_s_this_invocation": f"{this_wall:.1f}" if this_wall is not None else "",
            "converged": converged_column(record), "readout_us": readout_column(record),
            "folder": str(case.folder)}


def converged_column(record: dict) -> str:
    """yes / no from the case's last read-out judgment, empty if it was never judged."""
    judged = record.get("readouts") or []
    return ("yes" if judged[-1]["converged"] else "no") if judged else ""


def readout_column(record: dict) -> str:
    judged = record.get("readouts") or []
    return f"{judged[-1]['time_us']:.4g}" if judged else ""


# ----------------------------------------------------------------------------- main

def number_list(text: str) -> list[float]:
    try:
        values = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected comma-separated numbers, got {text!r}")
    if not values or any(v <= 0 for v in values):
        raise argparse.ArgumentTypeError(f"expected positive numbers, got {text!r}")
    return values


def variable(text: str) -> tuple[str, str]:
    name, sep, value = text.partition("=")
    if not sep or not name:
        raise argparse.ArgumentTypeError(f"expected NAME=VALUE, got {text!r}")
    return name, value


CASE_FOLDERS = __doc__.split("\n\n")[-2]


def parse_args(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter,
                                epilog=CASE_FOLDERS + "\n\nSee doc/impact_decks.md.")
    p.add_argument("--resolution", choices=sorted(PRESETS), default="quick",
                   help="deck preset: quick (dx 0.125 mm, 8 mm plate, 4 us) or paper (0.05 mm, 20 mm, 10 us)")
    p.add_argument("--speeds", type=number_list, default=list(SPEEDS), help="km/s (default 1,3,5,7,10)")
    p.add_argument("--thicknesses", type=number_list, default=list(THICKNESSES), help="mm (default 1,2,4)")
    p.add_argument("--ranks", type=int, default=1, help="MPI ranks per case (default 1)")
    p.add_argument("--out", type=Path, default=Path("runs"), help="output root (default ./runs)")
    p.add_argument("--time", type=float,
                   help="simulated time, us (default: the preset's, quick 4, paper 10)")
    p.add_argument("--materials", choices=("literature", "study"), default="literature")
    p.add_argument("--symmetry", choices=SYMMETRIES, default="none",
                   help="none (full model, default), half (plane y = 0), quarter (planes x = 0, "
                   "y = 0: a quarter of the particles) or axisymmetric (the 2D r-z model of the "
                   "normal impact, rings; no witness plates nor fragments in its analysis); "
                   "cases in <out>/<resolution>_<symmetry>")
    p.add_argument("--every", type=int, help="thermo interval, steps (deck default 100)")
    p.add_argument("--dumpevery", type=int, help="dump interval, steps (deck default 10 x every; 0: first and last frame)")
    p.add_argument("--restartevery", type=int, help="restart interval, steps (deck default 1000)")
    p.add_argument("--chunks", type=int, help="stop each case after this many restart intervals (job splitting)")
    p.add_argument("--var", type=variable, action="append", default=[], metavar="NAME=VALUE",
                   help="any other deck variable (e.g. dx=0.08 side=10 for a resolution study, "
                   "diameter=2, edges=free); a setting of the case that is not its default names "
                   "the case's folder (below)")
    p.add_argument("--mpirun", default="mpirun -np {ranks} --oversubscribe",
                   help="launcher for --ranks > 1, {ranks} is replaced (default: %(default)s)")
    g = p.add_argument_group("read-out time (doc/impact_decks.md, section Read-out time)")
    g.add_argument("--converge", type=float, metavar="TOL",
                   help="run each case until its answers (crater, hole, front and rear ejecta, "
                   "largest fragment) change by less than TOL (relative, e.g. 0.02) over the last "
                   "WINDOW of its simulated time, extending it by GROWTH up to CAP")
    g.add_argument("--window", type=float, default=0.25,
                   help="fraction of the simulated time judged (default 0.25)")
    g.add_argument("--cap", type=float, help="longest simulated time, us (default 2.5 x --time)")
    g.add_argument("--growth", type=float, default=1.5,
                   help="factor of the simulated time of each extension (default 1.5)")
    p.add_argument("--dry-run", action="store_true", help="list the cases and what would be done")
    p.add_argument("--analyse", "--analyze", action="store_true",
                   help="run `python3 -m analysis all` on every done case")
    args = p.parse_args(argv)
    if args.ranks < 1:
        p.error("--ranks must be >= 1")
    if args.time is None:
        args.time = PRESETS[args.resolution]["time"]
    if args.time <= 0:
        p.error("--time must be > 0")
    if args.converge is not None:
        if not 0.0 < args.converge < 1.0:
            p.error(f"--converge {args.converge:g}: expected a relative tolerance in (0, 1), e.g. 0.02")
        if not 0.0 < args.window < 1.0:
            p.error(f"--window {args.window:g}: expected a fraction of the simulated time in (0, 1)")
        if args.growth <= 1.0:
            p.error(f"--growth {args.growth:g}: expected a factor > 1")
        if args.cap is None:
            args.cap = 2.5 * args.time
        if args.cap < args.time:
            p.error(f"--cap {args.cap:g} us is shorter than --time {args.time:g} us")
        if args.dumpevery is None:
            # frames to judge: one per thermo row (about 0.3 us at the quick preset)
            args.dumpevery = args.every or 100
        elif args.dumpevery == 0:
            p.error("--converge needs frames in the window: --dumpevery 0 keeps only the last one")
    args.var = dict(args.var)
    for name in sorted(set(args.var) & set(RUNNER_VARIABLES)):
        option = RUNNER_VARIABLES[name]
        p.error(f"--var {name}=...: " + (f"use {option}" if option else
                                          "the runner sets it itself"))
    for name in sorted(set(args.var) & set(FROM_MATERIAL_FILE)):
        p.error(f"--var {name}=...: the deck takes the densities from the material file's records "
                f"(--var material_file=..., target_material=..., projectile_material=...)")
    if args.var.get(MATERIAL_FILE):
        # the deck runs in the case folder: a relative path is the invocation's
        args.var[MATERIAL_FILE] = os.path.abspath(args.var[MATERIAL_FILE])
    return args


def _terminate(signum, frame):
    raise KeyboardInterrupt      # a job scheduler's SIGTERM: stop LAMMPS, keep the restart files


def main(argv=None) -> int:
    args = parse_args(argv)
    signal.signal(signal.SIGTERM, _terminate)
    root = args.out / (args.resolution if args.symmetry == "none"
                       else f"{args.resolution}_{args.symmetry}")
    cases = [selected_case(root, v, t, args) for t in args.thicknesses for v in args.speeds]
    n = len(cases)
    print(f"run_matrix: {n} cases, resolution {args.resolution} (dx {shown(cases[0].dx)} mm, plate "
          f"{shown(cases[0].side)} mm), t = {fmt(args.time)} us, {args.ranks} rank(s), "
          f"symmetry {args.symmetry}, in {root}"
          + (" (dry run)" if args.dry_run else ""), flush=True)
    rows, failed = [], 0
    for i, case in enumerate(cases, 1):
        head = f"[{i:2d}/{n}] {case.name:<10}"
        try:
            line, bad, wall = run_one(case, args, head)
            if args.converge is not None and not args.dry_run and not bad:
                line, more, wall = run_until_converged(case, args, head, line, wall)
                bad += more
        except KeyboardInterrupt:
            print(f"{head} interrupted: rerun the same command to resume from the last restart file")
            rows.append(summary_row(case, args, None))
            write_summary(root, rows, args)
            return 130
        failed += bad
        print(f"{head} {line}", flush=True)
        rows.append(summary_row(case, args, wall))
    if not args.dry_run:
        # keep the rows of the other cases already in the folder (runs of other subsets), each
        # judged as the case its own record says it is, at its own target time
        selected = {c.folder.resolve() for c in cases}
        for folder in sorted(p for p in root.iterdir() if p.is_dir()):
            found = folder_case(folder, args) if folder.resolve() not in selected else None
            if found is not None:
                other, target = found
                rows.append(summary_row(other, args, None, time_us=target))
        path = write_summary(root, rows, args)
        print(f"run_matrix: summary of {len(rows)} cases in {path}")
    return 1 if failed else 0


def selected_case(root: Path, speed: float, thickness: float, args) -> Case:
    """The case of speed and thickness with this invocation's settings, and its folder."""
    settings = asked_settings(speed, thickness, args)
    folder, name = case_folder(root, settings, args)
    return Case(settings, folder, name, file_sha256(Path(settings[MATERIAL_FILE])))


def run_one(case: Case, args, head: str) -> tuple[str, int, float | None]:
    """Run (or skip, resume, extend) one case to args.time, analyse it with --analyse. Returns
    the line to print, the number of failures (0 or 1) and the wall time of this invocation."""
    state = case_state(case, args.time)
    wall, failed = None, 0
    if state.kind == "done":
        line = (f"skipped (done: t = {state.done.get('time_us', float('nan')):.4g} us at step "
                f"{state.step}, {case.particles:,} particles)")
    elif state.kind == "conflict":
        failed = 1
        line = (f"refused: {case.folder} holds {state.done['what']} of another case "
                f"({state.done['why']}); move it away or use another --out")
    elif state.kind == "busy":
        line = f"skipped (being run by {state.done['owner']}; delete {case.folder / LOCK} if stale)"
    elif args.dry_run:
        what = {"new": "run", "resume": f"resume from {state.restart}",
                "extend": f"extend from {FINAL} (done to {state.done.get('time_us', 0):.4g} us)"}[state.kind]
        line = f"would {what}: {case.particles:,} particles -> {case.folder}"
    else:
        print(f"{head} running ({state.kind}{' from ' + state.restart if state.restart else ''}, "
              f"{case.particles:,} particles, to {fmt(args.time)} us) ...", flush=True)
        entry = run_case(case, state, args)
        wall = entry["wall_s"]
        after = case_state(case, args.time)
        if entry["status"] == "done":
            line = (f"done in {wall:.1f} s wall ({args.ranks} rank(s)), {case.particles:,} particles, "
                    f"t = {after.done.get('time_us', float('nan')):.4g} us at step {after.step}")
        elif entry["status"] == "stopped":
            line = f"stopped after {wall:.1f} s at step {after.step} (rerun to continue)"
        else:
            failed = 1
            line = f"FAILED after {wall:.1f} s (rc {entry['returncode']}): {entry.get('error')}; see {case.folder / SCREEN}"
    if args.analyse and case_state(case, args.time).kind == "done":
        result = analyse(case, args.dry_run)
        if "FAILED" in result:
            failed = 1
        line += f"; {result}"
    return line, failed, wall


def next_target(target: float, reached_us: float, growth: float, cap: float) -> float:
    """The simulated time of the next extension: growth x the time reached, at most the cap, as
    the deck is given it (fmt, 6 digits). The case is done when the deck reaches the time it was
    given; with the unrounded time it would fall short by the rounding and count as failed."""
    return float(fmt(min(cap, max(target, reached_us) * growth)))


def run_until_converged(case: Case, args, head: str, line: str, wall: float | None):
    """The read-out rule: judge the done case; while it is not converged and shorter than the
    cap, extend it by --growth and judge it again. Returns (line, failures, wall)."""
    failed = 0
    target = args.time
    while case_state(case, target).kind == "done":
        judged = readout(case, args)
        line += f"; {readout_text(judged)}"
        if judged is None:
            return line, 1, wall
        if judged["converged"] or judged["time_us"] >= args.cap * (1 - 1e-9):
            if not judged["converged"]:
                line += f" (the cap, {fmt(args.cap)} us: trends in {case.folder / 'analysis' / READOUT})"
            break
        print(f"{head} {line}", flush=True)
        target = next_target(target, judged["time_us"], args.growth, args.cap)
        longer = copy.copy(args)
        longer.time = target
        line, failed, more = run_one(case, longer, head)
        wall = (wall or 0.0) + (more or 0.0)
        if failed:
            break
    return line, failed, wall


def write_summary(root: Path, rows: list[dict], args) -> Path:
    root.mkdir(parents=True, exist_ok=True)
    path = root / "summary.csv"
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=SUMMARY_COLUMNS)
        writer.writeheader()
        writer.writerows(rows)
    return path


if __name__ == "__main__":
    sys.exit(main())

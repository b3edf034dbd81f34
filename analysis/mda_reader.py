"""Positions and velocities through MDAnalysis' LAMMPS dump reader (MDAnalysis 2.4).

`read_frame_mdanalysis` opens the dump with `MDAnalysis.Universe(path, format="LAMMPSDUMP")`,
takes x, y, z, vx, vy, vz of the frame from MDAnalysis and the other per-atom columns (type, the
compute columns, ...) from `analysis.dumpio`, merged by atom ID. It is the `--reader mdanalysis`
option of the CLI; the default reader is `analysis.dumpio`, because MDAnalysis 2.4's
`DumpReader`, checked on the dumps of examples/sphere_plate, does not serve as it is:

* `dump_modify time yes` (which the decks no longer use) puts `ITEM: TIME` before `ITEM: TIMESTEP`;
  DumpReader reads the 4th line of the file as the number of atoms and counts 9 header lines per
  frame, so it fails ("not enough values to unpack") or reads garbage. Such dumps are refused
  here with that reason (`mdanalysis_problems`).
* Units: for LAMMPS dumps MDAnalysis converts nothing (DumpReader.units is None for length,
  time and velocity): the numbers of an SI dump (m, m/s) come out unchanged although MDAnalysis
  calls its lengths Angstrom. Nothing is rescaled here either: values stay SI.
* Positions are translated so that the box's lower corner is at the origin (new in 2.4); the
  box of the deck is shrink-wrapped (`boundary s s s`) and moves from frame to frame. The lower
  box bounds of the frame are added back here.
* Positions and velocities are float32 (7 digits: ~1e-10 m at the 1e-2 m scale of the deck).
* ts.time is frame index x dt (dt = 1 by default), not the dump's time or timestep; the
  timestep is ts.data['step'].
* The number of atoms must be the same in every frame (atoms lost through a fixed boundary
  break the frame offsets); frames are located by counting lines (natoms + 9 per frame).
* It parses atom lines one by one in Python (~8 us per atom measured, ~100 s per frame of 13
  million atoms, against ~1.3 us per atom for numpy's reader).
* What it reads of a `dump custom` (MDAnalysis/coordinates/LAMMPS.py and topology/LAMMPSParser.py
  of 2.4.2): `id` and `type` (the topology, both required), the positions from the first of
  x y z, xs ys zs, xu yu zu, xsu ysu zsu that the header has, vx vy vz and fx fy fz when present.
  It reads no other column, whatever its name: not the deck's readable per-atom columns
  (`density`, `ejecta_class`, ... analysis.columns) nor older `f_ID[k]`, `c_ID[k]`, and not
  `mass` either (every mass is guessed 1.0, also for the axisymmetric model's ring masses).
  Those columns come from `analysis.dumpio` here, under the names the analysis asks for.
So it serves only for a dump without TIME/UNITS items and with a constant number of atoms,
and then gives the same numbers as `analysis.dumpio` to float32 precision. The readable column
names change nothing in what MDAnalysis reads: no column is renamed or dropped for it.
"""
from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np

from analysis.dumpio import DumpFormatError, DumpFrame, read_frame

MDA_COLUMNS = ("x", "y", "z", "vx", "vy", "vz")


def mdanalysis_problems(path: str | Path) -> list[str]:
    """Reasons why MDAnalysis 2.4's DumpReader cannot read this dump correctly ([] if none)."""
    path = Path(path)
    problems = []
    with path.open("rb") as stream:
        head = [stream.readline().strip() for _ in range(12)]
    if not head or head[0] != b"ITEM: TIMESTEP":
        problems.append("the frames start with ITEM: TIME or ITEM: UNITS (dump_modify time/units "
                        "yes), which MDAnalysis' DumpReader does not skip")
    if b"ITEM: ATOMS" in [h[:11] for h in head]:
        names = set([h for h in head if h.startswith(b"ITEM: ATOMS")][0].decode().split()[2:])
        if not {"id", "type"} <= names:
            problems.append("no id and type columns (MDAnalysis' topology needs both)")
        if not any({f"x{s}", f"y{s}", f"z{s}"} <= names for s in ("", "s", "u", "su")):
            problems.append("no x y z columns (nor xs, xu, xsu ...)")
        if not {"vx", "vy", "vz"} <= names:
            problems.append("no vx vy vz columns")
    return problems


def read_frame_mdanalysis(path: str | Path, index: int = -1, columns=None, optional=(),
                          progress=None) -> DumpFrame:
    """Frame `index` with positions and velocities from MDAnalysis, other columns from dumpio.

    The frame's atoms are in ascending ID order (MDAnalysis sorts them so). Raises
    DumpFormatError when MDAnalysis cannot read the dump (see `mdanalysis_problems`).
    """
    path = Path(path)
    if not path.is_file():
        raise DumpFormatError(f"dump file {path} does not exist")
    problems = mdanalysis_problems(path)
    if problems:
        raise DumpFormatError(f"{path}: MDAnalysis cannot read this dump: {'; '.join(problems)} "
                              f"(use the default reader)")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:        # imported by MDAnalysis with a DeprecationWarning that MDAnalysis makes loud
            import xdrlib  # noqa: F401
        except ImportError:
            pass
        import MDAnalysis
        universe = MDAnalysis.Universe(str(path), format="LAMMPSDUMP")
    ts = universe.trajectory[index]
    own = None if columns is None else \
        list(dict.fromkeys(["id"] + [c for c in columns if c not in MDA_COLUMNS]))
    frame = read_frame(path, index, own, optional, progress)
    if ts.data.get("step") != frame.timestep or ts.n_atoms != frame.natoms:
        raise DumpFormatError(f"{path}: MDAnalysis frame {index} (step {ts.data.get('step')}, "
                              f"{ts.n_atoms} atoms) is not the dump's frame (step "
                              f"{frame.timestep}, {frame.natoms} atoms): the number of atoms "
                              f"changes between frames?")
    order = np.argsort(frame["id"], kind="stable")
    data = {c: v[order] for c, v in frame.data.items()}
    lo = frame.box[:, 0]
    positions = ts.positions.astype(np.float64) + lo[None, :]
    velocities = ts.velocities.astype(np.float64)
    for k, c in enumerate(("x", "y", "z")):
        data[c] = positions[:, k]
    for k, c in enumerate(("vx", "vy", "vz")):
        data[c] = velocities[:, k]
    names = list(dict.fromkeys(list(frame.columns) + list(MDA_COLUMNS)))
    return DumpFrame(frame.timestep, frame.time, frame.box, names, data)

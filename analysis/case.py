"""One impact run ("case"): its files, the analysed dump frame and the plate geometry.

A case is a folder with a LAMMPS log (`log.lammps`, or the only `log*` file) and a dump
(`dump.sphere_plate`, or the only `dump*` file), or a dump file given directly (its folder's
`log.lammps` is used when there is one). The analyses read two frames: the first (for the
original plate and projectile) and the analysed one (default: the last), each streamed from the
file with only the columns needed (`analysis.dumpio`).

Geometry (`Geometry`), each value from the first source that has it:

| value | meaning | sources, in order |
|---|---|---|
| dx | particle spacing (m) | option; log `lattice sc <a>`; median nearest-neighbour distance of the 20000 plate (type 1) particles of the first frame closest to the axis |
| z_front, z_rear | the plate's original front (impact side, +z) and rear surfaces (m), atom positions as in compute sph/ejecta | options; the log line `compute <ID> sph/ejecta: ... plate surfaces <z_rear> <z_front>`; max / min z of the type 1 particles of the first frame |
| axis (x_c, y_c) | the impact axis (a line parallel to z) | option; mean x, y of the type 2 (projectile) particles of the first frame; else of type 1 |
| r_edge | distance from the axis to the nearest plate edge (m) | first frame, type 1 particles |
| masses | particle mass per type (kg) | options; the dump's `mass` column; log `mass <type> <value>`; reference density x dx^3 (below); else an error that asks for --mass or --density |
| densities | reference density rho0 per type (kg/m^3) | option (--density); the run record's `rho1_kg_m3` (type 1), `rho2_kg_m3` (type 2), which the deck takes from the material file; the particle mass / dx^3 (3D); the axisymmetric plate's ring masses / (2 pi r dx^2) of the first frame |
| particle volume | dx^3, the volume of a particle of the original lattice (= m / rho0) | |

The plate's normal is z and the projectile comes from +z, as in examples/sphere_plate.
Impact speed = -(mean vz of the type 2 particles of the first frame), m/s.

The case's settings (speed, thickness, diameter, materials, plate, edges, physics keywords)
come from its folder's run record, run.json (`analysis.record`), which `Case.record` holds and
`analysis all` copies into the answers; a folder without one (older than the record) gets a
note saying so (`Case.notes`), and the steps that need the settings fall back to the folder name.

Axisymmetric (RZ) model (`in.impact -var symmetry axisymmetric`: LAMMPS `dimension 2`, dump x =
r >= 0, y = the axial coordinate, z = vz = 0, every particle a ring with its own mass in the
dump's `mass` column). Recognised from compute sph/ejecta's log line "compute ID sph/ejecta:
geometry rz, ...", else from the case folder's run record or impact.done ("symmetry
axisymmetric"). Its frames
are presented to the rest of the analysis as the 3D layout at azimuth 0: x = r, y = 0, z = the
dump's y (vx = v_r, vy = 0, vz = the dump's vy), the axis at (0, 0), so that every radial distance
sqrt(x^2 + y^2) is r and z is the axial coordinate as in the 3D model; `Case.masses` are the
per-atom ring masses (whole-body masses), dx comes from the log's `lattice sq <a>`, r_edge is the
largest r of the plate's rings. What needs a 3D body (fragments, witness-plate scars) is refused
by the modules that measure it (`Case.axisymmetric`).
Simulated time of the analysed frame: its `ITEM: TIME` (`dump_modify time yes`), else the Time
of the log's thermo row at its step (the decks dump without `time yes`, so that MDAnalysis can
read their dumps, and print thermo at every dump step).
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from analysis import columns
from analysis.dumpio import DumpFormatError, DumpFrame, read_columns_header, read_frame
from analysis.lammps_log import ThermoRun, parse_thermo
from analysis.record import DENSITY_KEYS, RECORD, RecordError, read_record, record_densities
from analysis.table import NotMeasured

FRAME_COLUMNS = ["id", "type", "x", "y", "z", "vx", "vy", "vz"]
FIRST_COLUMNS = ["id", "type", "x", "y", "z", "vz"]
_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


class AnalysisError(ValueError):
    """A case cannot be analysed (missing file or column, no target, ...); the message says why."""


@dataclass
class LogInfo:
    """What the analysis takes from a LAMMPS log (commands as echoed after substitution)."""

    path: Path
    text: str = field(repr=False)
    dx: float | None = None
    masses: dict[int, float] = field(default_factory=dict)
    surfaces: tuple[float, float] | None = None      # (z_rear, z_front) of compute sph/ejecta
    initial_mass: float | None = None
    compute_id: str | None = None
    linking_length: float | None = None
    damage_fix_id: str | None = None      # ID of the echoed `fix ID group sph/damage ...`
    # symmetry planes of a half or quarter model, [(axis 0|1, position)], from compute
    # sph/ejecta's line "compute ID sph/ejecta: symmetry quarter (planes x 0 y 0), outputs ..."
    planes: list[tuple[int, float]] = field(default_factory=list)
    symmetry: str = "none"
    full_reading: bool = True        # the compute's outputs are full-model equivalents
    # "rz" for the axisymmetric model, from the compute's line "compute ID sph/ejecta: geometry rz,
    # the fragments are rings: ..."; "3d" otherwise
    geometry: str = "3d"
    _thermo: list[ThermoRun] | None = field(default=None, repr=False)

    @property
    def thermo(self) -> list[ThermoRun]:
        if self._thermo is None:
            self._thermo = parse_thermo(self.text)
        return self._thermo

    def thermo_row(self, step: int) -> dict[str, float] | None:
        """Values of the last thermo row printed at timestep `step` (None if there is none), each
        under its readable and its old name (analysis.columns: `front_ejecta_mass`, `c_ej[2]`)."""
        for run in reversed(self.thermo):
            if "Step" not in run.columns:
                continue
            hits = np.nonzero(run["Step"] == step)[0]
            if len(hits):
                return run.row(hits[-1])
        return None


def parse_log(path: str | Path) -> LogInfo:
    path = Path(path)
    if not path.is_file():
        raise AnalysisError(f"LAMMPS log file {path} does not exist")
    text = path.read_text(errors="replace")
    info = LogInfo(path, text)
    # sc: the 3D lattice; sq: the axisymmetric model's square lattice of the r-z plane
    for match in re.finditer(rf"^\s*lattice\s+s[cq]\s+({_NUMBER})(\s+origin(\s+{_NUMBER}){{3}})?\s*$",
                             text, re.M):
        info.dx = float(match.group(1))
    for match in re.finditer(rf"^\s*mass\s+(\d+)\s+({_NUMBER})\s*$", text, re.M):
        info.masses[int(match.group(1))] = float(match.group(2))
    pattern = (rf"^compute (\S+) sph/ejecta: linking length ({_NUMBER}), plate surfaces "
               rf"({_NUMBER}) ({_NUMBER}), initial mass ({_NUMBER})")
    for match in re.finditer(pattern, text, re.M):
        info.compute_id = match.group(1)
        info.surfaces = (float(match.group(3)), float(match.group(4)))
        info.initial_mass = float(match.group(5))
        info.linking_length = float(match.group(2))
    for match in re.finditer(r"^\s*fix\s+(\S+)\s+\S+\s+sph/damage\b", text, re.M):
        info.damage_fix_id = match.group(1)
    pattern = (r"^compute (\S+) sph/ejecta: symmetry (half|quarter) \(planes ([^)]*)\), outputs "
               r"(full-model equivalents|of the model)")
    for match in re.finditer(pattern, text, re.M):
        if info.compute_id is not None and match.group(1) != info.compute_id:
            continue
        words = match.group(3).split()
        info.planes = [("xy".index(a), float(c)) for a, c in zip(words[::2], words[1::2])]
        info.symmetry = match.group(2)
        info.full_reading = match.group(4) == "full-model equivalents"
    for match in re.finditer(r"^compute (\S+) sph/ejecta: geometry rz\b", text, re.M):
        if info.compute_id is not None and match.group(1) != info.compute_id:
            continue
        info.geometry, info.symmetry = "rz", AXISYMMETRIC
    return info


AXISYMMETRIC = "axisymmetric"
RZ_MASS_COLUMN = "mass"
# why the axisymmetric model does not give an answer (NotMeasured.reason; doc/analysis.md)
RZ_FRAGMENTS = ("a fragment of the axisymmetric model is a set of rings, each ring a whole circle "
                "of material that a real impact breaks into an unknown number of pieces: fragment "
                "counts, sizes and their largest need the 3D model")
RZ_WITNESS = ("the ejecta of the axisymmetric model are rings, which land on a witness plate as "
              "circles of material, not as fragments: the scars need the 3D model")


def needs_3d(reason: str) -> NotMeasured:
    """The value of an answer the axisymmetric model cannot give (JSON null, "needs 3D" in
    tables), with the reason."""
    return NotMeasured(reason=reason)


def done_symmetry(folder: Path, record: dict | None = None) -> str | None:
    """The case's symmetry from its run record, else the `symmetry` word of the deck's
    impact.done in the folder; None without either."""
    if record is not None:
        return record["case"].get("symmetry", "none")
    path = folder / "impact.done"
    if not path.is_file():
        return None
    words = path.read_text(errors="replace").split()
    pairs = dict(zip(words[::2], words[1::2]))
    return pairs.get("symmetry", "none")


def axisymmetric_frame(frame: DumpFrame) -> DumpFrame:
    """An RZ frame (x = r, y axial, z = 0) in the 3D layout of the analysis at azimuth 0: x = r,
    y = 0, z = the axial coordinate, and the velocities likewise (vx = v_r, vz = v_axial). Only
    the columns present are moved; the others (mass, class, damage ...) are kept as they are."""
    data = dict(frame.data)
    for radial, axial, out in (("y", "z", "z"), ("vy", "vz", "vz")):
        if radial in frame.data:
            data[out] = frame.data[radial]
            data[radial] = np.zeros_like(frame.data[radial])
        elif axial in frame.data:
            data.pop(axial)       # the dump's zero column would pass for the axial one
    box = frame.box.copy() if frame.box is not None else None
    if box is not None:
        box[2] = frame.box[1]
        box[1] = [0.0, 0.0]
    return DumpFrame(frame.timestep, frame.time, box, list(frame.columns), data)


def mirror_frame(frame: DumpFrame, planes: list[tuple[int, float]], linking_length: float | None,
                 fragment_column: str | None = None, id_offset: int = 0) -> DumpFrame:
    """The full model of a half or quarter model: the particles and their images in the planes
    (and in both planes). Positions x_a -> 2c - x_a and velocities v_a -> -v_a along each plane's
    normal; atom IDs made unique, an image's ID offset by a multiple of the larger of id_offset
    and the frame's largest ID + 1 (give two frames of one run the first frame's, so that an atom's
    images keep their IDs when atoms were lost in between); a fragment within half the linking
    length of a plane (linked to its own image, as compute sph/ejecta decides) keeps its fragment
    ID in its image in that plane, the other images are fragments of their own (IDs offset)."""
    if not planes:
        return frame
    n = frame.natoms
    data = frame.data
    big = 0
    if "id" in data:
        big = max(id_offset, int(np.max(data["id"])) + 1 if n else 1)
    fbig = int(np.max(np.abs(data[fragment_column]))) + 1 if fragment_column and n else 1
    touched = {}
    if fragment_column and linking_length:
        ids = np.rint(data[fragment_column]).astype(np.int64)
        for p, (a, c) in enumerate(planes):
            near = np.abs(data["xyz"[a]] - c) < 0.5 * linking_length
            touched[p] = np.isin(ids, np.unique(ids[near]))
    pieces = {k: [v] for k, v in data.items()}
    for subset in range(1, 1 << len(planes)):
        for k, v in data.items():
            w = v.copy()
            for p, (a, c) in enumerate(planes):
                if not (subset >> p) & 1:
                    continue
                if k == "xyz"[a]:
                    w = 2.0 * c - w
                elif k == "v" + "xyz"[a]:
                    w = -w
            if k == "id":
                w = w + subset * big
            elif k == fragment_column:
                # the reflections the fragment is not linked through make it another fragment
                offset = np.zeros(n, dtype=np.int64)
                for p in range(len(planes)):
                    if (subset >> p) & 1:
                        linked = touched.get(p, np.zeros(n, bool))
                        offset += np.where(linked, 0, 1 << p)
                w = np.where(w > 0, w + offset * fbig, w)
            pieces[k].append(w)
    mirrored = {k: np.concatenate(v) for k, v in pieces.items()}
    box = frame.box.copy() if frame.box is not None else None
    if box is not None:
        for a, c in planes:
            lo, hi = box[a]
            box[a] = [min(lo, 2 * c - hi), max(hi, 2 * c - lo)]
    return DumpFrame(frame.timestep, frame.time, box, list(frame.columns), mirrored)


@dataclass
class Geometry:
    dx: float
    z_front: float
    z_rear: float
    axis: tuple[float, float]
    r_edge: float
    masses: dict[int, float]
    sources: dict[str, str] = field(default_factory=dict)
    # reference densities rho0 (kg/m^3) per atom type, where known (module docstring)
    densities: dict[int, float] = field(default_factory=dict)

    @property
    def thickness(self) -> float:
        """Original plate thickness: z_front - z_rear + dx (faces of the particles' volumes)."""
        return self.z_front - self.z_rear + self.dx

    @property
    def particle_volume(self) -> float:
        return self.dx ** 3

    def mass_of(self, types: np.ndarray) -> np.ndarray:
        types = np.asarray(types).astype(int)
        out = np.empty(len(types))
        for t in np.unique(types):
            if t not in self.masses:
                raise AnalysisError(f"no particle mass for atom type {t}: give --mass {t}=KG")
            out[types == t] = self.masses[t]
        return out


@dataclass
class Case:
    name: str
    dump: Path
    log: Path | None
    first_step: int          # timestep of the first frame (the geometry's reference)
    frame: DumpFrame
    geometry: Geometry
    class_column: str | None
    fragment_column: str | None
    log_info: LogInfo | None
    impact_speed: float
    warnings: list[str] = field(default_factory=list)   # what may make the answers wrong
    damage_column: str | None = None    # f_ID[1] of fix sph/damage (damage D), if dumped
    # the axisymmetric (RZ) model: the frame is its r-z plane at azimuth 0 (module docstring),
    # every particle a ring with its own mass
    axisymmetric: bool = False
    record: dict | None = None          # the folder's run record (run.json), None without one
    notes: list[str] = field(default_factory=list)     # where the case's settings came from
    projectile_mass: float = math.nan   # kg, the type-2 particles of the first frame (full model)

    @property
    def label(self) -> str:
        """The case name for plot titles; a symmetric model says that it is shown mirrored."""
        symmetry, _ = symmetry_of(self)
        if self.axisymmetric:
            return f"{self.name} (axisymmetric model, r-z plane)"
        return self.name if symmetry == "none" else f"{self.name} ({symmetry} model, mirrored)"

    @property
    def types(self) -> np.ndarray:
        return self.frame["type"].astype(int)

    @property
    def classes(self) -> np.ndarray:
        if self.class_column is None:
            raise AnalysisError(f"{self.dump}: no ejecta class column ({columns.CLASS}, or "
                                f"c_<ID>[2] of compute sph/ejecta) in the dump: add c_ej[1] "
                                f"c_ej[2] to the dump command")
        return np.rint(self.frame[self.class_column]).astype(int)

    @property
    def masses(self) -> np.ndarray:
        """Particle masses (kg): per type, or in the axisymmetric model each ring's own mass."""
        if self.axisymmetric:
            return self.frame[RZ_MASS_COLUMN]
        return self.geometry.mass_of(self.frame["type"])

    @property
    def radius(self) -> np.ndarray:
        """Distance of every particle of the frame from the impact axis (m): in the axisymmetric
        model its r, in 3D sqrt((x - x_c)^2 + (y - y_c)^2)."""
        axis = self.geometry.axis
        return np.hypot(self.frame["x"] - axis[0], self.frame["y"] - axis[1])

    @property
    def damage(self) -> np.ndarray | None:
        """Damage D of every particle of the frame (fix sph/damage), None when it is not dumped."""
        return None if self.damage_column is None else self.frame[self.damage_column]

    def target_mask(self, material: str = "plate") -> np.ndarray:
        """Particles of the target body (class 0); material 'plate': of type 1 only.

        Without a class column: all type 1 particles (ejecta plate material included).
        """
        if material not in ("plate", "body"):
            raise ValueError(f"material must be 'plate' or 'body', not {material!r}")
        if self.class_column is None:
            return self.types == 1
        mask = self.classes == 0
        if material == "plate":
            mask &= self.types == 1
        return mask


def find_case_files(path: str | Path) -> tuple[Path, Path | None]:
    """(dump, log) of a case folder, or of a dump file and its folder's log.lammps."""
    path = Path(path)
    if path.is_dir():
        dump = _one(path, "dump.sphere_plate", "dump*", "dump")
        log = _one(path, "log.lammps", "log*", "log", required=False)
        return dump, log
    if not path.exists():
        raise DumpFormatError(f"dump file or case folder {path} does not exist")
    log = path.parent / "log.lammps"
    return path, (log if log.is_file() else None)


def _one(folder: Path, name: str, pattern: str, what: str, required: bool = True) -> Path | None:
    if (folder / name).is_file():
        return folder / name
    skip = (".png", ".csv", ".md", ".json", ".txt")
    found = sorted(p for p in folder.glob(pattern) if p.is_file() and p.suffix not in skip)
    if len(found) == 1:
        return found[0]
    if not required:
        return None
    if not found:
        raise DumpFormatError(f"case folder {folder} has no {what} file ({name} or {pattern})")
    raise AnalysisError(f"case folder {folder} has several {what} files "
                        f"({', '.join(p.name for p in found)}): name the one to use")


def detect_class_column(names: list[str], compute_id: str | None = None) -> tuple[str | None, str | None]:
    """(class column, fragment column) of compute sph/ejecta in the dump's columns: the deck's
    `ejecta_class` and `fragment_id` (also found as c_ej[2], c_ej[1]; analysis.columns), or
    c_<ID>[2] and c_<ID>[1] of another compute ID, the log's first."""
    candidates = []
    if compute_id:
        candidates.append(compute_id)
    candidates.append(columns.DECK_EJECTA)
    for name in names:
        match = re.fullmatch(r"c_(\w+)\[2\]", name)
        if match:
            candidates.append(match.group(1))
    for cid in dict.fromkeys(candidates):
        klass, fragment = columns.ejecta_dump_columns(cid)
        if columns.find_dump(klass, names):
            return klass, (fragment if columns.find_dump(fragment, names) else None)
    return None, None


def fragment_column_of(class_column: str) -> str:
    """The fragment column that goes with a class column (`--class-column`)."""
    cid = columns.ejecta_compute_of(class_column)
    if cid is not None:
        return columns.ejecta_dump_columns(cid)[1]
    return class_column.replace("[2]", "[1]")


def detect_damage_column(names: list[str], fix_id: str | None = None) -> str | None:
    """The dump's damage column: that of the log's fix sph/damage, else the deck's `damage` (also
    found as f_damage[1]); None when neither is dumped."""
    ids = ([fix_id] if fix_id else []) + [columns.DECK_DAMAGE]
    for name in dict.fromkeys(columns.damage_dump_column(i) for i in ids):
        if columns.find_dump(name, names):
            return name
    return None


def estimate_spacing(x: np.ndarray, y: np.ndarray, z: np.ndarray, axis: tuple[float, float],
                     sample: int = 20000) -> float:
    """Median nearest-neighbour distance of the `sample` particles closest to the axis (in xy)."""
    from scipy.spatial import cKDTree
    r2 = (x - axis[0]) ** 2 + (y - axis[1]) ** 2
    if len(r2) > sample:
        pick = np.argpartition(r2, sample)[:sample]
    else:
        pick = np.arange(len(r2))
    if len(pick) < 2:
        raise AnalysisError("cannot estimate the particle spacing from fewer than 2 particles: "
                            "give --dx")
    points = np.column_stack([x[pick], y[pick], z[pick]])
    dist, _ = cKDTree(points).query(points, k=2)
    return float(np.median(dist[:, 1]))


def load_case(path: str | Path | None = None, *, dump: str | Path | None = None,
              log: str | Path | None = None, index: int = -1, dx: float | None = None,
              z_front: float | None = None, z_rear: float | None = None,
              axis: tuple[float, float] | None = None, masses: dict[int, float] | None = None,
              densities: dict[int, float] | None = None, class_column: str | None = None,
              reader: str = "numpy", progress: bool | None = None, name: str | None = None) -> Case:
    """Read a case: its log (if any), the first frame and frame `index` of its dump."""
    if path is not None:
        found_dump, found_log = find_case_files(path)
        dump = dump or found_dump
        log = log or found_log
    if dump is None:
        raise AnalysisError("no dump file given")
    dump = Path(dump)
    log = Path(log) if log else None
    info = parse_log(log) if log else None
    folder = Path(path) if path is not None and Path(path).is_dir() else dump.parent
    try:
        record = read_record(folder)
    except RecordError as err:
        raise AnalysisError(str(err))
    notes = [] if record is not None else [
        f"{folder}: no run record ({RECORD}, written by examples/impact/in.impact since it has "
        f"one): the case's diameter, materials, plate, edges and physics are not known to the "
        f"analysis; its speed and thickness are taken from the folder name or the data"]
    sources = {}
    rz = False
    if info is not None and info.geometry == "rz":
        rz, sources["symmetry"] = True, (f"log ({info.path.name}: compute sph/ejecta geometry rz), "
                                         f"the r-z plane as x = r, y = 0, z = axial")
    elif done_symmetry(folder, record) == AXISYMMETRIC and not (info and info.planes):
        # the deck's record or marker, where the log does not say (a log without the compute's
        # geometry line); a log with symmetry planes is of a half or quarter model whatever
        # they say
        what = RECORD if record is not None else "impact.done"
        rz, sources["symmetry"] = True, (f"{what} (symmetry axisymmetric), the r-z plane as "
                                         f"x = r, y = 0, z = axial")
    # RZ: the axial coordinate and velocity are the dump's y and vy; the first frame's ring
    # masses give the plate's density
    first = read_frame(dump, 0, FIRST_COLUMNS + (["vy"] if rz else []),
                       [RZ_MASS_COLUMN] if rz else [], progress=progress)
    names = read_columns_header(dump)
    if rz:
        if RZ_MASS_COLUMN not in names:
            raise DumpFormatError(f"{dump}: an axisymmetric model's dump needs the per-atom ring "
                                  f"masses, column '{RZ_MASS_COLUMN}' (the deck dumps it)")
        if masses or densities:
            raise AnalysisError(f"{dump}: the axisymmetric model's ring masses come from the dump's "
                                f"'{RZ_MASS_COLUMN}' column: --mass and --density do not apply")
        if axis is not None and tuple(axis) != (0.0, 0.0):
            raise AnalysisError(f"{dump}: the axisymmetric model's axis is r = 0: --axis does "
                                f"not apply")
        first = axisymmetric_frame(first)
    if class_column is None:
        class_column, fragment_column = detect_class_column(names, info.compute_id if info else None)
    else:
        if not columns.find_dump(class_column, names):
            raise DumpFormatError(f"{dump}: the dump has no column {class_column}")
        fragment_column = fragment_column_of(class_column)
        fragment_column = fragment_column if columns.find_dump(fragment_column, names) else None
    damage_column = detect_damage_column(names, info.damage_fix_id if info else None)
    optional = [c for c in (class_column, fragment_column, damage_column) if c]
    if "mass" in names:
        optional.append("mass")
    if reader == "numpy":
        frame = read_frame(dump, index, FRAME_COLUMNS, optional, progress)
    elif reader == "mdanalysis":
        from analysis.mda_reader import read_frame_mdanalysis
        frame = read_frame_mdanalysis(dump, index, FRAME_COLUMNS, optional, progress)
    else:
        raise ValueError(f"reader must be 'numpy' or 'mdanalysis', not {reader!r}")
    if rz:
        frame = axisymmetric_frame(frame)
    if frame.time is None and info is not None:
        # a dump without ITEM: TIME (the decks' default, which MDAnalysis reads): the time of the
        # log's thermo row at the frame's step
        row = info.thermo_row(frame.timestep)
        if row is not None and "Time" in row:
            frame.time = row["Time"]
            sources["time"] = f"log ({info.path.name}: thermo row at step {frame.timestep})"
    if info and info.planes and not rz:
        # a half or quarter model: analyse the full model (the particles and their images)
        # the first frame's ID offset for both, so that an atom's images have the same IDs in
        # both frames however many atoms were lost in between
        id_offset = int(np.max(first["id"])) + 1 if first.natoms and "id" in first else 0
        frame = mirror_frame(frame, info.planes, info.linking_length, fragment_column, id_offset)
        first = mirror_frame(first, info.planes, info.linking_length, id_offset=id_offset)
        sources["symmetry"] = (f"log ({info.path.name}: compute sph/ejecta symmetry "
                               f"{info.symmetry}), particles mirrored")
    ftype = first["type"].astype(int)
    plate, ball = ftype == 1, ftype == 2
    if not plate.any():
        raise AnalysisError(f"{dump}: the first frame has no plate particles (type 1)")
    if rz:
        axis, sources["axis"] = (0.0, 0.0), "axisymmetric model: r = 0"
    elif axis is not None:
        sources["axis"] = "option"
    else:
        pick = ball if ball.any() else plate
        axis = (float(first["x"][pick].mean()), float(first["y"][pick].mean()))
        sources["axis"] = "first frame, " + ("projectile" if ball.any() else "plate") + " mean x, y"
    if dx is not None:
        sources["dx"] = "option"
    elif info and info.dx:
        dx, sources["dx"] = info.dx, f"log ({info.path.name}: lattice {'sq' if rz else 'sc'})"
    else:
        dx = estimate_spacing(first["x"][plate], first["y"][plate], first["z"][plate], axis)
        sources["dx"] = "first frame, nearest-neighbour distance"
    if z_front is None or z_rear is None:
        if info and info.surfaces:
            z_rear = info.surfaces[0] if z_rear is None else z_rear
            z_front = info.surfaces[1] if z_front is None else z_front
            sources["surfaces"] = f"log ({info.path.name}: compute sph/ejecta plate surfaces)"
        else:
            z_rear = float(first["z"][plate].min()) if z_rear is None else z_rear
            z_front = float(first["z"][plate].max()) if z_front is None else z_front
            sources["surfaces"] = "first frame, extent of the plate"
    else:
        sources["surfaces"] = "option"
    px, py = first["x"][plate], first["y"][plate]
    if rz:
        # the disc's outermost ring (the 3D model's: its outermost lattice row)
        r_edge = float(np.abs(px).max())
    else:
        r_edge = float(min(px.max() - axis[0], axis[0] - px.min(), py.max() - axis[1],
                           axis[1] - py.min()))
    mass_table: dict[int, float] = {}
    present = set(np.unique(frame["type"].astype(int)).tolist()) | set(np.unique(ftype).tolist())
    dumped = _dumped_masses(dump, frame) if "mass" in frame.data and not rz else {}
    # the reference densities: the option's, else the run record's (the material file's)
    density_table: dict[int, float] = {}
    for t, rho in record_densities(record).items():
        density_table[t], sources[f"density {t}"] = rho, f"{RECORD} ({DENSITY_KEYS[t]})"
    for t, rho in (densities or {}).items():
        density_table[t], sources[f"density {t}"] = rho, "option"
    if rz:
        sources["masses"] = f"dump ({dump.name}: per-atom ring masses, column {RZ_MASS_COLUMN})"
        present = set()
        if 1 not in density_table and plate.any():
            density_table[1] = _ring_density(first, plate, dx)
            sources["density 1"] = (f"dump ({dump.name}: the plate's ring masses of the first "
                                    f"frame / (2 pi r dx^2))")
    for t in sorted(present):
        if masses and t in masses:
            mass_table[t], sources[f"mass {t}"] = masses[t], "option"
        elif t in dumped:
            mass_table[t], sources[f"mass {t}"] = dumped[t], f"dump ({dump.name}: mass column)"
        elif info and t in info.masses:
            mass_table[t], sources[f"mass {t}"] = info.masses[t], f"log ({info.path.name})"
        else:
            rho = density_table.get(t)
            if rho is None:
                raise AnalysisError(
                    f"{dump}: no mass or density for atom type {t}: no mass command in the log, "
                    f"no mass column in the dump and no run record ({RECORD}) with its density "
                    f"({DENSITY_KEYS.get(t, 'rho<type>_kg_m3')}): give --mass {t}=KG or "
                    f"--density {t}=KG_M3")
            mass_table[t], sources[f"mass {t}"] = (rho * dx ** 3,
                                                    f"{rho:g} kg/m^3 ({sources[f'density {t}']}) "
                                                    f"x dx^3")
        if t not in density_table:
            density_table[t] = mass_table[t] / dx ** 3
            sources[f"density {t}"] = f"mass {t} / dx^3"
    speed = float(-first["vz"][ball].mean()) if ball.any() else math.nan
    # the projectile's mass in the model: its rings' own masses (RZ) or its particles' (3D, the
    # full model of a symmetric one: the first frame is mirrored)
    if rz:
        projectile_mass = float(np.sum(first[RZ_MASS_COLUMN][ball]))
    else:
        projectile_mass = float(ball.sum()) * mass_table[2] if 2 in mass_table else math.nan
    geometry = Geometry(float(dx), float(z_front), float(z_rear), (float(axis[0]), float(axis[1])),
                        r_edge, mass_table, sources, density_table)
    warnings = _frame_warnings(dump, first.timestep, frame)
    for t in sorted(dumped):
        logged = info.masses.get(t) if info else None
        if logged is not None and abs(logged - dumped[t]) > 1e-9 * abs(dumped[t]):
            warnings.append(f"{dump}: the mass column gives type {t} the mass {dumped[t]:.10g} kg, "
                            f"the log {info.path} {logged:.10g} kg: the log is probably of another "
                            f"run (the dump's masses are used; give --log with the case's own log)")
    if name is None:
        name = (Path(path).name if path is not None and Path(path).is_dir()
                else dump.parent.name if dump.parent.name else dump.stem)
    return Case(name, dump, log, first.timestep, frame, geometry, class_column, fragment_column, info, speed,
                warnings, damage_column, rz, record, notes, projectile_mass)



def symmetry_of(case: Case) -> tuple[str, int]:
    """('none' | 'half' | 'quarter' | 'axisymmetric', number of copies of the model in the full
    model: 1 for the axisymmetric one, whose rings are already the whole body)."""
    if case.axisymmetric:
        return AXISYMMETRIC, 1
    info = case.log_info
    if info is None or not info.planes:
        return "none", 1
    return info.symmetry, 1 << len(info.planes)


def _ring_density(first: DumpFrame, plate: np.ndarray, dx: float) -> float:
    """The plate's reference density (kg/m^3) from the axisymmetric model's first frame: its
    rings' masses 2 pi r rho0 dx^2 (the deck's) at their radii r (the median, kg/m^3)."""
    r = np.abs(first["x"][plate])
    mass = first[RZ_MASS_COLUMN][plate]
    inside = r > 0
    if not inside.any():
        raise AnalysisError("the axisymmetric plate has no ring off the axis: its density is not "
                            "known")
    return float(np.median(mass[inside] / (2 * math.pi * r[inside] * dx ** 2)))


def _dumped_masses(dump: Path, frame: DumpFrame) -> dict[int, float]:
    """The per-type masses of the dump's per-atom mass column (the same for every atom of a type)."""
    types = frame["type"].astype(int)
    mass = frame["mass"]
    out = {}
    for t in np.unique(types):
        values = mass[types == t]
        low, high = float(values.min()), float(values.max())
        if high - low > 1e-9 * abs(high):
            raise AnalysisError(f"{dump}: the mass column holds different masses for atom type {t} "
                                f"({low:.6g} to {high:.6g} kg): the analysis needs one mass per "
                                f"type (give --mass {t}=KG to choose one); ring masses of an "
                                f"axisymmetric model are read as such when its log (compute "
                                f"sph/ejecta's 'geometry rz' line) or impact.done is found")
        out[int(t)] = high
    return out


def _frame_warnings(dump: Path, first_step: int, frame: DumpFrame) -> list[str]:
    """Warnings about the analysed frame."""
    if frame.timestep == first_step:
        return [f"{dump}: the analysed frame (timestep {frame.timestep}) is the dump's first "
                f"frame, before the impact: the projectile is counted as front ejecta and there is "
                f"no crater; analyse a later frame (--frame -1, the last, is the default; does the "
                f"dump hold only one frame?)"]
    return []

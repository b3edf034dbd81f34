"""The names of the impact deck's output columns, in one place: its dump and its thermo output.

examples/impact/in.impact names its columns with `dump_modify colname` and `thermo_modify
colname`, so that a viewer (OVITO, MDAnalysis) and a reader of the log see `pressure` or
`front_ejecta_mass` instead of `f_sph[2]` or `c_ej[2]`. Runs made before it have LAMMPS' own
names, built from the deck's fix and compute IDs (`f_sph[k]` of fix sph/impact `sph`, `c_ej[k]`
of compute sph/ejecta `ej`, `f_damage[k]` of fix sph/damage `damage`, `c_pmax`, `c_epsmax`).
Each readable name has that old name as its alias, and the readers look a column up under
either: `analysis.dumpio` (a frame asked for `ejecta_class` of a dump that has `c_ej[2]`, or the
other way round) and `analysis.lammps_log` (a thermo table's `front_ejecta_mass` or `c_ej[2]`).
The rest of the analysis uses the readable names.

LAMMPS' own names (`id type x y z vx vy vz mass`, `Step Time Dt Atoms CPU`) are kept: OVITO and
MDAnalysis map them themselves. A dump and a thermo table are separate name spaces (`f_sph[1]` is
the density in the dump and the internal energy in the thermo output), so each has its table.
Units are SI (the deck's `units si`) and are given here and in the docs, not in the names.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Iterable


@dataclass(frozen=True)
class Column:
    name: str         # the readable name the deck writes
    old: str          # LAMMPS' default name of the same column (the deck's IDs), its alias
    unit: str         # SI unit, "-" for a number without one
    meaning: str


# per-atom columns of dump.impact after id type x y z vx vy vz (and mass in the axisymmetric model)
DUMP = (
    Column("density", "f_sph[1]", "kg/m^3", "density rho (fix sph/impact, per-atom column 1)"),
    Column("pressure", "f_sph[2]", "Pa", "pressure P, positive in compression (column 2)"),
    Column("temperature", "f_sph[3]", "K", "temperature T (column 3)"),
    Column("plastic_strain", "f_sph[4]", "-", "equivalent plastic strain eps_p (column 4)"),
    Column("von_mises_stress", "f_sph[6]", "Pa", "von Mises stress sqrt(3/2 S:S) (column 6)"),
    Column("smoothing_length", "f_sph[8]", "m", "smoothing length h (column 8)"),
    Column("fragment_id", "c_ej[1]", "-", "fragment ID, the smallest atom ID of the atom's "
           "fragment (compute sph/ejecta, per-atom column 1)"),
    Column("ejecta_class", "c_ej[2]", "-", "0 target body, 1 front ejecta, 2 rear ejecta, "
           "3 lodged debris (compute sph/ejecta, per-atom column 2)"),
    Column("damage", "f_damage[1]", "-", "damage D, 0 to 1 (fix sph/damage, per-atom column 1)"),
)

# thermo columns of the log after Step Time Dt Atoms CPU
THERMO = (
    Column("internal_energy", "f_sph[1]", "J", "internal energy, sum m e (fix sph/impact)"),
    Column("kinetic_energy", "f_sph[2]", "J", "kinetic energy, sum m v^2 / 2"),
    Column("total_energy", "f_sph[3]", "J", "total energy, internal + kinetic"),
    Column("max_pressure", "c_pmax", "Pa", "largest pressure of any particle at this step"),
    Column("max_plastic_strain", "c_epsmax", "-", "largest equivalent plastic strain"),
    Column("failed_particles", "f_damage", "-", "number of failed particles (fix sph/damage)"),
    Column("front_fragments", "c_ej[1]", "-", "number of front ejecta fragments "
           "(compute sph/ejecta)"),
    Column("front_ejecta_mass", "c_ej[2]", "kg", "mass of the front ejecta"),
    Column("rear_fragments", "c_ej[3]", "-", "number of rear ejecta fragments"),
    Column("rear_ejecta_mass", "c_ej[4]", "kg", "mass of the rear ejecta"),
    Column("all_fragments", "c_ej[5]", "-", "number of fragments, the target body included"),
    Column("largest_fragment_mass", "c_ej[6]", "kg", "mass of the most massive ejecta fragment "
           "(0 if none)"),
    Column("largest_fragment_diameter", "c_ej[7]", "m", "its equivalent-sphere diameter"),
    Column("ejecta_momentum", "c_ej[8]", "kg m/s", "momentum of all ejecta along the axis, "
           "signed (+ towards the front)"),
    Column("ejecta_kinetic_energy", "c_ej[9]", "J", "kinetic energy of all ejecta"),
    Column("lost_mass", "c_ej[10]", "kg", "initial mass - mass of the group now"),
    Column("target_mass", "c_ej[11]", "kg", "mass of the target body"),
    Column("initial_mass", "c_ej[12]", "kg", "initial mass of the group"),
    Column("lodged_fragments", "c_ej[13]", "-", "number of lodged-debris fragments (inside the "
           "plate's slab, slower than the lodged speed; not ejecta)"),
    Column("lodged_mass", "c_ej[14]", "kg", "mass of the lodged debris"),
    Column("softening_particles", "f_damage[2]", "-", "number of softening particles "
           "(initiated, not failed)"),
    Column("fracture_energy", "f_damage[3]", "J", "fracture energy spent by the crack bands "
           "(already part of the internal energy)"),
)

# the columns the analysis looks for by name
CLASS = "ejecta_class"
FRAGMENT = "fragment_id"
DAMAGE = "damage"
# the deck's IDs of compute sph/ejecta and fix sph/damage (the old names are built from them)
DECK_EJECTA = "ej"
DECK_DAMAGE = "damage"


def _pairs(table: tuple[Column, ...]) -> dict[str, str]:
    pairs = {}
    for column in table:
        pairs[column.name] = column.old
        pairs[column.old] = column.name
    return pairs


_DUMP_ALIAS = _pairs(DUMP)
_THERMO_ALIAS = _pairs(THERMO)


def dump_alias(name: str) -> str | None:
    """The other name of a dump column (readable <-> old), None when it has none."""
    return _DUMP_ALIAS.get(name)


def thermo_alias(name: str) -> str | None:
    """The other name of a thermo column (readable <-> old), None when it has none."""
    return _THERMO_ALIAS.get(name)


def _find(name: str, names: Iterable[str], aliases: dict[str, str]) -> str | None:
    names = names if isinstance(names, (set, frozenset, dict)) else set(names)
    if name in names:
        return name
    other = aliases.get(name)
    return other if other in names else None


def find_dump(name: str, names: Iterable[str]) -> str | None:
    """The column of `names` (a dump's header) that is `name` or its alias; None if neither."""
    return _find(name, names, _DUMP_ALIAS)


def find_thermo(name: str, names: Iterable[str]) -> str | None:
    """The column of `names` (a thermo header) that is `name` or its alias; None if neither."""
    return _find(name, names, _THERMO_ALIAS)


def ejecta_dump_columns(compute_id: str) -> tuple[str, str]:
    """(class column, fragment column) of compute sph/ejecta `compute_id` in a dump: the readable
    names for the deck's compute, c_ID[2] and c_ID[1] for another one."""
    if compute_id == DECK_EJECTA:
        return CLASS, FRAGMENT
    return f"c_{compute_id}[2]", f"c_{compute_id}[1]"


def ejecta_compute_of(class_column: str | None) -> str | None:
    """The compute ID behind a class column: the deck's for its readable name (and c_ej[2]),
    ID for c_ID[2], None for anything else."""
    if class_column is None:
        return None
    if class_column == CLASS:
        return DECK_EJECTA
    match = re.fullmatch(r"c_(\w+)\[2\]", class_column)
    return match.group(1) if match else None


def ejecta_thermo(compute_id: str, k: int) -> str:
    """The thermo column of element k (1..12) of compute sph/ejecta `compute_id`'s vector: the
    readable name for the deck's compute (the readers also find it as c_ej[k]), c_ID[k] else."""
    if compute_id == DECK_EJECTA:
        return _THERMO_ALIAS[f"c_{DECK_EJECTA}[{k}]"]
    return f"c_{compute_id}[{k}]"


def damage_dump_column(fix_id: str) -> str:
    """The dump column of the damage D of fix sph/damage `fix_id`."""
    return DAMAGE if fix_id == DECK_DAMAGE else f"f_{fix_id}[1]"

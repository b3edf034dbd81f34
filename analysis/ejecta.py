"""Ejecta mass, front and rear, from the dump, and its cross-check against the log.

With the class column of compute sph/ejecta (`ejecta_class`, c_ej[2] in older dumps: 0 target
body, 1 front ejecta, 2 rear ejecta, 3 lodged debris; see doc/compute_sph_ejecta.md) and the
particle mass m_i of each atom's type (`analysis.case`: the log's `mass` commands, else reference
density x dx^3):

    M_front = sum of m_i over class 1,  M_rear = sum over class 2,  M_target = sum over class 0,
    M_lodged = sum over class 3 (debris loose inside the plate's slab: in no answer, but counted).

This is the study's "number of scattered particles x mass per particle", projectile material
included (as in the compute). The fast part, M_front_fast and M_rear_fast, counts only the
particles faster than FAST_SPEED (0.1 km/s) in the lab frame: pieces that come off the crater lip
or the petals at tens of m/s unlink from the plate late (the quick v3_t1 case on the 20 mm plate
loses its crater lip, a ring of 2.8 mg of plate material at r = 1.0-1.8 mm moving off at a median
55 m/s, between 11.7 and 12 us) and keep the total moving, while the fast part stops changing
early (doc/results_3d.md, section Read-out time). Fragments: the number of distinct fragment IDs
(`fragment_id`, c_ej[1]) of the class. `cross_check` compares these with the compute's thermo
output at the frame's timestep (the deck's names, analysis.columns; c_ej[k] in older logs):
front_ejecta_mass, rear_ejecta_mass, target_mass, lodged_mass (c_ej[2], [4], [11], [14]),
front_fragments / rear_fragments / all_fragments (c_ej[1], [3], [5]), and M_target + M_front +
M_rear + M_lodged + lost_mass (c_ej[10]) against the initial mass (initial_mass, c_ej[12], or the compute's log line), whichever
the log has; for a compute of another ID, its c_ID[k].

Axisymmetric model: m_i is each ring's own mass (the dump's `mass` column), so the sums are the
whole body's, as the compute's. A fragment there is a set of rings (one ring stands for a whole
circle of material, which a real impact breaks into pieces), so the fragment counts are not
reported (null, "needs 3D") and not cross-checked; the masses are.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from analysis import columns
from analysis.case import RZ_FRAGMENTS, AnalysisError, Case, needs_3d

FAST_SPEED = 100.0    # m/s: ejecta faster than this are the fast part


@dataclass
class EjectaMasses:
    front: float                  # kg
    rear: float
    target: float
    n_front: int                  # particles
    n_rear: int
    n_target: int
    fragments_front: int | None   # distinct fragment IDs (None without the fragment column)
    fragments_rear: int | None
    fragments_all: int | None
    front_fast: float = math.nan  # kg, particles faster than FAST_SPEED
    rear_fast: float = math.nan
    fast_speed: float = FAST_SPEED   # m/s
    # the axisymmetric model: its fragments are sets of rings, the counts are not reported
    axisymmetric: bool = False
    lodged: float = 0.0           # kg, lodged debris (class 3): neither front nor rear ejecta

    @property
    def total(self) -> float:
        return self.front + self.rear + self.target + self.lodged

    def summary(self) -> dict[str, object]:
        mg = 1e6
        refused = needs_3d(RZ_FRAGMENTS) if self.axisymmetric else None
        return {"front_ejecta_mass_mg": self.front * mg, "rear_ejecta_mass_mg": self.rear * mg,
                "target_mass_mg": self.target * mg, "lodged_mass_mg": self.lodged * mg,
                "front_ejecta_particles": self.n_front,
                "rear_ejecta_particles": self.n_rear,
                "front_fragments": refused if refused is not None else self.fragments_front,
                "rear_fragments": refused if refused is not None else self.fragments_rear,
                "front_fast_ejecta_mass_mg": self.front_fast * mg,
                "rear_fast_ejecta_mass_mg": self.rear_fast * mg,
                "fast_ejecta_speed_km_s": self.fast_speed * 1e-3}


def ejecta_masses(case: Case, fast_speed: float = FAST_SPEED) -> EjectaMasses:
    """Masses by class; the fast part: particles faster than fast_speed (m/s)."""
    classes = case.classes
    masses = case.masses
    sums = [float(masses[classes == k].sum()) for k in (0, 1, 2, 3)]    # 3: lodged debris
    counts = [int((classes == k).sum()) for k in (0, 1, 2)]
    fragments = [None, None, None]
    # RZ: no counts (the compute's fragments are sets of rings; module docstring), so the
    # cross-check compares the masses only
    if case.fragment_column is not None and not case.axisymmetric:
        ids = np.rint(case.frame[case.fragment_column]).astype(np.int64)
        fragments = [len(np.unique(ids[classes == 1])), len(np.unique(ids[classes == 2])),
                     len(np.unique(ids[classes >= 0]))]
    frame = case.frame
    if not fast_speed >= 0.0:
        raise ValueError(f"fast-ejecta speed {fast_speed:g} m/s: expected a speed >= 0")
    fast = np.sqrt(frame["vx"] ** 2 + frame["vy"] ** 2 + frame["vz"] ** 2) > fast_speed
    fast_sums = [float(masses[(classes == k) & fast].sum()) for k in (1, 2)]
    return EjectaMasses(sums[1], sums[2], sums[0], counts[1], counts[2], counts[0], *fragments,
                        *fast_sums, fast_speed, case.axisymmetric, lodged=sums[3])


@dataclass
class CheckRow:
    quantity: str
    dump: float
    log: float

    @property
    def difference(self) -> float:
        return self.dump - self.log

    @property
    def relative(self) -> float:
        if self.log == 0:
            return 0.0 if self.dump == 0 else math.inf
        return self.difference / abs(self.log)


def cross_check(case: Case, result: EjectaMasses | None = None) -> list[CheckRow]:
    """Dump-derived ejecta values against compute sph/ejecta's thermo columns at the same step."""
    if case.log_info is None:
        raise AnalysisError(f"{case.dump}: no LAMMPS log to cross-check with (give --log)")
    result = result or ejecta_masses(case)
    step = case.frame.timestep
    row = case.log_info.thermo_row(step)
    if row is None:
        raise AnalysisError(f"{case.log}: no thermo row at timestep {step} (the dump frame's): "
                            f"print thermo at the dump interval")
    cid = (columns.ejecta_compute_of(case.class_column) or case.log_info.compute_id
           or columns.DECK_EJECTA)
    c = lambda k: columns.ejecta_thermo(cid, k)  # noqa: E731
    rows = []
    pairs = [(2, "front ejecta mass (kg)", result.front), (4, "rear ejecta mass (kg)", result.rear),
             (11, "target mass (kg)", result.target), (14, "lodged mass (kg)", result.lodged)]
    if result.fragments_front is not None:
        pairs += [(1, "front ejecta fragments", result.fragments_front),
                  (3, "rear ejecta fragments", result.fragments_rear),
                  (5, "fragments (target included)", result.fragments_all)]
    # a symmetric model is analysed as the full model (its particles mirrored); the compute gives
    # full-model equivalents by default, the model's own sums with `symmetry model`
    info = case.log_info
    scale = 1.0
    if info.planes and not info.full_reading:
        scale = float(1 << len(info.planes))
        pairs = [q for q in pairs if q[0] in (2, 4, 11, 14)]    # fragment counts do not scale
    masses_k = (2, 4, 10, 11, 12, 14)
    for k, name, value in pairs:
        if c(k) in row:
            rows.append(CheckRow(name, float(value), row[c(k)] * (scale if k in masses_k else 1.0)))
    initial = row.get(c(12), case.log_info.initial_mass)
    if info.planes and c(12) not in row and initial is not None and info.full_reading:
        initial *= float(1 << len(info.planes))    # the log line has the model's initial mass
    elif c(12) in row and initial is not None:
        initial *= scale
    if c(10) in row and initial is not None:
        rows.append(CheckRow("target + ejecta + lodged + lost mass (kg) vs initial mass",
                             result.total + scale * row[c(10)], float(initial)))
    if not rows:
        old = columns.thermo_alias(c(2)), columns.thermo_alias(c(4))
        also = f" (or {old[0]} / {old[1]})" if all(old) else ""
        raise AnalysisError(f"{case.log}: the thermo output has no {c(2)} / {c(4)} columns{also} "
                            f"of compute sph/ejecta")
    return rows

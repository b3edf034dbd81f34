"""Read-out time: are a case's answers converged in simulated time?

The answers of an impact (front crater diameter, hole diameter, front and rear ejecta mass and
their parts faster than 0.1 km/s, largest fragment) keep changing while the crater grows, the
plate rings and fragments separate.
A case is read out at its last dump frame t_end. The rule (doc/analysis.md, section "Read-out
time"):

    a quantity q is converged at t_end when, for every dump frame at t in the window
    [t_end (1 - window), t_end],   |q(t) - q(t_end)| <= max(tolerance |q(t_end)|, floor),

with floor a resolution limit of the measurement: a quarter of the particle spacing for lengths
(the crater is measured on rings one spacing wide), four plate particles for masses (the
regression tolerances' floor). A case is converged when all its quantities are. A quantity with
fewer than two frames in the window, or frames that span less than half of it, or not measured in
one of them (no crater found), cannot be judged and counts as not converged. For each
quantity the report also gives its trend, the least-squares slope over the window (per us), so
that a quantity that cannot converge in the time a user can afford (fragments still separating)
is reported with the rate at which it still moves.

The crater, hole and ejecta masses come from the frames' analysis (the same functions as
`analysis all`); the largest fragment from compute sph/ejecta's thermo row at the frame's step
(largest_fragment_mass, c_ej[6] in older logs), absent when the log has no such row.

The axisymmetric model is judged without the largest fragment: its fragments are sets of rings
(analysis.case.RZ_FRAGMENTS), so largest_fragment_mass is not a fragment's mass; the judgment
lists it under `needs_3d` with the reason instead, and the case is converged when the other
quantities are.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from analysis.answers import READOUT, answer
from analysis.case import RZ_FRAGMENTS, Case, load_case
from analysis.crater import measure_crater
from analysis.dumpio import iter_frames
from analysis.ejecta import ejecta_masses

MG = 1.0e6                           # kg -> mg
# the judged quantities (analysis.answers.READOUT) -> kind (the kind sets the floor)
QUANTITIES = {name: answer(name).kind for name in READOUT}
LENGTH_FLOOR_SPACINGS = 0.25         # floor of lengths, in particle spacings
MASS_FLOOR_PARTICLES = 4             # floor of masses, in plate particles
# quantities the axisymmetric model does not give -> why (not judged there)
NEEDS_3D = {"largest_fragment_mass_mg": RZ_FRAGMENTS}


@dataclass
class QuantityReadout:
    name: str
    times_us: list[float]
    values: list[float | None]
    tolerance: float                 # the allowed change over the window (display units)
    converged: bool
    change: float | None             # largest |q(t) - q(t_end)| over the window
    trend_per_us: float | None       # least-squares slope over the window
    reason: str = ""

    def summary(self) -> dict[str, object]:
        return {"converged": self.converged, "value": self.values[-1] if self.values else None,
                "change": self.change, "allowed": self.tolerance,
                "trend_per_us": self.trend_per_us, "reason": self.reason,
                "times_us": self.times_us, "values": self.values}


@dataclass
class Readout:
    case: str
    time_us: float                   # t_end
    window: float
    relative_tolerance: float
    frames: int                      # frames in the window
    quantities: dict[str, QuantityReadout] = field(default_factory=dict)
    needs_3d: dict[str, str] = field(default_factory=dict)   # not judged (axisymmetric) -> why

    @property
    def converged(self) -> bool:
        return bool(self.quantities) and all(q.converged for q in self.quantities.values())

    def summary(self) -> dict[str, object]:
        return {"case": self.case, "time_us": self.time_us, "window": self.window,
                "relative_tolerance": self.relative_tolerance, "frames_in_window": self.frames,
                "converged": self.converged,
                "not_converged": [n for n, q in self.quantities.items() if not q.converged],
                "quantities": {n: q.summary() for n, q in self.quantities.items()},
                **({"needs_3d": dict(self.needs_3d)} if self.needs_3d else {})}


def frame_times(dump: str | Path, log_info=None) -> list[tuple[int, float | None]]:
    """(timestep, time in s) of every frame of the dump, in order: its ITEM: TIME, else the Time
    of the log's thermo row at its step (the decks dump without `time yes`), else None."""
    times = []
    for frame in iter_frames(dump, columns=["id"]):
        time = frame.time
        if time is None and log_info is not None:
            row = log_info.thermo_row(frame.timestep)
            time = row.get("Time") if row else None
        times.append((frame.timestep, time))
    return times


def floor_of(kind: str, dx_mm: float, plate_density: float | None = None) -> float:
    """The rule's floor of a quantity kind: a quarter spacing (mm) for a length, four plate
    particles (mg: 4 rho0 dx^3 with the plate's reference density, kg/m^3) for a mass, none for
    anything else (a speed)."""
    if kind == "length":
        return LENGTH_FLOOR_SPACINGS * dx_mm
    if kind == "mass":
        if plate_density is None:
            raise ValueError("the floor of a mass needs the plate's reference density (kg/m^3)")
        return MASS_FLOOR_PARTICLES * plate_density * (dx_mm * 1e-3) ** 3 * MG
    return 0.0


def frame_at_time(times: list[tuple[int, float | None]], time_us: float,
                  tolerance: float = 0.02) -> int:
    """Index of the frame nearest to time_us among frame_times()'s (step, time) list; an error
    when even the nearest is more than `tolerance` (relative) away, naming the nearest."""
    known = [(abs(t * 1e6 - time_us), k) for k, (_, t) in enumerate(times) if t is not None]
    if not known:
        raise ValueError("no frame of the dump has a time")
    gap, index = min(known)
    if gap > tolerance * abs(time_us):
        nearest = times[index][1] * 1e6
        raise ValueError(f"no frame at {time_us:g} us: the nearest is at {nearest:.4g} us "
                         f"(frames from {times[0][1] * 1e6:.4g} to {times[-1][1] * 1e6:.4g} us); "
                         f"expected a time within {tolerance:.0%} of a frame")
    return index


def case_frame_at_time(path: str | Path, time_us: float, dump: str | Path | None = None,
                       log: str | Path | None = None) -> int:
    """The frame of a case (folder or dump) nearest time_us, as load_case's `index` counted from
    the end (the dump reader finds such a frame without reading the frames before it); the error
    of frame_at_time when no frame lies within 2 % of the time."""
    from analysis.case import find_case_files, parse_log
    found_dump, found_log = find_case_files(path)
    dump, log = Path(dump or found_dump), log or found_log
    times = frame_times(dump, parse_log(log) if log else None)
    return frame_at_time(times, time_us) - len(times)


def frame_answers(case: Case, crater_options: dict | None = None) -> dict[str, float | None]:
    """The read-out quantities of one loaded frame."""
    crater = measure_crater(case, **(crater_options or {})).summary()
    masses = ejecta_masses(case).summary()
    row = case.log_info.thermo_row(case.frame.timestep) if case.log_info else None
    fragment = row.get("largest_fragment_mass") if row and not case.axisymmetric else None
    return {"crater_diameter_mm": crater.get("crater_diameter_mm"),
            "hole_diameter_mm": crater.get("hole_diameter_mm"),
            "front_ejecta_mass_mg": masses["front_ejecta_mass_mg"],
            "rear_ejecta_mass_mg": masses["rear_ejecta_mass_mg"],
            "front_fast_ejecta_mass_mg": masses["front_fast_ejecta_mass_mg"],
            "rear_fast_ejecta_mass_mg": masses["rear_fast_ejecta_mass_mg"],
            "largest_fragment_mass_mg": fragment * MG if fragment is not None else None}


def judge(name: str, times_us, values, relative: float, floor: float) -> QuantityReadout:
    """Apply the rule to one quantity's series over the window (last value: t_end)."""
    times_us, values = list(times_us), list(values)
    allowed = floor
    known = [(t, v) for t, v in zip(times_us, values) if v is not None and not math.isnan(v)]
    if len(values) < 2:
        return QuantityReadout(name, times_us, values, allowed, False, None, None,
                               "fewer than 2 frames in the window")
    if len(known) != len(values):
        return QuantityReadout(name, times_us, values, allowed, False, None, None,
                               "not measured in every frame of the window")
    end = float(known[-1][1])
    allowed = max(relative * abs(end), floor)
    change = float(max(abs(v - end) for _, v in known))
    t = np.array([k[0] for k in known])
    v = np.array([k[1] for k in known])
    trend = float(np.polyfit(t, v, 1)[0]) if np.ptp(t) > 0 else None
    converged = bool(change <= allowed)
    reason = "" if converged else f"changes by {change:.4g} over the window (allowed {allowed:.4g})"
    return QuantityReadout(name, times_us, values, allowed, converged, change, trend, reason)


def readout(folder: str | Path, window: float = 0.25, relative: float = 0.02,
            crater_options: dict | None = None, load_options: dict | None = None) -> Readout:
    """Judge the case in `folder` (log.lammps + dump) at its last frame."""
    if not 0.0 < window < 1.0:
        raise ValueError(f"window {window:g} is not a fraction of the simulated time in (0, 1)")
    if not relative > 0.0:
        raise ValueError(f"tolerance {relative:g} must be > 0")
    load_options = load_options or {}
    last = load_case(folder, index=-1, **load_options)
    times = frame_times(last.dump, last.log_info)
    if any(t is None for _, t in times):
        raise ValueError(f"{last.dump}: a frame without time: neither ITEM: TIME (dump_modify time "
                         f"yes) nor a thermo row at its step in the log")
    t_end = times[-1][1]
    start = t_end * (1.0 - window)
    inside = [k for k, (_, t) in enumerate(times) if t >= start * (1 - 1e-9)]
    series: dict[str, list] = {name: [] for name in QUANTITIES}
    times_us = []
    for k in inside:
        # counted from the end: the dump reader finds a frame near the end without reading the
        # frames before it (a positive index reads the whole file up to it, once per frame)
        case = last if k == len(times) - 1 else load_case(folder, index=k - len(times),
                                                          **load_options)
        answers = frame_answers(case, crater_options)
        times_us.append(case.frame.time * 1e6)
        for name in QUANTITIES:
            value = answers[name]
            series[name].append(float(value) if value is not None else None)
    dx_mm = last.geometry.dx * 1e3
    plate_density = last.geometry.densities.get(1)      # the case's (analysis.case)
    result = Readout(last.name, t_end * 1e6, window, relative, len(inside))
    judged = QUANTITIES
    if last.axisymmetric:
        result.needs_3d = dict(NEEDS_3D)
        judged = {n: k for n, k in QUANTITIES.items() if n not in NEEDS_3D}
    # frames that cover less than half the window cannot show that nothing moves over it
    covered = times_us[-1] - times_us[0] >= 0.5 * window * t_end * 1e6 * (1 - 1e-9)
    for name, kind in judged.items():
        verdict = judge(name, times_us, series[name], relative, floor_of(kind, dx_mm, plate_density))
        if not covered and verdict.converged:
            verdict.converged = False
            verdict.reason = (f"the frames in the window span {times_us[-1] - times_us[0]:.3g} us, "
                              f"less than half the window: dump more often (dumpevery)")
        result.quantities[name] = verdict
    return result

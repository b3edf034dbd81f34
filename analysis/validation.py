"""Validation report: the answers of an impact matrix against independent references.

`python3 -m analysis validate <matrix_dir> [--out REPORT.md | DIR] [--images DIR]` reads
`<matrix_dir>/<resolution>/<case>/analysis/answers.json` (written by `scripts/run_matrix.py
--analyse`; resolution `quick` by default) and writes a Markdown report with plots
(`<images>/validation_*.png`): by default into the run folder, `<matrix_dir>/validation.md`
with `<matrix_dir>/images/`; a folder as --out gets `<DIR>/validation.md`, and the plots go to
`images/` beside the report unless --images says otherwise. The repository's own report is
regenerated only when asked for: `--out doc/validation.md` (plots in doc/images). Every reference is computed by analysis/references from its
published formula; nothing of ours enters a reference. `--planar` also runs the small planar
deck tests of tests/decks (a few minutes on one core) and puts their measured-against-reference
lines into the report.

The report is regenerated whole, except the hand-written part between the markers
HAND_BEGIN / HAND_END (the "why" of the disagreements), which is kept as it is.
"""
from __future__ import annotations

import csv
import json
import math
import os
import re
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from analysis.answers import answer
from analysis.record import Identity, alike, identity, speed_and_thickness
from analysis.table import NEEDS_3D
from analysis.references import ballistic, crater_shape, hole, shock, study
from analysis.references.materials import (A2024_T3, A6061_T6, PROJECTILE_DIAMETER_MM,
                                           STEINBERG_2024, STEINBERG_6061_T6)

# the repository's read-out time study, the default of `validate --time-study`
DEFAULT_LATE = Path(__file__).resolve().parents[1] / "doc" / "data" / "time20"

HAND_BEGIN = "<!-- hand-written: begin (kept as it is by python3 -m analysis validate) -->"
HAND_END = "<!-- hand-written: end -->"
HAND_PLACEHOLDER = ("## Why we disagree (hand-written)\n\n"
                    "(Nothing written yet: explain here, by hand, each disagreement listed above.)\n")

AGREES, WITHIN, BEYOND, NOT_CHECKED = ("agrees", "disagrees, within the scatter",
                                       "**disagrees beyond the scatter**", "not checked")
REGIME_NAMES = {"perforation": "perforated", "detached_spall": "detached spall",
                "incipient_spall": "incipient spall", "none": "no rear damage"}


@dataclass
class Case:
    name: str
    speed: float          # km/s
    thickness: float      # mm
    answers: dict
    identity: Identity | None = None     # its settings (analysis.record)

    def get(self, key):
        """An answer, None when missing or null (older answers lack some fields)."""
        value = self.answers.get(key)
        if isinstance(value, float) and not math.isfinite(value):
            return None
        return value


# --------------------------------------------------------------------------------------------
# reading the matrix

def case_root(matrix_dir: Path, resolution: str) -> Path:
    """The folder holding the case folders: <matrix_dir>/<resolution>, or matrix_dir itself."""
    sub = matrix_dir / resolution
    return sub if sub.is_dir() else matrix_dir


def _named_case(name: str, answers: dict) -> Case:
    """A case of the speed and thickness of its run record (the answers' run_record), else (answers
    older than the record) of its folder name v<speed>_t<thickness>, else of the speed and
    thickness its answers measured."""
    who = identity(answers, name)
    record = answers.get("run_record")
    if who.from_record:
        speed, thickness = float(record["case"]["speed_km_s"]), float(record["case"]["thickness_mm"])
    else:
        speed, thickness = speed_and_thickness(name)
    if math.isnan(speed):
        speed = answers.get("impact_speed_km_s", math.nan)
    if math.isnan(thickness):
        thickness = answers.get("thickness_mm", math.nan)
    return Case(name, float(speed), float(thickness), answers, who)


def read_cases(matrix_dir: str | Path, resolution: str = "quick", log=None) -> list[Case]:
    """The cases of the matrix that the references are for: those of the references' projectile
    (the study's 1 mm sphere); the others are left out with a note on `log`, and so is a note
    for cases without a run record (their speed and thickness from their folder names)."""
    root = case_root(Path(matrix_dir), resolution)
    cases = []
    # a run's case folders keep their answers in analysis/, a kept copy (doc/data) in the folder
    paths = sorted(root.glob("*/analysis/answers.json")) or sorted(root.glob("*/answers.json"))
    for path in paths:
        name = path.parent.parent.name if path.parent.name == "analysis" else path.parent.name
        cases.append(_named_case(name, json.loads(path.read_text())))
    if not cases:
        raise FileNotFoundError(f"no {root}/<case>/analysis/answers.json (nor <case>/answers.json): run "
                                f"scripts/run_matrix.py --analyse first")
    log = log or sys.stderr
    cases = of_the_references_projectile(cases, root, log)
    old = [c.name for c in cases if not c.identity.from_record]
    if old:
        print(f"analysis validate: note: {len(old)} case(s) without a run record: speed and "
              f"thickness from their folder names, the projectile taken as the study's "
              f"{PROJECTILE_DIAMETER_MM:g} mm sphere", file=log)
    cases.sort(key=lambda c: (c.thickness, c.speed))
    return cases


def of_the_references_projectile(cases: list[Case], root, log=None) -> list[Case]:
    """The cases whose projectile is the references' (the study's 1 mm sphere); the others are
    left out with a note (the references are computed for that diameter)."""
    log = log or sys.stderr
    other = [c for c in cases if c.identity.get("diameter_mm") is not None
             and not math.isclose(c.identity.get("diameter_mm"), PROJECTILE_DIAMETER_MM)]
    if other:
        print(f"analysis validate: note: left out {', '.join(c.name for c in other)} of {root}: "
              f"their projectile (run record) is not the {PROJECTILE_DIAMETER_MM:g} mm sphere the "
              f"references are computed for", file=log)
    kept = [c for c in cases if c not in other]
    if cases and not kept:
        raise FileNotFoundError(f"{root}: no case of the references' {PROJECTILE_DIAMETER_MM:g} "
                                f"mm projectile")
    return kept


def late_partners(late: list[Case], cases: list[Case]) -> dict[str, str]:
    """late case -> the matrix case it is read later of: alike in every setting but the plate
    side (the time study runs on the study's plate; analysis.record, kind "time"), the one of
    its name first. A late case with no such partner gets no "at the preset's time" column."""
    partners = {}
    for c in late:
        found = [e for e in cases if not alike(e.identity, c.identity, "time")]
        found.sort(key=lambda e: e.name != c.name)
        if found:
            partners[c.name] = found[0].name
    return partners


def read_late_cases(time_dir: str | Path) -> list[Case]:
    """The last answers of each read-out time study in time_dir (`<case>/t<T>us.json`, written by
    `python3 -m analysis all <case> --at T --json`; doc/results_3d.md, section Read-out
    time), as cases: the answers read at the latest time each case was run to."""
    from analysis.uncertainty import time_studies
    cases = [_named_case(name, found["answers"][-1])
             for name, found in time_studies(time_dir).items()]
    cases = of_the_references_projectile(cases, time_dir)
    cases.sort(key=lambda c: (c.thickness, c.speed))
    return cases


def late_rows(rows: list[dict], late: list[Case], early_rows: list[dict], key: str,
              partners: dict[str, str] | None = None) -> list[dict]:
    """rows (of the late cases) with the time each was read at and, from early_rows (the same
    comparison in the preset's matrix), what `key` was there for its partner (late_partners;
    default: the case of its name)."""
    by_name = {row["case"]: row for row in rows}
    early = {row["case"]: row for row in early_rows}
    out = []
    for c in late:
        row = by_name.get(c.name)
        if row is None:
            continue
        row = {"case": row["case"], "read at (us)": c.get("time_us"),
               **{k: v for k, v in row.items() if k != "case"}}
        partner = c.name if partners is None else partners.get(c.name)
        if partner in early:
            row[f"{key} at the preset's time"] = early[partner].get(key)
        out.append(row)
    return out


def read_presets(matrix_dir: str | Path, resolution: str = "quick") -> dict:
    """dx, plate side and simulated time of the matrix from its summary.csv (if any)."""
    path = case_root(Path(matrix_dir), resolution) / "summary.csv"
    if not path.exists():
        return {}
    with path.open() as stream:
        rows = list(csv.DictReader(stream))
    values = {}
    for key in ("dx_mm", "side_mm", "sim_time_us", "ranks"):
        found = sorted({r[key] for r in rows if r.get(key)})
        if found:
            values[key] = ", ".join(found) if key != "sim_time_us" else \
                f"{min(map(float, found)):.3g}-{max(map(float, found)):.3g}"
    return values


# --------------------------------------------------------------------------------------------
# comparisons

def scatter_verdict(agree: bool, margin: float, scatter: float) -> str:
    """Verdict of a threshold prediction: `margin` = t / t_threshold (< 1: the threshold is
    crossed). A disagreement is within the scatter when the margin is within +-scatter of 1
    (the threshold thickness itself is uncertain by that fraction)."""
    if agree:
        return AGREES
    return WITHIN if 1.0 - scatter <= margin <= 1.0 + scatter else BEYOND


def our_regime(case: Case) -> str | None:
    """perforation, detached_spall (rear ejecta, not perforated) or none; None if unknown."""
    perforated, rear = case.get("perforated"), case.get("rear_ejecta_mass_mg")
    if perforated is None:
        return None
    if perforated:
        return "perforation"
    if rear is None:
        return None
    return "detached_spall" if rear > 0 else "none"


def ballistic_rows(cases: list[Case]) -> list[dict]:
    rows = []
    scatter = ballistic.COUR_PALAIS_SCATTER
    for c in cases:
        p_inf = float(ballistic.crater_depth_mm(c.speed))
        t_perf, t_spall = 1.8 * p_inf, 2.2 * p_inf
        predicted = ballistic.predicted_regime(c.thickness, c.speed)
        ours = our_regime(c)
        row = {"case": c.name, "V (km/s)": c.speed, "t (mm)": c.thickness,
               "P_inf (mm)": p_inf, "t/t_perf": c.thickness / t_perf,
               "t/t_spall": c.thickness / t_spall,
               "Cour-Palais": REGIME_NAMES[predicted],
               "ours": REGIME_NAMES.get(ours, "unknown"),
               **{answer(k).title("column"): c.get(k)
                  for k in ("hole_diameter_mm", "rear_ejecta_mass_mg", "rear_bulge_height_mm")}}
        if ours is None:
            row["perforation"] = row["detached spall"] = NOT_CHECKED
        else:
            row["perforation"] = scatter_verdict(
                (ours == "perforation") == (predicted == "perforation"), row["t/t_perf"], scatter)
            ours_spall = ours in ("perforation", "detached_spall")
            cp_spall = predicted in ("perforation", "detached_spall")
            row["detached spall"] = scatter_verdict(ours_spall == cp_spall, row["t/t_spall"],
                                                    scatter)
        rows.append(row)
    return rows


def our_limit_bracket(cases: list[Case], thickness: float) -> tuple[float, float, bool]:
    """(highest speed not perforated below the lowest perforated, lowest perforated speed,
    monotone): the ballistic limit of the matrix lies in that interval. inf when nothing
    perforates, nan bounds when unknown."""
    mine = sorted((c for c in cases if c.thickness == thickness and c.get("perforated")
                   is not None), key=lambda c: c.speed)
    perforated = [c.speed for c in mine if c.get("perforated")]
    intact = [c.speed for c in mine if not c.get("perforated")]
    upper = min(perforated) if perforated else math.inf
    below = [v for v in intact if v < upper]
    lower = max(below) if below else 0.0
    monotone = not any(v > upper for v in intact)
    return lower, upper, monotone


def limit_rows(cases: list[Case]) -> list[dict]:
    rows = []
    for t in sorted({c.thickness for c in cases}):
        lower, upper, monotone = our_limit_bracket(cases, t)
        v_cp = ballistic.ballistic_limit_speed_km_s(t)
        inside = lower < v_cp <= upper
        if inside:
            verdict = AGREES
        else:
            # a limit thickness within +-s of the equation's (t ~ V^(2/3), so V ~ t^(3/2)) is a
            # limit speed between V (1 + s)^(-3/2) and V (1 - s)^(-3/2): the same test as the
            # per-case margin t/t_perf in [1 - s, 1 + s]
            s_ = ballistic.COUR_PALAIS_SCATTER
            fastest, slowest = v_cp * (1.0 - s_) ** -1.5, v_cp * (1.0 + s_) ** -1.5
            verdict = WITHIN if lower < fastest and slowest <= upper else BEYOND
        rows.append({"t (mm)": t,
                     "Cour-Palais perforation (km/s)": v_cp,
                     "detached spall (km/s)": ballistic.ballistic_limit_speed_km_s(t, "detached_spall"),
                     "incipient spall (km/s)": ballistic.ballistic_limit_speed_km_s(t, "incipient_spall"),
                     "Rockwell (km/s)": ballistic.rockwell_limit_speed_km_s(t),
                     "Fish-Summers (km/s, MEMORY K)": ballistic.fish_summers_limit_speed_km_s(t),
                     "ours: limit in (km/s)": (f"({lower:g}, {upper:g}]" if math.isfinite(upper)
                                               else f"> {lower:g}")
                                              + ("" if monotone else " (not monotone)"),
                     "verdict": verdict})
    return rows


def depth_rows(cases: list[Case], thickest: float | None = None) -> list[dict]:
    """Front crater depth on the thickest plate (of the cases, or `thickest` mm) against
    Cour-Palais P_inf (semi-infinite). The verdict is the depth's; beside it the depth to the
    intact floor (damage D < 1, `crater_intact_depth_mm`, analysis.md section Crater), the other
    bound of a floor lined with failed material, where the answers have it."""
    if thickest is None:
        thickest = max(c.thickness for c in cases)
    rows = []
    for c in (c for c in cases if c.thickness == thickest):
        p_inf = float(ballistic.crater_depth_mm(c.speed))
        depth, status = c.get("crater_depth_mm"), c.get("crater_depth_status")
        if status is None:
            status = "no status (older analysis)" if depth is not None else "missing"
        elif status != "measured":
            depth = None
        ratio = depth / p_inf if depth is not None else None
        if ratio is None:
            verdict = NOT_CHECKED
        elif abs(ratio - 1.0) <= ballistic.COUR_PALAIS_SCATTER:
            verdict = AGREES
        else:
            verdict = BEYOND
        note = []
        if depth is not None and depth >= c.thickness:
            note.append("floor behind the rear plane")
        if c.thickness < 3.0 * p_inf:
            note.append("t < 3 P_inf: not semi-infinite")
        bulge = c.get("rear_bulge_height_mm")
        intact = c.get("crater_intact_depth_mm") \
            if c.get("crater_intact_depth_status") == "measured" else None
        rows.append({"case": c.name, "V (km/s)": c.speed, "depth (mm)": depth, "status": status,
                     "P_inf (mm)": p_inf,
                     "Rockwell p (mm)": float(ballistic.rockwell_crater_depth_mm(c.speed)),
                     "depth/P_inf": ratio, "verdict": verdict,
                     "intact floor (mm)": intact,
                     "intact/P_inf": intact / p_inf if intact is not None else None,
                     "depth - rear bulge (mm)": depth - bulge if depth is not None
                     and bulge is not None else None,
                     "note": "; ".join(note)})
    return rows


def _band_verdict(value: float | None, lo: float, hi: float, semi_infinite: bool) -> str:
    """A crater diameter against its semi-infinite estimate [lo, hi]: not checked without a
    value; on a thin plate the estimate is information only (inside / outside, no verdict)."""
    if value is None:
        return NOT_CHECKED
    if not semi_infinite:
        return ("inside" if lo <= value <= hi else "outside") + " (thin plate, no verdict)"
    return AGREES if lo <= value <= hi else BEYOND


def diameter_rows(cases: list[Case]) -> list[dict]:
    rows = []
    for c in cases:
        p_inf = float(ballistic.crater_depth_mm(c.speed))
        lo, hi = crater_shape.ridge_diameter_range_mm(p_inf)
        d = c.get("crater_diameter_mm")
        semi_infinite = c.thickness >= 3.0 * p_inf
        verdict = _band_verdict(d, lo, hi, semi_infinite)
        depth = c.get("crater_depth_mm") if c.get("crater_depth_status") in (None, "measured") \
            else None
        # the surface-level diameter against depth/diameter 0.5-0.6 directly, without the lip
        # factor from memory (answers analysed before it have no crater_surface_diameter_mm)
        s_lo, s_hi = crater_shape.surface_diameter_range_mm(p_inf)
        ds = c.get("crater_surface_diameter_mm")
        s_verdict = _band_verdict(ds, s_lo, s_hi, semi_infinite)
        rows.append({"case": c.name, "V (km/s)": c.speed, "t (mm)": c.thickness,
                     "D ridge (mm)": d, "estimate (mm)": f"{lo:.2f}-{hi:.2f}",
                     "D / mid-band": d / (0.5 * (lo + hi)) if d is not None else None,
                     "t/P_inf": c.thickness / p_inf,
                     "depth/D": depth / d if depth is not None and d else None,
                     "verdict": verdict,
                     "D surface (mm)": ds, "surface estimate (mm)": f"{s_lo:.2f}-{s_hi:.2f}",
                     "depth/D surface": depth / ds if depth is not None and ds else None,
                     "surface verdict": s_verdict})
    return rows


def hole_rows(cases: list[Case]) -> list[dict]:
    rows = []
    d = PROJECTILE_DIAMETER_MM
    for c in cases:
        if not c.get("perforated"):
            continue
        dh = c.get("hole_diameter_mm")
        p_inf = float(ballistic.crater_depth_mm(c.speed))
        lo, hi = hole.hole_diameter_bounds_mm(d, p_inf)
        validity = hole.maiden_validity(c.thickness, d)
        maiden = hole.maiden_hole_diameter_mm(c.speed, c.thickness, d)
        ratio = dh / maiden if dh is not None else None
        if ratio is None or validity == "outside":
            maiden_verdict = NOT_CHECKED + (" (t/d outside the fit)" if validity == "outside"
                                            else "")
        elif abs(ratio - 1.0) <= hole.MAIDEN_FLAG:
            maiden_verdict = AGREES
        else:
            maiden_verdict = BEYOND
        bound_verdict = NOT_CHECKED if dh is None else (AGREES if lo <= dh <= hi else
                                                        "**outside the bound**")
        rows.append({"case": c.name, "V (km/s)": c.speed, "t (mm)": c.thickness, "D_h (mm)": dh,
                     "Maiden (mm)": maiden, "t/d": c.thickness / d, "Maiden range": validity,
                     "D_h/Maiden": ratio, "Maiden verdict": maiden_verdict,
                     "bound (mm)": f"{lo:.2f}-{hi:.2f}", "bound verdict": bound_verdict})
    return rows


def _case(cases: list[Case], name: str) -> Case | None:
    return next((c for c in cases if c.name == name), None)


def _scars(cases, speed):
    mine = sorted((c for c in cases if c.speed == speed), key=lambda c: c.thickness)
    return [(c.thickness, c.get("front_wp_largest_scar_mm")) for c in mine
            if c.get("front_wp_largest_scar_mm") is not None]


def study_rows(cases: list[Case]) -> list[dict]:
    """What we can check of each of the study's findings, from our answers only."""
    rows = []
    for finding in study.FINDINGS:
        evidence, verdict = "", NOT_CHECKED
        if finding.key == "front_crater":
            evidence = ("the test diameters are only in the study's Fig. 6 (not in our copy): "
                        "our diameters are compared with the ridge estimate instead (above)")
        elif finding.key == "front_scar" and not any(
                c.get("front_wp_largest_scar_mm") is not None for c in cases):
            # the axisymmetric model's answers (and any without witness plates): nothing to check
            evidence = "no largest front scar in these answers" + (
                f" ({NEEDS_3D}: its ejecta are rings)"
                if any(c.get("symmetry") == "axisymmetric" for c in cases) else "")
        elif finding.key == "front_scar":
            trends = []
            monotone = True
            for t in sorted({c.thickness for c in cases}):
                mine = sorted((c for c in cases if c.thickness == t
                               and c.get("front_wp_largest_scar_mm") is not None),
                              key=lambda c: c.speed)
                values = [c.get("front_wp_largest_scar_mm") for c in mine]
                monotone &= all(b >= a for a, b in zip(values, values[1:]))
                trends.append(f"t = {t:g} mm: " + ", ".join(f"{v:.2f}" for v in values))
            evidence = ("test values only in Fig. 8: the 10-20 % is not checkable. Trend with "
                        "speed, largest front scar (mm) at increasing V: " + "; ".join(trends))
            verdict = ("trend with speed agrees (grows with V)" if monotone
                       else "**trend with speed differs (not monotone)**")
        elif finding.key in ("perforated_v3_t1", "not_perforated_v5_t2"):
            c = _case(cases, finding.cases[0])
            if c is not None and c.get("perforated") is not None:
                test_perforated = finding.key == "perforated_v3_t1"
                margin = c.thickness / (1.8 * float(ballistic.crater_depth_mm(c.speed)))
                ours = bool(c.get("perforated"))
                evidence = (f"ours: {'perforated' if ours else 'not perforated'} (hole "
                            f"{c.get('hole_diameter_mm') or 0:.2f} mm, rear ejecta "
                            f"{c.get('rear_ejecta_mass_mg') or 0:.2f} mg); Cour-Palais "
                            f"t/t_perf = {margin:.2f}")
                verdict = (AGREES + " with the test" if ours == test_perforated
                           else "**disagrees with the test**" + (
                               " (as the study's simulation did)"
                               if finding.key == "not_perforated_v5_t2" else ""))
        elif finding.key == "front_dispersal_v10":
            at10 = _scars(cases, 10.0)
            below = [s for s in sorted({c.speed for c in cases}) if s <= 7.0]
            if len(at10) >= 2:
                ratio10 = at10[-1][1] / at10[0][1]
                spreads = []
                for s in below:
                    sc = _scars(cases, s)
                    if len(sc) >= 2:
                        spreads.append(max(v for _, v in sc) / min(v for _, v in sc))
                grows = all(b[1] > a[1] for a, b in zip(at10, at10[1:]))
                # a distinct 10 km/s effect: a growth with thickness at least 10 % beyond the
                # largest spread over thickness at the lower speeds (the scars are counts of
                # particles: a spread of a few % is one or two particles)
                clear = grows and (not spreads or ratio10 > 1.1 * max(spreads))
                evidence = ("largest front scar (mm) at 10 km/s, t = "
                            + ", ".join(f"{t:g}: {v:.2f}" for t, v in at10)
                            + f" (thickest/thinnest {ratio10:.2f})")
                if spreads:
                    evidence += (f"; at <= 7 km/s the largest/smallest over thickness is up to "
                                 f"{max(spreads):.2f}")
                evidence += "; the peeling itself (Fig. 9) is not measured"
                verdict = ("reproduced: the largest front ejecta grow with thickness at 10 km/s "
                           "only" if clear else
                           "**not reproduced** in the largest front scar" + (
                               " (it grows with thickness at 10 km/s, but no more than at the "
                               "lower speeds)" if grows else ""))
        rows.append({"finding": finding.statement, "ours": evidence, "verdict": verdict})
    return rows


# --------------------------------------------------------------------------------------------
# planar / shock references

PLANAR_SPEEDS = (1000.0, 3000.0, 5000.0, 7000.0, 10000.0)
STUDY_POLYNOMIAL_6061 = (74.2e9, 60.5e9, 36.5e9, 1.96)   # the study's C1, C2, C3 (Pa), C4

# The deck tests that compare SPH runs with these references, and what they assert
# (as in the test files; ctest label deck).
DECK_CHECKS = [
    ("planar Hugoniot of 6061-T6 (Steinberg), V = 1, 5, 10 km/s",
     "tests/decks/test_planar_impact.py::test_gruneisen_shock_matches_rankine_hugoniot",
     "P, Us, up within 3 %"),
    ("planar Hugoniot of the study's polynomial 6061 EOS, V = 5 km/s",
     "tests/decks/test_planar_impact.py::test_polynomial_shock_matches_its_jump_conditions",
     "P, Us, up within 3 %"),
    ("Hugoniot temperature (Walsh-Christian), 6061, V = 2 and 4.45 km/s",
     "tests/decks/test_failure_regime.py::test_shock_temperature_is_the_hugoniot_temperature",
     "P within 5 %, T within 10 %"),
    ("elastic precursor speed C_L of 6061-T6 and 2024-T3 (uniaxial strain)",
     "tests/decks/test_elastic_wave.py::test_longitudinal_wave_speed",
     "within 3 % of C_L, within 1 % of the lattice-corrected 0.982 C_L"),
    ("spall plane f in front of the rear face (f = 16 spacings, 300 m/s)",
     "tests/decks/test_failure_regime.py::test_spall_plane_one_flyer_thickness_in_front_of_the_rear_face",
     "band centre within 3 spacings of f, scab f thick within 20 %"),
    ("Hugoniot elastic limit (HEL) of 6061-T6, V = 300 m/s",
     "tests/decks/test_elastic_precursor.py::test_precursor_carries_the_hugoniot_elastic_limit",
     "-sigma_zz at the onset of yield within 5 % of the HEL, von Mises within 5 % of Y, "
     "particle velocity within 5 % of HEL / (rho0 C_L)"),
]


def planar_reference_rows() -> list[dict]:
    rows = []
    for v in PLANAR_SPEEDS:
        p61, us61, _ = shock.symmetric_impact_state(v, STEINBERG_6061_T6)
        p24, us24, _ = shock.symmetric_impact_state(v, STEINBERG_2024)
        p_match, up_t = shock.impedance_match(v, STEINBERG_2024, STEINBERG_6061_T6)
        p_poly, us_poly, _ = shock.polynomial_symmetric_impact_state(
            v, STEINBERG_6061_T6.rho0, *STUDY_POLYNOMIAL_6061)
        rows.append({"V (km/s)": v / 1000.0,
                     "6061 on 6061 P (GPa)": p61 / 1e9, "Us (km/s)": us61 / 1000.0,
                     "study polynomial P (GPa)": p_poly / 1e9,
                     "2024 on 2024 P (GPa)": p24 / 1e9,
                     "2024 sphere on 6061 P (GPa)": p_match / 1e9,
                     "up in 6061 (km/s)": up_t / 1000.0})
    return rows


def elastic_rows() -> list[dict]:
    rows = []
    for solid in (A6061_T6, A2024_T3):
        k = shock.bulk_modulus(solid.hugoniot)
        nu = shock.poisson_ratio(k, solid.shear_modulus)
        rows.append({"material": solid.name, "K = rho0 C^2 (GPa)": k / 1e9,
                     "G (GPa)": solid.shear_modulus / 1e9, "nu": nu,
                     "C_L (km/s)": shock.longitudinal_wave_speed(k, solid.shear_modulus,
                                                                 solid.hugoniot.rho0) / 1000.0,
                     "Y = JC A (MPa)": solid.yield_strength / 1e6,
                     "HEL (GPa)": shock.hugoniot_elastic_limit(solid.yield_strength, nu) / 1e9})
    return rows


PLANAR_TESTS = ["tests/decks/test_planar_impact.py",
                "tests/decks/test_elastic_wave.py::test_longitudinal_wave_speed",
                "tests/decks/test_elastic_precursor.py",
                "tests/decks/test_failure_regime.py::test_shock_temperature_is_the_hugoniot_temperature",
                "tests/decks/test_failure_regime.py::test_spall_plane_one_flyer_thickness_in_front_of_the_rear_face"]
PRINTED = re.compile(r"^(V=|polynomial V=|Al\d{4}-T\d: measured|HEL: measured|failed target layers)")


def run_planar_decks(repo: Path, log=sys.stderr) -> tuple[int, list[str], str]:
    """Run the planar deck tests (pytest -s, one deck at a time, niced) and return (exit code,
    their measured-against-reference lines, pytest's summary line)."""
    command = ["nice", "-n", "19", sys.executable, "-m", "pytest", "-q", "-s",
               "-p", "no:cacheprovider"] + [str(repo / t) for t in PLANAR_TESTS]
    env = dict(os.environ, PYTHONPATH=str(repo))
    # the decks run in temporary folders: a relative build folder would not be found from there
    if env.get("SPH_IMPACT_BUILD_DIR"):
        env["SPH_IMPACT_BUILD_DIR"] = str(Path(env["SPH_IMPACT_BUILD_DIR"]).resolve())
    print("analysis validate: running " + " ".join(PLANAR_TESTS), file=log)
    proc = subprocess.run(command, cwd=repo, env=env, capture_output=True, text=True)
    lines = proc.stdout.splitlines()
    measured = [l.strip().lstrip(".") for l in lines if PRINTED.search(l.strip().lstrip("."))]
    summary = next((l for l in reversed(lines) if " passed" in l or " failed" in l
                    or " error" in l), f"pytest exit code {proc.returncode}")
    return proc.returncode, measured, summary.strip("= ")


# --------------------------------------------------------------------------------------------
# plots

def _fig(width: float = 6.4):
    from analysis.plotting import new_figure
    figure = new_figure(width, 4.6)
    return figure, figure.subplots()


def _finish(figure, ax, path: Path, xlabel: str, ylabel: str, title: str, **legend) -> Path:
    """Axis labels, title, grid and legend (keywords of ax.legend) of a report plot; saves it."""
    from analysis.plotting import save
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(**legend)
    return save(figure, path)


def plot_ballistic(cases: list[Case], path: Path) -> Path:
    figure, ax = _fig(8.6)
    v = np.linspace(0.3, 11.0, 300)
    p = ballistic.crater_depth_mm(v)
    s = ballistic.COUR_PALAIS_SCATTER
    ax.fill_between(v, 1.8 * p * (1 - s), 1.8 * p * (1 + s), color="C3", alpha=0.12,
                    label="perforation +-30 % (scatter, MEMORY)")
    for k, style, label in ((1.8, "-", "perforation t = 1.8 P_inf"),
                            (2.2, "--", "detached spall t = 2.2 P_inf"),
                            (3.0, ":", "incipient spall t = 3.0 P_inf")):
        ax.plot(v, k * p, style, color="C3", label=label)
    ax.plot(v, 1.8 * ballistic.rockwell_crater_depth_mm(v), "-.", color="C0",
            label="Rockwell t = 1.8 p")
    markers = {"perforation": ("o", "C3", "ours: perforated"),
               "detached_spall": ("s", "C1", "ours: rear ejecta, not perforated"),
               "none": ("o", "none", "ours: no rear ejecta")}
    shown = set()
    for c in cases:
        regime = our_regime(c)
        if regime is None:
            continue
        marker, face, label = markers[regime]
        ax.plot([c.speed], [c.thickness], marker, mfc=face, mec="k", ms=8, ls="none",
                label=None if regime in shown else label)
        shown.add(regime)
    ax.set_ylim(0, 6)
    return _finish(figure, ax, path, "impact speed V (km/s)",
                   "plate thickness t (mm)",
                   "Single-wall ballistic limit (Cour-Palais / Christiansen)",
                   fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))


def plot_crater_depth(rows: list[dict], thickness: float, path: Path) -> Path:
    figure, ax = _fig()
    v = np.linspace(0.3, 11.0, 300)
    p = ballistic.crater_depth_mm(v)
    s = ballistic.COUR_PALAIS_SCATTER
    ax.fill_between(v, p * (1 - s), p * (1 + s), color="C0", alpha=0.15, label="+-30 % (MEMORY)")
    ax.plot(v, p, "-", color="C0", label="Cour-Palais P_inf")
    ax.plot(v, ballistic.rockwell_crater_depth_mm(v), "--", color="C2", label="Rockwell p")
    measured = [(r["V (km/s)"], r["depth (mm)"]) for r in rows
                if r["depth (mm)"] is not None and r["status"] == "measured"]
    unverified = [(r["V (km/s)"], r["depth (mm)"]) for r in rows
                  if r["depth (mm)"] is not None and r["status"] != "measured"]
    if measured:
        ax.plot(*zip(*measured), "o", color="k", label=f"ours, t = {thickness:g} mm")
    if unverified:
        ax.plot(*zip(*unverified), "o", mfc="none", color="k",
                label=f"ours, t = {thickness:g} mm (no depth status)")
    intact = [(r["V (km/s)"], r["intact floor (mm)"]) for r in rows
              if r.get("intact floor (mm)") is not None]
    if intact:
        ax.plot(*zip(*intact), "v", color="C3",
                label=f"ours, t = {thickness:g} mm, intact floor (D < 1)")
    ax.axhline(thickness, color="grey", lw=0.8, ls=":", label="plate thickness")
    return _finish(figure, ax, path, "impact speed V (km/s)",
                   "front crater depth (mm)",
                   "Crater depth against Cour-Palais (semi-infinite target)", fontsize=8)


def plot_crater_diameter(cases: list[Case], path: Path) -> Path:
    figure, ax = _fig()
    v = np.linspace(0.3, 11.0, 300)
    band = np.array([crater_shape.ridge_diameter_range_mm(p) for p in ballistic.crater_depth_mm(v)])
    ax.fill_between(v, band[:, 0], band[:, 1], color="C0", alpha=0.2,
                    label="ridge estimate (1.1-1.3) P_inf / (0.5-0.6)")
    surface = np.array([crater_shape.surface_diameter_range_mm(p)
                        for p in ballistic.crater_depth_mm(v)])
    ax.fill_between(v, surface[:, 0], surface[:, 1], color="C7", alpha=0.25,
                    label="surface-level estimate P_inf / (0.5-0.6)")
    for k, t in enumerate(sorted({c.thickness for c in cases})):
        pts = [(c.speed, c.get("crater_diameter_mm")) for c in cases
               if c.thickness == t and c.get("crater_diameter_mm") is not None]
        if pts:
            ax.plot(*zip(*sorted(pts)), "o-", color=f"C{k + 1}", label=f"ours, t = {t:g} mm")
        pts = [(c.speed, c.get("crater_surface_diameter_mm")) for c in cases
               if c.thickness == t and c.get("crater_surface_diameter_mm") is not None]
        if pts:
            ax.plot(*zip(*sorted(pts)), "s--", mfc="none", color=f"C{k + 1}",
                    label=f"ours at the surface, t = {t:g} mm")
    return _finish(figure, ax, path, "impact speed V (km/s)",
                   "front crater diameter, ridge to ridge and at the surface (mm)",
                   "Crater diameter: ridge to ridge (filled), at the surface (open)", fontsize=8)


def plot_hole(cases: list[Case], path: Path) -> Path:
    figure, ax = _fig()
    d = PROJECTILE_DIAMETER_MM
    v = np.linspace(1.0, 11.0, 300)
    lo, hi = hole.hole_diameter_bounds_mm(d, ballistic.crater_depth_mm(v))
    ax.fill_between(v, np.full_like(v, lo), hi, color="grey", alpha=0.15,
                    label="bound d <= D_h <= 1.2 x 2 P_inf")
    thin = min(c.thickness for c in cases)
    ax.plot(v, hole.maiden_hole_diameter_mm(v, thin, d), "--", color="C0",
            label=f"Maiden, t = {thin:g} mm (t/d = {thin / d:g}, {hole.maiden_validity(thin, d)}; MEMORY)")
    for k, t in enumerate(sorted({c.thickness for c in cases})):
        pts = [(c.speed, c.get("hole_diameter_mm")) for c in cases
               if c.thickness == t and c.get("perforated") and c.get("hole_diameter_mm") is not None]
        if pts:
            ax.plot(*zip(*sorted(pts)), "o-" if t == thin else "s:", color=f"C{k + 1}",
                    label=f"ours, t = {t:g} mm")
    return _finish(figure, ax, path, "impact speed V (km/s)",
                   "hole diameter D_h (mm)",
                   "Hole diameter of the perforated plates", fontsize=7, loc="upper left")


def plot_hugoniot(path: Path) -> Path:
    figure, ax = _fig()
    up = np.linspace(0.0, 6000.0, 200)
    for material, style in ((STEINBERG_6061_T6, "-"), (STEINBERG_2024, "--")):
        ax.plot(up / 1000, shock.linear_hugoniot_pressure(up, material) / 1e9, style,
                label=f"{material.name} (rho0 {material.rho0:g}, C {material.c0:g}, "
                      f"S1 {material.s1:g})")
    poly = [shock.polynomial_symmetric_impact_state(2 * u, STEINBERG_6061_T6.rho0,
                                                    *STUDY_POLYNOMIAL_6061) for u in up[1:]]
    ax.plot(up[1:] / 1000, [q[0] / 1e9 for q in poly], ":", color="C2",
            label="study's polynomial 6061 EOS (its Hugoniot)")
    for v in PLANAR_SPEEDS:
        p, u = shock.impedance_match(v, STEINBERG_2024, STEINBERG_6061_T6)
        ax.plot(u / 1000, p / 1e9, "k^", ms=6)
        ax.annotate(f"{v / 1000:g} km/s", (u / 1000, p / 1e9), fontsize=7,
                    xytext=(4, -10), textcoords="offset points")
    ax.axhline(125.0, color="grey", lw=0.8, ls=":", label="shock melting begins ~125 GPa (MEMORY)")
    return _finish(figure, ax, path, "particle velocity up (km/s)",
                   "shock pressure P (GPa)",
                   "Hugoniots (Steinberg); triangles: 2024 sphere on 6061 plate",
                   fontsize=7, loc="upper left")


# --------------------------------------------------------------------------------------------
# the report

def _table(rows: list[dict], digits: int = 3) -> str:
    from analysis.table import markdown
    return markdown(rows) if rows else "(no case)\n"


def _label(row: dict) -> str:
    if "case" in row:
        return row["case"]
    if "t (mm)" in row:
        return f"t = {row['t (mm)']:g} mm"
    return row.get("finding", "")


def _disagreements(sections: dict[str, list[dict]]) -> tuple[list[str], list[str]]:
    """(beyond the scatter, within it): every bold verdict, and every WITHIN verdict."""
    beyond, within = [], []
    for title, rows in sections.items():
        for row in rows:
            for key, value in row.items():
                if not isinstance(value, str):
                    continue
                line = f"- {title}, {_label(row)}: {key} {value.replace('**', '')}"
                if value.startswith("**"):
                    beyond.append(line)
                elif value == WITHIN:
                    within.append(line)
    return beyond, within


def hand_written_part(path: Path) -> str:
    """The text between HAND_BEGIN and HAND_END of an existing report, else a placeholder."""
    if path.exists():
        text = path.read_text()
        begin, end = text.find(HAND_BEGIN), text.find(HAND_END)
        if begin >= 0 and end > begin:
            return text[begin + len(HAND_BEGIN):end].strip("\n") + "\n"
    return HAND_PLACEHOLDER


def _late_flag(late_dir) -> str:
    """How the report's command line names its read-out time study ('' for the default)."""
    if late_dir is None:
        return " --time-study none"
    return "" if Path(late_dir).resolve() == DEFAULT_LATE else f" --time-study {late_dir}"


def _display(path) -> str:
    """A path as the report shows it: relative to the repository when inside it."""
    try:
        return str(Path(path).resolve().relative_to(DEFAULT_LATE.parents[2]))
    except ValueError:
        return str(path)


def _late_section(late: list[Case], early_rows: dict[str, list[dict]], late_dir,
                  thickest: float, partners: dict[str, str] | None = None) -> str:
    """Section 7: the ballistic limit, crater depth and hole read at the read-out time study's
    last time, beside the preset matrix's rows of sections 1, 2 and 4 (early_rows: "ballistic",
    "depth", "hole"), with their own list of disagreements."""
    text = []
    w = text.append
    dx = sorted({f"{c.get('dx_mm'):g}" for c in late if c.get("dx_mm") is not None})
    w("\n## 7. Read later: the read-out time study\n")
    known = [c.identity.get("side_mm") for c in late if c.identity is not None]
    sides = sorted({f"{side:g}" for side in known if side is not None})
    models = sorted({str(c.get("symmetry")) for c in late if c.get("symmetry")})
    w(f"The same comparisons for the {len(late)} cases of the read-out time study in "
      f"`{_display(late_dir)}` ({', '.join(dx) or '?'} mm spacing, plate side "
      f"{', '.join(sides) or '?'} mm, symmetry {', '.join(models) or '?'}), each read at the last "
      "time it was run to. The last column is the same comparison in sections 1-4, at the "
      "preset's time.\n")
    b_rows = late_rows(ballistic_rows(late), late, early_rows["ballistic"], "ours", partners)
    w(_table([{k: v for k, v in row.items() if k != "P_inf (mm)"} for row in b_rows]))
    d_rows = late_rows(depth_rows(late, thickest), late, early_rows["depth"], "depth (mm)",
                       partners)
    w(f"\nCrater depth on the {thickest:g} mm plate:\n")
    w(_table(d_rows) if d_rows else f"(no {thickest:g} mm case in the time study)\n")
    h_rows = late_rows(hole_rows(late), late, early_rows["hole"], "D_h (mm)", partners)
    w("\nHole diameter:\n")
    w(_table(h_rows))
    beyond, within = _disagreements({"ballistic limit (late)": b_rows,
                                     "crater depth (late)": d_rows,
                                     "hole diameter (late)": h_rows})
    w("\nRead late, beyond the scatter of the reference:\n")
    w("\n".join(beyond) + "\n" if beyond else "None.\n")
    w("Read late, within the scatter:\n")
    w("\n".join(within) + "\n" if within else "None.\n")
    return "\n".join(text)


def _sources_table() -> str:
    sources = [ballistic.COUR_PALAIS, ballistic.ROCKWELL, ballistic.FISH_SUMMERS,
               crater_shape.CRATER_SHAPE, hole.MAIDEN, hole.HOLE_BOUND, shock.STEINBERG,
               shock.ELASTIC_PRECURSOR, shock.SPALL_PLANE, study.STUDY]
    rows = [{"reference": s.name, "citation": s.citation, "confidence": s.confidence,
             "scatter": s.scatter or "-",
             "MEMORY values (not read in a source)": "; ".join(s.memory) or "-"}
            for s in sources]
    return _table(rows)


def _span(values: list[float]) -> str:
    if not values:
        return "?"
    lo, hi = f"{min(values):.3g}", f"{max(values):.3g}"
    return lo if lo == hi else f"{lo}-{hi}"


REPORT = "validation.md"       # the report's name in a folder (--out DIR, the default's)


def report_paths(matrix_dir: str | Path, out: str | Path | None = None,
                 images: str | Path | None = None) -> tuple[Path, Path]:
    """(report, plots folder): out, a folder's validation.md when out is no .md file, by default
    the matrix folder's; the plots in images, by default images/ beside the report."""
    out = Path(matrix_dir if out is None else out)
    if out.suffix != ".md":
        out = out / REPORT
    return out, (out.parent / "images" if images is None else Path(images))


def write_report(matrix_dir: str | Path, out: str | Path | None = None,
                 images: str | Path | None = None, resolution: str = "quick",
                 planar: tuple[int, list[str], str] | None = None,
                 late_dir: str | Path | None = None) -> Path:
    """Write the report (report_paths: by default <matrix_dir>/validation.md, its plots in
    <matrix_dir>/images) and return its path."""
    out, images = report_paths(matrix_dir, out, images)
    matrix_dir = Path(matrix_dir)
    images_flag = "" if images == out.parent / "images" else f" --images {images}"
    cases = read_cases(matrix_dir, resolution)
    late = read_late_cases(late_dir) if late_dir is not None else []
    presets = read_presets(matrix_dir, resolution)
    hand = hand_written_part(out)
    rel = lambda p: os.path.relpath(p, out.parent)  # noqa: E731

    b_rows, l_rows = ballistic_rows(cases), limit_rows(cases)
    d_rows, dia_rows, h_rows = depth_rows(cases), diameter_rows(cases), hole_rows(cases)
    s_rows = study_rows(cases)
    thickest = max(c.thickness for c in cases)
    plots = {
        "ballistic": plot_ballistic(cases, images / "validation_ballistic_limit.png"),
        "depth": plot_crater_depth(d_rows, thickest, images / "validation_crater_depth.png"),
        "diameter": plot_crater_diameter(cases, images / "validation_crater_diameter.png"),
        "hole": plot_hole(cases, images / "validation_hole_diameter.png"),
        "hugoniot": plot_hugoniot(images / "validation_hugoniot.png"),
    }
    dx = sorted({c.get("dx_mm") for c in cases if c.get("dx_mm") is not None})
    times = [c.get("time_us") for c in cases if c.get("time_us") is not None]
    symmetry = sorted({c.get("symmetry") or "none" for c in cases})
    thin = min(c.thickness for c in cases)

    text = []
    w = text.append
    w("# Validation against independent references\n")
    w(f"Generated by `/usr/bin/python3 -m analysis validate {matrix_dir}"
      f"{'' if resolution == 'quick' else ' --resolution ' + resolution} --out {out}"
      f"{images_flag}{' --planar' if planar else ''}"
      f"{_late_flag(late_dir)}` "
      f"(analysis/validation.py) from "
      f"{len(cases)} cases of `{case_root(matrix_dir, resolution)}` "
      f"(the `answers.json` of each case): spacing {', '.join(f'{x:g}' for x in dx)} mm, plate "
      f"side {presets.get('side_mm', '?')} mm, answers read at {_span(times)} us, symmetry "
      f"{', '.join(symmetry)}. Everything above "
      f"the hand-written section is regenerated; the references are computed by "
      f"`analysis/references/` from their published formulas (unit tests: "
      f"`analysis/tests/test_validation.py`), never from our outputs. "
      f"The study's simulation used a 20 mm plate at 0.05 mm spacing read at its own time; its "
      f"tests a 50 mm plate.\n")
    w("**MEMORY** marks a value that shared/reference/VALIDATION.md took from memory, not from "
      "a source read: a disagreement with it is weaker evidence. The scatter used to call a "
      f"disagreement \"beyond the scatter\" is +-{ballistic.COUR_PALAIS_SCATTER:.0%} in thickness "
      "for the Cour-Palais equations (the upper end of the +-20-30 % of VALIDATION.md, MEMORY), "
      "the stated range for the crater shape, the bound itself for the hole, and "
      f"+-{hole.MAIDEN_FLAG:.0%} for Maiden's equation, whose scatter is not stated (our "
      "choice).\n")

    w("## References\n")
    w(_sources_table())

    w("\n## 1. Single-wall ballistic limit (perforation and detached spall)\n")
    w("Cour-Palais crater depth P_inf = 5.24 d^(19/18) HB^(-1/4) (rho_p/rho_t)^(1/2) "
      "(V/C_t)^(2/3) (cgs: d = 0.1 cm, HB = 95, rho_p = 2.785, rho_t = 2.703 g/cm^3, "
      f"C_t = sqrt(E/rho_t) = {A6061_T6.bar_sound_speed_km_s:.3f} km/s with E = 68.9 GPa); "
      "perforation when t <= 1.8 P_inf, detached spall when t <= 2.2 P_inf, incipient spall "
      "when t <= 3.0 P_inf. Ours: perforated (the analysis' open line of sight along the axis), "
      "detached spall = rear ejecta mass > 0 without perforation; incipient spall is not "
      "measured (the rear bulge height is listed). Margins t/t_perf = t / (1.8 P_inf) and "
      "t/t_spall = t / (2.2 P_inf): below 1 the equation predicts the damage. The equation was "
      "fitted at about 2-8 km/s: the 1 and 10 km/s rows are extrapolations.\n")
    w(_table(b_rows))
    w("\nBallistic-limit speed per thickness (the V at which t = 1.8 P_inf; Rockwell: t = 1.8 p; "
      "Fish-Summers: its own limit thickness) and the interval in which the matrix puts it "
      "(between the fastest unperforated and the slowest perforated case):\n")
    w(_table(l_rows))
    w(f"\n![ballistic limit]({rel(plots['ballistic'])})\n")

    w(f"\n## 2. Crater depth on the {thickest:g} mm plate against Cour-Palais\n")
    w("P_inf is the crater depth in a semi-infinite target; ours is `crater_depth_mm` (the "
      "floor of the plate body below the original front surface, doc/analysis.md), used only "
      "when its `crater_depth_status` is `measured`; answers written before that field existed "
      "have no status, and their depth is shown but marked. The Rockwell depth is the "
      "cross-check. Agreement: within +-30 %. `depth - rear bulge` (no reference: a "
      "diagnostic) takes off how far the rear face on the axis has moved back, i.e. the part "
      "of the depth that is the plate bending or bulging rather than cratering, which a "
      "semi-infinite target does not have. `intact floor` (`crater_intact_depth_mm`, where "
      "the dump has the damage D) is the depth to the plate body that has not failed (D < 1): "
      "the floor of a thick target is lined with failed material, so the depth and the intact "
      "floor bound the crater's floor; the verdict is the depth's.\n")
    w(_table(d_rows))
    w(f"\n![crater depth]({rel(plots['depth'])})\n")

    w("\n## 3. Crater diameter against the ridge and surface-level estimates\n")
    w("The study's crater diameter is ridge to ridge. The references give depth/diameter "
      f"{crater_shape.DEPTH_OVER_DIAMETER[0]:g}-{crater_shape.DEPTH_OVER_DIAMETER[1]:g} "
      "(ESA MASTER; LDEF, Love et al. 1995) for the surface-level diameter, and a lip "
      f"(ridge) diameter {crater_shape.LIP_OVER_SURFACE_DIAMETER[0]:g}-"
      f"{crater_shape.LIP_OVER_SURFACE_DIAMETER[1]:g} times that (MEMORY, low confidence): the "
      "estimate is 1.1 P_inf/0.6 to 1.3 P_inf/0.5. It holds for a semi-infinite target; for "
      "t < 3 P_inf (rows with t/P_inf < 3) the plate is thin and the comparison is for "
      "information only. depth/D (ours, where the depth is usable) is expected at "
      f"{crater_shape.DEPTH_OVER_DIAMETER[0] / crater_shape.LIP_OVER_SURFACE_DIAMETER[1]:.2f}-"
      f"{crater_shape.DEPTH_OVER_DIAMETER[1] / crater_shape.LIP_OVER_SURFACE_DIAMETER[0]:.2f} "
      "for a ridge diameter. `D surface` (`crater_surface_diameter_mm`: where the crater's wall "
      "reaches the original front surface, analysis/crater.py) is compared with the "
      "surface-level estimate P_inf/0.6 to P_inf/0.5 directly, without the lip factor; "
      "depth/D surface is expected at "
      f"{crater_shape.DEPTH_OVER_DIAMETER[0]:g}-{crater_shape.DEPTH_OVER_DIAMETER[1]:g}.\n")
    w(_table(dia_rows))
    w(f"\n![crater diameter]({rel(plots['diameter'])})\n")

    w("\n## 4. Hole diameter of the perforated plates\n")
    w("Maiden, Gehring & McMillan (1963): D_h/d = 0.45 V (t/d)^(2/3) + 0.90 (V in km/s; "
      "MEMORY, medium-low confidence), fitted to thin sheets t/d < 0.5: the "
      f"{thin:g} mm plate (t/d = {thin / PROJECTILE_DIAMETER_MM:g}) is "
      f"{hole.maiden_validity(thin, PROJECTILE_DIAMETER_MM)}, thicker plates are outside the "
      "fit and get no verdict. The physical bound d <= D_h <= 1.2 x 2 P_inf applies to every "
      "perforated plate. Ours: `hole_diameter_mm`, the narrowest open channel along the axis.\n")
    w(_table(h_rows))
    w(f"\n![hole diameter]({rel(plots['hole'])})\n")

    w("\n## 5. The study's findings against its gas-gun tests\n")
    w("As the study states them (quotes in analysis/references/study.py); the test values "
      "themselves are in figures we do not have, so only what the text says is checked.\n")
    for finding in study.FINDINGS:
        w(f"- *{finding.statement}*: \"{finding.quote}\"")
    w("")
    w(_table(s_rows))

    w("\n## 6. Planar shocks: Hugoniots, elastic precursor, spall plane\n")
    w("References computed by analysis/references/shock.py: Rankine-Hugoniot states of "
      "Steinberg's linear Hugoniots (6061-T6: rho0 2703, C 5240 m/s, S1 1.40; 2024: 2785, "
      "5328, 1.338), the impedance match of the 2024 sphere on the 6061 plate (the peak "
      "pressure of the impact, planar), and the Hugoniot of the study's polynomial 6061 EOS. "
      "The study printed Steinberg's 6061 set for its 2024 projectile (NOTES.md section 4): "
      "its '2024' Hugoniot is the 6061 column.\n")
    w(_table(planar_reference_rows()))
    w("\nElastic precursor in uniaxial strain: C_L = sqrt((K + 4G/3)/rho0), HEL = Y (1 - nu)/"
      "(1 - 2 nu) with nu from K and G, Y the Johnson-Cook A of the literature set "
      "(VALIDATION.md expects 0.6-0.7 GPa for 6061-T6). Spall: the acoustic estimate puts the "
      "spall plane one flyer thickness f in front of the target's rear face; spall strength "
      "1.2 GPa (6061-T6) and 1.5 GPa (2024) in the material file, inside the 1-1.5 GPa of "
      "VALIDATION.md.\n")
    w(_table(elastic_rows()))
    w("\nWhich deck test compares the SPH code with each of these (ctest label `deck`; this "
      "report does not rerun the 3D matrix):\n")
    w(_table([{"reference": r, "deck test": t, "asserts": a} for r, t, a in DECK_CHECKS]))
    if planar is None:
        w("\nThe deck tests were not run for this report (run `analysis validate ... --planar` "
          "to include their measured values, or `scripts/test.sh -R 'planar|elastic|failure'`).\n")
    else:
        code, measured, summary = planar
        w(f"\nRun for this report (`--planar`): {summary} (exit code {code}), with the plugin "
          "built from this checkout (its physics need not be the matrix's). Their printed "
          "measured-against-reference lines (SI units: Pa, m/s, K):\n")
        w("```\n" + "\n".join(measured) + "\n```\n")
    w(f"![Hugoniots]({rel(plots['hugoniot'])})\n")

    if late:
        w(_late_section(late, {"ballistic": b_rows, "depth": d_rows, "hole": h_rows},
                        late_dir, thickest, late_partners(late, cases)))

    w("\n## Disagreements\n")
    sections = {"ballistic limit": b_rows + l_rows, "crater depth": d_rows,
                "crater diameter": dia_rows, "hole diameter": h_rows, "study": s_rows}
    beyond, within = _disagreements(sections)
    w("Beyond the scatter of the reference (or against the study's test):\n")
    w("\n".join(beyond) + "\n" if beyond else "None.\n")
    w("Within the scatter:\n")
    w("\n".join(within) + "\n" if within else "None.\n")
    w("\n" + HAND_BEGIN)
    w(hand.rstrip("\n"))
    w(HAND_END + "\n")
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text("\n".join(text))
    return out

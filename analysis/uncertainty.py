"""The uncertainty of a preset's answers: particle spacing, plate edges and round-off.

    python3 -m analysis uncertainty <cases> [--resolution-study DIR] [--plate-study DIR]
        [--reference FILE] [--time-study DIR[,DIR...]] [--time-edges DIR]

A case is a finished case folder (<case>/analysis/answers.json), a folder with answers.json (the
quick matrix kept in doc/data/quick_quarter/<case>/) or an answers file. For each answer of the study
(analysis.answers.STUDY: crater, hole, front and rear ejecta, the largest scar on each witness
plate, the rear cloud's leading edge) the value q of the preset run gets an estimate f of the
converged answer and a combined uncertainty U from three measured sources:

* **spacing** (the resolution study, `analysis resolution`, one folder per case under DIR with an
  answers file per spacing, doc/data/resolution/<case>/dx<dx>.json):
  * a case of the study: its estimate f (Richardson extrapolation or the finest run) and
    uncertainty u;
  * any other case: the relative biases b = (q_preset - f) / f measured on the studied cases for
    that answer (those perforated at the preset spacing for a perforated case, those not for one
    that is not, all of them if none is alike; of those, the nearest in impact speed at or below
    and at or above the case's speed), transferred: the converged value is taken to lie
    between the smallest and the largest of q itself (b = 0: the studied cases give the bias'
    direction and its size there, not its size here) and q (f_s -+ u_s) / q_s of each of them
    (q_s its preset value, f_s +- u_s its estimate: q / (1 + b) widened by the studied case's own
    uncertainty); f is the middle of that interval and u its half-width.
* **plate edges** (the plate-size study, one folder per case under DIR with
  side<side>_<held|free>.json): e = (q_preset_plate - q_study_plate) / q_study_plate, the preset's
  plate (8 mm, held) against the study's (20 mm, held), the largest |e| of the studied cases of
  the same plate thickness, else of all studied cases; it contributes |e| f.
* **round-off**: the regression's measured spread (a third of each tolerance of
  tests/regression/quick_reference.json, the tolerances being 3 x the largest measured spread),
  for the answers the regression covers.

U = sqrt(u^2 + (e f)^2 + u_roundoff^2): the sources are independent. Lengths and masses are
not negative, so the interval f +- U is cut at 0 (`low`). An answer the preset does not measure
(no hole: not perforated) and an answer that is 0 (no rear ejecta) keep the estimate 0, unless the
resolution study of that case found otherwise: a relative bias says nothing about them.

**Read-out time** (the time study, one folder per case under --time-study DIR with the answers of
one run of the case at several times, any <name>.json from `analysis all --at T --json`, and the
read-out rule's judgment at its last time, readout.json). With q_late that run's answer at its
last time t_end (on the study's plate), f is carried to t_end: the answer there is q_late with
the spacing correction the preset needed at its own time, which is not measured at t_end (the
spacing study ran to the preset's time). It may scale with the answer, q_late f / q = f r with
r = q_late / q, or stay as it was, q_late + f - q. f_t is the middle of the two, and U_t has
three parts: half their difference, the relative U / f of the preset's time (times f_t), and the
run's own movement, its change over the read-out window (the rule's largest |q(t) - q(t_end)|
from readout.json for the quantities it judges, else over the answers files inside the window)
relative to q_late. The growth is taken from the preset's value q, not from the run's own value
at the preset's time q_early (reported beside it): where the preset's plate and the study's
disagree at the preset's time, the study's plate decides. An answer that is 0 at the preset's
time and not at t_end (a hole that opens later, rear ejecta that come off later), or whose
estimate at the preset's time is 0 (a hole that the spacing study closes), takes
f_t = max(q_late + f - q, 0) with the preset's U as it is and the change unscaled. The answer
is converged in time when that change is within the rule's tolerance (or its floor).

**The study plate's own edges at t_end** (--time-edges DIR, one folder per case with the answers
of the same run with free edges, `--var edges=free`, at the same times; doc/data/time20_free):
e_t = (q_free(t_end) - q_late) / q_late, the largest |e_t| of the cases of the same plate
thickness (of all of them when none has it), adds a fourth part |e_t| f_t to U_t. Where the held run went on
longer than the free one, e_t is measured at the free run's last time and carried. (The preset
plate's edge bias e of the preset's time stays inside U / f, the second part.)

--time-study may name several time studies (DIR,DIR,...): a case in more than one takes the one that
ran longest (doc/data/time20 to 12 us and doc/data/time20_cap18 to 18 us).

**Alike** (analysis.record, STUDY_KEYS): a study counts for a case only when the two share the
settings that decide the answers (speed, thickness, diameter, materials and the material file's
content, spacing, plate side and shape, edges, model, impact point, physics keywords), but for
those the kind of study varies by design: its own resolution study may differ in the spacing
only, the studied cases whose biases are transferred also in speed and thickness (and the case
must be at the preset spacing, whose biases they are), the plate-size study's preset plate in
speed and thickness (its side, shape and edges are the case's), its own time study in the plate
side, the free-edge runs in speed, thickness, side and edges. The settings come from the answers'
run records; answers without one are matched as before, by name, and taken as of the reference
geometry (1 mm sphere, literature materials, square plate, held edges), their physics unknown
and not compared. Without an alike resolution study, own or to transfer from, the case's answers
get no estimate (`no_estimate`, "(no estimate)" in the table, the reason below it); plate-size,
time and free-edge studies that are not alike are left out with their part of U
(`studies_not_used`).

Without a time study the answers are those at the preset's read-out time; where the case has a
read-out judgment (the --json output of analysis readout, readout.json beside answers.json, or
<stem>.readout.json beside an answers file <stem>.json) its trend per us is reported beside each
answer it covers.
"""
from __future__ import annotations

import json
import math
import re
from dataclasses import asdict, dataclass, field
from pathlib import Path

from analysis.answers import READOUT, STUDY, answer
from analysis.case import AnalysisError
from analysis.readout import floor_of
from analysis.record import (Identity, alike, identity, legacy_density, record_densities,
                             speed_and_thickness)
from analysis.resolution import answer_value, model_of, resolution
from analysis.table import NEEDS_3D

PRESET_PLATE = "side8_held"            # the quick preset's plate
STUDY_PLATE = "side20_held"            # the study's plate
# the preset plate's settings, for plate-size studies without a run record (its file's name)
PRESET_PLATE_SETTINGS = {"side_mm": 8.0, "edges": "held"}
NO_ALIKE = "no alike study"            # spacing_method of an answer no study may be applied to


@dataclass
class AnswerUncertainty:
    name: str
    preset: float | None                 # the preset run's value q
    estimate: float | None = None        # f
    uncertainty: float | None = None     # U (combined)
    low: float | None = None             # max(f - U, 0)
    high: float | None = None            # f + U
    spacing_method: str = ""             # studied | transferred | none
    spacing_uncertainty: float | None = None
    transferred_from: list = field(default_factory=list)
    edge_bias: float | None = None       # e (relative)
    edge_from: str | None = None
    roundoff: float | None = None
    trend_per_us: float | None = None    # read-out trend at the read-out time
    time_converged: bool | None = None
    # the time study (None without one): f and U above are then carried to time_late_us
    time_late_us: float | None = None    # the time study's last time t_end
    time_factor: float | None = None     # r = q_late / q (None: q or f is 0)
    time_early: float | None = None      # q_early: the time study's value at the preset's time
    time_late: float | None = None       # q_late: its value at t_end
    time_change: float | None = None     # its change over the read-out window at t_end
    estimate_at_preset_time: float | None = None   # f before the time factor
    # the crater at t_end has a second ridge (analysis crater): that ridge's diameter, else None
    time_second_ridge: float | None = None
    time_edge_bias: float | None = None  # e_t: free against held edges of the study's plate at t_end
    time_edge_from: str | None = None


def load_case_answers(path: str | Path) -> tuple[dict, dict | None]:
    """(answers, read-out judgment or None) of a case folder or an answers file."""
    path = Path(path)
    if path.is_dir():
        # a run's case folder keeps them in analysis/, a kept copy (doc/data) in the folder itself
        inner = path if (path / "answers.json").is_file() else path / "analysis"
        answers_file, readout_file = inner / "answers.json", inner / "readout.json"
    else:
        answers_file, readout_file = path, path.with_name(path.stem + ".readout.json")
    if not answers_file.is_file():
        raise AnalysisError(f"{answers_file}: no answers (run `python3 -m analysis all` on the case, "
                            f"or scripts/run_matrix.py --analyse)")
    answers = json.loads(answers_file.read_text())
    if not answers.get("case"):
        raise AnalysisError(f"{answers_file}: no case name")
    readout = json.loads(readout_file.read_text()) if readout_file.is_file() else None
    return answers, readout


def _study_folders(root: str | Path | None, what: str) -> list[Path]:
    """The case folders of a study's root (none without a root; a missing root is an error)."""
    if root is None:
        return []
    root = Path(root)
    if not root.is_dir():
        raise AnalysisError(f"{root}: no such {what} study folder")
    return sorted(p for p in root.iterdir() if p.is_dir())


def resolution_studies(root: str | Path | None, preset_dx_mm: float) -> dict:
    """case -> resolution() verdict, for every folder of root with two spacings or more."""
    studies = {}
    for folder in _study_folders(root, "resolution"):
        files = sorted(folder.glob("dx*.json"))
        if len(files) >= 2:
            verdict = resolution(files, preset_dx_mm=preset_dx_mm)
            answers = [json.loads(f.read_text()) for f in files]
            preset = [a for a in answers if a.get("dx_mm") is not None
                      and math.isclose(a["dx_mm"], preset_dx_mm, rel_tol=1e-6)]
            who = identity((preset or answers)[0], folder.name)
            # not JSON: the uncertainty's output names the studies only
            verdict["_identity"] = who
            verdict["_speed"] = (who.get("speed_km_s") if who.from_record else
                                 verdict.get("impact_speed_km_s") or case_speed(folder.name))
            studies[folder.name] = verdict
    return studies


def edge_studies(root: str | Path | None) -> dict:
    """case -> {answer: relative edge bias of the preset plate against the study's}."""
    studies = {}
    for folder in _study_folders(root, "plate-size"):
        preset, study = folder / f"{PRESET_PLATE}.json", folder / f"{STUDY_PLATE}.json"
        if not (preset.is_file() and study.is_file()):
            continue
        a, b = json.loads(preset.read_text()), json.loads(study.read_text())
        biases = {}
        for name in STUDY:
            q, ref = _value(a, name), _value(b, name)
            if q is not None and ref:
                biases[name] = (q - ref) / ref
        # its preset plate is the one a case must have for the bias to be the case's
        studies[folder.name] = {"thickness_mm": a.get("thickness_mm"), "biases": biases,
                                "model": model_of(a),
                                "_identity": identity(a, folder.name, PRESET_PLATE_SETTINGS)}
    return studies


def time_studies(root: str | Path | list | None) -> dict:
    """case -> {"answers": [answers, ...] ordered by time, "readout": judgment at the last time}.

    root may be several study folders (a list, or one string "DIR,DIR,..."): a case studied in
    more than one takes the study that ran longest (its last time the latest)."""
    if isinstance(root, str) and "," in root:
        root = root.split(",")
    roots = root if isinstance(root, (list, tuple)) else [root]
    studies = {}
    for one in roots:
        for folder in _study_folders(one, "read-out time"):
            files = [f for f in folder.glob("*.json") if not f.name.endswith("readout.json")]
            series = sorted((json.loads(f.read_text()) for f in files),
                            key=lambda a: a.get("time_us", math.nan))
            if len(series) < 2:
                continue
            judged = folder / "readout.json"
            study = {"answers": series, "model": model_of(series[-1]),
                     "readout": json.loads(judged.read_text()) if judged.is_file() else None,
                     "_identity": identity(series[-1], folder.name)}
            known = studies.get(folder.name)
            if known is None or (series[-1].get("time_us", -math.inf)
                                 > known["answers"][-1].get("time_us", -math.inf)):
                studies[folder.name] = study
    return studies


def _answers_at(series: list[dict], t: float) -> dict | None:
    """The answers of a time series at t (within 2 %), None when it has none there."""
    nearest = min(series, key=lambda a: abs(a.get("time_us", math.inf) - t))
    return nearest if abs(nearest.get("time_us", math.inf) - t) <= 0.02 * t else None


def time_edge_studies(root: str | Path | None, times: dict, skipped: list | None = None) -> dict:
    """case -> {"thickness_mm", "time_us", "biases": {answer: e_t}}: the case's free-edge run
    against its (held) time study in `times`, at the latest time both reach (the held run's last
    time, or the free run's last where the held one ran longer: the bias is then the one measured
    there, carried to the held run's end). A free-edge case without a held time study in `times`
    has nothing to be compared with and is left out (the report lists the cases used,
    studied_time_edges); so is one whose held study of the same name is of another case (other
    than in its edges: the reason goes to `skipped`)."""
    studies = {}
    for case, free in time_studies(root).items():
        if case not in times:
            continue
        why = alike(free["_identity"], times[case]["_identity"], "free edges of a time study")
        if why:
            if skipped is not None:
                skipped.append(f"free-edge run {case} ({root}): not of the held time study's "
                               f"case ({'; '.join(why)})")
            continue
        t_common = min(times[case]["answers"][-1].get("time_us", math.nan),
                       free["answers"][-1].get("time_us", math.nan))
        held, late = (_answers_at(times[case]["answers"], t_common),
                      _answers_at(free["answers"], t_common))
        if held is None or late is None:
            raise AnalysisError(f"{root}/{case}: the free-edge and the held runs have no answers "
                                f"at the same time (the latest both reach: {t_common:.4g} us)")
        biases = {}
        for name in STUDY:
            q, ref = _value(late, name), _value(held, name)
            if q is not None and ref:
                biases[name] = (q - ref) / ref
        studies[case] = {"thickness_mm": held.get("thickness_mm"), "time_us": t_common,
                         "biases": biases, "model": model_of(held), "_identity": free["_identity"]}
    return studies


def _edge_bias(name: str, thickness_mm, edges: dict) -> tuple[float | None, str | None]:
    """(bias, case) of an answer from an edge study: of the cases of the same plate thickness
    (all of them when none has it), the one of the largest |bias|; (None, None) when no case
    measured the answer."""
    known = [(abs(s["biases"][name]), c) for c, s in edges.items() if name in s["biases"]]
    same = [(b, c) for b, c in known if edges[c]["thickness_mm"] == thickness_mm]
    if not known:
        return None, None
    _, case = max(same or known)
    return edges[case]["biases"][name], case


def _time_floor(name: str, answers: dict) -> float:
    """The read-out rule's floor (analysis.readout.floor_of) of an answer, by its unit; a mass's
    with the plate density of the answers' run record (else the reference geometry's, with a
    warning: analysis.record.legacy_density)."""
    kind = answer(name).kind
    density = None
    if kind == "mass":
        density = record_densities(answers.get("run_record")).get(1) or legacy_density(1)
    return floor_of(kind, answers.get("dx_mm") or 0.0, density)


def window_change(series: list[dict], name: str, window: float = 0.25):
    """(largest |q(t) - q(t_end)|, slope per us) of an answer over the answers files inside the
    read-out window of a time study ordered by time; (None, None) with fewer than two files there
    or a file without the answer. A file counts from the window's start less the 2 % that
    `analysis all --at` allows between the time asked for and the frame's."""
    t_end = series[-1]["time_us"]
    inside = [a for a in series if a.get("time_us", -1) >= (1 - window) * t_end * 0.98]
    values = [_value(a, name) for a in inside]
    if len(inside) < 2 or None in values:
        return None, None
    change = max(abs(v - values[-1]) for v in values)
    span = inside[-1]["time_us"] - inside[0]["time_us"]
    return change, ((values[-1] - values[0]) / span if span > 0 else None)


def time_converged(name: str, late: dict, change: float | None, relative: float = 0.02) -> bool:
    """The read-out rule: the change over the window within the tolerance or the floor."""
    q = _value(late, name)
    return (change is not None and q is not None
            and change <= max(relative * abs(q), _time_floor(name, late)))


def time_judgment(study: dict, name: str) -> tuple[float | None, float | None, bool | None]:
    """(change over the read-out window at t_end, trend per us, converged) of an answer of a time
    study: the rule's own judgment (readout.json) for the quantities it judges, else the same
    test on the answers files inside the window; converged is None when neither can judge it."""
    readout = study["readout"] or {}
    judged = readout.get("quantities", {}).get(name)
    if judged is not None and judged.get("change") is not None:
        return judged["change"], judged.get("trend_per_us"), bool(judged["converged"])
    change, trend = window_change(study["answers"], name, readout.get("window", 0.25))
    if judged is None and change is None:
        return None, None, None
    late = study["answers"][-1]
    return change, trend, time_converged(name, late, change,
                                         readout.get("relative_tolerance", 0.02))


def apply_time(result: "AnswerUncertainty", name: str, preset_time_us: float | None,
               study: dict, edge: tuple[float | None, str | None] = (None, None)) -> None:
    """Carry f and U from the preset's read-out time to the time study's last time; edge is the
    study plate's own edge bias there and the case it comes from (_edge_bias)."""
    series = study["answers"]
    late = series[-1]
    t_end = late.get("time_us")
    if preset_time_us is None or t_end is None:
        return
    early = min(series, key=lambda a: abs(a.get("time_us", math.inf) - preset_time_us))
    if abs(early["time_us"] - preset_time_us) > 0.02 * preset_time_us or early is late:
        raise AnalysisError(f"time study of {late.get('case')}: no answers at the preset's "
                            f"read-out time {preset_time_us:g} us (nearest "
                            f"{early.get('time_us'):.4g} us)")
    q_early, q_late = _value(early, name), _value(late, name)
    if q_late is None:
        return
    change, trend, converged = time_judgment(study, name)
    result.time_late_us, result.time_early, result.time_late = t_end, q_early, q_late
    if name == "crater_diameter_mm" and late.get("crater_ridge_ambiguous"):
        result.time_second_ridge = late.get("crater_second_ridge_diameter_mm")
    result.time_change, result.trend_per_us = change, trend
    result.time_converged = converged is True
    result.estimate_at_preset_time = result.estimate
    f, big_u, q = result.estimate, result.uncertainty or 0.0, result.preset
    parts = []
    if q and f:
        # the late answer is the run's on the study's plate, q_late; the spacing correction the
        # preset needed at its time (f against q) is not measured at t_end: it may scale with
        # the answer (q_late f / q) or stay as it was (q_late + f - q); the answer lies between.
        # Measured from q, not q_early: where the preset's plate and the study's disagree at
        # the preset's time (v10_t4's rear ejecta, 2.3 against 0.24 mg), the study's plate wins
        r = q_late / q
        scaled, shifted = r * f, f + (q_late - q)
        f_t = 0.5 * (scaled + shifted)
        parts = [big_u / f * f_t, 0.5 * abs(scaled - shifted)]
    else:
        # nothing at the preset's time to scale: shifted only, the preset's U kept as it is (a
        # hole that the spacing study closes keeps that study's spread)
        r, f_t = None, max(q_late + (f or 0.0) - (q or 0.0), 0.0)
        parts = [big_u]
        if not big_u:
            result.spacing_method = "none"
    result.time_factor = r
    if change is not None:
        parts.append(change * (f_t / q_late) if r is not None and q_late else change)
    result.time_edge_bias, result.time_edge_from = edge
    if result.time_edge_bias is not None:
        parts.append(abs(result.time_edge_bias) * f_t)
    result.estimate = f_t
    result.uncertainty = math.sqrt(sum(p * p for p in parts)) if parts else None
    if result.uncertainty is not None:
        result.low = max(f_t - result.uncertainty, 0.0)
        result.high = f_t + result.uncertainty


def roundoff_spreads(reference: str | Path | None) -> dict:
    """answer -> (relative, absolute) measured round-off spread of the regression."""
    if reference is None:
        return {}
    tolerances = json.loads(Path(reference).read_text())["tolerances"]
    # the regression's tolerances are named after the answers they cover
    return {name: (tolerances[name].get("rel", 0.0) / 3.0, tolerances[name].get("abs", 0.0) / 3.0)
            for name in STUDY if name in tolerances}


def _value(answers: dict, name: str) -> float | None:
    value = answer_value(answers, name)
    return None if value is None or (isinstance(value, float) and math.isnan(value)) else value


def case_speed(case: str, answers: dict | None = None) -> float | None:
    """A case's impact speed (km/s): its run record's, else its answers' impact_speed_km_s, else
    its name v<s>_t<t>."""
    record = (answers or {}).get("run_record")
    if isinstance(record, dict) and record.get("case", {}).get("speed_km_s") is not None:
        return float(record["case"]["speed_km_s"])
    if answers and answers.get("impact_speed_km_s") is not None:
        return float(answers["impact_speed_km_s"])
    speed, _ = speed_and_thickness(case)
    return None if math.isnan(speed) else speed


def nearest_in_speed(biases: list, speed: float | None, studies: dict) -> list:
    """Of the studied cases' (case, bias), those nearest in impact speed: the nearest at or
    below the speed and the nearest at or above it (one case where a studied case has the
    speed). The spacing bias changes its size and sign with the speed (measured: at 1 km/s the
    front ejecta are a threshold answer that a finer spacing multiplies, at 10 km/s a spray
    that it thins), so a case takes the biases of the regime it lies in, not of all of them.
    Without speeds all are kept."""
    speeds = {c: studies[c].get("_speed") or studies[c].get("impact_speed_km_s") or case_speed(c)
              for c, _ in biases}
    if speed is None or any(v is None for v in speeds.values()):
        return biases
    below = [speeds[c] for c, _ in biases if speeds[c] <= speed]
    above = [speeds[c] for c, _ in biases if speeds[c] >= speed]
    keep = {max(below)} if below else set()
    keep |= {min(above)} if above else set()
    return [(c, b) for c, b in biases if speeds[c] in keep]


def answer_uncertainty(name: str, answers: dict, own_study: dict | None, studies: dict,
                       edges: dict, roundoff: dict, readout: dict | None,
                       time_study: dict | None = None,
                       time_edges: dict | None = None) -> AnswerUncertainty:
    """One answer's estimate and uncertainty from the case's own resolution study (own_study),
    the biases of the studied cases (studies: those alike enough to transfer from), the
    plate-size study (edges), the round-off spreads, and, when the case has a time study, carried
    to its last time (time_edges: the study plate's own edges there); every study given has
    been checked to be of a case alike to this one (choose_studies)."""
    q = _value(answers, name)
    result = AnswerUncertainty(name, q)
    if q is None:
        result.spacing_method = "none"
        if time_study is not None:
            apply_time(result, name, answers.get("time_us"), time_study,
                       _edge_bias(name, answers.get("thickness_mm"), time_edges or {}))
        return result
    # spacing
    own = (own_study or {}).get("quantities", {}).get(name)
    if own is not None and own["method"] != "missing":
        f, u = own["value"], own["uncertainty"]
        result.spacing_method = "studied"
    else:
        biases = [(c, s["quantities"][name]["preset_bias"]) for c, s in sorted(studies.items())
                  if s["quantities"].get(name, {}).get("preset_bias") is not None
                  and s["quantities"][name]["preset_bias"] > -0.99]   # -1: a limit at infinity
        # a perforated plate's biases for a perforated plate, a cratered one's for a cratered one
        same_plate = [(c, b) for c, b in biases
                      if studies[c]["preset_perforated"] == answers.get("perforated")]
        biases = nearest_in_speed(same_plate or biases, case_speed(answers["case"], answers),
                                  studies)
        if not biases or q == 0.0:
            # a relative bias says nothing about an answer that is 0 (no hole, no rear ejecta)
            f, u = q, None
            result.spacing_method = "none"
        else:
            # the studied cases give the direction and the size of the bias there, not its size
            # here: the interval also holds the preset's value itself (b = 0). Each studied case
            # carries its own uncertainty: its converged value lies in f_s +- u_s, so the ratio
            # q_s -> converged lies in (f_s +- u_s) / q_s, and both ends are transferred (a
            # threshold answer whose study spreads by 170 % does not give a 20 % interval here)
            candidates = [q]
            for c, _ in biases:
                studied = studies[c]["quantities"][name]
                ratio = studied["value"] / studied["preset_value"]          # 1 / (1 + b)
                spread = (studied["uncertainty"] or 0.0) / abs(studied["preset_value"])
                candidates += [q * max(ratio - spread, 0.0), q * (ratio + spread)]
            f = 0.5 * (max(candidates) + min(candidates))
            u = 0.5 * (max(candidates) - min(candidates))
            result.spacing_method = "transferred"
            result.transferred_from = [c for c, _ in biases]
    result.estimate = f
    result.spacing_uncertainty = u
    # edges
    result.edge_bias, result.edge_from = _edge_bias(name, answers.get("thickness_mm"), edges)
    # round-off
    if name in roundoff:
        rel, absolute = roundoff[name]
        result.roundoff = max(rel * abs(q), absolute) if q else 0.0
    parts = [u or 0.0, abs(result.edge_bias or 0.0) * abs(f), result.roundoff or 0.0]
    if u is not None or result.edge_bias is not None or result.roundoff is not None:
        result.uncertainty = math.sqrt(sum(p * p for p in parts))
        result.low = max(f - result.uncertainty, 0.0)
        result.high = f + result.uncertainty
    if time_study is not None:
        apply_time(result, name, answers.get("time_us"), time_study,
                   _edge_bias(name, answers.get("thickness_mm"), time_edges or {}))
    elif readout is not None and name in READOUT:
        judged = readout.get("quantities", {}).get(name)
        if judged is not None:
            result.trend_per_us = judged.get("trend_per_us")
            result.time_converged = judged.get("converged")
    return result


@dataclass
class StudyChoice:
    """The studies that count for one case, each of a case alike to it (analysis.record,
    STUDY_KEYS), and why the others do not."""

    own: str | None = None             # its own resolution study
    pool: dict = field(default_factory=dict)        # resolution studies to transfer from
    edges: dict = field(default_factory=dict)       # plate-size studies
    time: str | None = None            # its own read-out time study
    time_edges: dict = field(default_factory=dict)  # free-edge runs of time studies
    no_estimate: list = field(default_factory=list)  # why the case's answers get no estimate
    not_used: list = field(default_factory=list)     # studies given but left out, and why


STUDY_NAMES = {"spacing": "resolution study", "spacing transferred": "resolution studies",
               "plate edges": "plate-size studies", "time": "read-out time study",
               "time edges": "free-edge time studies"}


def _split(me: Identity, studies: dict, kind: str) -> tuple[dict, dict]:
    """(the studies alike to the case for `kind`, {study: [reasons]} of the others)."""
    ok, unlike = {}, {}
    for c, s in studies.items():
        why = alike(me, s["_identity"], kind)
        if why:
            unlike[c] = why
        else:
            ok[c] = s
    return ok, unlike


def _named_first(me: Identity, alike_ones: dict) -> str | None:
    """The case's own study among the alike ones: the one named after it, v<speed>_t<thickness>
    (the layout of the studies), else the first by name."""
    if not alike_ones:
        return None
    return me.base_name if me.base_name in alike_ones else sorted(alike_ones)[0]


def _reasons(kind: str, unlike: dict) -> str:
    """'resolution studies v1_t4, v3_t1: <their differences from the case>', the studies of the
    same differences named together (analysis.record.differences: '... here, ... in <study>',
    'there' for the group)."""
    groups: dict[tuple, list] = {}
    for c in sorted(unlike):
        key = tuple(r.replace(f" in {c}", " there") for r in unlike[c])
        groups.setdefault(key, []).append(c)
    return "; ".join(f"{STUDY_NAMES[kind]} {', '.join(names)}: {', '.join(why)}"
                     for why, names in groups.items())


def choose_studies(me: Identity, dx_mm, preset_dx_mm: float, studies: dict, edges: dict,
                   times: dict, time_edges: dict) -> StudyChoice:
    """The studies of each kind that count for the case (module docstring, "alike"): a study of
    another case is never applied. Without an alike resolution study (own or to transfer from)
    the case's answers get no estimate; plate-size, time and free-edge studies that are not
    alike are left out, their part of the uncertainty with them, and listed."""
    choice = StudyChoice()
    own_ok, _ = _split(me, studies, "spacing")
    choice.own = _named_first(me, own_ok)
    pool, unlike = _split(me, {c: s for c, s in studies.items() if c != choice.own},
                          "spacing transferred")
    if pool and dx_mm is not None and not math.isclose(dx_mm, preset_dx_mm, rel_tol=1e-6):
        # the transferred biases are those of the preset spacing, not of this case's
        unlike.update({c: [f"dx_mm {dx_mm:g} mm here: the transferred biases are those of the "
                           f"preset spacing, {preset_dx_mm:g} mm"] for c in pool})
        pool = {}
    choice.pool = pool
    if studies and choice.own is None and not pool:
        choice.no_estimate.append(_reasons("spacing transferred", unlike))
    elif unlike and choice.own is None:
        choice.not_used.append(_reasons("spacing transferred", unlike))
    choice.edges, unlike = _split(me, edges, "plate edges")
    if unlike and not choice.no_estimate:
        choice.not_used.append(_reasons("plate edges", unlike) + " (no plate-edge part in U)")
    time_ok, time_unlike = _split(me, times, "time")
    choice.time = _named_first(me, time_ok)
    if choice.no_estimate:
        choice.time = None
    elif choice.time is None and me.base_name in time_unlike:
        choice.not_used.append(_reasons("time", {me.base_name: time_unlike[me.base_name]})
                               + " (the answers stay at the preset's time)")
    if choice.time is not None:
        choice.time_edges, unlike = _split(me, time_edges, "time edges")
        if unlike:
            choice.not_used.append(_reasons("time edges", unlike)
                                   + " (no part of the study plate's own edges in U_t)")
    return choice


def uncertainty(cases: list, resolution_root=None, plate_root=None, reference=None,
                preset_dx_mm: float = 0.125, time_root=None, time_edge_root=None) -> dict:
    studies = resolution_studies(resolution_root, preset_dx_mm)
    edges = edge_studies(plate_root)
    roundoff = roundoff_spreads(reference)
    times = time_studies(time_root)
    skipped: list[str] = []
    time_edges = time_edge_studies(time_edge_root, times, skipped) if times else {}
    rows, without_record = {}, []
    for path in cases:
        answers, readout = load_case_answers(path)
        if answers["case"] in rows:
            raise AnalysisError(f"case {answers['case']} given twice ({path})")
        me = identity(answers)
        if not me.from_record:
            without_record.append(answers["case"])
        model = model_of(answers)
        # only studies of alike cases count (the model among the settings); the round-off
        # spreads are the 3D regression's
        choice = choose_studies(me, answers.get("dx_mm"), preset_dx_mm, studies, edges, times,
                                time_edges)
        m_roundoff = roundoff if model == "3d" else {}
        own = studies[choice.own] if choice.own else None
        time_study = times[choice.time] if choice.time else None
        late = time_study["answers"][-1] if time_study else None
        refused = {n: r for n, r in (answers.get("needs_3d") or {}).items() if n in STUDY}

        def one(name):
            if name in refused:
                return AnswerUncertainty(name, None, spacing_method="none")
            if choice.no_estimate:
                return AnswerUncertainty(name, _value(answers, name), spacing_method=NO_ALIKE)
            return answer_uncertainty(name, answers, own, choice.pool, choice.edges, m_roundoff,
                                      readout, time_study, choice.time_edges)
        rows[answers["case"]] = {
            "perforated": answers.get("perforated"),
            "time_us": answers.get("time_us"),
            "model": model,
            "perforated_late": late.get("perforated") if late else None,
            "time_late_us": late.get("time_us") if late else None,
            "answers": {name: asdict(one(name)) for name in STUDY},
            **({"needs_3d": refused} if refused else {}),
            **({"no_estimate": "; ".join(choice.no_estimate)} if choice.no_estimate else {}),
            **({"studies_not_used": choice.not_used} if choice.not_used else {})}
    ordered = dict(sorted(rows.items(), key=lambda item: _case_key(item[0])))
    notes = skipped[:]
    if without_record:
        notes.append(f"{len(without_record)} case(s) without a run record "
                     f"({', '.join(without_record)}): matched to the studies by their names "
                     f"v<speed>_t<thickness>, their spacing and model, and taken as of the "
                     f"reference geometry (1 mm sphere, literature materials, square plate, held "
                     f"edges)")
    return {"preset_dx_mm": preset_dx_mm, "studied_spacing": sorted(studies),
            "studied_edges": sorted(edges), "studied_time": sorted(times),
            "studied_time_edges": sorted(time_edges), "cases": ordered,
            **({"notes": notes} if notes else {})}


def _case_key(case: str):
    match = re.fullmatch(r"v([0-9.]+)_t([0-9.]+)", case)
    return (float(match[2]), float(match[1])) if match else (math.inf, case)


def _cell(a: dict) -> str:
    preset = "-" if a["preset"] is None else f"{a['preset']:.3g}"
    if a["spacing_method"] == NO_ALIKE:
        return f"{preset} (no estimate)"
    if a["estimate"] is None:
        return preset
    if not a["preset"] and not a["estimate"]:
        return "0"
    if a["uncertainty"] is None:
        return f"{preset} (no estimate)"
    mark = {"studied": "", "transferred": "t", "none": "q"}[a["spacing_method"]]
    if a["time_late_us"] is not None:
        mark += f" @{a['time_late_us']:.3g}"
    if a.get("time_second_ridge") is not None:
        mark += f" (2 ridges: {a['time_second_ridge']:.3g})"
    moving = ""
    if a["time_converged"] is False:
        trend = a["trend_per_us"]
        moving = f"* ({trend:+.2g}/us)" if trend is not None else "*"
    return f"{preset} -> {a['estimate']:.3g} +- {a['uncertainty']:.2g}{mark}{moving}"


def markdown(result: dict) -> str:
    """One row per case: each answer as `preset -> estimate +- U`."""
    head = ["case", "perforated"] + [answer(name).title("column") for name in STUDY]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for case, row in result["cases"].items():
        perforated = {True: "yes", False: "no"}.get(row["perforated"], "-")
        if row.get("time_late_us") is not None and row["perforated_late"] != row["perforated"]:
            late = {True: "yes", False: "no"}.get(row["perforated_late"], "-")
            perforated += f" ({late} @{row['time_late_us']:.3g})"
        cells = [case, perforated]
        cells += [NEEDS_3D if name in row.get("needs_3d", {}) else _cell(row["answers"][name])
                  for name in STUDY]
        lines.append("| " + " | ".join(cells) + " |")
    lines.append("")
    lines.append("`q -> f +- U`: the preset's value, the estimate of the converged answer and its "
                 "combined uncertainty (spacing, plate edges, round-off). t: spacing bias "
                 f"transferred from the studied cases ({', '.join(result['studied_spacing'])}) "
                 "alike in perforation and nearest in speed; "
                 "q: no spacing estimate; *: still moving at the read-out time (analysis readout), "
                 "with its trend over the read-out window where the window has two frames.")
    unlike = [(case, row) for case, row in result["cases"].items()
              if row.get("no_estimate") or row.get("studies_not_used")]
    if unlike:
        lines.append("")
        lines.append("Studies are applied only to cases alike to theirs (doc/analysis.md, section "
                     "Uncertainty, \"Alike\"):")
        for case, row in unlike:
            if row.get("no_estimate"):
                lines.append(f"* {case}: no estimate: {row['no_estimate']}")
            for text in row.get("studies_not_used", []):
                lines.append(f"* {case}: not used: {text}")
    if any(row.get("model") == "rz" for row in result["cases"].values()):
        lines.append("")
        lines.append("Axisymmetric cases draw only on studies of the axisymmetric model (and on no "
                     "round-off spread: the regression's is the 3D model's); they have no "
                     f"witness-plate scars ({NEEDS_3D}).")
    if result.get("studied_time"):
        lines.append("")
        lines.append("@T: carried to T us by the case's own time study on the study's plate "
                     f"({', '.join(result['studied_time'])}): with q(T) that run's value at T, f "
                     "between f q(T) / q and q(T) + f - q (the spacing correction of the preset's "
                     "time as a factor or as an offset), U with half their difference and the "
                     "run's change over the read-out window"
                     + (" and the study plate's own edge bias at T, free against held edges, from "
                        f"{', '.join(result['studied_time_edges'])} (the largest of the same plate "
                        "thickness, else of all)" if result.get("studied_time_edges") else "")
                     + "; * then means still moving at T (not converged by the read-out rule).")
    if any(row["answers"]["crater_diameter_mm"].get("time_second_ridge") is not None
           for row in result["cases"].values()):
        lines.append("")
        lines.append("(2 ridges: D): the crater at T has a second ridge (analysis crater, "
                     "crater_ridge_ambiguous): its value is the higher ridge's diameter, D the "
                     "other's, and which one is the crater's rim the profile cannot settle.")
    return "\n".join(lines) + "\n"

"""Convergence in the particle spacing: what each answer tends to, or its uncertainty.

A resolution study runs one case at several spacings dx (`scripts/run_matrix.py --var dx=...`,
one --out per spacing) and analyses each (`python3 -m analysis all`, or run_matrix --analyse,
which writes <case>/analysis/answers.json). `python3 -m analysis resolution <case folders>`
reads those answers and, per quantity, from the three finest spacings dx1 > dx2 > dx3 with
values f1, f2, f3:

* **monotone** (f2 - f1 and f3 - f2 non-zero and of one sign): Richardson extrapolation to
  dx = 0, f = f3 + (f3 - f2) dx3^p / (dx2^p - dx3^p), with the observed order p solved from
  (f2 - f1) / (f3 - f2) = (dx1^p - dx2^p) / (dx2^p - dx3^p); an order above 2 is taken as 2
  (a larger correction than the true one: the conservative side). The uncertainty is |f - f3|:
  the part of the answer the finest run has not reached.
* **diverging** (monotone, but no order of at least 0.5 fits: the changes do not shrink, or
  shrink more slowly than dx^0.5, so the spacings are not in the asymptotic range and an
  extrapolation would amplify the last change; with the study's refinement ratios of 1.2 to 1.33
  an order of 0.5 adds 6.5 to 10.5 times it, and took a scar diameter below 0): the value is f3 and
  the uncertainty the spread (max - min) of the three;
* **not monotone**: the value is f3 and the uncertainty the spread (max - min) of the three.
* **converged** when the last refinement moved the answer by at most the tolerance (relative
  to f3, default 2 %, as the read-out rule in time).
* the **bias** of a preset spacing (default 0.125 mm, quick): (f_preset - f) / f.

The folders must hold one case: answers with a run record (`run_record`, analysis.record) the
same settings but the spacing (their folder names may differ: v3_t1, v3_t1_dx0.1), answers
without one the same case name.

With two spacings only: the value is the finer one and the uncertainty their difference.
Roache's grid convergence index (J. Fluids Eng. 116 (1994) 405; Celik et al., J. Fluids Eng.
130 (2008) 078001) is the same extrapolation with a safety factor; we report the bare
difference and say so.
"""
from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path

from scipy.optimize import brentq

from analysis.answers import STUDY, answer
from analysis.case import AnalysisError
from analysis.record import alike, identity

ORDER_BOUNDS = (0.5, 2.0)


@dataclass
class QuantityResolution:
    name: str
    dx_mm: list
    values: list
    value: float | None = None           # extrapolated (monotone) or the finest
    uncertainty: float | None = None
    method: str = ""                     # extrapolated | spread | missing
    order: float | None = None           # observed order p (monotone)
    converged: bool = False
    last_change: float | None = None     # |f3 - f2| / |f3|
    preset_value: float | None = None
    preset_bias: float | None = None     # (f_preset - value) / value


def observed_order(dx: tuple, f: tuple) -> float | None:
    """p with (f2 - f1) / (f3 - f2) = (dx1^p - dx2^p) / (dx2^p - dx3^p), or None if no p in
    (0.05, 20) fits (changes that do not shrink with dx)."""
    ratio = (f[1] - f[0]) / (f[2] - f[1])

    def mismatch(p):
        return (dx[0] ** p - dx[1] ** p) / (dx[1] ** p - dx[2] ** p) - ratio

    lo, hi = 0.05, 20.0
    try:
        if mismatch(lo) * mismatch(hi) > 0.0:
            return None
        return brentq(mismatch, lo, hi, xtol=1e-10)
    except (ValueError, ZeroDivisionError, OverflowError):
        return None


def estimate(name: str, dx_mm: list, values: list, tolerance: float = 0.02,
             preset_dx_mm: float | None = 0.125) -> QuantityResolution:
    """The resolution verdict of one quantity from its values at the spacings dx_mm."""
    pairs = sorted(zip(dx_mm, values), key=lambda p: -p[0])
    result = QuantityResolution(name, [p[0] for p in pairs], [p[1] for p in pairs])
    known = [(d, v) for d, v in pairs if v is not None]
    if len(known) < 2 or len(known) < len(pairs):
        result.method = "missing"
        return result
    finest = known[-3:]
    dx = tuple(d for d, _ in finest)
    f = tuple(v for _, v in finest)
    f_fine = f[-1]
    monotone = len(finest) == 3 and (f[1] - f[0]) * (f[2] - f[1]) > 0.0
    p = observed_order(dx, f) if monotone else None
    if p is not None and p < ORDER_BOUNDS[0]:
        p = None                  # changes that shrink too slowly: not in the asymptotic range
    if p is not None:
        p = min(p, ORDER_BOUNDS[1])
        result.order = p
        result.value = f[2] + (f[2] - f[1]) * dx[2] ** p / (dx[1] ** p - dx[2] ** p)
        result.uncertainty = abs(result.value - f[2])
        result.method = "extrapolated"
    else:
        # not monotone, or monotone with changes that grow (no order fits): the spread
        result.value = f_fine
        result.uncertainty = max(f) - min(f)
        result.method = "diverging" if monotone else "spread"
    change = abs(f[-1] - f[-2])
    result.last_change = change / abs(f_fine) if f_fine != 0.0 else (0.0 if change == 0 else math.inf)
    result.converged = result.last_change <= tolerance
    if preset_dx_mm is not None:
        for d, v in known:
            if math.isclose(d, preset_dx_mm, rel_tol=1e-6):
                result.preset_value = v
                if result.value:
                    result.preset_bias = (v - result.value) / result.value
    return result


def load_answers(folder: str | Path) -> dict:
    """<folder>/analysis/answers.json, or <folder> itself if it is the file."""
    path = Path(folder)
    if path.is_dir():
        path = path / "analysis" / "answers.json"
    if not path.is_file():
        raise AnalysisError(f"{path}: no answers.json (run `python3 -m analysis all` on the case, "
                            f"or scripts/run_matrix.py --analyse)")
    answers = json.loads(path.read_text())
    if answers.get("dx_mm") is None:
        raise AnalysisError(f"{path}: no dx_mm")
    return answers


def model_of(answers: dict) -> str:
    """'rz' for answers of the axisymmetric model, '3d' for the others (the half and quarter
    models are analysed as the full model they mirror): studies of one model say nothing about
    the other's spacing, plate or time biases."""
    return "rz" if answers.get("symmetry") == "axisymmetric" else "3d"


def answer_value(answers: dict, name: str):
    """The answer `name` of one case's answers; a plate that is not perforated has a hole of 0."""
    value = answers.get(name)
    if name == "hole_diameter_mm" and value is None and answers.get("perforated") is False:
        return 0.0
    return value


def resolution(folders: list, tolerance: float = 0.02,
               preset_dx_mm: float | None = 0.125) -> dict:
    """Per quantity, the verdict over the case folders (one case at several spacings)."""
    answers = [load_answers(folder) for folder in folders]
    who = [identity(a) for a in answers]
    if any(w.from_record for w in who):
        # one case: the same settings but the spacing, from the run records (the folder names
        # differ: v3_t1, v3_t1_dx0.1, ...)
        for other in who[1:]:
            why = alike(who[0], other, "spacing")
            if why:
                raise AnalysisError(f"the folders hold different cases ({who[0].name} and "
                                    f"{other.name}: {'; '.join(why)}): a resolution study is one "
                                    f"case at several spacings")
        case_name = who[0].base_name
    else:
        # answers older than the run record: one case name
        cases = {a.get("case") for a in answers}
        if len(cases) > 1:
            raise AnalysisError(f"the folders hold different cases {sorted(map(str, cases))}: a "
                                f"resolution study is one case at several spacings")
        case_name = answers[0].get("case")
    models = {model_of(a) for a in answers}
    if len(models) > 1:
        raise AnalysisError("the folders mix the axisymmetric model's answers and the 3D model's: "
                            "a resolution study is one model at several spacings")
    dx = [a["dx_mm"] for a in answers]
    if len(set(dx)) < len(dx):
        raise AnalysisError(f"two folders have the same spacing (dx {sorted(dx)} mm)")
    if len(dx) < 2:
        raise AnalysisError("a resolution study needs at least two spacings")
    quantities = {}
    for name in STUDY:              # the study's answers (analysis.answers)
        values = [answer_value(a, name) for a in answers]
        quantities[name] = asdict(estimate(name, dx, values, tolerance, preset_dx_mm))
    preset = [a for a in answers if preset_dx_mm is not None
              and math.isclose(a["dx_mm"], preset_dx_mm, rel_tol=1e-6)]
    return {"case": case_name, "impact_speed_km_s": answers[0].get("impact_speed_km_s"),
            "dx_mm": sorted(dx, reverse=True),
            "tolerance": tolerance, "preset_dx_mm": preset_dx_mm, "model": models.pop(),
            "preset_perforated": preset[0].get("perforated") if preset else None,
            "quantities": quantities}


def markdown(result: dict) -> str:
    """One row per quantity: values at each spacing (coarse to fine), the estimate and verdicts."""
    dx = result["dx_mm"]
    head = (["quantity"] + [f"dx {d:g}" for d in dx]
            + ["estimate", "+-", "method (order)", "last change", "preset bias"])
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for name, q in result["quantities"].items():
        by_dx = dict(zip(q["dx_mm"], q["values"]))
        cells = [answer(name).title("row")]
        cells += [f"{by_dx[d]:.3g}" if by_dx.get(d) is not None else "-" for d in dx]
        if q["method"] == "missing":
            cells += ["-", "-", "missing", "-", "-"]
        else:
            order = f" ({q['order']:.2g})" if q["order"] is not None else ""
            bias = f"{100 * q['preset_bias']:+.0f} %" if q["preset_bias"] is not None else "-"
            cells += [f"{q['value']:.3g}", f"{q['uncertainty']:.2g}", q["method"] + order,
                      f"{100 * q['last_change']:.1f} %" + ("" if q["converged"] else " (not conv.)"),
                      bias]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"

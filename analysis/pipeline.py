"""All measures of one case in one pass: crater, ejecta (+ log cross-check), witness plates,
debris cloud; optionally their PNG plots and fragment tables (used by `all` and `matrix`).

The summary ends with `run_record`, the case folder's run record (run.json: every setting of the
run; null for a folder without one).

Output files in `out` (when given), named after the case: <name>_crater.png, <name>_scars.png,
<name>_front_fragments.csv, <name>_rear_fragments.csv, <name>_cloud.png and, in 3D,
<name>_size_distribution.csv (the ejecta fragments' cumulative size distribution of ISO 11227,
analysis.iso11227).

The axisymmetric model has no witness plates nor fragment counts: those answers are NotMeasured
(null in JSON, "needs 3D (axisymmetric model)" in tables), `needs_3d` maps each of them to the
reason, and no scar map nor fragment table is written.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

from analysis.case import AnalysisError, Case, symmetry_of
from analysis.cloud import debris_cloud, plot_cloud
from analysis.crater import measure_crater, plot_crater, ridge_warning
from analysis.ejecta import cross_check, ejecta_masses
from analysis.iso11227 import iso11227, write_distribution_csv
from analysis.table import NotMeasured
from analysis.witness import (SIDES, plot_scar_map, refused_summary, witness_plate,
                              write_fragments_csv)


LOG_TOLERANCE = 1e-6    # largest relative difference of dump and log of the same run (round-off)


@dataclass
class Options:
    crater: dict = field(default_factory=dict)     # keywords of measure_crater
    witness: dict = field(default_factory=dict)    # keywords of witness_plate
    cloud: dict = field(default_factory=dict)      # keywords of debris_cloud
    cloud_plot: dict = field(default_factory=dict) # keywords of plot_cloud
    check: bool = True                             # cross-check the ejecta with the log
    fast_speed: float = 100.0                      # m/s, the ejecta's fast part
    plots: bool = True


def case_header(case: Case) -> dict[str, object]:
    f = case.frame
    return {"case": case.name,
            "step": f.timestep,
            "time_us": f.time * 1e6 if f.time is not None else math.nan,
            "particles": f.natoms,
            "symmetry": symmetry_of(case)[0],
            "model_particles": f.natoms // symmetry_of(case)[1],
            "impact_speed_km_s": case.impact_speed * 1e-3,
            "thickness_mm": case.geometry.thickness * 1e3,
            "dx_mm": case.geometry.dx * 1e3}


def check_summary(rows) -> dict[str, object]:
    worst = max(rows, key=lambda r: abs(r.relative))
    return {"log_check_max_rel_diff": abs(worst.relative), "log_check_worst": worst.quantity}


def check_warning(case: Case, rows) -> str | None:
    """A warning when the log's compute sph/ejecta values do not match the dump's."""
    worst = max(rows, key=lambda r: abs(r.relative))
    if abs(worst.relative) <= LOG_TOLERANCE:
        return None
    return (f"{case.log}: the log's {worst.quantity} at timestep {case.frame.timestep} is "
            f"{worst.log:.6g}, the dump's {worst.dump:.6g} (relative difference "
            f"{abs(worst.relative):.2g}): the log is probably of another run; give the case's "
            f"own log with --log (or --no-check)")


def analyse(case: Case, options: Options | None = None, out: str | Path | None = None) -> dict:
    """Summary of every measure of the case (display units in the keys); writes plots to out."""
    options = options or Options()
    out = Path(out) if out is not None else None
    summary = case_header(case)
    crater = measure_crater(case, **options.crater)
    summary.update(crater.summary())
    if warning := ridge_warning(case, crater):
        case.warnings.append(warning)
    masses = ejecta_masses(case, options.fast_speed)
    summary.update(masses.summary())
    if options.check:
        if case.log_info is None:
            summary.update({"log_check_max_rel_diff": math.nan, "log_check_worst": "no log"})
        else:
            try:
                rows = cross_check(case, masses)
                summary.update(check_summary(rows))
                warning = check_warning(case, rows)
                if warning:
                    case.warnings.append(warning)
            except AnalysisError as err:
                summary.update({"log_check_max_rel_diff": math.nan, "log_check_worst": str(err)})
    plates = [] if case.axisymmetric else [witness_plate(case, side, **options.witness)
                                           for side in SIDES]
    for plate in plates:
        summary.update(plate.summary())
    if case.axisymmetric:
        for side in SIDES:
            summary.update(refused_summary(side))
    cloud = debris_cloud(case, **options.cloud)
    summary.update(cloud.summary())
    try:
        iso = iso11227(case, masses=masses)
        summary.update(iso.summary())
    except AnalysisError as err:     # no projectile in the first frame: no ratios, the rest stands
        iso = None
        summary["iso11227_note"] = str(err)
    add_reasons(summary)
    # the case's settings, so that whoever reads the answers knows what case they are of
    # (null for a folder older than the run record)
    summary["run_record"] = case.record
    if out is not None:
        if options.plots:
            plot_crater(case, crater, out / f"{case.name}_crater.png",
                        slab=options.crater.get("slab"))
            if plates:
                plot_scar_map(plates, out / f"{case.name}_scars.png", case.label)
            plot_cloud(case, out / f"{case.name}_cloud.png", result=cloud, **options.cloud_plot)
        for plate in plates:
            write_fragments_csv(plate, out / f"{case.name}_{plate.side}_fragments.csv")
        if iso is not None and iso.distributions:
            write_distribution_csv(iso, out / f"{case.name}_size_distribution.csv")
    return summary


def add_reasons(summary: dict) -> dict:
    """summary["needs_3d"] = {answer: reason} of its NotMeasured answers (none: no key)."""
    reasons = {k: v.reason for k, v in summary.items() if isinstance(v, NotMeasured)}
    if reasons:
        summary["needs_3d"] = reasons
    return summary

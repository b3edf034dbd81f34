"""The test matrix: every case folder of a glob, one table, the study's three trend plots.

`run_matrix(["runs/v*_t*"], out)` analyses every folder the patterns match (sorted by name;
each with a log and a dump, see `analysis.case`) with `analysis.pipeline.analyse`, and writes

    out/matrix.csv, out/matrix.md         one row per case (display units in the column names)
    out/crater_diameter.png               front crater diameter vs impact speed  (Fig. 6)
    out/ejecta_mass.png                   front (solid) and rear (dashed) ejecta mass  (Fig. 7)
    out/front_scar.png                    largest front witness-plate scar  (Fig. 8)
    out/cases/<name>_*.png, *.csv          the per-case plots and fragment tables

one line per plate thickness in each plot. Speed (km/s) and thickness (mm) of a case come from
its run record (run.json), which also gives the row its diameter, plate side and shape, edges,
materials and physics keywords. A folder without one (older than the record; a note says so)
takes them from its folder name, matched by `name_pattern` (default `v<speed>_t<thickness>`,
e.g. `v5_t1`, `v3.5_t2`: groups `speed` and `thickness`), else from the data: -mean vz of the
projectile in the first frame and z_front - z_rear + dx. A case that fails is reported (column `error`) and the
others are still analysed.

Cases of the axisymmetric model have no witness plates nor fragment counts: their cells read
"needs 3D (axisymmetric model)" (analysis.table.NotMeasured; the reasons are in each case's
answers, `needs_3d`), and a trend plot with nothing else to show says so.
"""
from __future__ import annotations

import glob
import math
import sys
from pathlib import Path

from analysis.answers import MATRIX, answer
from analysis.case import load_case
from analysis.pipeline import Options, analyse
from analysis.record import NAME_PATTERN, speed_and_thickness  # noqa: F401 (used by others)
from analysis.table import NotMeasured, write_csv, write_markdown


# the case, its speed and thickness (from its run record), the answers (analysis.answers.MATRIX)
TABLE_COLUMNS = ["case", "speed_km_s", "thickness_mm", *MATRIX, "error"]


def case_folders(patterns: list[str]) -> list[Path]:
    found = {Path(p) for pattern in patterns for p in glob.glob(pattern) if Path(p).is_dir()}
    return sorted(found, key=lambda p: str(p))


def run_matrix(patterns: list[str], out: str | Path, name_pattern: str = NAME_PATTERN,
               options: Options | None = None, load: dict | None = None,
               progress: bool | None = None, log=sys.stderr) -> tuple[list[dict], int]:
    """Analyse every case folder; write the table and the plots. Returns (rows, failures)."""
    out = Path(out)
    folders = case_folders(patterns)
    if not folders:
        raise FileNotFoundError(f"no case folder matches {' '.join(patterns)}")
    rows, failures = [], 0
    for folder in folders:
        speed, thickness = speed_and_thickness(folder.name, name_pattern)
        row = {"case": folder.name, "speed_km_s": speed, "thickness_mm": thickness}
        try:
            case = load_case(folder, progress=progress, **(load or {}))
            summary = analyse(case, options, out / "cases")
            for text in case.warnings:
                print(f"analysis matrix: {folder}: warning: {text}", file=log)
            if case.record is not None:
                # the settings the case was run with, never its folder's name
                row.update(record_columns(case.record))
            else:
                print(f"analysis matrix: {folder}: note: no run record (run.json): speed and "
                      f"thickness from the folder name, else from the data", file=log)
            if math.isnan(row["speed_km_s"]):
                row["speed_km_s"] = round(summary["impact_speed_km_s"], 3)
            if math.isnan(row["thickness_mm"]):
                row["thickness_mm"] = round(summary["thickness_mm"], 3)
            # needs_3d (the reasons of the NotMeasured cells) and the record stay in the case's
            # own answers
            row.update({k: v for k, v in summary.items()
                        if k not in row and k not in ("needs_3d", "run_record")})
            row["error"] = ""
        except (OSError, ValueError) as err:
            failures += 1
            row["error"] = str(err)
            print(f"analysis matrix: {folder}: error: {err}", file=log)
        rows.append(row)
    rows.sort(key=lambda r: (_num(r["thickness_mm"]), _num(r["speed_km_s"]), r["case"]))
    ordered = [{c: r.get(c) for c in TABLE_COLUMNS} for r in rows]
    write_csv(rows, out / "matrix.csv")
    write_markdown(ordered, out / "matrix.md", "Impact matrix")
    plot_trends(rows, out)
    return rows, failures


def record_columns(record: dict) -> dict:
    """The columns of a case's row from its run record: speed, thickness and the other settings
    that tell cases apart (diameter, side, plate, edges, materials, physics)."""
    case, physics = record["case"], record.get("physics", {})
    columns = {"speed_km_s": float(case["speed_km_s"]), "thickness_mm": float(case["thickness_mm"])}
    for key in ("diameter_mm", "side_mm", "plate", "edges", "materials"):
        if key in case:
            columns[key] = case[key]
    columns.update({key: physics[key] for key in ("temperature", "melt", "spall", "softening")
                    if key in physics})
    return columns


def _num(value) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        return math.inf
    return math.inf if math.isnan(v) else v


def plot_trends(rows: list[dict], out: str | Path) -> list[Path]:
    """The three trend plots vs impact speed, one line per plate thickness."""
    from analysis.plotting import new_figure, save
    out = Path(out)
    thicknesses = sorted({_num(r["thickness_mm"]) for r in rows})
    specs = [("crater_diameter.png", answer("crater_diameter_mm").title(),
              [("crater_diameter_mm", "-")]),
             ("ejecta_mass.png", "ejecta mass (mg)",
              [("front_ejecta_mass_mg", "-"), ("rear_ejecta_mass_mg", "--")]),
             ("front_scar.png", "largest front scar diameter (mm)",
              [("front_wp_largest_scar_mm", "-")])]
    paths = []
    for name, label, series in specs:
        figure = new_figure(6.0, 4.5)
        ax = figure.subplots()
        for k, t in enumerate(thicknesses):
            mine = sorted((r for r in rows if _num(r["thickness_mm"]) == t),
                          key=lambda r: _num(r["speed_km_s"]))
            colour = f"C{k % 10}"
            for key, style in series:
                points = [(_num(r["speed_km_s"]), _num(r.get(key))) for r in mine]
                points = [(s, v) for s, v in points if math.isfinite(s) and math.isfinite(v)]
                if not points:
                    continue
                tag = f"t = {t:g} mm" if math.isfinite(t) else "t = ?"
                if len(series) > 1:
                    tag += " " + key.split("_")[0]
                ax.plot([p[0] for p in points], [p[1] for p in points], style, color=colour,
                        label=tag, marker="o" if style == "-" else "s",
                        mfc=colour if style == "-" else "none")
        refused = [r.get(key) for r in rows for key, _ in series
                   if isinstance(r.get(key), NotMeasured)]
        if refused and not ax.get_lines():
            ax.text(0.5, 0.5, refused[0].label, transform=ax.transAxes, ha="center", va="center")
        ax.set_xlabel(answer("impact_speed_km_s").title())
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8)
        paths.append(save(figure, out / name))
    return paths

"""The answers: every quantity of a case that a table, a study or the demo reports, named once.

An answer is a key of the case's answers (`python3 -m analysis all --json`, the
`analysis/answers.json` of scripts/run_matrix.py --analyse), with its unit and its name in
three widths:

    label    what it is, in words, for a line of its own    "largest front witness-plate scar"
    row      a row of a study's table (resolution, RZ vs 3D)  "largest front scar"
    column   a column of a wide table (uncertainty, time)    "front scar"

`title()` adds the unit: "front scar (mm)". The measures (analysis/crater.py, ejecta.py,
witness.py, cloud.py) compute the answers; this module only names them, and the groups below
say which answers each table or study reports, in its order:

    SUMMARY     the one-case summary of `python3 -m analysis answers` (scripts/demo.sh)
    STUDY       the study's answers: the resolution study and the uncertainty
    READOUT     the answers the read-out rule judges in simulated time (analysis readout)
    TIME_STUDY  the columns of the read-out time study's table (scripts/time_study_table.py)
    RZ_VS_3D    the rows of the axisymmetric-against-3D comparison (scripts/compare_rz_3d.py)
    MATRIX      the answer columns of the matrix table (analysis matrix, matrix.md)

Importing nothing else of the package, it can be used by every layer.
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Answer:
    key: str                  # its name in the answers
    label: str                # in words, for a line of its own
    unit: str                 # mm, mg, km/s, us; "" for a yes/no, a count, a status
    row: str = ""             # in a study's rows (default: label)
    column: str = ""          # in a wide table's header (default: row)
    fmt: str = ".3g"          # how a value is printed (format spec)

    @property
    def kind(self) -> str:
        """length, mass, speed, time or other: the read-out rule's floor depends on it."""
        return {"mm": "length", "mg": "mass", "km/s": "speed", "us": "time"}.get(self.unit, "other")

    def title(self, width: str = "label") -> str:
        """The name of `width` (label, row or column) with the unit: 'front scar (mm)'."""
        name = {"label": self.label, "row": self.row or self.label,
                "column": self.column or self.row or self.label}[width]
        return f"{name} ({self.unit})" if self.unit else name

    def format(self, value) -> str:
        """A value as the summary prints it: yes/no for a flag, fmt for a number, - for none."""
        if value is None:
            return "-"
        if isinstance(value, bool):
            return "yes" if value else "no"
        if isinstance(value, (int, float)):
            return format(value, self.fmt)
        return str(value)


_ALL = (
    Answer("impact_speed_km_s", "impact speed", "km/s"),
    Answer("thickness_mm", "plate thickness", "mm"),
    Answer("time_us", "simulated time", "us"),
    Answer("crater_diameter_mm", "front crater diameter", "mm", column="crater"),
    Answer("crater_surface_diameter_mm", "front crater diameter at the original surface", "mm",
           row="crater diameter at the surface", column="crater at surface"),
    Answer("crater_diameter_x_mm", "front crater diameter, x-z section", "mm"),
    Answer("crater_diameter_y_mm", "front crater diameter, y-z section", "mm"),
    Answer("crater_second_ridge_diameter_mm", "second ridge diameter", "mm"),
    Answer("crater_depth_mm", "crater depth", "mm"),
    Answer("crater_depth_status", "crater depth status", ""),
    Answer("crater_intact_depth_mm", "intact-floor depth", "mm"),
    Answer("crater_max_depth_mm", "deepest crater depth (rings centred on the deepest floor)", "mm"),
    Answer("perforated", "perforated", ""),
    Answer("hole_diameter_mm", "hole diameter", "mm", column="hole"),
    Answer("rear_crater_diameter_mm", "rear crater diameter", "mm"),
    Answer("rear_bulge_height_mm", "rear bulge height", "mm", column="rear bulge"),
    Answer("rear_bulge_radius_mm", "rear bulge radius", "mm"),
    Answer("rear_bulge_diameter_mm", "rear bulge diameter", "mm"),
    Answer("front_ejecta_mass_mg", "front ejecta mass", "mg", row="front ejecta"),
    Answer("rear_ejecta_mass_mg", "rear ejecta mass", "mg", row="rear ejecta"),
    Answer("front_fast_ejecta_mass_mg", "front ejecta mass faster than 0.1 km/s", "mg",
           row="front ejecta > 0.1 km/s", column="front, > 0.1 km/s"),
    Answer("rear_fast_ejecta_mass_mg", "rear ejecta mass faster than 0.1 km/s", "mg",
           row="rear ejecta > 0.1 km/s", column="rear, > 0.1 km/s"),
    Answer("lodged_mass_mg", "lodged debris mass (loose in the plate, slower than 0.1 km/s)", "mg",
           row="lodged debris", column="lodged"),
    Answer("log_check_max_rel_diff", "ejecta masses against the log, largest relative difference",
           ""),
    Answer("largest_fragment_mass_mg", "largest fragment mass", "mg", row="largest fragment"),
    Answer("front_wp_largest_scar_mm", "largest front witness-plate scar", "mm",
           row="largest front scar", column="front scar"),
    Answer("front_wp_fragments", "front witness-plate fragments", ""),
    Answer("rear_wp_largest_scar_mm", "largest rear witness-plate scar", "mm",
           row="largest rear scar", column="rear scar"),
    Answer("rear_wp_fragments", "rear witness-plate fragments", ""),
    Answer("rear_leading_edge_velocity_km_s", "rear debris leading edge", "km/s",
           row="rear cloud leading edge", column="rear edge"),
    Answer("rear_mean_axial_velocity_km_s", "rear debris mean axial velocity", "km/s",
           row="rear cloud mean axial velocity"),
    Answer("front_direction_deg", "front ejecta momentum, angle from the front normal", "deg"),
    Answer("rear_direction_deg", "rear debris momentum, angle from the rear normal", "deg"),
)
ANSWERS: dict[str, Answer] = {a.key: a for a in _ALL}


def answer(key: str) -> Answer:
    """The registered answer of a key (a KeyError names the key)."""
    return ANSWERS[key]


def _group(*keys: str) -> tuple[str, ...]:
    for key in keys:
        answer(key)
    return keys


SUMMARY = _group("impact_speed_km_s", "thickness_mm", "time_us", "crater_diameter_mm",
                 "perforated", "hole_diameter_mm", "front_ejecta_mass_mg", "rear_ejecta_mass_mg",
                 "front_wp_largest_scar_mm", "rear_wp_largest_scar_mm",
                 "rear_leading_edge_velocity_km_s", "rear_mean_axial_velocity_km_s")
STUDY = _group("crater_diameter_mm", "hole_diameter_mm", "front_ejecta_mass_mg",
               "rear_ejecta_mass_mg", "front_wp_largest_scar_mm", "rear_wp_largest_scar_mm",
               "rear_leading_edge_velocity_km_s")
READOUT = _group("crater_diameter_mm", "hole_diameter_mm", "front_ejecta_mass_mg",
                 "rear_ejecta_mass_mg", "front_fast_ejecta_mass_mg", "rear_fast_ejecta_mass_mg",
                 "largest_fragment_mass_mg")
TIME_STUDY = _group("crater_diameter_mm", "hole_diameter_mm", "front_ejecta_mass_mg",
                    "front_fast_ejecta_mass_mg", "rear_ejecta_mass_mg",
                    "rear_fast_ejecta_mass_mg", "front_wp_largest_scar_mm",
                    "rear_wp_largest_scar_mm")
RZ_VS_3D = _group("crater_diameter_mm", "crater_second_ridge_diameter_mm", "hole_diameter_mm",
                  "crater_depth_mm", "crater_intact_depth_mm", "front_ejecta_mass_mg",
                  "rear_ejecta_mass_mg", "front_fast_ejecta_mass_mg", "rear_fast_ejecta_mass_mg",
                  "rear_leading_edge_velocity_km_s", "rear_mean_axial_velocity_km_s")
MATRIX = _group("time_us", "crater_diameter_mm", "crater_surface_diameter_mm",
                "crater_diameter_x_mm", "crater_diameter_y_mm",
                "crater_second_ridge_diameter_mm", "crater_depth_mm", "crater_depth_status",
                "crater_intact_depth_mm", "perforated", "hole_diameter_mm",
                "rear_crater_diameter_mm", "rear_bulge_height_mm", "rear_bulge_radius_mm",
                "rear_bulge_diameter_mm", "front_ejecta_mass_mg", "rear_ejecta_mass_mg",
                "lodged_mass_mg", "log_check_max_rel_diff", "front_wp_largest_scar_mm", "front_wp_fragments",
                "rear_wp_largest_scar_mm", "rear_wp_fragments", "rear_leading_edge_velocity_km_s",
                "rear_mean_axial_velocity_km_s")


def summary_lines(values: dict, keys: tuple[str, ...] = SUMMARY) -> str:
    """`  <label (unit)>  <value>` lines of the answers `keys` (aligned; the demo's output)."""
    titles = [answer(k).title() for k in keys]
    width = max(len(t) for t in titles)
    # an answer the model cannot give (the axisymmetric model's scars) says so, not "-"
    refused = values.get("needs_3d") or {}
    return "".join(f"  {t:<{width}}  "
                   + ("needs 3D (axisymmetric model)" if k in refused and values.get(k) is None
                      else answer(k).format(values.get(k))) + "\n"
                   for k, t in zip(keys, titles))

"""A case's run record and its identity: which settings make two cases "the same".

examples/impact/in.impact writes every setting of a case into the case folder's `run.json`
(the run record, doc/impact_decks.md, section Output): speed, thickness, diameter, spacing,
plate side and shape, edges, symmetry, impact point, materials and their file, the physics
keywords, the target and reached time. The analysis takes a case's metadata from it, and
`analysis all` copies it into the answers (`run_record`), so that every later step (matrix,
resolution, uncertainty, validate) knows what case an answers file is of.

A case's **identity** (`Identity`) is the settings that decide its answers (IDENTITY), from its
record. Answers without a record (folders older than it, and the repository's kept studies in
doc/data) fall back to what the older analysis used: speed and thickness from the case name
v<speed>_t<thickness> (else from the answers' measured values), the spacing and the model
(3D or axisymmetric) from the answers, and the geometry of the only runs the repository made
before the record, the reference study's (LEGACY, "the reference geometry": a 1 mm sphere, the
literature materials, a square plate with held edges, the impact on the axis); their physics keywords, plate side and material file
are unknown and not compared.

The reference densities (kg/m^3) of a case are its record's `rho1_kg_m3` (the plate, type 1) and
`rho2_kg_m3` (the sphere, type 2), which the deck takes from the material file
(`record_densities`). Answers without a record get the densities of the reference geometry's
materials, read from the repository's material file (`legacy_density`, with a warning).

A study is used for a case only when the two are alike in the settings its kind compares
(STUDY_KEYS; doc/analysis.md, section Uncertainty): all of them but those the study varies by
design (the spacing of a resolution study, the plate of a plate-size or time study, the speed
and thickness of the studied cases whose biases are transferred).
"""
from __future__ import annotations

import json
import math
import re
from dataclasses import dataclass, field
from pathlib import Path

RECORD = "run.json"
SCHEMA_VERSION = 1
NAME_PATTERN = r"v(?P<speed>\d+(?:\.\d*)?)_t(?P<thickness>\d+(?:\.\d*)?)"

# the settings that decide a case's answers; "model" is 3d (the full, half and quarter models:
# the analysis reads the last two as the full model they mirror) or rz (axisymmetric)
IDENTITY = ("speed_km_s", "thickness_mm", "diameter_mm", "materials", "material_sha256",
            "plate_material", "projectile_material", "dx_mm", "side_mm", "plate", "edges", "model", "x0_mm", "y0_mm", "angle_deg", "temperature",
            "melt", "spall", "softening", "friction")
PHYSICS = ("temperature", "melt", "spall", "softening", "friction")
# what answers without a record are taken to be: the study's geometry, the only one the
# repository ran before the record
LEGACY = {"diameter_mm": 1.0, "materials": "literature", "plate_material": "Al6061-T6",
          "projectile_material": "Al2024-T3", "plate": "square", "edges": "held",
          "x0_mm": 0.0, "y0_mm": 0.0, "angle_deg": 0.0}
# the material files of `materials` (the deck's ${potentials}/Al_${materials}.sphimpact)
POTENTIALS = Path(__file__).resolve().parents[1] / "potentials"
# the record's density of each atom type
DENSITY_KEYS = {1: "rho1_kg_m3", 2: "rho2_kg_m3"}
UNITS = {"speed_km_s": "km/s", "thickness_mm": "mm", "diameter_mm": "mm", "dx_mm": "mm",
         "side_mm": "mm", "x0_mm": "mm", "y0_mm": "mm", "angle_deg": "degrees"}

_ALL = set(IDENTITY)
# study kind -> the settings a case and a study must share for the study to count for the case
STUDY_KEYS = {
    # the case's own resolution study: the same case at other spacings
    "spacing": _ALL - {"dx_mm"},
    # the biases of other studied cases, transferred: any speed and thickness
    "spacing transferred": _ALL - {"speed_km_s", "thickness_mm", "dx_mm"},
    # the plate-size study's preset plate against the study's: its preset plate is the case's
    # (side, shape, edges), any speed and thickness
    "plate edges": _ALL - {"speed_km_s", "thickness_mm"},
    # the case's own read-out time study: the same case on the study's plate
    "time": _ALL - {"side_mm"},
    # free against held edges of the study's plate at the late time: any speed and thickness
    "time edges": _ALL - {"speed_km_s", "thickness_mm", "side_mm", "edges"},
    # a time study's free-edge run and its held run: the same case but for the edges
    "free edges of a time study": _ALL - {"edges"},
}


class RecordError(ValueError):
    """A run record that cannot be read (the message names the file)."""


def read_record(folder: str | Path) -> dict | None:
    """The run record of a case folder, None when it has none (a folder older than the record)."""
    path = Path(folder) / RECORD
    if not path.is_file():
        return None
    try:
        record = json.loads(path.read_text())
    except ValueError as err:
        raise RecordError(f"{path}: not valid JSON ({err})")
    if not isinstance(record, dict) or not isinstance(record.get("case"), dict) \
            or not isinstance(record.get("physics"), dict):
        raise RecordError(f"{path}: not a run record of examples/impact/in.impact (no 'case' "
                          f"and 'physics')")
    version = record.get("schema_version")
    if not isinstance(version, int) or version > SCHEMA_VERSION:
        raise RecordError(f"{path}: run record schema_version {version!r}, this analysis reads "
                          f"{SCHEMA_VERSION} and older")
    return record


def record_densities(record: dict | None) -> dict[int, float]:
    """{atom type: reference density, kg/m^3} of a run record: those of DENSITY_KEYS it has as
    numbers (none without a record)."""
    case = record.get("case", {}) if isinstance(record, dict) else {}
    out = {}
    for atom_type, key in DENSITY_KEYS.items():
        value = case.get(key)
        if isinstance(value, (int, float)) and not isinstance(value, bool) and value > 0:
            out[atom_type] = float(value)
    return out


def legacy_density(atom_type: int) -> float:
    """The reference density (kg/m^3) of atom type 1 (the plate) or 2 (the sphere) of answers
    without a run record: that of the reference geometry's record (LEGACY) in its material file
    (potentials/Al_literature.sphimpact), with a warning that it is assumed."""
    import warnings

    from analysis.material_file import material_density
    material = LEGACY["plate_material" if atom_type == 1 else "projectile_material"]
    path = POTENTIALS / f"Al_{LEGACY['materials']}.sphimpact"
    warnings.warn(f"answers without a run record ({RECORD}): the density of atom type "
                  f"{atom_type} is taken as that of the reference geometry's {material} in {path}",
                  stacklevel=2)
    return material_density(path, material)


def speed_and_thickness(name: str, pattern: str = NAME_PATTERN) -> tuple[float, float]:
    """(speed km/s, thickness mm) from a folder name; NaN for what the name does not give."""
    match = re.search(pattern, name)
    speed = thickness = math.nan
    if match:
        groups = match.groupdict()
        if groups.get("speed"):
            speed = float(groups["speed"])
        if groups.get("thickness"):
            thickness = float(groups["thickness"])
    return speed, thickness


def model_of_symmetry(symmetry: str | None) -> str:
    return "rz" if symmetry == "axisymmetric" else "3d"


@dataclass
class Identity:
    """The settings of one case (IDENTITY -> value; None: not known), and where they came from."""

    name: str
    values: dict
    from_record: bool
    assumed: set = field(default_factory=set)    # keys taken from LEGACY (no record)

    def get(self, key):
        return self.values.get(key)

    @property
    def base_name(self) -> str:
        """v<speed>_t<thickness> (the study folders' names), else the case's name."""
        speed, thickness = self.values.get("speed_km_s"), self.values.get("thickness_mm")
        if isinstance(speed, (int, float)) and isinstance(thickness, (int, float)) \
                and math.isfinite(speed) and math.isfinite(thickness):
            return f"v{speed:g}_t{thickness:g}"
        return self.name


def identity_from_record(name: str, record: dict) -> Identity:
    case, physics = record.get("case", {}), record.get("physics", {})
    values = {key: case.get(key, physics.get(key)) for key in IDENTITY if key != "model"}
    values["model"] = model_of_symmetry(case.get("symmetry"))
    # a record of the deck before its friction variable: fix sph/damage's default, none
    if physics and values.get("friction") is None:
        values["friction"] = 0.0
    # a record of the deck before its angle variable: a normal impact
    if case and values.get("angle_deg") is None:
        values["angle_deg"] = 0.0
    if values.get("material_sha256") == "unknown":
        values["material_sha256"] = None
    return Identity(name, values, True)


def identity(answers: dict, name: str | None = None, known: dict | None = None) -> Identity:
    """The identity of a case from its answers: their run record, else the older fallback (the
    module docstring) with `known` (what a study's layout says, e.g. the plate of a plate-size
    study's file side8_held.json: side_mm 8, edges held)."""
    name = name or str(answers.get("case", "?"))
    record = answers.get("run_record")
    if isinstance(record, dict) and isinstance(record.get("case"), dict):
        return identity_from_record(name, record)
    speed, thickness = speed_and_thickness(str(answers.get("case", name)))
    if math.isnan(speed) and answers.get("impact_speed_km_s") is not None:
        speed = round(float(answers["impact_speed_km_s"]), 6)
    if math.isnan(thickness) and answers.get("thickness_mm") is not None:
        thickness = round(float(answers["thickness_mm"]), 6)
    model = model_of_symmetry(answers.get("symmetry"))
    values = {key: None for key in IDENTITY}
    values.update(speed_km_s=None if math.isnan(speed) else speed,
                  thickness_mm=None if math.isnan(thickness) else thickness,
                  dx_mm=answers.get("dx_mm"), model=model)
    values.update(LEGACY)
    assumed = set(LEGACY)
    if model == "rz":
        values["plate"] = "disc"          # the axisymmetric model's plate is always a disc
    for key, value in (known or {}).items():
        values[key] = value
        assumed.discard(key)
    return Identity(name, values, False, assumed)


def _same(a, b) -> bool:
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return math.isclose(a, b, rel_tol=1e-6, abs_tol=1e-9)
    try:                                  # a spall cut-off given as text: -1.5e9 and -1.5e+09
        return math.isclose(float(a), float(b), rel_tol=1e-9)
    except (TypeError, ValueError):
        return str(a) == str(b)


def _shown(key: str, value) -> str:
    text = f"{value:g}" if isinstance(value, float) else str(value)
    return f"{text} {UNITS[key]}" if key in UNITS else text


def differences(case: Identity, study: Identity, keys) -> list[str]:
    """The settings of `keys` in which the study differs from the case, each as
    'diameter_mm 2 mm here, 1 mm in v3_t1 (no run record there: taken as the reference
    geometry)' (LEGACY); a setting unknown on either side is not compared."""
    out = []
    for key in IDENTITY:
        if key not in keys:
            continue
        mine, theirs = case.get(key), study.get(key)
        if mine is None or theirs is None or _same(mine, theirs):
            continue
        text = f"{key} {_shown(key, mine)} here, {_shown(key, theirs)} in {study.name}"
        without = [where for where, ident in (("here", case), ("there", study))
                   if key in ident.assumed]
        if without:
            text += f" (no run record {' nor '.join(without)}: taken as the reference geometry)"
        out.append(text)
    return out


def alike(case: Identity, study: Identity, kind: str) -> list[str]:
    """Why the study of `kind` does not count for the case ([]: it does)."""
    return differences(case, study, STUDY_KEYS[kind])

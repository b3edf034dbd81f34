"""The reference densities of an sph-impact material file (`potentials/*.sphimpact`,
doc/material_file.md): `density` of each `material <name> ... end` record, kg/m^3.

Only what the analysis needs of a file: the plugin's parser (src-plugin/physics/material_parser.h)
checks the rest. Used for answers without a run record (analysis.record.legacy_density), whose
materials are the reference geometry's; a case with a record has its densities there.
"""
from __future__ import annotations

import math
from pathlib import Path


class MaterialFileError(ValueError):
    """A material file whose densities cannot be read (the message names the file)."""


def read_densities(path: str | Path) -> dict[str, float]:
    """{material name: density (kg/m^3)} of the records of the file at `path`."""
    path = Path(path)
    try:
        text = path.read_text(errors="replace")
    except OSError as err:
        raise MaterialFileError(f"material file {path}: cannot be read ({err.strerror})")
    densities: dict[str, float] = {}
    name = None
    for number, line in enumerate(text.splitlines(), 1):
        words = line.split("#", 1)[0].split()
        if not words:
            continue
        if words[0] == "material" and len(words) == 2:
            name = words[1]
        elif words[0] == "end":
            if name is not None and name not in densities:
                raise MaterialFileError(f"material file {path}: record {name} has no density")
            name = None
        elif words[0] == "density" and name is not None:
            try:
                value = float(words[1]) if len(words) == 2 else math.nan
            except ValueError:
                value = math.nan
            if not (math.isfinite(value) and value > 0):
                raise MaterialFileError(f"material file {path}, line {number}: density "
                                        f"{' '.join(words[1:])!r} of {name} is not a number > 0 "
                                        f"(kg/m^3)")
            densities[name] = value
    return densities


def material_density(path: str | Path, material: str) -> float:
    """The density (kg/m^3) of the record `material` of the file at `path`."""
    densities = read_densities(path)
    if material not in densities:
        raise MaterialFileError(f"material file {path}: no record {material} (it has: "
                                f"{', '.join(densities) or 'none'})")
    return densities[material]

#!/usr/bin/env python3
"""Energy balance of finished impact runs as a Markdown table (doc/results_fracture.md).

    /usr/bin/python3 scripts/energy_table.py <matrix folder>/paper_axisymmetric

For every case folder v*_t* with a log.lammps of examples/impact/in.impact: the total energy
(internal + kinetic, `total_energy`) at the first thermo row and at the last, its relative drift,
the fracture energy the crack bands have spent by the end (`fracture_energy` of fix sph/damage,
already part of the internal energy) and its share of the impact energy (the total at step 0,
the projectile's kinetic energy). A run extended from restart files has one log with every
chunk's rows; the first row of the first chunk and the last row of the last are read.
"""
from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from analysis.lammps_log import read_thermo  # noqa: E402
from analysis.matrix import speed_and_thickness  # noqa: E402


def row(case: Path) -> str | None:
    runs = read_thermo(case / "log.lammps")
    if not runs:
        return None
    first, last = runs[0], runs[-1]
    if "total_energy" not in first or "fracture_energy" not in last:
        return None
    e0 = float(first["total_energy"][0])
    e1 = last.last("total_energy")
    fracture = last.last("fracture_energy")
    t_us = last.last("Time") * 1e6
    return (f"| {case.name} | {t_us:.3g} | {e0:.5g} | {e1:.5g} | {(e1 - e0) / e0:+.1e} | "
            f"{fracture:.3g} | {100 * fracture / e0:.1f} % |")


def main(root: str) -> None:
    print("| case | t (us) | total energy at 0 (J) | at the end (J) | drift | fracture energy spent (J) "
          "| of the impact energy |")
    print("|---|---|---|---|---|---|---|")
    cases = [p for p in Path(root).glob("v*_t*") if (p / "log.lammps").is_file()]
    for case in sorted(cases, key=lambda p: speed_and_thickness(p.name)[::-1]):
        line = row(case)
        if line:
            print(line)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])

"""Short table of the answers of an impact run: `python3 -m analysis.summary log.lammps [dump]`.

Reads the thermo output of the impact deck (examples/sphere_plate) and, when given, the last frame
of its dump, and prints the energy balance, the peak pressure and where the projectile went.

A log of the axisymmetric model (compute sph/ejecta's "geometry rz" line) makes the dump's y the
axial coordinate, and the projectile's mean position and velocity the mass-weighted ones of its
rings (the dump's `mass` column): the projectile's centre of mass, as the 3D model's plain mean
of equal-mass particles is.
"""
from __future__ import annotations

import argparse
import sys

import numpy as np

from analysis.answers import answer
from analysis.case import axisymmetric_frame, parse_log
from analysis.dumpio import read_last_frame
from analysis.lammps_log import read_thermo


def summarise(log_path: str, dump_path: str | None = None) -> list[tuple[str, str]]:
    runs = read_thermo(log_path)
    if not runs:
        raise ValueError(f"{log_path} has no thermo output")
    thermo = runs[-1]
    rows = [(answer("time_us").title(), f"{thermo.last('Time') * 1e6:.3f}"),
            ("steps", f"{int(thermo.last('Step'))}"),
            ("particles", f"{int(thermo.last('Atoms'))}")]
    # the deck's thermo names (analysis.columns; a log of an older run has f_sph[1..3], c_pmax,
    # c_epsmax, which the thermo table also finds under these names)
    if "total_energy" in thermo:
        total = thermo["total_energy"]
        rows += [("kinetic energy at start (J)", f"{thermo['kinetic_energy'][0]:.4g}"),
                 ("internal energy at end (J)", f"{thermo.last('internal_energy'):.4g}"),
                 ("total energy drift (%)", f"{100 * (total[-1] - total[0]) / total[0]:+.3f}")]
    if "max_pressure" in thermo:
        rows.append(("peak pressure (GPa)", f"{thermo['max_pressure'].max() / 1e9:.1f}"))
    if "max_plastic_strain" in thermo:
        rows.append(("max plastic strain", f"{thermo.last('max_plastic_strain'):.2f}"))
    if dump_path:
        frame = read_last_frame(dump_path)
        weights = None
        if parse_log(log_path).geometry == "rz":
            frame = axisymmetric_frame(frame)      # z: the axial coordinate
            weights = frame["mass"]
        projectile = frame["type"] == 2
        plate = ~projectile
        w = weights[projectile] if weights is not None else None
        rows += [("projectile mean z (mm)",
                  f"{1e3 * np.average(frame['z'][projectile], weights=w):.3f}"),
                 ("projectile mean vz (km/s)",
                  f"{np.average(frame['vz'][projectile], weights=w) / 1e3:.3f}"),
                 ("plate: lowest particle z (mm)", f"{1e3 * frame['z'][plate].min():.3f}")]
        fastest = np.sqrt(frame["vx"] ** 2 + frame["vy"] ** 2 + frame["vz"] ** 2).max()
        rows.append(("fastest particle (km/s)", f"{fastest / 1e3:.3f}"))
    return rows


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("log", help="LAMMPS log file of the impact run")
    parser.add_argument("dump", nargs="?", help="dump file of the run (last frame is used)")
    args = parser.parse_args(argv)
    try:
        rows = summarise(args.log, args.dump)
    except (OSError, ValueError) as err:
        print(f"summary: error: {err}", file=sys.stderr)
        return 1
    width = max(len(name) for name, _ in rows)
    for name, value in rows:
        print(f"  {name:<{width}}  {value}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

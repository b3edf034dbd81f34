#!/usr/bin/env python3
"""The particles of axisymmetric runs in a window of the r-z plane at several times, coloured by
their ejecta class or damage, with the hole and the ejecta masses at each time.

    /usr/bin/python3 scripts/rz_sections.py <case folder> [<case folder> ...] --times 13.5,20.25,30
        [--window 0:4:-2.5:0.5] [--colour class] [--png sections.png]

For each case folder (an axisymmetric run of examples/impact/in.impact) and each time (us; the
frame nearest it, within 2 %, as `python3 -m analysis ... --at`), prints a Markdown row of the
crater's ridge-to-ridge and surface-level diameters and the hole diameter (analysis.crater), the
front, rear and lodged masses (analysis.ejecta), and how
many particles of each class lie in the window; with --png, draws the window's particles (r and
z in mm, z from the original front surface), one row per time and one column per case, coloured
by the class of compute sph/ejecta (0 target body, 1 front ejecta, 2 rear ejecta, 3 lodged
debris) or by fix sph/damage's damage D (--colour damage).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from analysis.answers import answer  # noqa: E402
from analysis.case import AnalysisError, load_case  # noqa: E402
from analysis.crater import measure_crater  # noqa: E402
from analysis.ejecta import ejecta_masses  # noqa: E402
from analysis.readout import case_frame_at_time  # noqa: E402

CLASSES = (0, 1, 2, 3)
# the answers of each time's row: the crater (ridge to ridge and at the original surface), the
# hole, the ejecta and lodged masses
ANSWER_COLUMNS = ("crater_diameter_mm", "crater_surface_diameter_mm", "hole_diameter_mm",
                  "front_ejecta_mass_mg", "rear_ejecta_mass_mg", "lodged_mass_mg")


def window_mask(r: np.ndarray, z: np.ndarray, window: tuple[float, float, float, float]) -> np.ndarray:
    """The particles inside the window (r_lo, r_hi, z_lo, z_hi), all in the same unit as r, z."""
    r_lo, r_hi, z_lo, z_hi = window
    return (r >= r_lo) & (r <= r_hi) & (z >= z_lo) & (z <= z_hi)


def parse_window(text: str) -> tuple[float, float, float, float]:
    values = tuple(float(v) for v in text.split(":"))
    if len(values) != 4 or values[0] >= values[1] or values[2] >= values[3]:
        raise ValueError(f"--window {text} is not r_lo:r_hi:z_lo:z_hi (mm) with lo < hi")
    return values


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("cases", nargs="+", type=Path)
    parser.add_argument("--times", required=True, help="simulated times, us, comma-separated")
    parser.add_argument("--window", default="0:4:-2.5:0.5",
                        help="r_lo:r_hi:z_lo:z_hi in mm, z from the original front surface")
    parser.add_argument("--colour", choices=("class", "damage"), default="class")
    parser.add_argument("--png", type=Path, default=None, help="draw the sections into this file")
    args = parser.parse_args(argv)
    try:
        window = parse_window(args.window)
        times = [float(t) for t in args.times.split(",")]
    except ValueError as err:
        print(f"rz_sections: {err}", file=sys.stderr)
        return 2

    columns = [answer(key).title("column") for key in ANSWER_COLUMNS]
    print("| case | t (us) | " + " | ".join(columns)
          + " | in the window: body / front / rear / lodged particles |")
    print("|---|---|" + "---|" * (len(columns) + 1))
    panels = []
    for t in times:
        row = []
        for folder in args.cases:
            try:
                case = load_case(folder, index=case_frame_at_time(folder, t))
            except (ValueError, AnalysisError) as err:
                print(f"rz_sections: {folder}: {err}", file=sys.stderr)
                return 2
            if not case.axisymmetric:
                print(f"rz_sections: {folder} is not an axisymmetric run", file=sys.stderr)
                return 2
            values = {**measure_crater(case).summary(), **ejecta_masses(case).summary()}
            r = case.radius * 1e3
            z = (case.frame["z"] - case.geometry.z_front) * 1e3
            inside = window_mask(r, z, window)
            classes = case.classes
            counts = " / ".join(str(int((inside & (classes == k)).sum())) for k in CLASSES)
            cells = " | ".join(answer(key).format(values.get(key)) for key in ANSWER_COLUMNS)
            print(f"| {folder.name} | {case.frame.time * 1e6:.3g} | {cells} | {counts} |")
            if args.colour == "damage":
                if case.damage is None:
                    print(f"rz_sections: {folder}: no damage column in the dump", file=sys.stderr)
                    return 2
                colour = case.damage[inside]
            else:
                colour = classes[inside]
            row.append({"title": f"{folder.name}, {case.frame.time * 1e6:.3g} us",
                        "x": r[inside], "y": z[inside], "c": colour})
        panels.append(row)
    if args.png:
        from analysis.plotting import section_grid
        if args.colour == "damage":
            section_grid(panels, args.png, "damage D", 0.0, 1.0, ylabel="z above the front (mm)")
        else:
            import matplotlib
            four = matplotlib.colormaps["viridis"].resampled(len(CLASSES))   # one colour a class
            section_grid(panels, args.png, "class: 0 body, 1 front, 2 rear, 3 lodged", -0.5, 3.5,
                         cmap=four, ylabel="z above the front (mm)")
        print(f"\nwrote {args.png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

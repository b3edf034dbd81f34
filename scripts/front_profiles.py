#!/usr/bin/env python3
"""The front profiles of one case at several spacings: where the crater's ridge (its lip) is.

    /usr/bin/python3 scripts/front_profiles.py <case folder> [<case folder> ...] [--at US]
        [--png profiles.png] [--bins 0.8:2.6:0.1] [--sections sections.png --times 2,6]

For each case folder (a run of examples/impact/in.impact), the frame at --at (default: the last)
is measured as `python3 -m analysis crater` measures it (analysis.crater.measure_crater: the
front profile z_top(r) of the plate body, the ridge, the hole) and printed as
  - a Markdown table of the lip: spacing, hole diameter, the crater's ridge-to-ridge and
    surface-level diameters, the ridge's radius and height above the original front surface,
    and the lip's extent: the rings around the ridge, contiguous with it, whose top is more than
    a tenth of a spacing above the original surface (the far plate moves by elastic waves and
    its deflection, which are not the lip);
  - the profiles on a common radial grid (--bins lo:hi:step in mm; the highest ring top in each
    bin, in um above the original surface), so that spacings can be set side by side;
and, with --png, drawn over each other.

With --sections, the particles themselves at each of --times (us): a Markdown table of the lip's
particles (plate material of the target body more than a tenth of a spacing above the original
front surface, outside the hole and inside the --bins range: how many, how far out and how high
they reach, how many are damaged, D > 0, and how many failed, D = 1, by fix sph/damage's damage
column), and a figure, one row per time and one column per case, of the plate particles in the
--bins range from 0.5 mm below the front surface up, in the r-z plane, coloured by D: whether
the lip is material that failed or material that flowed.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from analysis.answers import answer  # noqa: E402
from analysis.case import load_case  # noqa: E402
from analysis.crater import measure_crater  # noqa: E402
from analysis.readout import case_frame_at_time  # noqa: E402

# a ring belongs to the lip when its top is this many spacings above the original front surface
LIP_THRESHOLD_DX = 0.1


def lip_extent(r: np.ndarray, height: np.ndarray, ridge_radius: float, dx: float):
    """The radii (first, last) and count of the rings of the lip around the ridge."""
    above = np.isfinite(height) & (height > LIP_THRESHOLD_DX * dx)
    k = int(np.argmin(np.abs(r - ridge_radius)))
    if not above[k]:
        return float("nan"), float("nan"), 0
    lo = hi = k
    while lo > 0 and above[lo - 1]:
        lo -= 1
    while hi + 1 < len(above) and above[hi + 1]:
        hi += 1
    return float(r[lo]), float(r[hi]), hi - lo + 1


def lip_particles(r: np.ndarray, height: np.ndarray, damage: np.ndarray | None, dx: float,
                  r_hole: float, r_max: float) -> dict[str, float]:
    """The particles of the lip: higher than LIP_THRESHOLD_DX spacings above the original front
    surface, farther from the axis than the hole's edge and nearer than r_max (the far plate's
    flexure is no lip); how many, their outermost radius and highest point, and how many of them
    are damaged (D > 0) and failed (D >= 1)."""
    lip = (height > LIP_THRESHOLD_DX * dx) & (r > r_hole) & (r < r_max)
    count = int(lip.sum())
    damaged = failed = float("nan")
    if damage is not None:
        damaged = int((damage[lip] > 0.0).sum())
        failed = int((damage[lip] >= 1.0).sum())
    return {"count": count,
            "r_max": float(r[lip].max()) if count else float("nan"),
            "height_max": float(height[lip].max()) if count else float("nan"),
            "damaged": damaged, "failed": failed}


def binned(r: np.ndarray, height: np.ndarray, edges: np.ndarray) -> list[float]:
    values = []
    for lo, hi in zip(edges[:-1], edges[1:]):
        inside = (r >= lo) & (r < hi) & np.isfinite(height)
        values.append(float(np.max(height[inside])) if inside.any() else float("nan"))
    return values


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("cases", nargs="+", type=Path)
    parser.add_argument("--at", type=float, default=None, help="simulated time, us (default: last frame)")
    parser.add_argument("--png", type=Path, default=None, help="draw the profiles into this file")
    parser.add_argument("--bins", default="0.8:2.6:0.1", help="radial grid lo:hi:step, mm")
    parser.add_argument("--sections", type=Path, default=None,
                        help="draw the plate particles near the lip, coloured by damage, into this file")
    parser.add_argument("--times", default="2,6",
                        help="simulated times of --sections, us, comma-separated (default 2,6)")
    args = parser.parse_args(argv)
    lo, hi, step = (float(v) for v in args.bins.split(":"))
    edges = np.arange(lo, hi + 0.5 * step, step) * 1e-3

    measured = []
    for folder in args.cases:
        index = -1
        if args.at is not None:
            # as `python3 -m analysis crater --at`: the frame nearest the time, an error beyond 2 %
            try:
                index = case_frame_at_time(folder, args.at)
            except ValueError as err:
                print(f"front_profiles: {folder}: {err}", file=sys.stderr)
                return 2
        case = load_case(folder, index=index)
        result = measure_crater(case)
        height = result.front.z - result.z_front
        first, last, count = lip_extent(result.front.r, height, result.ridge.radius, result.dx)
        measured.append((folder, case, result, height, first, last, count))

    ridge_title = answer("crater_diameter_mm").title("column")
    surface_title = answer("crater_surface_diameter_mm").title("column")
    print(f"| case | dx (mm) | t (us) | hole (mm) | {ridge_title} | {surface_title} | "
          "ridge radius (mm) | ridge height (mm) | lip: rings > 0.1 dx above the surface |")
    print("|---|---|---|---|---|---|---|---|---|")
    for folder, case, result, height, first, last, count in measured:
        lip = f"{count}, r {first * 1e3:.3g}-{last * 1e3:.3g} mm" if count else "none"
        print(f"| {folder.name} | {result.dx * 1e3:.4g} | {case.frame.time * 1e6:.3g} | "
              f"{result.hole_diameter * 1e3:.3g} | {result.diameter * 1e3:.3g} | "
              f"{result.surface_diameter * 1e3:.3g} | {result.ridge.radius * 1e3:.3g} | "
              f"{result.ridge_height * 1e3:.3g} | {lip} |")
    print()
    print("| case | " + " | ".join(f"{e * 1e3:.3g}" for e in edges[:-1]) + " |")
    print("|---|" + "---|" * (len(edges) - 1))
    for folder, case, result, height, *_ in measured:
        row = binned(result.front.r, height, edges)
        print(f"| {folder.name} | " + " | ".join("-" if not np.isfinite(v) else f"{v * 1e6:.0f}"
                                                 for v in row) + " |")
    if args.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 3.5))
        for folder, case, result, height, *_ in measured:
            ok = np.isfinite(height)
            ax.plot(result.front.r[ok] * 1e3, height[ok] * 1e3, marker=".", ms=3,
                    label=f"dx {result.dx * 1e3:.4g} mm")
        ax.axhline(0.0, color="0.6", lw=0.8)
        ax.set_xlim(lo, hi)
        ax.set_xlabel("r (mm)")
        ax.set_ylabel("height above the front surface (mm)")
        first = measured[0][1]
        ax.set_title(f"top of the plate body at {first.frame.time * 1e6:.3g} us", fontsize=10)
        ax.legend()
        fig.tight_layout()
        fig.savefig(args.png, dpi=120)
        print(f"\nwrote {args.png}")
    if args.sections:
        return draw_sections(args.cases, [float(t) for t in args.times.split(",")], lo, hi,
                             args.sections)
    return 0


def draw_sections(folders: list[Path], times: list[float], r_lo: float, r_hi: float,
                  path: Path) -> int:
    """The table of the lip's particles and the figure of --sections (r_lo, r_hi in mm)."""
    from analysis.plotting import section_grid
    print("\n| case | dx (mm) | t (us) | lip particles | outermost r (mm) | highest (mm) | damaged (D > 0) | failed (D = 1) |")
    print("|---|---|---|---|---|---|---|---|")
    panels = []
    for t in times:
        row = []
        for folder in folders:
            try:
                index = case_frame_at_time(folder, t)
            except ValueError as err:
                print(f"front_profiles: {folder}: {err}", file=sys.stderr)
                return 2
            case = load_case(folder, index=index)
            result = measure_crater(case)
            plate = case.target_mask("plate")
            r = case.radius[plate]
            height = case.frame["z"][plate] - result.z_front
            damage = case.damage
            damage = damage[plate] if damage is not None else None
            lip = lip_particles(r, height, damage, result.dx, 0.5 * result.hole_diameter,
                                r_hi * 1e-3)
            print(f"| {folder.name} | {result.dx * 1e3:.4g} | {case.frame.time * 1e6:.3g} | "
                  f"{lip['count']} | {lip['r_max'] * 1e3:.3g} | {lip['height_max'] * 1e3:.3g} | "
                  f"{lip['damaged']} | {lip['failed']} |")
            near = (r > r_lo * 1e-3) & (r < r_hi * 1e-3) & (height > -0.5e-3)
            row.append({"title": f"dx {result.dx * 1e3:.4g} mm, {case.frame.time * 1e6:.3g} us",
                        "x": r[near] * 1e3, "y": height[near] * 1e3,
                        "c": damage[near] if damage is not None else np.zeros(int(near.sum()))})
        panels.append(row)
    section_grid(panels, path, "damage D", 0.0, 1.0, ylabel="z above the front (mm)")
    print(f"\nwrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

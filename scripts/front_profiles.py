#!/usr/bin/env python3
"""The front profiles of one case at several spacings: where the crater's ridge (its lip) is.

    /usr/bin/python3 scripts/front_profiles.py <case folder> [<case folder> ...] [--at US]
        [--png profiles.png] [--bins 0.8:2.6:0.1]

For each case folder (a run of examples/impact/in.impact), the frame at --at (default: the last)
is measured as `python3 -m analysis crater` measures it (analysis.crater.measure_crater: the
front profile z_top(r) of the plate body, the ridge, the hole) and printed as
  - a Markdown table of the lip: spacing, hole diameter, ridge radius and height above the
    original front surface, and the lip's extent: the rings around the ridge, contiguous with it,
    whose top is more than a tenth of a spacing above the original surface (the far plate moves
    by elastic waves and its deflection, which are not the lip);
  - the profiles on a common radial grid (--bins lo:hi:step in mm; the highest ring top in each
    bin, in um above the original surface), so that spacings can be set side by side;
and, with --png, drawn over each other.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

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

    print("| case | dx (mm) | t (us) | hole (mm) | ridge radius (mm) | ridge height (mm) | lip: rings > 0.1 dx above the surface |")
    print("|---|---|---|---|---|---|---|")
    for folder, case, result, height, first, last, count in measured:
        lip = f"{count}, r {first * 1e3:.3g}-{last * 1e3:.3g} mm" if count else "none"
        print(f"| {folder.name} | {result.dx * 1e3:.4g} | {case.frame.time * 1e6:.3g} | "
              f"{result.hole_diameter * 1e3:.3g} | {result.ridge.radius * 1e3:.3g} | "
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
    return 0


if __name__ == "__main__":
    sys.exit(main())

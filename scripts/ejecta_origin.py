#!/usr/bin/env python3
"""Where a case's ejecta came from: their mass by material and by the radius and depth they
started at.

    /usr/bin/python3 scripts/ejecta_origin.py <case folder> [--class front] [--bins 0,0.5,1,1.5,2,3]

The last frame of the case's dump (a run of examples/impact/in.impact, read by
analysis.case.load_case as every analysis reads it) gives each particle's ejecta class (compute
sph/ejecta: front, rear or lodged) and mass; the first frame, matched by atom id, where it
started. Printed as a Markdown table, one row per atom type and bin of the starting distance from
the impact axis (--bins, mm; the last bin open to the plate's edge): the class's mass there (mg),
its particle count, the range of starting depths below the front layer's particle centres (the
case's z_front, mm; negative: above them, the projectile) and its median speed in the last frame
(km/s). Masses are the full body's, as the answers give them (load_case mirrors a half or
quarter model); in the axisymmetric model every particle is a ring and the masses are the
rings' own.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from analysis.case import load_case  # noqa: E402

CLASSES = {"front": 1, "rear": 2, "lodged": 3}     # compute sph/ejecta's ejecta_class


def origin_rows(folder: Path, cls: str, edges_mm: list[float]) -> list[dict]:
    """One dict per atom type and starting-radius bin holding particles of class `cls`."""
    last, first = load_case(folder, index=-1), load_case(folder, index=0)
    start = {int(i): k for k, i in enumerate(first.frame["id"])}
    order = np.array([start[int(i)] for i in last.frame["id"]])
    radius0 = first.radius[order] * 1e3
    depth0 = (first.geometry.z_front - first.frame["z"][order]) * 1e3
    speed = np.sqrt(sum(last.frame[c] ** 2 for c in ("vx", "vy", "vz"))) * 1e-3
    chosen = last.classes == CLASSES[cls]
    mass = last.masses * 1e6
    edges = list(edges_mm) + [np.inf]
    rows = []
    for atom_type in np.unique(last.types[chosen]):
        of_type = chosen & (last.types == atom_type)
        for lo, hi in zip(edges[:-1], edges[1:]):
            sel = of_type & (radius0 >= lo) & (radius0 < hi)
            if sel.any():
                rows.append({"type": int(atom_type), "from_mm": lo, "to_mm": hi,
                             "mass_mg": float(mass[sel].sum()), "particles": int(sel.sum()),
                             "depth_mm": (float(depth0[sel].min()), float(depth0[sel].max())),
                             "median_speed_km_s": float(np.median(speed[sel]))})
    return rows


def table(rows: list[dict], cls: str) -> list[str]:
    lines = [f"| type | started at r (mm) | {cls} mass (mg) | particles | starting depth (mm) "
             f"| median speed (km/s) |", "|---|---|---|---|---|---|"]
    for row in rows:
        span = f"{row['from_mm']:g}-{row['to_mm']:g}" if np.isfinite(row["to_mm"]) \
            else f"{row['from_mm']:g} and out"
        lo, hi = row["depth_mm"]
        lines.append(f"| {row['type']} | {span} | {row['mass_mg']:.3g} | {row['particles']} | "
                     f"{lo:.3g} to {hi:.3g} | {row['median_speed_km_s']:.3g} |")
    return lines


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("case", type=Path)
    parser.add_argument("--class", dest="cls", choices=sorted(CLASSES), default="front")
    parser.add_argument("--bins", default="0,0.5,1,1.5,2,3",
                        help="edges of the starting-radius bins, mm, ascending")
    args = parser.parse_args(argv)
    edges = [float(e) for e in args.bins.split(",")]
    if any(b <= a for a, b in zip(edges, edges[1:])) or edges[0] < 0:
        parser.error(f"--bins {args.bins}: expected ascending distances from the axis in mm, "
                     f"from 0 or more, such as 0,0.5,1,2")
    rows = origin_rows(args.case, args.cls, edges)
    total = sum(row["mass_mg"] for row in rows)
    print(f"{args.case}: {args.cls} ejecta {total:.4g} mg")
    print("\n".join(table(rows, args.cls)))
    return 0


if __name__ == "__main__":
    sys.exit(main())

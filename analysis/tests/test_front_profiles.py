"""scripts/front_profiles.py: the lip's extent on a hand-made profile."""
import importlib.util
import math
from pathlib import Path

import numpy as np

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "front_profiles.py"
spec = importlib.util.spec_from_file_location("front_profiles", SCRIPT)
front_profiles = importlib.util.module_from_spec(spec)
spec.loader.exec_module(front_profiles)

DX = 1e-4


def test_the_lip_is_the_run_of_rings_above_a_tenth_of_a_spacing_around_the_ridge():
    r = (np.arange(12) + 0.5) * DX
    # hole (NaN), crater wall, a lip of three rings (the middle one the ridge), a ring 0.05 dx
    # high that is not lip, the plate, then a ring far out that rises again (not contiguous)
    height = np.array([math.nan, -5, -1, 0.3, 2.0, 0.8, 0.05, -0.4, -0.4, 0.5, -0.4, -0.4]) * DX
    first, last, count = front_profiles.lip_extent(r, height, ridge_radius=r[4], dx=DX)
    assert count == 3
    assert (first, last) == (r[3], r[5])


def test_no_lip_when_the_ridge_is_not_above_the_surface():
    r = (np.arange(5) + 0.5) * DX
    height = np.array([-3, -1, 0.05, -0.1, -0.1]) * DX
    first, last, count = front_profiles.lip_extent(r, height, ridge_radius=r[2], dx=DX)
    assert count == 0 and math.isnan(first) and math.isnan(last)


def test_binned_takes_the_highest_top_in_each_bin():
    r = np.array([0.05, 0.15, 0.16, 0.35]) * 1e-3
    height = np.array([1.0, 2.0, 3.0, math.nan])
    edges = np.array([0.0, 0.1, 0.2, 0.3, 0.4]) * 1e-3
    values = front_profiles.binned(r, height, edges)
    assert values[:2] == [1.0, 3.0]
    assert math.isnan(values[2]) and math.isnan(values[3])


def test_lip_particles_are_above_the_surface_between_the_hole_and_the_limit():
    # (r, height) in spacings: two lip particles, one failed, one damaged; one in the hole, one
    # below the threshold, one beyond the radial limit (the far plate's flexure)
    r = np.array([0.5, 2.0, 2.5, 3.0, 9.0]) * DX
    height = np.array([3.0, 2.0, 4.0, 0.05, 0.5]) * DX
    damage = np.array([1.0, 1.0, 0.3, 0.0, 0.0])
    lip = front_profiles.lip_particles(r, height, damage, DX, r_hole=1.0 * DX, r_max=5.0 * DX)
    assert lip["count"] == 2
    assert lip["r_max"] == r[2] and lip["height_max"] == height[2]
    assert lip["damaged"] == 2 and lip["failed"] == 1


def test_lip_particles_without_a_damage_column_or_a_lip():
    r = np.array([2.0, 3.0]) * DX
    height = np.array([-1.0, 0.0]) * DX
    lip = front_profiles.lip_particles(r, height, None, DX, r_hole=0.0, r_max=5.0 * DX)
    assert lip["count"] == 0
    assert math.isnan(lip["r_max"]) and math.isnan(lip["height_max"])
    assert math.isnan(lip["damaged"]) and math.isnan(lip["failed"])

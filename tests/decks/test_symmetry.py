"""Symmetry planes of fix sph/impact (keyword symmetry): the mirror half of a model.

References, all independent of the code under test:
* an elastic wave leaving a symmetry plane (a column moving into the plane) travels at the
  longitudinal speed c_L = sqrt((K + 4G/3)/rho0) (and at the SPH long-wave speed a c_L on this
  lattice), leaving the material at rest: the symmetric Riemann problem of test_elastic_wave.py,
  whose middle plane is now the symmetry plane;
* a planar shock travelling along symmetry planes (a column closed laterally by two planes normal
  to x and two normal to y, the images of the images included) meets the Rankine-Hugoniot jump
  conditions of the linear Us-up Hugoniot, as the laterally periodic column does;
* a uniformly stressed block closed by planes (the EOS constant C0 gives every particle the same
  pressure or tension) is in equilibrium: no particle moves, as in the infinite lattice; without
  the planes the faces accelerate, so the test can fail;
* no particle crosses a plane, and none is lost.
The mirror images are exactly the particles of the full model, so the half column also reproduces
the full column of test_elastic_wave.py layer by layer, to round-off; and on 2 ranks, or continued
from a restart file, it is the same run.
# ctest: mpi
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from analysis.dumpio import iter_dump, read_last_frame
from deckrun import LITERATURE as REPO_POTENTIALS, run_deck, run_ok
from test_elastic_wave import (MATERIALS as ELASTIC, V0, column_deck, crossing_time,
                               lattice_gradient_factor, longitudinal_speed, write_elastic_material)
from test_planar_impact import (MATERIALS as SHOCK_MATERIALS, SPACING, deck as planar_deck,
                                hugoniot_linear, measure)

NLAT = 4


# ---------------------------------------------------------------------------------------------
# an elastic wave leaving (in the full model: crossing) the plane

def half_column_deck(tmp_path, name, nsteps=680, nx=130, stations=(30, 110)):
    """The upper half of test_elastic_wave's column, laid along x with the middle plane as the
    symmetry plane x = 0 (sites at (k + 1/2) dx), moving at -V0 into it."""
    rho0 = ELASTIC[name][0]
    z1, z2 = stations
    return f"""units si
atom_style atomic
atom_modify map array
boundary s p p
newton on
lattice sc {SPACING} origin 0.5 0.5 0.5
region box block 0 {nx} 0 {NLAT} 0 {NLAT} units lattice
create_box 1 box
create_atoms 1 box
mass 1 {rho0 * SPACING**3}
region s1 block {z1} {z1 + 1} INF INF INF INF units lattice
region s2 block {z2} {z2 + 1} INF INF INF INF units lattice
region wall block 0 1 INF INF INF INF units lattice
group s1 region s1
group s2 region s2
group wall region wall
pair_style sph/impact
pair_coeff * * {write_elastic_material(tmp_path, name)} {name}-elastic
fix sph all sph/impact h0 {1.2 * SPACING} hmax 1.1 symmetry x 0.0
neighbor {0.2 * SPACING} bin
neigh_modify every 1 delay 0 check yes
timestep 1e-9
velocity all set {-V0} 0 0 units box
variable v1 equal vcm(s1,x)
variable v2 equal vcm(s2,x)
variable vw equal vcm(wall,x)
variable n1 equal count(s1)
variable n2 equal count(s2)
variable xmin equal bound(all,xmin)
variable vlat atom sqrt(vy*vy+vz*vz)
compute vlat all reduce max v_vlat
thermo_style custom step time dt atoms v_n1 v_n2 v_v1 v_v2 v_vw v_xmin c_vlat f_sph[1] f_sph[2] f_sph[3]
thermo_modify format float %.15g
thermo 1
run {nsteps}
"""


@pytest.mark.parametrize("name", list(ELASTIC))
def test_elastic_wave_leaves_the_plane_at_the_longitudinal_speed(tmp_path, name):
    thermo = run_ok(half_column_deck(tmp_path, name), tmp_path).thermo[-1]
    assert thermo.last("Atoms") == 130 * NLAT * NLAT
    assert thermo.last("v_n1") == NLAT * NLAT and thermo.last("v_n2") == NLAT * NLAT
    time = thermo["Time"]
    # in the frame of test_elastic_wave (upper half moving at -V0 towards the middle plane)
    t1 = crossing_time(time, thermo["v_v1"], -0.5 * V0)
    t2 = crossing_time(time, thermo["v_v2"], -0.5 * V0)
    measured = 80 * SPACING / (t2 - t1)
    theory = longitudinal_speed(name)
    print(f"{name}: measured {measured:.1f} m/s, c_L {theory:.1f} m/s ({measured / theory - 1:+.2%})")
    assert measured == pytest.approx(theory, rel=0.03)
    assert measured == pytest.approx(lattice_gradient_factor() * theory, rel=0.01)
    # the layer on the plane is stopped by its mirror (within 5 % of V0) and the front has passed
    assert abs(thermo.last("v_vw")) <= 0.05 * V0
    assert abs(thermo.last("v_v2")) <= 0.1 * V0
    # nothing crosses the plane, uniaxial strain, energy conserved (the plane does no work)
    assert np.min(thermo["v_xmin"]) > 0.0
    assert np.max(thermo["c_vlat"]) <= 1e-6 * V0
    e0 = thermo["f_sph[3]"][0]
    drift = np.max(np.abs(thermo["f_sph[3]"] / e0 - 1.0))
    # measured 6.8e-6 for both materials (commit eb1f769, `pytest -s test_symmetry.py -k
    # elastic_wave`); bound about 7 x that
    print(f"{name}: energy drift {drift:.3e}")
    assert drift <= 5e-5


def test_half_column_is_the_full_column_layer_by_layer(tmp_path):
    """The images are the particles of the full model: each station of the half column has the
    velocity history of the same station of the full column (test_elastic_wave), to round-off."""
    name = "Al6061-T6"
    half = run_ok(half_column_deck(tmp_path / "half", name, nsteps=300), tmp_path / "half").thermo[-1]
    full = run_ok(column_deck(tmp_path / "full", name, nsteps=300), tmp_path / "full").thermo[-1]
    assert np.allclose(half["Time"], full["Time"], rtol=1e-9, atol=0)
    for column in ("v_v1", "v_v2"):
        # full: vcm(s, z) of the upper half; half: vcm(s, x) of the column moving in -x
        assert np.max(np.abs(half[column] - full[column])) <= 1e-6 * V0, column
    # the half model holds half the energy of the full one
    assert half["f_sph[3]"][-1] == pytest.approx(0.5 * full["f_sph[3]"][-1], rel=1e-6)


def test_half_column_on_two_ranks_and_from_a_restart(tmp_path):
    name = "Al6061-T6"
    deck = half_column_deck(tmp_path / "one", name, nsteps=300)
    one = run_ok(deck, tmp_path / "one").thermo[-1]
    # 2 ranks split along x: the plane's neighbourhood on one rank, ghosts across the other
    two = run_ok(deck.replace("newton on", "newton on\nprocessors 2 1 1"), tmp_path / "two",
                 nprocs=2).thermo[-1]
    for column in ("v_v1", "v_v2", "v_vw", "f_sph[3]"):
        assert np.allclose(two[column], one[column], rtol=0, atol=1e-9 * np.abs(one[column]).max()), column
    # 150 steps, write_restart, 150 more in the same process; and read_restart, the same fix and
    # pair again, 150 more steps (a run break resets the predicted velocity: compare like with like)
    first = deck.replace("run 300", "run 150\nwrite_restart half.restart\nrun 150")
    broken = run_ok(first, tmp_path / "restart").thermo[-1]
    settings = deck[deck.index("pair_style"):deck.index("timestep")]
    outputs = deck[deck.index("variable v1"):deck.index("run 300")]
    # (the groups come with the restart file)
    second = ("units si\natom_modify map array\nread_restart half.restart\n" + settings + outputs
              + "run 150\n")
    continued = run_ok(second, tmp_path / "restart").thermo[-1]
    assert continued["Step"][-1] == 300
    for column in ("v_v2", "v_vw"):
        assert continued.last(column) == pytest.approx(broken.last(column), abs=1e-9 * V0), column
    assert continued.last("f_sph[3]") == pytest.approx(broken.last("f_sph[3]"), rel=1e-9)
    # and the run break itself changes little
    assert continued.last("v_vw") == pytest.approx(one.last("v_vw"), abs=1e-6 * V0)


# ---------------------------------------------------------------------------------------------
# a planar shock along the planes

def closed_column_deck(V, planes_x=True, planes_y=True):
    """test_planar_impact's column with its periodic lateral faces replaced by symmetry planes at
    x = 0, 4 dx (and y = 0, 4 dx): the sites are at half-spacing offsets from the planes."""
    deck = planar_deck("Al6061-gruneisen", V)
    bx = "s" if planes_x else "p"
    by = "s" if planes_y else "p"
    deck = deck.replace("boundary p p s", f"boundary {bx} {by} s")
    deck = deck.replace(f"lattice sc {SPACING}", f"lattice sc {SPACING} origin 0.5 0.5 0.0")
    planes = ""
    if planes_x:
        planes += f" symmetry x 0.0 symmetry x {NLAT * SPACING}"
    if planes_y:
        planes += f" symmetry y 0.0 symmetry y {NLAT * SPACING}"
    deck = deck.replace(f"fix sph all sph/impact h0 {1.2 * SPACING}",
                        f"fix sph all sph/impact h0 {1.2 * SPACING}{planes}")
    return deck.replace("dump profile all custom 5 profile.dump id type z vz f_sph[2]",
                        "dump profile all custom 5 profile.dump id type x y z vx vy vz f_sph[2]")


@pytest.mark.parametrize("planes_y", [False, True], ids=["half", "quarter"])
def test_planar_shock_along_the_planes_meets_the_jump_conditions(tmp_path, planes_y):
    V = 5000.0
    (tmp_path / "materials.sphimpact").write_text(SHOCK_MATERIALS)
    run_ok(closed_column_deck(V, planes_y=planes_y), tmp_path)
    P, Us, up = measure(tmp_path, V)
    P_rh, Us_rh, up_rh = hugoniot_linear(V)
    print(f"P {P:.4e} vs {P_rh:.4e}, Us {Us:.1f} vs {Us_rh:.1f}, up {up:.1f} vs {up_rh:.1f}")
    assert P == pytest.approx(P_rh, rel=0.03)
    assert Us == pytest.approx(Us_rh, rel=0.03)
    assert up == pytest.approx(up_rh, rel=0.03)
    # uniaxial strain: the planes keep every particle laterally at rest and inside the column
    lateral, inside = 0.0, True
    for frame in iter_dump(tmp_path / "profile.dump"):
        lateral = max(lateral, np.abs(frame["vx"]).max(), np.abs(frame["vy"]).max())
        for c in "xy":
            inside &= bool(((frame[c] > 0) & (frame[c] < NLAT * SPACING)).all())
    assert lateral <= 1e-6 * V
    assert inside


# ---------------------------------------------------------------------------------------------
# equilibrium: particles at rest next to planes stay at rest

def stressed_block_deck(tmp_path, pressure, planes=True):
    rho0 = 2703.0
    tmp_path.mkdir(parents=True, exist_ok=True)
    (tmp_path / "m.sphimpact").write_text(
        "# DATE: 2026-12-15 UNITS: si CONTRIBUTOR: sph-impact tests\n"
        "material uniform\n  density 2703.0\n  shear_modulus 27.6e9\n  specific_heat 896.0\n"
        "  room_temperature 293.15\n  melt_temperature 925.0\n"
        f"  eos polynomial {pressure} 74.2e9 60.5e9 36.5e9 1.96 0 0\n  strength elastic\nend\n")
    symmetry = (f"symmetry x 0.0 symmetry x {6 * SPACING} symmetry y 0.0 symmetry y {6 * SPACING}"
                if planes else "")
    return f"""units si
atom_style atomic
atom_modify map array
boundary s s p
newton on
lattice sc {SPACING} origin 0.5 0.5 0.5
region box block 0 6 0 6 0 6 units lattice
create_box 1 box
create_atoms 1 box
mass 1 {rho0 * SPACING**3}
pair_style sph/impact
pair_coeff * * m.sphimpact uniform
fix sph all sph/impact h0 {1.2 * SPACING} {symmetry}
neighbor {0.2 * SPACING} bin
neigh_modify every 1 delay 0 check yes
variable speed atom sqrt(vx*vx+vy*vy+vz*vz)
compute vmax all reduce max v_speed
compute pmin all reduce min f_sph[2]
compute pmax all reduce max f_sph[2]
thermo_style custom step time atoms c_vmax c_pmin c_pmax
thermo_modify format float %.15g
thermo 10
run 100
"""


@pytest.mark.parametrize("pressure", [1.0e9, -0.5e9], ids=["compression", "tension"])
def test_uniformly_stressed_block_between_planes_stays_at_rest(tmp_path, pressure):
    """1 GPa of pressure (or 0.5 GPa of tension, with its artificial stress) in every particle;
    closed by four planes and periodic along z, the block is an infinite uniform lattice."""
    thermo = run_ok(stressed_block_deck(tmp_path, pressure), tmp_path).thermo[-1]
    assert thermo.last("Atoms") == 216
    assert thermo["c_pmax"][0] == pytest.approx(pressure, rel=1e-9)
    # the forces of the images balance those of the neighbours: nothing moves (a net force of
    # 1e-12 of the pressure's on a particle would give 1e-6 m/s here)
    assert np.max(thermo["c_vmax"]) < 1e-6
    assert thermo.last("c_pmin") == pytest.approx(pressure, rel=1e-9)
    # without the planes the free faces accelerate: the test can fail
    free = run_ok(stressed_block_deck(tmp_path / "free", pressure, planes=False),
                  tmp_path / "free").thermo[-1]
    assert np.max(free["c_vmax"]) > 1.0


# ---------------------------------------------------------------------------------------------
# no particle crosses a plane

def test_fast_block_and_lone_particle_do_not_cross_the_plane(tmp_path):
    rho0 = 2703.0
    deck = f"""units si
atom_style atomic
atom_modify map array
boundary s s s
newton on
lattice sc {SPACING} origin 0.5 0.5 0.5
region box block 0 20 -10 10 0 8 units lattice
region block block 2 8 0 6 0 6 units lattice
region lone block 16 17 -4 -3 2 3 units lattice
create_box 2 box
create_atoms 1 region block
create_atoms 2 region lone
mass * {rho0 * SPACING**3}
group block type 1
group lone type 2
velocity block set -3000 0 0 units box
velocity lone set -2000 0 0 units box
pair_style sph/impact
pair_coeff * * {REPO_POTENTIALS} Al6061-T6 Al6061-T6
fix sph all sph/impact h0 {1.2 * SPACING} symmetry x 0.0
neighbor {0.5 * SPACING} bin
neigh_modify every 1 delay 0 check yes
variable xmin equal bound(all,xmin)
variable vlone equal vcm(lone,x)
thermo_style custom step time atoms v_xmin v_vlone f_sph[3]
thermo_modify format float %.15g
thermo 1
run 600
"""
    thermo = run_ok(deck, tmp_path).thermo[-1]
    assert thermo.last("Atoms") == 6 * 6 * 6 + 1
    # the block hits the plane as it would hit its mirror image: it is stopped and pushed back;
    # the lone particle meets its own image and turns round; none is ever on the other side
    assert np.min(thermo["v_xmin"]) > 0.0
    assert thermo.last("v_vlone") > 0.0
    # the plane does no work: the total energy of the model is kept (as in the full model)
    e = thermo["f_sph[3]"]
    drift = np.max(np.abs(e / e[0] - 1.0))
    # measured 2.0e-4 (commit eb1f769, `pytest -s test_symmetry.py -k fast_block`); bound 5 x that
    print(f"energy drift {drift:.3e}")
    assert drift <= 1e-3


# ---------------------------------------------------------------------------------------------
# bad input

BLOCK = """units si
atom_style atomic
atom_modify map array
boundary {boundary}
newton on
lattice sc 1.0e-4 origin {origin}
region box block 0 4 0 4 0 4 units lattice
create_box 1 box
create_atoms 1 box
mass 1 2.703e-9
pair_style sph/impact
pair_coeff * * {potentials} Al6061-T6
fix sph all sph/impact h0 1.2e-4 {symmetry}
neighbor 2e-5 bin
neigh_modify every 1 delay 0 check yes
run 1
"""


@pytest.mark.parametrize("boundary, origin, symmetry, message", [
    ("s s s", "0.5 0.5 0.5", "symmetry x 2.0e-4",
     "symmetry x 0.0002: there are particles on both sides of the plane (32 below, 32 above)"),
    ("s s s", "0.5 0.5 0.5", "symmetry y 0.01",
     "symmetry y 0.01: the plane is outside the box"),
    ("p s s", "0.5 0.5 0.5", "symmetry x 0.0", "symmetry x 0: the box is periodic in x"),
    ("s s s", "0.0 0.0 0.0", "symmetry y 0.0",
     "particle(s) lie exactly on the plane and would coincide with their own mirror image"),
    ("s s s", "0.5 0.5 0.5", "symmetry z 0.0", "symmetry z: the plane must be normal to x or y"),
    ("s s s", "0.5 0.5 0.5", "symmetry x", "keyword symmetry needs 2 values"),
    ("s s s", "0.5 0.5 0.5", "symmetry x 0.0 symmetry x 2.0e-4",
     "symmetry x 0 and symmetry x 0.0002 are 0.0002 apart, less than the cutoff"),
    ("s s s", "0.5 0.5 0.5", "symmetry x 0.0 symmetry x 0.0", "symmetry x 0 is given twice"),
])
def test_bad_symmetry_planes(tmp_path, boundary, origin, symmetry, message):
    deck = BLOCK.format(boundary=boundary, origin=origin, symmetry=symmetry,
                        potentials=REPO_POTENTIALS)
    result = run_deck(deck, tmp_path)
    assert result.returncode != 0
    assert any(message in line for line in result.error_lines()), result.output[-2000:]


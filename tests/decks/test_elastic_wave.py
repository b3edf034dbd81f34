"""Elastic longitudinal wave speed in uniaxial strain.

A column of 4 x 4 x 260 simple-cubic sites (spacing 1e-4 m, h0 = 1.2 spacing), periodic across
(boundary p p s), so the lateral strain is zero and the wave is one of uniaxial strain, whose
speed is the longitudinal one

    c_L = sqrt((K + 4 G / 3) / rho0),   K = C1 (polynomial EOS) or rho0 C^2 (Gruneisen EOS).

(Were the periodic images missing, the column would be a free thin bar and the front would
travel at the bar speed sqrt(E / rho0), 19 % slower.)  The material never yields
(`strength elastic`), with the Al6061-T6 (polynomial EOS) and Al2024-T3 (Gruneisen EOS) numbers of
potentials/Al_literature.sphimpact.

Set-up: a symmetric Riemann problem. The lower half moves at +1 m/s, the upper half at -1 m/s,
both unstressed: two compression fronts leave the middle plane, behind them the material is at
rest (by symmetry). The upper front takes a layer from -1 to 0 m/s; its arrival time at a layer
is taken when the layer's mean velocity crosses -0.5 m/s (half the jump), interpolated between
steps, at two layers 30 and 110 spacings above the middle plane; the speed is their distance
over the difference of the two times, so the start-up of the front cancels. The free ends
reflect nothing before the front has passed both layers.

The pair style runs with its default artificial viscosity (alpha 1, beta 2). Without it
(`viscosity 0 0`) the run must stay stable too: see test_inviscid_column_energy at the end.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from analysis.references.shock import longitudinal_wave_speed
from deckrun import run_deck, run_ok

SPACING = 1.0e-4
H0 = 1.2 * SPACING
NLAT = 4                   # periodic sites across
NZ = 260                   # sites along z
MIDDLE = 130               # the lower half is z < 129.5 spacings
STATIONS = (MIDDLE + 30, MIDDLE + 110)    # layers (lattice index) where the front is timed
V0 = 1.0                   # m/s, each half; the jump is V0

MATERIALS = {
    # name: (rho0, G, eos line, bulk modulus K from the EOS)
    "Al6061-T6": (2703.0, 27.6e9, "eos polynomial    0.0 74.2179e9 60.4876e9 36.5152e9 1.97 0.0 0.0",
                  74.2179e9),                                    # K = C1
    "Al2024-T3": (2785.0, 28.6e9, "eos gruneisen     5328.0 1.338 0.0 0.0 2.00 0.48",
                  2785.0 * 5328.0**2),                           # K = rho0 C^2
}


def longitudinal_speed(name: str) -> float:
    rho0, shear, _, bulk = MATERIALS[name]
    return longitudinal_wave_speed(bulk, shear, rho0)


def write_elastic_material(directory, name: str) -> str:
    rho0, shear, eos, _ = MATERIALS[name]
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / "elastic.sphimpact"
    path.write_text(
        "# DATE: 2026-12-13 UNITS: si CONTRIBUTOR: sph-impact tests CITATION: Steinberg numbers "
        "of Al_literature.sphimpact, elastic\n"
        f"material {name}-elastic\n"
        f"  density           {rho0}\n"
        f"  shear_modulus     {shear}\n"
        "  specific_heat     896.0\n"
        "  room_temperature  293.15\n"
        "  melt_temperature  925.0\n"
        f"  {eos}\n"
        "  strength elastic\n"
        "end\n")
    return str(path)


def column_deck(tmp_path, name: str, pair_options: str = "", fix_options: str = "",
                nsteps: int = 680, every: int = 1) -> str:
    rho0 = MATERIALS[name][0]
    z1, z2 = STATIONS
    # hmax 1.1: the smoothing length changes by ~1e-4 in this weak wave; the smaller neighbour
    # cutoff (2 hmax h0) only makes the run faster
    return f"""units si
atom_style atomic
atom_modify map array
boundary p p s
newton on
lattice sc {SPACING}
region box block 0 {NLAT} 0 {NLAT} 0 {NZ - 1} units lattice
create_box 1 box
create_atoms 1 box
mass 1 {rho0 * SPACING**3}
region lower block INF INF INF INF INF {MIDDLE - 0.5} units lattice
group lower region lower
group upper subtract all lower
region s1 block INF INF INF INF {z1 - 0.5} {z1 + 0.5} units lattice
region s2 block INF INF INF INF {z2 - 0.5} {z2 + 0.5} units lattice
group s1 region s1
group s2 region s2
pair_style sph/impact {pair_options}
pair_coeff * * {write_elastic_material(tmp_path, name)} {name}-elastic
fix sph all sph/impact h0 {H0} hmax 1.1 {fix_options}
neighbor {0.2 * SPACING} bin
neigh_modify every 1 delay 0 check yes
timestep 1e-9
velocity lower set 0 0 {V0} units box
velocity upper set 0 0 {-V0} units box
variable v1 equal vcm(s1,z)
variable v2 equal vcm(s2,z)
variable n1 equal count(s1)
variable n2 equal count(s2)
variable vlat atom sqrt(vx*vx+vy*vy)
compute vlat all reduce max v_vlat
compute vzmax all reduce max vz
thermo_style custom step time dt atoms v_n1 v_n2 v_v1 v_v2 c_vlat c_vzmax f_sph[1] f_sph[2] f_sph[3]
thermo_modify format float %.12g
thermo {every}
run {nsteps}
"""


def crossing_time(time: np.ndarray, v: np.ndarray, level: float) -> float:
    """First time at which v rises through level, linearly interpolated."""
    above = np.nonzero(v >= level)[0]
    assert len(above) > 0 and above[0] > 0, f"the front never reached the level {level}"
    k = above[0]
    return time[k - 1] + (level - v[k - 1]) * (time[k] - time[k - 1]) / (v[k] - v[k - 1])


def lattice_gradient_factor(h_over_dx: float = 1.2) -> float:
    """a = -sum_j V_j x_ij,z dW/dz(x_ij) over an infinite simple cubic lattice (cubic spline,
    h = 1.2 dx): the SPH estimate of dz/dz, 1 in the continuum, 0.98 on this lattice. The SPH
    momentum and continuity equations each carry it once, so long waves travel at a c_L."""
    h = h_over_dx
    r = np.arange(-4, 5, dtype=float)
    X, Y, Z = np.meshgrid(r, r, r, indexing="ij")
    R = np.sqrt(X**2 + Y**2 + Z**2)
    m = (R > 0) & (R < 2 * h)
    q = R[m] / h
    dwdr = np.where(q < 1.0, -3.0 * q + 2.25 * q * q, -0.75 * (2.0 - q) ** 2) / (math.pi * h**4)
    return float(-np.sum(Z[m] * dwdr * Z[m] / R[m]))


@pytest.mark.parametrize("name", list(MATERIALS))
def test_longitudinal_wave_speed(tmp_path, name):
    thermo = run_ok(column_deck(tmp_path, name), tmp_path).thermo[-1]
    assert thermo.last("Atoms") == NLAT * NLAT * NZ
    assert thermo.last("v_n1") == NLAT * NLAT and thermo.last("v_n2") == NLAT * NLAT

    time = thermo["Time"]
    t1 = crossing_time(time, thermo["v_v1"], -0.5 * V0)
    t2 = crossing_time(time, thermo["v_v2"], -0.5 * V0)
    distance = (STATIONS[1] - STATIONS[0]) * SPACING
    measured = distance / (t2 - t1)
    theory = longitudinal_speed(name)
    print(f"{name}: measured {measured:.1f} m/s, c_L {theory:.1f} m/s "
          f"({measured / theory - 1:+.2%}), lattice a c_L {lattice_gradient_factor() * theory:.1f}")
    # continuum theory, within 3 %
    assert measured == pytest.approx(theory, rel=0.03)
    # sharper: the SPH long-wave speed on this lattice, a c_L (a = 0.982), within 1 %
    assert measured == pytest.approx(lattice_gradient_factor() * theory, rel=0.01)

    # the front has fully passed the far station: it is at rest behind it (within 10 % of V0)
    assert abs(thermo.last("v_v2")) <= 0.1 * V0
    # uniaxial strain: the periodic images keep every layer laterally at rest
    assert np.max(thermo["c_vlat"]) <= 1e-6 * V0
    # no velocity overshoot beyond the jump (the viscosity keeps the front monotone to 5 %)
    assert np.max(thermo["c_vzmax"]) <= 1.05 * V0
    # energy conserved (the viscosity heats what it takes)
    e0 = thermo["f_sph[3]"][0]
    drift = np.max(np.abs(thermo["f_sph[3]"] / e0 - 1.0))
    # measured 6.8e-6 for both materials (commit eb1f769, `pytest -s test_elastic_wave.py`); bound
    # about 7 x that
    print(f"{name}: energy drift {drift:.3e}")
    assert drift <= 5e-5


# Without artificial viscosity nothing damps the elastic modes: the time integration itself must
# not make them grow. (It did, 22 % in 680 steps, when density and stress were advanced with the
# rates of the previous force evaluation; fix sph/impact now advances them like the positions.)
def test_inviscid_column_energy(tmp_path):
    result = run_deck(column_deck(tmp_path, "Al6061-T6", pair_options="viscosity 0 0", nsteps=680,
                                  every=20), tmp_path)
    if result.returncode != 0:
        pytest.fail(f"LAMMPS failed ({result.returncode}):\n{result.output[-3000:]}")
    thermo = result.thermo[-1]
    e0 = thermo["f_sph[3]"][0]
    drift = np.max(np.abs(thermo["f_sph[3]"] / e0 - 1.0))
    # measured 5.3e-4 (commit eb1f769, `pytest -s test_elastic_wave.py`): the bound, 1.9 x that, is
    # the test's point (the old integration grew these modes by 22 %)
    print(f"inviscid column: energy drift {drift:.3e}")
    assert drift <= 1e-3
    assert np.max(thermo["c_vzmax"]) <= 1.5 * V0

"""Rigid-body motion must not strain an SPH solid.

A 6 x 6 x 6 block (simple cubic, spacing 1e-4 m, h0 = 1.2 spacing, free boundaries s s s) of an
elastic (never yielding) material with the Al6061-T6 numbers of the literature file:

* rigid translation at 1000 m/s along (1, 1, 1): v_i - v_j = 0 bit for bit, so the SPH velocity
  gradient, the forces and hence every stress must be exactly zero, with and without the
  kernel-gradient correction;
* rigid rotation about the block's z axis (rim speed 100 m/s at the in-plane corners).  A freely
  spinning body is not stress free: its particles need the centripetal acceleration omega^2 r,
  which only the stress can give, so the continuum answer is a centrifugal stress of order
  rho v_rim^2 (27 MPa here), growing as omega^2.  A kinematic error of the SPH velocity gradient
  instead grows as G omega t (the scale of the shear stress a wrong strain rate of order omega
  builds up in time t: 9 GPa after the 400 steps here).  With `pair_style sph/impact correction
  yes` (exact velocity gradient for linear velocity fields) the stress must stay at the
  centrifugal level.  Without the correction the SPH gradient is wrong at the free surface
  (particle deficiency), and the block develops a spurious surface shear stress that we check
  against an independent lattice-sum prediction; that it violates the rigid-body bounds is
  recorded as a strict xfail (a known limitation of uncorrected SPH, see the test).

Every expected value is computed here from the formulas, never from an earlier run.
"""
from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from deckrun import block_deck, run_deck, run_ok

# Al6061-T6 numbers of potentials/Al_literature.sphimpact, with `strength elastic`
RHO0 = 2703.0          # kg/m^3
G = 27.6e9             # Pa, shear modulus
C1 = 74.2179e9         # Pa, polynomial EOS C1 = rho0 C^2 = bulk modulus K
K = C1
E_YOUNG = 9.0 * K * G / (3.0 * K + G)                     # 73.7 GPa
C_LONG = math.sqrt((K + 4.0 * G / 3.0) / RHO0)            # 6409 m/s

SPACING = 1.0e-4       # m
SITES = 6              # lattice sites per edge (region 0..5 lattice units, boundary s)
H0 = 1.2 * SPACING     # as block_deck sets it
CENTRE = 0.5 * (SITES - 1) * SPACING                      # block centre, x = y = z = 2.5e-4 m
MASS = RHO0 * SPACING**3

MATERIAL = "Al6061-T6-elastic"


def write_elastic_material(directory) -> str:
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / "elastic.sphimpact"
    path.write_text(
        "# DATE: 2026-12-13 UNITS: si CONTRIBUTOR: sph-impact tests CITATION: Al6061-T6 of "
        "Al_literature.sphimpact (Steinberg), elastic\n"
        f"material {MATERIAL}\n"
        f"  density           {RHO0}\n"
        f"  shear_modulus     {G}\n"
        "  specific_heat     896.0\n"
        "  room_temperature  293.15\n"
        "  melt_temperature  925.0\n"
        f"  eos polynomial    0.0 {C1} 60.4876e9 36.5152e9 1.97 0.0 0.0\n"
        "  strength elastic\n"
        "end\n")
    return str(path)


def base_deck(tmp_path, pair_options: str) -> str:
    return block_deck(material=MATERIAL, file=write_elastic_material(tmp_path), spacing=SPACING,
                      extent=(SITES - 1,) * 3, boundary="s s s", density=RHO0,
                      pair_options=pair_options)


STRESS_COMPUTES = """compute vm all reduce max f_sph[6]
compute pmax all reduce max f_sph[2]
compute pmin all reduce min f_sph[2]
"""

CORRECTION = [pytest.param("", id="plain"), pytest.param("correction yes", id="corrected")]


# ------------------------------------------------------------------------------------------------
# rigid translation
# ------------------------------------------------------------------------------------------------

SPEED = 1000.0         # m/s along (1, 1, 1)
NSTEPS_TRANSLATION = 300


@pytest.mark.parametrize("pair_options", CORRECTION)
def test_rigid_translation_is_stress_free(tmp_path, pair_options):
    v = SPEED / math.sqrt(3.0)
    deck = base_deck(tmp_path, pair_options) + f"""
velocity all set {v!r} {v!r} {v!r} units box
fix x0 all store/state 0 x y z
{STRESS_COMPUTES}
variable uerr atom sqrt((x-f_x0[1]-{v!r}*time)^2+(y-f_x0[2]-{v!r}*time)^2+(z-f_x0[3]-{v!r}*time)^2)
compute uerr all reduce max v_uerr
variable verr atom sqrt((vx-{v!r})^2+(vy-{v!r})^2+(vz-{v!r})^2)
compute verr all reduce max v_verr
thermo_style custom step time dt atoms c_vm c_pmax c_pmin c_uerr c_verr f_sph[1] f_sph[2]
thermo_modify format float %.10g
thermo 10
run {NSTEPS_TRANSLATION}
"""
    thermo = run_ok(deck, tmp_path).thermo[-1]
    assert thermo.last("Atoms") == SITES**3
    assert thermo.last("Step") == NSTEPS_TRANSLATION
    assert thermo.last("Time") > 0.0

    # v_i - v_j is 0 exactly, so L = 0, no force, no stress: the tolerance only admits round-off,
    # 1e-9 of the stress rho c v that a velocity mismatch of the size of v would produce.
    stress_tol = 1e-9 * RHO0 * C_LONG * SPEED                        # 17 Pa
    assert np.max(thermo["c_vm"]) <= stress_tol
    assert np.max(np.abs(thermo["c_pmax"])) <= stress_tol
    assert np.max(np.abs(thermo["c_pmin"])) <= stress_tol
    # every particle moved by v t and kept its velocity (no force acted)
    assert np.max(thermo["c_uerr"]) <= 1e-6 * SPACING
    assert np.max(thermo["c_verr"]) <= 1e-9 * SPEED
    # no heating; kinetic energy 1/2 M v^2
    assert np.max(np.abs(thermo["f_sph[1]"])) <= 1e-12 * 0.5 * MASS * SITES**3 * SPEED**2
    kinetic = 0.5 * MASS * SITES**3 * SPEED**2
    assert thermo["f_sph[2]"] == pytest.approx(np.full(len(thermo["f_sph[2]"]), kinetic), rel=1e-12)


# ------------------------------------------------------------------------------------------------
# rigid rotation about the z axis through the block centre
# ------------------------------------------------------------------------------------------------

V_RIM = 100.0                                  # m/s at the in-plane corners
R_RIM = math.sqrt(2.0) * CENTRE                # in-plane distance of a corner column to the axis
NSTEPS_ROTATION = 400

# lattice offsets from the axis (x', y'), the same for every z layer
_OFFSETS = [((i - 0.5 * (SITES - 1)) * SPACING, (j - 0.5 * (SITES - 1)) * SPACING)
            for i in range(SITES) for j in range(SITES)]


def omega_of(v_rim: float) -> float:
    return v_rim / R_RIM


def run_rotation(tmp_path, pair_options: str, v_rim: float = V_RIM, nsteps: int = NSTEPS_ROTATION,
                 every: int = 10):
    omega = omega_of(v_rim)
    deck = base_deck(tmp_path, pair_options) + f"""
variable vx atom {-omega!r}*(y-{CENTRE!r})
variable vy atom {omega!r}*(x-{CENTRE!r})
variable vz atom 0.0
velocity all set v_vx v_vy v_vz units box
{STRESS_COMPUTES}
variable r0 atom sqrt((x-{CENTRE!r})^2+(y-{CENTRE!r})^2)
fix r0 all store/state 0 v_r0
variable dr atom abs(sqrt((x-xcm(all,x))^2+(y-xcm(all,y))^2)-f_r0)
compute drmax all reduce max v_dr
variable lz equal angmom(all,z)
thermo_style custom step time dt atoms c_vm c_pmax c_pmin c_drmax v_lz f_sph[1] f_sph[2] f_sph[3]
thermo_modify format float %.10g
thermo {every}
run {nsteps}
"""
    result = run_deck(deck, tmp_path)
    if result.returncode != 0:    # pytest.fail, not an AssertionError: never taken for the xfail
        pytest.fail(f"LAMMPS failed ({result.returncode}):\n{result.output[-3000:]}")
    return result.thermo[-1]


def angular_momentum(omega: float) -> float:
    """L_z of the rigidly rotating lattice: sum m omega r^2 over all sites."""
    return SITES * sum(MASS * omega * (x * x + y * y) for x, y in _OFFSETS)


def check_initial_state(thermo, omega):
    assert thermo["Atoms"][0] == SITES**3
    assert thermo["v_lz"][0] == pytest.approx(angular_momentum(omega), rel=1e-10)
    assert thermo["f_sph[2]"][0] == pytest.approx(0.5 * angular_momentum(omega) * omega, rel=1e-10)


def centrifugal_scale(v_rim: float) -> float:
    """rho v_rim^2: the stress that supplies the centripetal acceleration of a spinning body.
    A disc spinning at rim speed v carries at most (3 + nu)/8 rho v^2 = 0.42 rho v^2; the block
    starts unstressed, so the stress overshoots the steady one by up to a factor 2 (sudden
    loading), and the corners of a square add to that: bounds below use 2 rho v^2 for the
    von Mises stress and rho v^2 for the pressure."""
    return RHO0 * v_rim**2


def rigid_body_bounds(thermo, v_rim):
    """The checks a rigidly rotating elastic block must pass (see the module docstring)."""
    omega = omega_of(v_rim)
    sigma_c = centrifugal_scale(v_rim)                               # 27 MPa
    vm_max = float(np.max(thermo["c_vm"]))
    p_max = float(np.max(np.abs(np.concatenate([thermo["c_pmax"], thermo["c_pmin"]]))))
    # stress: centrifugal level, i.e. < 2 rho v^2; for scale, G omega t (spurious-strain stress)
    t_end = thermo.last("Time")
    spurious_scale = G * omega * t_end                               # 8.7 GPa
    assert 2.0 * sigma_c < 1e-2 * spurious_scale    # the bound below is tight against the defect
    assert vm_max <= 2.0 * sigma_c, (
        f"max von Mises {vm_max:.4g} Pa > 2 rho v^2 = {2 * sigma_c:.4g} Pa "
        f"({vm_max / spurious_scale:.3g} of G omega t)")
    assert p_max <= sigma_c, f"max |P| {p_max:.4g} Pa > rho v^2 = {sigma_c:.4g} Pa"
    # rigid: distance to the axis kept. An elastic stretch under the centrifugal stress is
    # < 2 rho v^2 / E * R = 2.6e-3 spacing; stress-free (ballistic) particles would drift out by
    # R (sqrt(1 + (omega t)^2) - 1) = 0.17 spacing in this run. Bound: 1e-2 spacing.
    ballistic = R_RIM * (math.sqrt(1.0 + (omega * t_end) ** 2) - 1.0)
    elastic = 2.0 * sigma_c / E_YOUNG * R_RIM
    assert elastic < 1e-2 * SPACING < 0.2 * ballistic
    assert np.max(thermo["c_drmax"]) <= 1e-2 * SPACING
    # the spin goes on: angular momentum kept, and the kinetic energy loses at most the elastic
    # energy of the centrifugal stress (a fraction ~ rho v^2 / E = 4e-4 of it): bound 1 %
    lz0 = angular_momentum(omega)
    assert np.max(np.abs(thermo["v_lz"] / lz0 - 1.0)) <= 1e-3
    ke0 = 0.5 * lz0 * omega
    assert np.min(thermo["f_sph[2]"]) >= 0.99 * ke0
    # total energy conserved: measured 4.9e-7 with the correction (commit eb1f769, `pytest -s
    # test_rigid_motion.py -k corrected_rotation_keeps`); bound about 10 x that
    drift = np.max(np.abs(thermo["f_sph[3]"] / ke0 - 1.0))
    print(f"energy drift {drift:.3e}")
    assert drift <= 5e-6


def test_corrected_rotation_keeps_block_rigid(tmp_path):
    thermo = run_rotation(tmp_path, "correction yes")
    check_initial_state(thermo, omega_of(V_RIM))
    rigid_body_bounds(thermo, V_RIM)


def test_corrected_rotation_stress_is_centrifugal(tmp_path):
    # the stress that remains with the correction is the physical centrifugal stress: it scales
    # as omega^2 (ratio 4 when the rim speed doubles), a kinematic error would scale as omega (2)
    fast = run_rotation(tmp_path / "fast", "correction yes", v_rim=V_RIM)
    slow = run_rotation(tmp_path / "slow", "correction yes", v_rim=0.5 * V_RIM)
    ratio = np.max(fast["c_vm"]) / np.max(slow["c_vm"])
    assert ratio == pytest.approx(4.0, rel=0.1)
    ratio_p = np.max(-fast["c_pmin"]) / np.max(-slow["c_pmin"])
    assert ratio_p == pytest.approx(4.0, rel=0.1)


# ------------------------------------------------------------------------------------------------
# uncorrected SPH: the free-surface error of the velocity gradient
# ------------------------------------------------------------------------------------------------

def cubic_dwdr(r: np.ndarray, h: float) -> np.ndarray:
    """dW/dr of the 3D cubic B-spline (Monaghan & Lattanzio 1985), support 2h."""
    q = r / h
    sigma = 1.0 / (math.pi * h**4)
    return np.where(q < 1.0, sigma * (-3.0 * q + 2.25 * q * q),
                    np.where(q < 2.0, sigma * (-0.75 * (2.0 - q) ** 2), 0.0))


def predicted_von_mises_rate(omega: float) -> float:
    """Largest d(von Mises)/dt at t = 0 from the plain SPH velocity gradient
    L_i = -(1/rho_i) sum_j m_j (v_i - v_j) (x) grad_i W_ij on the initial lattice, for the rigid
    rotation v = omega e_z x r; dS/dt = 2 G dev(sym L), von Mises = sqrt(3/2 S:S).
    In the interior L equals the spin exactly (sym L = 0); at the free surface the missing
    neighbours make sum_j V_j x_ij (x) grad W anisotropic and sym L != 0."""
    sites = np.array(list(itertools.product(range(SITES), repeat=3)), float) * SPACING
    rel = sites - CENTRE
    vel = omega * np.stack([-rel[:, 1], rel[:, 0], np.zeros(len(rel))], axis=1)
    volume = MASS / RHO0
    best = 0.0
    for i in range(len(sites)):
        xij = sites[i] - sites
        r = np.linalg.norm(xij, axis=1)
        near = (r > 0.0) & (r < 2.0 * H0)
        grad = (cubic_dwdr(r[near], H0) / r[near])[:, None] * xij[near]
        vij = vel[i] - vel[near]
        L = -volume * np.einsum("ja,jb->ab", vij, grad)
        D = 0.5 * (L + L.T)
        dev = D - np.trace(D) / 3.0 * np.eye(3)
        best = max(best, 2.0 * G * math.sqrt(1.5 * np.sum(dev * dev)))
    return best


def test_plain_rotation_first_step_matches_surface_deficiency(tmp_path):
    # after one step, von Mises = (rate at t = 0) * dt; the rate (0.50 G omega) follows from the
    # SPH sum on the lattice, computed above independently of the code
    omega = omega_of(V_RIM)
    thermo = run_rotation(tmp_path, "", nsteps=1, every=1)
    dt = thermo["Dt"][1]
    assert thermo["c_vm"][1] == pytest.approx(predicted_von_mises_rate(omega) * dt, rel=1e-2)
    # No force acts in step 1 (no stress at t = 0), so the particles fly straight:
    # x1 = (I + dt Omega) x0, and the state is advanced with the gradient of v0 at x1, exactly
    # Omega (I + dt Omega)^-1 = Omega - dt Omega^2 + ...: its symmetric part is the ballistic
    # (centrifugal) stretch dt omega^2 diag(1, 1, 0), a dilatation 2 (omega dt)^2 over the step,
    # so |P| <= K 2 (omega dt)^2 (K = C1 of the polynomial EOS).
    assert np.max(np.abs(thermo["c_pmax"][:2])) <= 2.0 * K * (omega * dt) ** 2
    # With the correction L is exact for the linear field; its deviatoric stretch
    # dt omega^2 diag(1/3, 1/3, -2/3) over one full step dt gives S = 2 G (omega dt)^2
    # diag(1/3, 1/3, -2/3), von Mises 2 G (omega dt)^2: smaller than the plain-SPH surface error by
    # a factor of order omega dt (1e-3).
    corrected = run_rotation(tmp_path / "corrected", "correction yes", nsteps=1, every=1)
    dt = corrected["Dt"][1]
    assert corrected["c_vm"][1] == pytest.approx(2.0 * G * (omega * dt) ** 2, rel=1e-2)


def test_plain_rotation_spurious_stress_bounded_by_surface_deficiency(tmp_path):
    # the spurious stress never grows faster than the t = 0 surface-deficiency rate
    omega = omega_of(V_RIM)
    thermo = run_rotation(tmp_path, "")
    envelope = predicted_von_mises_rate(omega) * thermo["Time"]
    assert np.all(thermo["c_vm"] <= 1.01 * envelope + 1.0)


@pytest.mark.xfail(strict=True, raises=AssertionError, reason=(
    "known limitation of uncorrected SPH: at the free surface the velocity gradient of a rigid "
    "rotation has a spurious symmetric part (about 0.5 G omega of von Mises rate here); the "
    "block reaches ~1.6 GPa von Mises (60 rho v^2, 0.18 G omega t) after 400 steps, loses ~60 % "
    "of its angular momentum and ~80 % of its kinetic energy into elastic energy. Use "
    "`pair_style sph/impact correction yes` for spinning bodies."))
def test_plain_rotation_keeps_block_rigid(tmp_path):
    thermo = run_rotation(tmp_path, "")
    rigid_body_bounds(thermo, V_RIM)

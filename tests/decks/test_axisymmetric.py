"""The axisymmetric (RZ) model, fix sph/impact geometry rz, against values computed here
independently of the code:

* the discrete equations conserve total energy and axial momentum: at any instant
  sum_i (v_i . f_i + m_i de_i/dt) = 0 and sum_i f_z,i = 0 to round-off, on an impact with failure,
  spall, the axis images and the hoop terms (measured with the forces and de/dt of one force
  evaluation, run 0, where the velocities the pair terms use are the atoms' own); the axial
  momentum of a free impact is conserved over a run;
* the hoop terms: the radial breathing frequency of a thin elastic ring, omega = sqrt(E/rho)/R
  (free faces: uniaxial hoop stress), and of a long thin tube, omega = sqrt(E/((1 - nu^2) rho))/R
  (axially periodic: plane strain), E and nu from the material's bulk and shear moduli;
* the planar Hugoniot (Rankine-Hugoniot jump conditions, analysis/references/shock.py) of a wide
  flyer on a wide target, read near the axis, at the 3D test's tolerance (test_planar_impact.py);
* the impact deck in RZ gives the same answer on 1 and 2 ranks and after a restart.
# ctest: mpi
"""
import re
from pathlib import Path

import numpy as np
import pytest

from analysis.dumpio import iter_dump, read_last_frame
from analysis.lammps_log import parse_thermo
from analysis.references.materials import Hugoniot
from analysis.references.shock import symmetric_impact_state
from deckrun import (LITERATURE, POTENTIALS, REPO, block_deck, deck_head, run_deck, run_ok,
                     shock_state)

IMPACT = REPO / "examples" / "impact" / "in.impact"


def rz_impact(spacing=1.25e-4, speed=3000.0, radius=24, layers=8, ball=4, steps=300,
              tail=""):
    """A sphere (radius `ball` spacings) on a free plate disc (`radius` x `layers` spacings) in
    the r-z plane, ring masses 2 pi r rho0 dx^2, with failure and the default artificial stress."""
    return deck_head("s s p", f"sq {spacing} origin 0.5 0.5 0", dimension=2) + f"""region box block 0 {radius} -{layers} {2 * ball + 2} -0.5 0.5 units lattice
create_box 2 box
region plate block 0 {radius} -{layers} -0.001 -0.5 0.5 units lattice
create_atoms 1 region plate
region ball sphere 0 {ball + 0.5} 0 {ball} units lattice
create_atoms 2 region ball
fix rmass all property/atom rmass ghost yes
group plate type 1
group ball type 2
variable m1 atom 2*PI*x*2703*{spacing}^2
variable m2 atom 2*PI*x*2785*{spacing}^2
set group plate mass v_m1
set group ball mass v_m2
velocity ball set 0 {-speed} 0 units box
pair_style sph/impact
pair_coeff * * {LITERATURE} Al6061-T6 Al2024-T3
fix sph all sph/impact h0 {1.2 * spacing} geometry rz
fix damage all sph/damage
neighbor {0.5 * spacing} bin
neigh_modify every 1 delay 0 check yes
timestep 1e-9
variable pzat atom mass*vy
compute pz all reduce sum v_pzat
thermo_style custom step time f_sph[3] c_pz f_damage
thermo_modify format float %.17g
thermo 20
run {steps}
{tail}"""


ONE_EVALUATION = """dump d all custom 1 evaluation.dump id type x y vx vy fx fy mass f_sph[17]
dump_modify d format float %.17g sort id
run 0
"""


def energy_and_axial_force_residuals(directory):
    frame = read_last_frame(directory / "evaluation.dump")
    m = frame["mass"]
    power = frame["vx"] * frame["fx"] + frame["vy"] * frame["fy"]
    heating = m * frame["f_sph[17]"]
    energy_rate = power.sum() + heating.sum()
    return (abs(energy_rate) / np.abs(heating).sum(),
            abs(frame["fy"].sum()) / np.abs(frame["fy"]).sum())


@pytest.mark.parametrize("nprocs", [1, 2])
def test_discrete_energy_and_axial_momentum_balance(tmp_path, nprocs):
    """One force evaluation of an impact with failed particles, on the axis images: the work rate
    of the forces and the heating rate cancel, the axial forces sum to zero, to round-off."""
    result = run_ok(rz_impact(tail=ONE_EVALUATION), tmp_path, nprocs=nprocs)
    assert result.thermo[0].last("f_damage") > 20, "no failure: the test would not see it"
    energy, axial = energy_and_axial_force_residuals(tmp_path)
    print(f"{nprocs} rank(s): energy rate residual {energy:.2e}, axial force residual {axial:.2e}")
    assert energy < 1e-12
    assert axial < 1e-12


def test_axial_momentum_of_a_free_impact_is_conserved(tmp_path):
    thermo = run_ok(rz_impact(steps=1500), tmp_path).thermo[0]
    pz = thermo["c_pz"]
    assert np.abs(pz - pz[0]).max() <= 1e-12 * abs(pz[0])
    # the energy changes by the time-integration error only: measured 7.2e-5 (commit eb1f769,
    # `pytest -s test_axisymmetric.py -k axial_momentum_of_a_free`); bound 5 x that
    total = thermo["f_sph[3]"]
    drift = np.abs(total - total[0]).max() / total[0]
    print(f"energy drift {drift:.3e}")
    assert drift <= 3.5e-4


# ---------------------------------------------------------------- breathing of a ring and a tube

RHO0, K_BULK, G_SHEAR = 2703.0, 74.2179e9, 27.6e9    # Al6061-T6 of potentials/Al_literature
E_YOUNG = 9.0 * K_BULK * G_SHEAR / (3.0 * K_BULK + G_SHEAR)
NU = (3.0 * K_BULK - 2.0 * G_SHEAR) / (2.0 * (3.0 * K_BULK + G_SHEAR))


def ring_deck(spacing, radius, width, axial_periodic, duration):
    """A ring of square cross-section width x width (spacings) at mean radius `radius` (m), all
    particles moving out at 1 m/s (elastic: strain 2e-4, stress 15 MPa, far below yield)."""
    n = width
    r0 = radius / spacing - 0.5 * n
    boundary = "s p p" if axial_periodic else "s s p"
    return deck_head(boundary, f"sq {spacing} origin 0.5 0.5 0", dimension=2) + f"""region box block 0 {r0 + n + 2} 0 {n} -0.5 0.5 units lattice
create_box 1 box
region ring block {r0} {r0 + n} 0 {n} -0.5 0.5 units lattice
create_atoms 1 region ring
fix rmass all property/atom rmass ghost yes
variable m atom 2*PI*x*{RHO0}*{spacing}^2
set group all mass v_m
velocity all set 1.0 0 0 units box
pair_style sph/impact
pair_coeff * * {LITERATURE} Al6061-T6
fix sph all sph/impact h0 {1.2 * spacing} geometry rz
neighbor {0.3 * spacing} bin
neigh_modify every 1 delay 0 check yes
timestep 1e-9
compute vr all reduce ave vx
thermo_style custom step time c_vr
thermo_modify format float %.17g
thermo 5
variable left equal {duration}-time
fix halt all halt 5 v_left <= 0.0 error continue message no
run 100000000
"""


def breathing_period(thermo):
    """Period of the mean radial velocity from its zero crossings (linear interpolation)."""
    t, v = thermo["Time"], thermo["c_vr"]
    crossings = []
    for k in range(len(v) - 1):
        if v[k] == 0.0 or v[k] * v[k + 1] < 0.0:
            crossings.append(t[k] - v[k] * (t[k + 1] - t[k]) / (v[k + 1] - v[k]))
    assert len(crossings) >= 4, "fewer than two periods"
    return 2.0 * np.mean(np.diff(crossings))


@pytest.mark.parametrize("axial_periodic", [False, True], ids=["ring", "tube"])
def test_breathing_frequency_of_a_thin_ring_and_a_tube(tmp_path, axial_periodic):
    spacing, radius = 5.0e-5, 5.0e-3
    # plane stress (free faces) E; plane strain (periodic along the axis) E / (1 - nu^2)
    modulus = E_YOUNG / (1.0 - NU ** 2) if axial_periodic else E_YOUNG
    omega = np.sqrt(modulus / RHO0) / radius
    period = 2.0 * np.pi / omega
    thermo = run_ok(ring_deck(spacing, radius, 10, axial_periodic, 2.3 * period), tmp_path).thermo[0]
    measured = breathing_period(thermo)
    print(f"{'tube' if axial_periodic else 'ring'}: period {measured * 1e6:.4f} us, "
          f"closed form {period * 1e6:.4f} us ({measured / period - 1:+.2%})")
    # thin-ring theory neglects the wall's thickness (width/R = 0.1: corrections of order
    # (w/R)^2 / 12 < 0.1 %) and rotary inertia; the tolerance separates the two cases, 5.8 % apart
    assert measured == pytest.approx(period, rel=0.01)


# ---------------------------------------------------------------- planar Hugoniot near the axis

C0, S1, GAMMA0, A = 5240.0, 1.40, 1.97, 0.48
STEINBERG_6061 = Hugoniot("Steinberg 6061-T6", RHO0, C0, S1, GAMMA0, A, "UCRL-MA-106439")
HYDRO = f"""# DATE: 2026-12-24 UNITS: si CITATION: Steinberg UCRL-MA-106439 (6061-T6 Hugoniot)
material Al6061-gruneisen
  density {RHO0}
  shear_modulus 27.6e9
  specific_heat 896
  room_temperature 293.15
  melt_temperature 925
  eos gruneisen {C0} {S1} 0 0 {GAMMA0} {A}
  strength none
end
"""
SPACING = 1.0e-4
TARGET_LAYERS, FLYER_LAYERS, DISC, READ = 120, 70, 110, 20


def planar_deck(V):
    """A flyer disc (DISC x FLYER_LAYERS spacings) on a target disc (DISC x TARGET_LAYERS) in the
    r-z plane; the edge release reaches the read-out radius READ after the measurement."""
    P, Us, up = symmetric_impact_state(V, STEINBERG_6061)
    t_end = 60 * SPACING / Us
    steps = int(t_end / (0.3 * 1.2 * SPACING * 0.8 / (1.6 * C0 + V))) + 20
    return deck_head("s s p", f"sq {SPACING} origin 0.5 0 0", dimension=2) + f"""region box block 0 {DISC} -1 {TARGET_LAYERS + FLYER_LAYERS + 1} -0.5 0.5 units lattice
create_box 2 box
region target block 0 {DISC} -0.5 {TARGET_LAYERS - 0.5} -0.5 0.5 units lattice
region flyer block 0 {DISC} {TARGET_LAYERS - 0.5} {TARGET_LAYERS + FLYER_LAYERS - 0.5} -0.5 0.5 units lattice
create_atoms 1 region target
create_atoms 2 region flyer
fix rmass all property/atom rmass ghost yes
variable m atom 2*PI*x*{RHO0}*{SPACING}^2
set group all mass v_m
group flyer type 2
velocity flyer set 0 {-V} 0 units box
pair_style sph/impact
pair_coeff * * materials.sphimpact Al6061-gruneisen Al6061-gruneisen
fix sph all sph/impact h0 {1.2 * SPACING} geometry rz
neighbor {0.2 * SPACING} bin
neigh_modify every 1 delay 0 check yes
timestep 1e-10
thermo 50
dump profile all custom 5 profile.dump id type x y vy f_sph[2]
dump_modify profile time yes sort id
run {steps}
"""


def measure_near_axis(directory: Path, rmin=0.0, rmax=READ):
    """Shock speed from the front position in time, P and up on the shocked plateau, over the
    rings from rmin to rmax spacings from the axis (by default all within READ, the axis images
    and the first rows included)."""
    front_times, front_z, plateaus = [], [], []
    for frame in iter_dump(directory / "profile.dump"):
        near = (frame["type"] == 1) & (frame["x"] >= rmin * SPACING) & (frame["x"] < rmax * SPACING)
        z, p, vz = frame["y"][near], frame["f_sph[2]"][near], frame["vy"][near]
        if not p.max() > 0.0:
            continue
        shocked = p > 0.5 * p.max()
        zfront = z[shocked].min()
        depth = (TARGET_LAYERS - 0.5) * SPACING - zfront
        if 15 * SPACING < depth < 55 * SPACING:
            front_times.append(frame.time)
            front_z.append(zfront)
            ztop = z[shocked].max()
            plateau = (z > zfront + 8 * SPACING) & (z < ztop - 8 * SPACING)
            if plateau.sum() >= 4 * (rmax - rmin):
                plateaus.append((p[plateau].mean(), -vz[plateau].mean()))
    assert len(front_times) > 5, "the shock did not cross the measurement window"
    assert len(plateaus) > 3, "no shocked plateau"
    return shock_state(front_times, front_z, plateaus)


@pytest.mark.parametrize("V", [1000.0, 5000.0, 10000.0])
def test_planar_hugoniot_near_the_axis(tmp_path, V):
    (tmp_path / "materials.sphimpact").write_text(HYDRO)
    run_ok(planar_deck(V), tmp_path)
    P, Us, up = measure_near_axis(tmp_path)
    P_rh, Us_rh, up_rh = symmetric_impact_state(V, STEINBERG_6061)
    print(f"V={V}: P {P:.4e} vs {P_rh:.4e}, Us {Us:.1f} vs {Us_rh:.1f}, up {up:.1f} vs {up_rh:.1f}")
    assert P == pytest.approx(P_rh, rel=0.03)
    assert Us == pytest.approx(Us_rh, rel=0.03)
    assert up == pytest.approx(up_rh, rel=0.03)
    # the first three rings alone, where the axis treatment acts: its error, measured -1.4 to
    # -3.6 % in P and -3.7 to -5.4 % in up (doc/fix_sph_impact.md, "Axisymmetric model")
    P3, Us3, up3 = measure_near_axis(tmp_path, 0, 3)
    print(f"  first 3 rings: P {P3 / P_rh - 1:+.1%}, Us {Us3 / Us_rh - 1:+.1%}, up {up3 / up_rh - 1:+.1%}")
    assert P3 == pytest.approx(P_rh, rel=0.06)
    assert Us3 == pytest.approx(Us_rh, rel=0.03)
    assert up3 == pytest.approx(up_rh, rel=0.06)


# ---------------------------------------------------------------- the impact deck: ranks, restart

QUICK = {"potentials": POTENTIALS, "symmetry": "axisymmetric", "speed": 5, "thickness": 1,
         "time": 1.5, "restartevery": 200, "dumpevery": 100, "digits": 17}


def final_by_initial_site(directory):
    frames = list(iter_dump(directory / "dump.impact"))
    first, last = frames[0], frames[-1]
    order_first = np.lexsort((np.round(first["y"] / 1e-7), np.round(first["x"] / 1e-7)))
    site_of_id = dict(zip(first["id"][order_first], range(len(order_first))))
    order = np.argsort([site_of_id[i] for i in last["id"]])
    return {c: last[c][order] for c in ("x", "y", "vx", "vy", "density", "pressure")}


def test_impact_deck_on_1_and_2_ranks_and_after_a_restart(tmp_path):
    run_ok(IMPACT.read_text(), tmp_path / "np1", variables=QUICK)
    run_ok(IMPACT.read_text(), tmp_path / "np2", nprocs=2, variables=QUICK)
    # stopped after two chunks (step 400), then resumed from restart.400
    stopped = tmp_path / "restart"
    run_ok(IMPACT.read_text(), stopped, variables=dict(QUICK, chunks=2))
    assert (stopped / "restart.400").exists()
    result = run_deck(IMPACT.read_text(), stopped, variables=dict(QUICK, resume="yes"))
    assert result.returncode == 0, result.output[-2000:]
    one = final_by_initial_site(tmp_path / "np1")
    for name in ("np2", "restart"):
        other = final_by_initial_site(tmp_path / name)
        for column, values in one.items():
            scale = np.abs(values).max()
            difference = np.abs(other[column] - values).max() / scale
            print(f"{name} {column}: {difference:.2e}")
            assert difference < 1e-9, f"{name}: {column} differs by {difference:.2e}"
    # compute sph/ejecta takes the same linking length in the resumed run as in the original
    # (from the rings' reference spacing, not from their radius now: 4-5 % shorter in the matrix's
    # extended runs before), and so the same fragments and ejecta to round-off
    lengths = [re.findall(r"sph/ejecta: linking length (\S+),", (tmp_path / name / "log.lammps")
                          .read_text()) for name in ("np1", "restart")]
    assert len(lengths[0]) == 1 and lengths[1], lengths
    assert set(lengths[1]) == set(lengths[0]), lengths
    rows = {name: parse_thermo((tmp_path / name / "log.lammps").read_text())[-1]
            for name in ("np1", "restart")}
    for column in ("front_ejecta_mass", "rear_ejecta_mass", "target_mass", "lodged_mass",
                   "all_fragments"):
        np.testing.assert_allclose(rows["restart"].last(column), rows["np1"].last(column),
                                   rtol=1e-9, atol=1e-12 * rows["np1"].last("initial_mass"),
                                   err_msg=column)


# ---------------------------------------------------------------- bad input

@pytest.mark.parametrize("change, message", [
    (("geometry rz", "geometry xy"), "geometry xy is unknown: expected 3d or rz"),
    (("geometry rz", ""), "needs geometry rz"),
    (("geometry rz", "geometry rz symmetry x 0.0"), "symmetry x 0.0: with geometry rz"),
    (("origin 0.5 0.5 0", "origin 0.0 0.5 0"), "at x = r <= 0"),
    (("boundary s s p", "boundary p s p"), "periodic in x"),
])
def test_rz_input_errors(tmp_path, change, message):
    deck = rz_impact(steps=1)
    assert change[0] in deck
    result = run_deck(deck.replace(*change), tmp_path)
    assert result.returncode != 0
    assert any(message in line for line in result.error_lines()), result.output[-2000:]


def test_the_unchanged_rz_deck_runs(tmp_path):
    """The decks of the error tests differ from this one by their change only."""
    run_ok(rz_impact(steps=1), tmp_path)


def test_rz_geometry_needs_a_2d_system(tmp_path):
    result = run_deck(block_deck(fix_options="geometry rz") + "run 1\n", tmp_path)
    assert result.returncode != 0
    assert any("geometry rz needs a 2d system" in line for line in result.error_lines()), \
        result.output[-2000:]


def test_ejecta_axis_must_be_the_axis_of_symmetry(tmp_path):
    deck = rz_impact(steps=1).replace("run 1\n", "compute ej all sph/ejecta axis z\n"
                                      "thermo_style custom step c_ej[2]\nrun 1\n")
    result = run_deck(deck, tmp_path)
    assert result.returncode != 0
    assert any("axis of symmetry, y" in line for line in result.error_lines()), result.output[-2000:]

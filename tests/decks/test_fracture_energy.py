"""fix sph/damage softening crack_band: fracture that costs energy.

Independent references, computed here, not by the code under test:
- the plane-strain fracture energy of 6061-T6 by hand, G_f = K_IC^2 (1 - nu^2) / E with the
  datasheet K_IC = 29 MPa m^0.5, E = 68.9 GPa, nu = 0.33 (the fracture_toughness line of the
  shipped 6061-T6 record, potentials/Al_literature.sphimpact, quotes them);
  a bar that separates across one crack band must have spent G_f per unit crack area, at every
  particle spacing (Bazant & Oh's crack band: the band's g = G_f / L_c with L_c the spacing);
- the band's internal energy: the SPH energy equation (pair sums of the stress power of the
  carried stress, physics/sph_interaction.h) integrates the work done on the band independently
  of the crack band's own bookkeeping w (strain increments of the state update);
- a fractured layer released at rest on an intact floor has no source of motion but the elastic
  energy stored at release: its kinetic energy must not grow beyond it;
- softening off (the default) and the crack band with G_f = 0 are today's instant failure:
  the same numbers to the last digit.
"""
import math

import numpy as np
import pytest

from analysis.dumpio import iter_dump
from deckrun import POTENTIALS, REPO, deck_head, run_deck, run_ok

RHO0 = 2703.0
C1 = 74.2179e9          # bulk modulus rho0 C^2 of Steinberg's 6061-T6 (polynomial C1)
SHEAR = 27.6e9
K_IC, E_YOUNG, NU = 29.0e6, 68.9e9, 0.33
G_F = K_IC**2 * (1.0 - NU**2) / E_YOUNG        # 10.88 kJ/m^2
LATERAL = 4                                      # sites across the laterally periodic column

# "Bar": elastic (never yields), no failure, no spall: it cannot fail. "Al6061-T6": the same
# elastic solid with a spall strength of 1 GPa and the fracture toughness of 6061-T6.
# No energy term in the EOS (C4 = 0): the fracture heat in e does not push.
MATERIALS = f"""# DATE: 2026-12-24 UNITS: si CITATION: test materials: Steinberg 6061-T6 rho0, C1 = rho0 C^2, G0; elastic; spall 1 GPa
material Bar
  density {RHO0}
  shear_modulus {SHEAR}
  specific_heat 896
  room_temperature 293.15
  melt_temperature 925
  eos polynomial 0 {C1} 0 0 0 0 0
  strength elastic
end
material Al6061-T6
  density {RHO0}
  shear_modulus {SHEAR}
  specific_heat 896
  room_temperature 293.15
  melt_temperature 925
  eos polynomial 0 {C1} 0 0 0 0 0
  strength elastic
  spall_strength 1.0e9
  fracture_toughness {K_IC} {E_YOUNG} {NU}
end
"""

BAR_LENGTH = 4.0e-3
RATE = 1.0e5            # 1/s, initial uniform stretch rate along z
PULL_TIME = 0.6e-6


def bar_deck(spacing, pair_options=""):
    """A laterally periodic column (uniaxial strain), BAR_LENGTH long, of material Bar with one
    layer of Al6061-T6 at its middle, the crack band; every particle starts with v_z = RATE (z -
    centre), so that the tension grows uniformly until the release waves from the free ends
    arrive (after 0.3 us), and the band layer spalls at P = -1 GPa at 0.14 us."""
    layers = int(round(BAR_LENGTH / spacing)) + 1
    mid = (layers - 1) // 2
    centre = mid * spacing
    return deck_head("p p s", f"sc {spacing}") + f"""region box block 0 {LATERAL} 0 {LATERAL} -1 {layers} units lattice
create_box 2 box
region bar block INF INF INF INF -0.5 {layers - 0.5} units lattice
create_atoms 1 region bar
region band block INF INF INF INF {mid - 0.5} {mid + 0.5} units lattice
set region band type 2
region lo block INF INF INF INF INF {mid - 0.5} units lattice
region hi block INF INF INF INF {mid + 0.5} INF units lattice
group band type 2
group lo region lo
group hi region hi
mass * {RHO0 * spacing**3}
pair_style sph/impact {pair_options}
pair_coeff * * materials.sphimpact Bar Al6061-T6
fix sph all sph/impact h0 {1.2 * spacing}
fix damage band sph/damage softening crack_band
variable vz atom {RATE}*(z-{centre})
velocity all set 0 0 v_vz
neighbor {0.5 * spacing} bin
neigh_modify every 1 delay 0 check yes
timestep 1e-10
variable me atom mass*f_sph[7]
compute heat band reduce sum v_me
compute vlo lo reduce ave vz
compute vhi hi reduce ave vz
variable left equal {PULL_TIME}-time
fix halt all halt 1 v_left < 0.0 error continue
thermo 1
thermo_style custom step time f_damage f_damage[2] f_damage[3] c_heat c_vlo c_vhi f_sph[3]
thermo_modify format float %.15g
run 100000
"""


@pytest.mark.parametrize("artificial_stress", [False, True], ids=["no_R", "default_R"])
@pytest.mark.parametrize("spacing", [1.0e-4, 0.5e-4, 0.25e-4])
def test_bar_separates_at_the_fracture_energy(tmp_path, spacing, artificial_stress):
    (tmp_path / "materials.sphimpact").write_text(MATERIALS)
    options = "" if artificial_stress else "artificial_stress 0 4"
    result = run_ok(bar_deck(spacing, options), tmp_path)
    assert f"G_f = {G_F:.6g} J/m^2 (material record: fracture_toughness)" in result.output
    thermo = result.thermo[-1]
    area = (LATERAL * spacing) ** 2
    failed, softening = thermo["f_damage"], thermo["f_damage[2]"]
    band_particles = LATERAL * LATERAL
    assert failed[-1] == band_particles and softening[-1] == 0, "the band did not separate"
    booked = thermo.last("f_damage[3]") / area
    heat = thermo.last("c_heat") / area
    separated = int(np.argmax(failed == band_particles))
    opening = thermo["c_vhi"] - thermo["c_vlo"]
    energy = thermo["f_sph[3]"]
    print(f"dx {spacing * 1e3:g} mm, R {artificial_stress}: booked {booked:.1f} J/m^2, band heat "
          f"{heat:.1f} J/m^2 (G_f {G_F:.1f}), separated at {thermo['Time'][separated] * 1e9:.0f} ns, "
          f"halves' relative velocity {opening[separated]:.2f} -> {opening[-1]:.2f} m/s, total "
          f"energy change {(energy[-1] - energy[0]) / (G_F * area):.2e} G_f A")
    # the booked energy per crack area is G_f (the last step's overshoot is one step's share)
    assert booked == pytest.approx(G_F, rel=2e-3)
    # the band's internal energy is the work done on it (its stored elastic energy at initiation
    # included, as in w); the artificial stress R splits its pair work evenly between both sides,
    # so without R only
    if not artificial_stress:
        assert heat == pytest.approx(G_F, rel=1e-2)
    # separated: once the band has failed, no tension pulls the halves back together
    assert (opening[separated:] >= opening[separated] * (1.0 - 1e-3)).all()
    assert opening[-1] > 0.0
    # the dissipated energy stays in e: the total energy is conserved, to the time-integration
    # error, which falls with the spacing: measured (commit eb1f769, `pytest -s
    # test_fracture_energy.py -k bar_separates_at`, without and with R) 5.1e-3 and 5.3e-3 G_f A at
    # 0.1 mm, 1.3e-3 and 1.9e-3 at 0.05 mm, 7.4e-5 and 3.2e-4 at 0.025 mm; bound about 3 x the
    # larger (2 x at 0.1 mm, where the bound was 1e-2 before)
    bound = {1.0e-4: 1e-2, 0.5e-4: 6e-3, 0.25e-4: 1e-3}[spacing]
    assert abs(energy[-1] - energy[0]) < bound * G_F * area


def test_bar_separates_alike_on_one_and_two_ranks(tmp_path):
    """The bar of the test above (0.1 mm, no R) on 2 MPI ranks, split along the bar (processors
    1 1 2: the band layer at the boundary of the two subdomains, its neighbours ghosts of the
    other rank): the band fails at the same step, and the booked fracture energy, the band's heat
    and the halves' opening velocity agree with the 1-rank run to round-off (the sums are taken in
    another order)."""
    deck = bar_deck(1.0e-4, "artificial_stress 0 4")
    deck = deck.replace("region box block", "processors 1 1 *\nregion box block", 1)
    runs = {}
    for n in (1, 2):
        (tmp_path / f"ranks{n}").mkdir()
        (tmp_path / f"ranks{n}" / "materials.sphimpact").write_text(MATERIALS)
        runs[n] = run_ok(deck, tmp_path / f"ranks{n}", nprocs=n).thermo[-1]
    one, two = runs[1], runs[2]
    band_particles = LATERAL * LATERAL
    steps = {n: int(np.argmax(r["f_damage"] == band_particles)) for n, r in runs.items()}
    print("separation step:", steps, "booked:", one.last("f_damage[3]"), two.last("f_damage[3]"))
    assert one["f_damage"][-1] == band_particles
    assert steps[1] == steps[2]
    for column in ("f_damage[3]", "c_heat", "c_vlo", "c_vhi", "f_sph[3]"):
        assert two.last(column) == pytest.approx(one.last(column), rel=1e-9, abs=1e-12), column


def layer_on_floor_deck(damage_options, spacing=1.0e-4, floor=12, top=8, rate=1.0e6, pull=60,
                        damp=3000, free=3000):
    """A laterally periodic column: an intact floor of Bar (`floor` layers) under a layer of
    Al6061-T6 (`top` layers) that is fractured by a prescribed uniaxial stretch (v_z = rate (z -
    interface), forces held at zero, `pull` steps of 1 ns: tension past the spall strength, then
    softening), moved back to its sites in as many steps, brought to rest with a viscous drag, and
    released: `free` steps without drag. Output: the kinetic energy, the largest speed and the
    stored elastic energy: psi(sigma) = P^2/(2K) + sigma_vm^2/(6G) of the carried stress of intact
    and failed particles, and for a softening one (1 - d) psi0+ + P_c^2/(2K) of its effective
    stress (the energy its secant stiffness (1 - d) stores)."""
    interface = (floor - 0.5) * spacing
    back = rate / (1.0 + rate * pull * 1e-9)
    return deck_head("p p s", f"sc {spacing}") + f"""region box block 0 {LATERAL} 0 {LATERAL} -1 {floor + top + 4} units lattice
create_box 2 box
region floor block INF INF INF INF -0.5 {floor - 0.5} units lattice
region top block INF INF INF INF {floor - 0.5} {floor + top - 0.5} units lattice
create_atoms 1 region floor
create_atoms 2 region top
group top type 2
mass * {RHO0 * spacing**3}
pair_style sph/impact
pair_coeff * * materials.sphimpact Bar Al6061-T6
fix sph all sph/impact h0 {1.2 * spacing} dtmax 1e-9
fix damage top sph/damage {damage_options}
neighbor {0.5 * spacing} bin
neigh_modify every 1 delay 0 check yes
timestep 1e-9
variable speed atom sqrt(vx*vx+vy*vy+vz*vz)
variable s0s0 atom f_damage[9]^2+f_damage[10]^2+f_damage[11]^2+2*(f_damage[12]^2+f_damage[13]^2+f_damage[14]^2)
variable pt0 atom (f_damage[15]<0)*f_damage[15]
variable pc0 atom (f_damage[15]>0)*f_damage[15]
variable soft atom (f_damage[8]>0)*(f_damage[2]==0)*(f_damage[5]>0)
variable psi atom mass/f_sph[1]*(v_soft*((1-f_damage[5])*(v_s0s0/(4*{SHEAR})+v_pt0^2/(2*{C1}))+v_pc0^2/(2*{C1}))+(1-v_soft)*(f_sph[2]^2/(2*{C1})+f_sph[6]^2/(6*{SHEAR})))
compute vmax all reduce max v_speed
compute stored all reduce sum v_psi
compute dmin top reduce min f_damage[5]
thermo_style custom step time f_damage f_damage[2] c_dmin f_sph[2] c_stored c_vmax
thermo_modify format float %.10g
thermo 100
fix hold all setforce 0 0 0
variable vz1 atom {rate}*(z-{interface})
velocity top set 0 0 v_vz1
run {pull}
variable vz2 atom {-back}*(z-{interface})
velocity top set 0 0 v_vz2
run {pull}
unfix hold
velocity all set 0 0 0
fix drag all viscous {RHO0 * spacing**3 / 100e-9}
run {damp}
unfix drag
run {free}
"""


def test_fractured_layer_on_a_floor_stays_at_rest(tmp_path):
    for name in ("crack_band", "instant"):
        (tmp_path / name).mkdir()
        (tmp_path / name / "materials.sphimpact").write_text(MATERIALS)
    band = run_ok(layer_on_floor_deck("softening crack_band"), tmp_path / "crack_band")
    pulled, _, _, released = band.thermo
    particles = 8 * LATERAL * LATERAL
    # fractured: every particle of the layer has initiated and softened (none fully failed: the
    # crack band carries what is left of its strength)
    assert pulled.last("f_damage") + pulled.last("f_damage[2]") == particles
    assert pulled.last("c_dmin") > 0.5
    kinetic, stored, vmax = released["f_sph[2]"], released["c_stored"], released["c_vmax"]
    print(f"crack band: d >= {pulled.last('c_dmin'):.3f}; released with max speed {vmax[0]:.2e} "
          f"m/s, kinetic {kinetic[0]:.2e} J, stored {stored[0]:.2e} J; max speed after "
          f"{vmax.max():.2e} m/s, at the end {vmax[-1]:.2e} m/s")
    # at rest: no velocity grows, no energy appears
    assert vmax.max() <= max(1.5 * vmax[0], 1e-4)
    assert vmax[-1] <= vmax[0]
    assert (kinetic + stored <= (kinetic[0] + stored[0]) * (1 + 1e-4)).all()
    # today's instant failure, same deck, for comparison (the failed layer's compressive-only
    # pairs against the floor's locked odd-even stress pattern push it off: its speed grows)
    instant = run_ok(layer_on_floor_deck(""), tmp_path / "instant").thermo[-1]
    print(f"instant failure: released with max speed {instant['c_vmax'][0]:.2e} m/s, max speed "
          f"after {instant['c_vmax'].max():.2e} m/s, stored {instant['c_stored'][0]:.2e} J")


SPHERE_PLATE = (REPO / "examples" / "sphere_plate" / "in.sphere_plate").read_text()
FINAL = ("write_dump all custom final.dump id type x y z vx vy vz f_sph[1] f_sph[2] f_sph[4] "
         "f_sph[7] f_damage[1] f_damage[2] modify sort id format float %.17g\n")


@pytest.mark.parametrize("options", ["softening off", "softening crack_band fracture_energy 0"])
def test_without_softening_the_answers_are_unchanged(tmp_path, options):
    """A 5 km/s sphere on a 2 x 2 x 1 mm plate, 200 steps (about 1500 particles fail): softening
    off, and the crack band with G_f = 0 (every band fails at initiation), give the default's
    numbers to the last digit."""
    variables = {"speed": 5, "side": 2, "steps": 200, "every": 50, "potentials": POTENTIALS}
    default = 'if "${damage} == yes" then "fix damage all sph/damage"'
    assert default in SPHERE_PLATE
    runs = {}
    for name, deck in (("default", SPHERE_PLATE),
                       ("other", SPHERE_PLATE.replace(default, f"fix damage all sph/damage {options}"))):
        run_ok(deck + FINAL, tmp_path / name, variables=variables)
        runs[name] = (tmp_path / name / "final.dump").read_text()
    final = next(iter_dump(tmp_path / "default" / "final.dump"))
    assert final["f_damage[2]"].sum() > 1000, "too few failed particles for the comparison"
    assert runs["other"] == runs["default"]


RZ_FINAL = FINAL.replace(" z vx vy vz", " vx vy").replace(
    " f_sph[7]", " f_sph[7] f_damage[5] f_damage[6] f_damage[9]")


def test_crack_band_in_rz_continues_exactly_after_a_restart(tmp_path):
    """The r-z impact deck of test_axisymmetric.py (3 km/s, failure, artificial stress) with the
    crack band: particles soften and book fracture energy, the total energy stays conserved, and
    a run resumed from a restart file at step 150 (d, w, psi_i, S0, P0 from the file) ends where
    the uninterrupted run does."""
    from test_axisymmetric import rz_impact
    deck = rz_impact(steps=150, tail="write_restart restart.150\nrun 150\n" + RZ_FINAL)
    deck = deck.replace("fix damage all sph/damage", "fix damage all sph/damage softening crack_band")
    deck = deck.replace("thermo_style custom step time f_sph[3] c_pz f_damage",
                        "thermo_style custom step time f_sph[3] c_pz f_damage f_damage[2] f_damage[3]")
    result = run_ok(deck, tmp_path / "whole")
    first, second = result.thermo
    assert first.last("f_damage[2]") > 0, "no softening particle at the restart"
    assert second.last("f_damage[3]") > 0
    energy = np.concatenate([first["f_sph[3]"], second["f_sph[3]"]])
    print(f"softening {first.last('f_damage[2]'):.0f}, failed {second.last('f_damage'):.0f}, "
          f"booked {second.last('f_damage[3]'):.3e} J, energy drift "
          f"{(energy.max() - energy.min()) / energy[0]:.2e}")
    # measured 7.2e-5 (commit eb1f769, `pytest -s test_fracture_energy.py -k crack_band_in_rz`);
    # bound 5 x that
    assert (energy.max() - energy.min()) / energy[0] < 3.5e-4
    # the resumed run: the pair, fixes and output again with the same IDs after read_restart
    physics = deck[deck.index("pair_style"):deck.index("run 150")]
    resumed = ("units si\ndimension 2\natom_style atomic\natom_modify map array\nnewton on\n"
               "read_restart ../whole/restart.150\nfix rmass all property/atom rmass ghost yes\n"
               + physics + "run 150\n" + RZ_FINAL)
    run_ok(resumed, tmp_path / "resumed")
    whole = next(iter_dump(tmp_path / "whole" / "final.dump"))
    again = next(iter_dump(tmp_path / "resumed" / "final.dump"))
    for column in ("x", "y", "vx", "vy", "f_sph[2]", "f_damage[5]", "f_damage[6]", "f_damage[9]"):
        scale = max(np.abs(whole[column]).max(), 1e-300)
        difference = np.abs(again[column] - whole[column]).max() / scale
        print(f"{column}: {difference:.2e}")
        assert difference < 1e-9, f"{column} differs by {difference:.2e} after the restart"


@pytest.mark.parametrize("arguments, message", [
    ("softening", "keyword softening needs a value"),
    ("softening yes", "softening yes is unknown: expected off or crack_band"),
    ("softening crack_band fracture_energy -5", "fracture_energy -5 must be >= 0"),
    ("softening crack_band friction -0.1", "friction -0.1 must be >= 0"),
    ("fracture_energy 1e4", "fracture_energy needs softening crack_band"),
    ("friction 0.6", "friction needs softening crack_band"),
])
def test_bad_softening_arguments(tmp_path, arguments, message):
    (tmp_path / "materials.sphimpact").write_text(MATERIALS)
    deck = bar_deck(1.0e-4).replace("sph/damage softening crack_band", f"sph/damage {arguments}")
    result = run_deck(deck.replace("run 100000", "run 0"), tmp_path)
    assert result.returncode != 0
    assert any(message in line for line in result.error_lines()), result.output[-2000:]


def test_material_without_fracture_toughness_needs_the_energy(tmp_path):
    (tmp_path / "materials.sphimpact").write_text(MATERIALS)
    deck = bar_deck(1.0e-4).replace("fix damage band", "fix damage all").replace("run 100000", "run 0")
    result = run_deck(deck, tmp_path)
    assert result.returncode != 0
    assert any("material Bar (atom type 1) has no fracture_toughness line" in line
               for line in result.error_lines()), result.output[-2000:]
    # with the keyword it runs, with the given G_f
    result = run_ok(deck.replace("softening crack_band", "softening crack_band fracture_energy 2e4"),
                    tmp_path)
    assert "G_f = 20000 J/m^2 (keyword fracture_energy)" in result.output


def friction_deck(friction, spacing=1.0e-4, layers=10, rate=1.0e6):
    """A laterally periodic column of Al6061-T6 under prescribed uniaxial strain (forces held at
    zero): stretched past the spall strength (20 ns at rate), where every band fails at once
    (fracture_energy 0), then compressed (40 ns at -rate) to a net compressive strain of 2 %."""
    centre = (layers - 1) / 2 * spacing
    options = "softening crack_band fracture_energy 0" + (f" friction {friction}" if friction else "")
    return deck_head("p p s", f"sc {spacing}") + f"""region box block 0 {LATERAL} 0 {LATERAL} -1 {layers} units lattice
create_box 1 box
region column block INF INF INF INF -0.5 {layers - 0.5} units lattice
create_atoms 1 region column
mass 1 {RHO0 * spacing**3}
pair_style sph/impact
pair_coeff * * materials.sphimpact Al6061-T6
fix sph all sph/impact h0 {1.2 * spacing} dtmax 1e-9
fix damage all sph/damage {options}
fix hold all setforce 0 0 0
neighbor {0.5 * spacing} bin
neigh_modify every 1 delay 0 check yes
timestep 1e-9
variable v1 atom {rate}*(z-{centre})
velocity all set 0 0 v_v1
run 20
variable v2 atom {-rate}*(z-{centre})/(1+{rate * 20e-9})
velocity all set 0 0 v_v2
run 40
write_dump all custom final.dump id z f_sph[2] f_sph[6] f_damage[2] f_damage[9] f_damage[10] f_damage[11] f_damage[15] modify sort id format float %.17g
"""


@pytest.mark.parametrize("friction", [0.0, 0.5, 2.0])
def test_failed_particles_keep_a_frictional_deviator_under_compression(tmp_path, friction):
    """Fully failed, then compressed in uniaxial strain: the carried von Mises stress is
    min(sigma_eff(S0), mu_d P) (frictional_strength.h, elastic: no intact yield limit), with the
    effective elastic state of uniaxial strain, sigma_eff(S0) / P0 = 2 G / K = 0.74 to first order."""
    (tmp_path / "materials.sphimpact").write_text(MATERIALS)
    run_ok(friction_deck(friction), tmp_path)
    final = next(iter_dump(tmp_path / "final.dump"))
    interior = (final["z"] > 3.5e-4) & (final["z"] < 5.5e-4)
    assert (final["f_damage[2]"][interior] == 1).all(), "the interior did not fail"
    P, vm = final["f_sph[2]"][interior], final["f_sph[6]"][interior]
    assert (P > 0).all()
    if friction == 0.0:
        # no frictional strength: the failed particle of instant failure (S0 no longer followed)
        assert (vm == 0.0).all()
        return
    S0 = np.stack([final[f"f_damage[{k}]"][interior] for k in (9, 10, 11)])
    vm0 = np.sqrt(1.5 * (S0**2).sum(axis=0))      # diagonal deviator (uniaxial strain)
    assert np.allclose(P, final["f_damage[15]"][interior], rtol=1e-12)
    assert vm0 / P == pytest.approx(2 * SHEAR / C1, rel=0.05)
    expected = np.minimum(vm0, friction * P)
    print(f"mu_d {friction}: P {P.mean():.3e} Pa, sigma_eff(S0) {vm0.mean():.3e}, carried "
          f"{vm.mean():.3e} (expected {expected.mean():.3e})")
    assert vm == pytest.approx(expected, rel=1e-9, abs=1e-6 * P.max())

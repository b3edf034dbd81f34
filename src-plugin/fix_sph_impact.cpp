// SPDX-License-Identifier: GPL-2.0-only
/* ----------------------------------------------------------------------
   sph-impact: SPH for hypervelocity impacts of metals, a LAMMPS plugin.

   fix sph/impact: owns the per-atom state of the SPH solid (density, specific internal energy,
   deviatoric stress, plastic strain, smoothing length) and integrates it with the positions and
   velocities by a leapfrog in which the state is advanced like the positions, with the half-step
   velocities (so that the stress the forces see is in step with the positions):

     initial_integrate:  v += dt/2 a;  e += dt/2 de/dt;  vest = v + dt/2 a;  x += dt v
     pre_force:          ghosts get v(n+1/2); pair: velocity gradient L of v(n+1/2) at x(n+1);
                         density and stress(n+1) from L (physics/solid_update.h);
                         pressure and sound speed from the EOS, artificial stress; ghosts updated
     (pair sph/impact:   forces at x(n+1) from the state (n+1), viscosity with vest; de/dt)
     final_integrate:    v += dt/2 a;  e += dt/2 de/dt
     end_of_step:        per-atom output; next time step from the CFL condition (global minimum)

   Advancing the state with the velocities of the end of the step instead (as fix sph of the SPH
   package does with density and energy) makes every elastic mode grow without artificial
   viscosity; with this ordering they stay bounded
   (tests/decks/test_elastic_wave.py::test_inviscid_column_energy).
------------------------------------------------------------------------- */

#include "fix_sph_impact.h"

#include "fix_sph_damage.h"
#include "pair_sph_impact.h"
#include "physics/solid_update.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "output.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::FixConst;
using namespace SPHImpact;

// columns that ghosts need for the pair sums
static constexpr int forward_columns[] = {
    Column::VEST, Column::VEST + 1, Column::VEST + 2, Column::RHO, Column::PRESSURE, Column::SOUND,
    Column::S, Column::S + 1, Column::S + 2, Column::S + 3, Column::S + 4, Column::S + 5, Column::H,
    Column::RSTRESS, Column::RSTRESS + 1, Column::RSTRESS + 2, Column::RSTRESS + 3,
    Column::RSTRESS + 4, Column::RSTRESS + 5};
static constexpr double BIG = 1.0e300;
enum { FORWARD_STATE, FORWARD_VELOCITY };
static constexpr int nforward = sizeof(forward_columns) / sizeof(int);
// bounds of the input checks: h0 / spacing (m/rho0)^(1/3), spacing / nearest-neighbour distance
// (0.89 on fcc and hcp, 0.92 on bcc, 1 on sc lattices), coincident atoms (fraction of a spacing)
static constexpr double H0_MIN_ERROR = 0.75, H0_MAX_ERROR = 4.0, H0_MIN_WARN = 1.0, H0_MAX_WARN = 2.0;
static constexpr double MASS_MIN_ERROR = 0.7, MASS_MAX_ERROR = 1.4, MASS_MIN_WARN = 0.85,
                        MASS_MAX_WARN = 1.15;
static constexpr double COINCIDENT = 0.1;

FixSPHImpact::FixSPHImpact(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), state(nullptr), xsph_epsilon(0.0), h0(0.0), hmin(0.2), hmax(1.25),
    cfl(0.3), dtmax(0.0), dtv(0.0), dtf(0.0), forward_mode(0), nmax_output(0),
    peratom_output(nullptr), pair(nullptr), damage(nullptr), model_geometry(Geometry::ThreeD)
{
  // geometry first: it decides which symmetry planes are allowed
  for (int k = 3; k < narg; k++)
    if (strcmp(arg[k], "geometry") == 0) {
      if (k + 1 >= narg)
        error->all(FLERR, "Illegal fix sph/impact command: keyword geometry needs a value (3d or rz)");
      parse_geometry(arg[k + 1]);
    }
  if (domain->dimension == 2 && model_geometry != Geometry::RZ)
    error->all(FLERR, "Fix sph/impact in a 2d system (dimension 2) needs geometry rz, the "
               "axisymmetric model with x = r and y = z; plane strain is not supported");
  if (domain->dimension == 3 && model_geometry == Geometry::RZ)
    error->all(FLERR, "Fix sph/impact geometry rz needs a 2d system (dimension 2, with x = r and "
               "y = z), got dimension 3");
  if (model_geometry == Geometry::RZ) {
    // the axis r = 0: the neighbours' mirror images fill the kernel support there
    if (domain->xperiodic)
      error->all(FLERR, "Fix sph/impact geometry rz: the box is periodic in x (= r); the axis needs "
                 "a non-periodic boundary (boundary f, s or m) in x");
    SymmetryPlane axis;
    axis.axis = 0;
    axis.position = 0.0;
    planes.push_back(axis);
  }

  int iarg = 3;
  while (iarg < narg) {
    const std::string word = arg[iarg];
    if (word == "symmetry") {
      parse_symmetry(narg - iarg - 1, &arg[iarg + 1]);
      iarg += 3;
      continue;
    }
    if (word == "geometry") {
      iarg += 2;
      continue;
    }
    if (word != "h0" && word != "hmin" && word != "hmax" && word != "cfl" && word != "dtmax")
      error->all(FLERR, "Unknown fix sph/impact keyword {}: expected h0, hmin, hmax, cfl, dtmax, "
                 "symmetry or geometry", word);
    if (iarg + 1 >= narg)
      error->all(FLERR, "Illegal fix sph/impact command: keyword {} needs a value", word);
    const double value = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    if (word == "h0") {
      if (value <= 0.0) error->all(FLERR, "Fix sph/impact h0 {} must be > 0 (a length)", value);
      h0 = value;
    } else if (word == "hmin") {
      if (value <= 0.0 || value > 1.0)
        error->all(FLERR, "Fix sph/impact hmin {} must be in (0, 1] (a factor of h0)", value);
      hmin = value;
    } else if (word == "hmax") {
      if (value < 1.0) error->all(FLERR, "Fix sph/impact hmax {} must be >= 1 (a factor of h0)", value);
      hmax = value;
    } else if (word == "cfl") {
      if (value <= 0.0 || value > 1.0)
        error->all(FLERR, "Fix sph/impact cfl {} must be in (0, 1]", value);
      cfl = value;
    } else if (word == "dtmax") {
      if (value <= 0.0) error->all(FLERR, "Fix sph/impact dtmax {} must be > 0 (a time)", value);
      dtmax = value;
    } else {
      error->all(FLERR, "Unknown fix sph/impact keyword {}: expected h0, hmin, hmax, cfl, dtmax, "
                 "symmetry or geometry", word);
    }
    iarg += 2;
  }
  if (h0 <= 0.0)
    error->all(FLERR, "Fix sph/impact needs the initial smoothing length: fix ID group sph/impact h0 <length>");

  time_integrate = 1;
  restart_peratom = 1;
  maxexchange = Column::NPERSIST + 2;    // pack_exchange
  comm_forward = nforward + 3;          // + SIZE0, ETA, SHEPARD in RZ (the pair's terms of ghosts)
  peratom_flag = 1;
  size_peratom_cols = Output::NCOLUMNS;
  peratom_freq = 1;
  vector_flag = 1;
  size_vector = 3;
  extvector = 1;
  global_freq = 1;
  nevery = 1;
  create_attribute = 1;    // created atoms get set_arrays (no state), not a stale row
  restart_info_pending = modify->nfix_restart_peratom > 0;
  spacing_warned = false;
  nsetup = 0;
  dt_set = 0.0;

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nmax; i++) set_arrays(i);
}

FixSPHImpact::~FixSPHImpact()
{
  if (modify->get_fix_by_id(id)) {
    atom->delete_callback(id, Atom::GROW);
    atom->delete_callback(id, Atom::RESTART);
  }
  memory->destroy(state);
  memory->destroy(peratom_output);
}

int FixSPHImpact::setmask()
{
  return INITIAL_INTEGRATE | PRE_FORCE | FINAL_INTEGRATE | END_OF_STEP;
}

void FixSPHImpact::init()
{
  pair = dynamic_cast<PairSPHImpact *>(force->pair_match("^sph/impact$", 0, 0));
  if (!pair) error->all(FLERR, "Fix sph/impact requires pair_style sph/impact");
  auto damage_fixes = modify->get_fix_by_style("^sph/damage$");
  damage = damage_fixes.empty() ? nullptr : static_cast<FixSPHDamage *>(damage_fixes[0]);
  if (!atom->rmass_flag && !atom->mass)
    error->all(FLERR, "Fix sph/impact requires an atom style with per-type or per-atom mass");
  check_integrators();
  check_timestep_setters();
  if (rz()) check_axis();
  check_smoothing_length();
  reset_dt();
}

/* ----------------------------------------------------------------------
   symmetry x|y <position>: a symmetry plane normal to x or y
------------------------------------------------------------------------- */

void FixSPHImpact::parse_symmetry(int narg, char **arg)
{
  if (narg < 2)
    error->all(FLERR, "Illegal fix sph/impact command: keyword symmetry needs 2 values "
               "(symmetry x|y <position>)");
  const std::string axis = arg[0];
  SymmetryPlane plane;
  if (axis == "x" && model_geometry == Geometry::RZ)
    error->all(FLERR, "Fix sph/impact symmetry x {}: with geometry rz, x is the radius r and the "
               "axis r = 0 is already the model's symmetry plane; a plane r = const is no symmetry "
               "of an axisymmetric body (symmetry y <z> is a mid-plane normal to the axis)", arg[1]);
  if (axis == "x")
    plane.axis = 0;
  else if (axis == "y")
    plane.axis = 1;
  else
    error->all(FLERR, "Fix sph/impact symmetry {}: the plane must be normal to x or y (symmetry x|y "
               "<position>)", axis);
  plane.position = utils::numeric(FLERR, arg[1], false, lmp);
  if (domain->periodicity[plane.axis])
    error->all(FLERR, "Fix sph/impact symmetry {} {}: the box is periodic in {}; a symmetry plane "
               "needs a non-periodic boundary (boundary f, s or m) in that dimension", axis,
               plane.position, axis);
  int same_axis = 0;
  for (const auto &p : planes)
    if (p.axis == plane.axis) {
      same_axis++;
      if (p.position == plane.position)
        error->all(FLERR, "Fix sph/impact symmetry {} {} is given twice", axis, plane.position);
    }
  if (same_axis >= 2)
    error->all(FLERR, "Fix sph/impact symmetry {} {}: at most two symmetry planes normal to {}",
               axis, plane.position, axis);
  planes.push_back(plane);
}

// the spacing and the mass of a particle of spacing dx, as the input checks write them
const char *FixSPHImpact::spacing_formula() const
{
  return rz() ? "(m/(2 pi r rho0))^(1/2)" : "(m/rho0)^(1/3)";
}
const char *FixSPHImpact::mass_formula() const
{
  return rz() ? "the ring mass 2 pi r rho0 dx^2" : "rho0 dx^3";
}

// RZ: every particle at r > 0 (a ring; one on the axis has no mass and no cross-section)
void FixSPHImpact::check_axis()
{
  bigint mine = 0, off = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if (!(atom->x[i][0] > 0.0)) mine++;
  MPI_Allreduce(&mine, &off, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (off > 0)
    error->all(FLERR, "Fix sph/impact geometry rz: {} particle(s) at x = r <= 0: an axisymmetric "
               "model has all its particles at r > 0, none on the axis (put the lattice at "
               "half-spacing offsets from x = 0)", off);
}

// geometry 3d | rz
void FixSPHImpact::parse_geometry(const std::string &name)
{
  if (name == "3d")
    model_geometry = Geometry::ThreeD;
  else if (name == "rz")
    model_geometry = Geometry::RZ;
  else
    error->all(FLERR, "Fix sph/impact geometry {} is unknown: expected 3d or rz", name);
}

// the reference size of atom i at the start of its state: m/rho0 (3D) or m/(2 pi r rho0) (RZ)
double FixSPHImpact::initial_size(int i) const
{
  const double rho0 = pair->material_of_type(atom->type[i]).density;
  if (!rz()) return atom_mass(i) / rho0;
  return Axisymmetric::ringArea(atom_mass(i), std::max(atom->x[i][0], 0.0), rho0);
}

// the particle spacing that atom i's mass gives at its reference density and present position:
// (m/rho0)^(1/3), or (m/(2 pi r rho0))^(1/2) in RZ
double FixSPHImpact::spacing_from_mass(int i) const
{
  const double rho0 = pair->material_of_type(atom->type[i]).density;
  if (!rz()) return cbrt(atom_mass(i) / rho0);
  return std::sqrt(Axisymmetric::ringArea(atom_mass(i), atom->x[i][0], rho0));
}

double FixSPHImpact::reference_spacing(int i) const
{
  return rz() ? std::sqrt(state[i][Column::SIZE0]) : cbrt(state[i][Column::SIZE0]);
}

double FixSPHImpact::hoop_radius(int i) const
{
  return Axisymmetric::hoopRadius(atom->x[i][0], reference_spacing(i));
}

// at the setup of every run: each plane within reach of the box, all particles on one side of it
// (the side of the first run is kept); two planes normal to the same axis at least a cutoff apart
void FixSPHImpact::check_symmetry()
{
  static const char *names = "xy";
  const double rc = cutoff();
  for (size_t p = 0; p < planes.size(); p++) {
    SymmetryPlane &plane = planes[p];
    const int a = plane.axis;
    const char name = names[a];
    for (size_t q = p + 1; q < planes.size(); q++)
      if (planes[q].axis == a && std::fabs(planes[q].position - plane.position) < rc)
        error->all(FLERR, "Fix sph/impact symmetry {} {} and symmetry {} {} are {} apart, less "
                   "than the cutoff 2 hmax h0 = {}: two planes normal to the same axis must be "
                   "at least a cutoff apart", name, plane.position, name, planes[q].position,
                   std::fabs(planes[q].position - plane.position), rc);
    // (the axis of an RZ model may be far from all particles: a ring)
    const bool axis = rz() && p == 0;
    if (!axis && (plane.position < domain->boxlo[a] - rc || plane.position > domain->boxhi[a] + rc))
      error->all(FLERR, "Fix sph/impact symmetry {} {}: the plane is outside the box ({} = {} to {}) "
                 "by more than the cutoff {}: it would act on no particle", name, plane.position,
                 name, domain->boxlo[a], domain->boxhi[a], rc);
    double **x = atom->x;
    bigint local[3] = {0, 0, 0}, count[3];    // below, on, above the plane
    for (int i = 0; i < atom->nlocal; i++) {
      const double d = x[i][a] - plane.position;
      local[d < 0.0 ? 0 : (d == 0.0 ? 1 : 2)]++;
    }
    MPI_Allreduce(local, count, 3, MPI_LMP_BIGINT, MPI_SUM, world);
    if (rz() && p == 0 && (count[0] > 0 || count[1] > 0))
      error->all(FLERR, "Fix sph/impact geometry rz: {} particle(s) at x = r <= 0: an axisymmetric "
                 "model has all its particles at r > 0, none on the axis (put the lattice at "
                 "half-spacing offsets from x = 0)", count[0] + count[1]);
    if (count[1] > 0)
      error->all(FLERR, "Fix sph/impact symmetry {} {}: {} particle(s) lie exactly on the plane and "
                 "would coincide with their own mirror image: put the lattice at half-spacing "
                 "offsets from the plane", name, plane.position, count[1]);
    if (count[0] > 0 && count[2] > 0)
      error->all(FLERR, "Fix sph/impact symmetry {} {}: there are particles on both sides of the "
                 "plane ({} below, {} above): a symmetric model has all of them on one side",
                 name, plane.position, count[0], count[2]);
    const int side = count[2] > 0 ? 1 : (count[0] > 0 ? -1 : 0);
    if (plane.side != 0 && side != 0 && side != plane.side)
      error->all(FLERR, "Fix sph/impact symmetry {} {}: the particles moved to the other side of "
                 "the plane since the last run", name, plane.position);
    if (plane.side == 0) plane.side = side;
  }
}

// no particle crosses a plane: one that would is reflected back with its normal velocity
// reversed, as by fix wall/reflect
void FixSPHImpact::reflect_at_planes(int i)
{
  double *xi = atom->x[i], *vi = atom->v[i];
  for (const auto &plane : planes) {
    const int a = plane.axis;
    if (plane.side * (xi[a] - plane.position) < 0.0) {
      xi[a] = 2.0 * plane.position - xi[a];
      vi[a] = -vi[a];
      state[i][Column::VEST + a] = -state[i][Column::VEST + a];
    }
  }
}

void FixSPHImpact::reset_dt()
{
  dtv = update->dt;
  dtf = 0.5 * update->dt;
}

double FixSPHImpact::atom_mass(int i) const
{
  return atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
}

/* ----------------------------------------------------------------------
   atoms that have no state yet (new, or created after the fix) start at the reference state of
   their material: rho = rho0, e = 0, no stress, h = h0, at rest in the force evaluation
------------------------------------------------------------------------- */

void FixSPHImpact::initialise_new_atoms()
{
  double **v = atom->v;
  for (int i = 0; i < atom->nlocal; i++) {
    double *s = state[i];
    if (s[Column::INITIALISED] > 0.0) continue;
    memset(s, 0, Column::NCOLUMNS * sizeof(double));
    s[Column::INITIALISED] = 1.0;
    s[Column::RHO] = pair->material_of_type(atom->type[i]).density;
    s[Column::H] = h0;
    s[Column::SIZE0] = initial_size(i);
    for (int a = 0; a < 3; a++) s[Column::VEST + a] = v[i][a];
  }
}

// pressure, sound speed and artificial stress of owned atoms, then forward to ghosts
void FixSPHImpact::update_derived_state()
{
  int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) {
    double *s = state[i];
    const Material &mat = pair->material_of_type(type[i]);
    const EosState eos = mat.eosState(s[Column::RHO], s[Column::ENERGY]);
    s[Column::PRESSURE] = eos.pressure;
    double shear = mat.strength_kind == Material::StrengthKind::None ? 0.0 : mat.shear_modulus;
    if (damage && damage->softening()) {
      // crack band: the spall pressure starts a band from the effective stress of this step
      // (S is still the effective deviator of the intact particle)
      if (damage->below_spall(i, mat, eos.pressure)) {
        const DegradedStress carried = damage->initiate(i, mat, fromVoigt(&s[Column::S]),
                                                        eos.pressure, reference_spacing(i), 0.0);
        toVoigt(carried.S, &s[Column::S]);
      }
      if (damage->tracks(i)) {
        // softening (or failed with a frictional share): the carried pressure of the effective
        // one, the carried deviator from the state update; the undamaged moduli in the sound speed
        s[Column::PRESSURE] = damage->carried_pressure(i, eos.pressure);
      } else if (damage->failed(i)) {
        s[Column::PRESSURE] = std::max(eos.pressure, 0.0);
        for (int k = 0; k < 6; k++) s[Column::S + k] = 0.0;
        shear = 0.0;
      }
    } else if (damage && (damage->spall_fails(i, mat, eos.pressure) || damage->failed(i))) {
      // a failed particle carries no deviatoric stress and no tension
      s[Column::PRESSURE] = std::max(eos.pressure, 0.0);
      for (int k = 0; k < 6; k++) s[Column::S + k] = 0.0;
      shear = 0.0;
    }
    // nothing to push against: no stress at all (its density and energy are kept, and its
    // pressure comes back from them when it meets other particles again)
    if (isolated(s)) {
      s[Column::PRESSURE] = 0.0;
      for (int k = 0; k < 6; k++) s[Column::S + k] = 0.0;
    }
    s[Column::SOUND] = sqrt(eos.sound_speed * eos.sound_speed + 4.0 * shear / (3.0 * s[Column::RHO]));
    // the Cauchy stress S - P I, for the failure flag and the artificial stress
    double sigma[6];
    for (int k = 0; k < 6; k++) sigma[k] = s[Column::S + k] - (k < 3 ? s[Column::PRESSURE] : 0.0);
    if (damage) s[Column::NO_TENSION] = hasNoTension(sigma) ? 1.0 : 0.0;
    const double epsilon = pair->artificial_stress_epsilon();
    // R = -epsilon sigma^aa / rho^2 in 3D, / (rho eta) in RZ (eta the kernel-summed ring density)
    if (epsilon > 0.0 && rz())
      toVoigt(artificialStressOver(fromVoigt(sigma), s[Column::RHO] * s[Column::ETA], epsilon),
              &s[Column::RSTRESS]);
    else if (epsilon > 0.0)
      toVoigt(artificialStress(fromVoigt(sigma), s[Column::RHO], epsilon), &s[Column::RSTRESS]);
  }
  forward_mode = FORWARD_STATE;
  comm->forward_comm(this);
  if (damage) damage->communicate();
}

void FixSPHImpact::setup_pre_force(int)
{
  if (!planes.empty()) check_symmetry();
  warn_stateless_atoms();
  check_mass_and_spacing();
  initialise_new_atoms();
  double **v = atom->v;
  for (int i = 0; i < atom->nlocal; i++)
    for (int a = 0; a < 3; a++) state[i][Column::VEST + a] = v[i][a];
  // the gradient pass counts the neighbours (isolated particles); its L is recomputed before use
  forward_mode = FORWARD_VELOCITY;
  comm->forward_comm(this);
  if (damage) damage->communicate();
  pair->compute_velocity_gradient();
  update_derived_state();
}

void FixSPHImpact::setup(int)
{
  set_timestep();
  remember_timestep();
  fill_output();
}

// the state step of the leapfrog: at x(n+1) with the half-step velocities
void FixSPHImpact::pre_force(int)
{
  initialise_new_atoms();
  forward_mode = FORWARD_VELOCITY;
  comm->forward_comm(this);
  // ghosts may be new after reneighbouring: the gradient pass needs their failed flags
  if (damage) damage->communicate();
  pair->compute_velocity_gradient();
  advance_state(dtv);
  update_derived_state();
}

// one step of density, stress and plastic strain of the atoms in the group (the energy follows
// the kicks: add_energy_rate)
void FixSPHImpact::advance_state(double dt)
{
  int *mask = atom->mask;
  int *type = atom->type;
  const bool corrected = pair->gradient_correction();
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double *s = state[i];
    const Material &mat = pair->material_of_type(type[i]);
    // pressure of the start of the step, for the damage triaxiality (the PRESSURE column of an atom
    // that just changed rank is not carried along)
    const double pressure_old = damage ? mat.eosState(s[Column::RHO], s[Column::ENERGY]).pressure : 0.0;
    SolidState solid;
    solid.rho = s[Column::RHO];
    solid.e = s[Column::ENERGY];
    // a softening particle's stress update advances its effective (undamaged) deviator, which fix
    // sph/damage keeps; the S column holds what it carries
    const bool tracked = damage && damage->tracks(i);
    solid.S = tracked ? damage->effective_deviator(i) : fromVoigt(&s[Column::S]);
    solid.eps_p = s[Column::EPS_P];
    const double *sums = pair->gradient_sums(i);
    Eigen::Matrix3d L = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(&sums[GradientSum::L]);
    // RZ: the pair sums -sum_j m_j v_ij (x) grad W over the kernel-summed ring density
    if (rz()) L /= s[Column::ETA];
    Eigen::Matrix3d L_continuity = L;
    // corrected velocity gradient L = LV M^-1 where M is invertible: for the stress rate with
    // correction yes; for both density and stress of an intact particle with failed neighbours
    // (LV and M leave them out, and LV M^-1 is exact for linear fields over the neighbours it
    // keeps). Where |det M| <= 1e-3 (too few intact neighbours) the plain sum over all neighbours
    // stands: unbiased, the particle then deforms with the debris around it
    const bool renormalise = damage && sums[GradientSum::EXCLUDED] > 0.0;
    if (corrected || renormalise) {
      Eigen::Matrix3d LV = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(&sums[GradientSum::LV]);
      Eigen::Matrix3d M = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(&sums[GradientSum::M]);
      // RZ: the sums have no azimuthal row or column; M's r-z block is inverted (M_thetatheta = 1)
      if (rz()) M(2, 2) = 1.0;
      Eigen::FullPivLU<Eigen::Matrix3d> lu(M);
      if (lu.isInvertible() && std::abs(M.determinant()) > 1e-3) {
        L = LV * lu.inverse();
        if (renormalise) L_continuity = L;
      }
    }
    if (rz()) {
      // the hoop strain rate of the half-step velocity, L_thetatheta = kappa v_r, with the kappa of
      // the last force pass (the hoop force's)
      const double hoop = Axisymmetric::hoopStrainRate(atom->v[i][0], s[Column::HOOP]);
      L(2, 2) = hoop;
      L_continuity(2, 2) = hoop;
    }
    advanceSolid(mat, solid, L_continuity, L, dt);
    if (isolated(s)) {
      // no neighbour: no stress to carry, and no deformation that could yield or damage it
      solid.S.setZero();
      solid.eps_p = s[Column::EPS_P];
      solid.epsdot_p = 0.0;
      if (tracked) damage->set_effective(i, solid.S, mat.eosState(solid.rho, s[Column::ENERGY]).pressure);
    } else if (damage) {
      if (tracked) {
        // crack band: the step of the softening damage with the new effective stress; the strain
        // increment D dt (deviator of the stress rate's L, trace of the continuity's) per reference
        // volume, J = rho0/rho at the middle of the step (w is an energy per volume m/rho0)
        const double P0 = mat.eosState(solid.rho, s[Column::ENERGY]).pressure;
        Eigen::Matrix3d D = 0.5 * (L + L.transpose());
        D.diagonal().array() += (L_continuity.trace() - D.trace()) / 3.0;
        const double J = 2.0 * mat.density / (s[Column::RHO] + solid.rho);
        const DegradedStress carried = damage->soften(i, mat, solid.S, P0, (J * dt) * D,
                                                      reference_spacing(i), solid.yield_stress);
        solid.S = carried.S;
      } else if (damage->failed(i)) {
        // failed: no deviatoric stress, no further plastic strain
        solid.S.setZero();
        solid.eps_p = s[Column::EPS_P];
        solid.epsdot_p = 0.0;
      } else if (damage->accumulate(i, mat, solid.eps_p - s[Column::EPS_P], pressure_old,
                                    vonMises(solid.S), solid.yield_stress, effectiveStrainRate(L),
                                    solid.rho, s[Column::ENERGY]) &&
                 damage->softening()) {
        // crack band: initiation (D = 1) from the effective stress of this step
        const double P0 = mat.eosState(solid.rho, s[Column::ENERGY]).pressure;
        solid.S = damage->initiate(i, mat, solid.S, P0, reference_spacing(i), solid.yield_stress).S;
      }
    }
    if (!(solid.rho > 0.0))
      error->one(FLERR, "Fix sph/impact: density of atom {} became {} on step {} (expansion of more "
                 "than its volume in one step: time step too large or the state is unstable)",
                 atom->tag[i], solid.rho, update->ntimestep);
    s[Column::RHO] = solid.rho;
    toVoigt(solid.S, &s[Column::S]);
    s[Column::EPS_P] = solid.eps_p;
    s[Column::EPSDOT_P] = solid.epsdot_p;
    if (rz()) {
      // the ring's cross-section A = m / (2 pi r rho) over its reference A0
      const double area = Axisymmetric::ringArea(atom_mass(i), hoop_radius(i), s[Column::RHO]);
      const double factor = smoothingLengthFactor(Geometry::RZ, area / s[Column::SIZE0]);
      s[Column::H] = h0 * std::min(hmax, std::max(hmin, factor));
    } else {
      s[Column::H] = h0 * std::min(hmax, std::max(hmin, cbrt(mat.density / s[Column::RHO])));
    }
  }
}

/* ---------------------------------------------------------------------- */

void FixSPHImpact::initial_integrate(int)
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  int *mask = atom->mask;
  const bool xsph = xsph_epsilon > 0.0;
  check_timestep_unchanged();

  for (int i = 0; i < atom->nlocal; i++) {
    double *s = state[i];
    if (!(mask[i] & groupbit)) {
      // not integrated here (another fix may move it): the forces see its present velocity
      for (int a = 0; a < 3; a++) s[Column::VEST + a] = v[i][a];
      continue;
    }
    const double dtfm = dtf / atom_mass(i);
    for (int a = 0; a < 3; a++) {
      v[i][a] += dtfm * f[i][a];
      s[Column::VEST + a] = v[i][a] + dtfm * f[i][a];
      const double drift = xsph ? v[i][a] + xsph_epsilon * pair->force_sums(i)[ForceSum::XSPH + a] : v[i][a];
      x[i][a] += dtv * drift;
    }
    if (!planes.empty()) reflect_at_planes(i);
  }
  add_energy_rate(dtf);
}

void FixSPHImpact::final_integrate()
{
  double **v = atom->v;
  double **f = atom->f;
  int *mask = atom->mask;

  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf / atom_mass(i);
    for (int a = 0; a < 3; a++) v[i][a] += dtfm * f[i][a];
  }
  add_energy_rate(dtf);
}

// de/dt of the force pass (stress power and dissipative heating), half a step at a time like the
// kicks of the forces that do the corresponding work
void FixSPHImpact::add_energy_rate(double dt)
{
  int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) state[i][Column::ENERGY] += dt * pair->force_sums(i)[ForceSum::DE];
}

void FixSPHImpact::end_of_step()
{
  set_timestep();
  remember_timestep();
  fill_output();
}

/* ----------------------------------------------------------------------
   CFL time step: dt = cfl * min_i h_i / max(vsig_i, c_i + |v_i|), the minimum over all ranks and
   over the particles that have a neighbour (an isolated one flies ballistically)
------------------------------------------------------------------------- */

void FixSPHImpact::set_timestep()
{
  double **v = atom->v;
  double dtmin_local = BIG;
  for (int i = 0; i < atom->nlocal; i++) {
    const double *s = state[i];
    if (isolated(s)) continue;    // ballistic: any time step moves it exactly
    const double speed = sqrt(v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
    const double vsig = std::max(pair->force_sums(i)[ForceSum::VSIG], s[Column::SOUND] + speed);
    if (vsig > 0.0) dtmin_local = std::min(dtmin_local, cfl * s[Column::H] / vsig);
  }
  double dt;
  MPI_Allreduce(&dtmin_local, &dt, 1, MPI_DOUBLE, MPI_MIN, world);
  if (dtmax > 0.0) dt = std::min(dt, dtmax);
  if (dt >= BIG) return;    // no atoms
  if (!std::isfinite(dt) || dt <= 0.0)
    error->all(FLERR, "Fix sph/impact time step {} is not finite and positive on step {}", dt,
               update->ntimestep);
  if (dt == update->dt) return;

  // as fix dt/reset does: tell everyone who depends on the time step
  update->update_time();
  update->dt = dt;
  update->dt_default = 0;
  if (force->pair) force->pair->reset_dt();
  for (auto &ifix : modify->get_fix_list()) ifix->reset_dt();
  output->reset_dt();
}

/* ---------------------------------------------------------------------- */

void FixSPHImpact::fill_output()
{
  int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) {
    const double *s = state[i];
    const Material &mat = pair->material_of_type(type[i]);
    double *o = peratom_output[i];
    o[Output::DENSITY] = s[Column::RHO];
    o[Output::PRESSURE] = s[Column::PRESSURE];
    o[Output::TEMPERATURE] = mat.temperature(s[Column::RHO], s[Column::ENERGY]);
    o[Output::PLASTIC_STRAIN] = s[Column::EPS_P];
    o[Output::PLASTIC_STRAIN_RATE] = s[Column::EPSDOT_P];
    o[Output::VON_MISES] = vonMises(fromVoigt(&s[Column::S]));
    o[Output::ENERGY] = s[Column::ENERGY];
    o[Output::SMOOTHING_LENGTH] = s[Column::H];
    o[Output::MATERIAL] = pair->material_index_of_type(type[i]) + 1;
    o[Output::SOUND_SPEED] = s[Column::SOUND];
  }
  // the Cauchy stress sigma = S - P I (Pa, tension positive) of the last force evaluation
  for (int i = 0; i < atom->nlocal; i++) {
    const double *s = state[i];
    double *o = peratom_output[i];
    for (int k = 0; k < 6; k++) o[Output::STRESS + k] = s[Column::S + k];
    for (int k = 0; k < 3; k++) o[Output::STRESS + k] -= s[Column::PRESSURE];
    o[Output::ENERGY_RATE] = pair->force_sums(i)[ForceSum::DE];
  }
}

// global vector: 1 internal energy sum m e, 2 kinetic energy, 3 their sum (energy units)
double FixSPHImpact::compute_vector(int n)
{
  double **v = atom->v;
  double local[2] = {0.0, 0.0};
  for (int i = 0; i < atom->nlocal; i++) {
    const double m = atom_mass(i);
    local[0] += m * state[i][Column::ENERGY];
    local[1] += 0.5 * m * (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
  }
  double global[2];
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, world);
  global[1] *= force->mvv2e;
  if (n == 0) return global[0];
  if (n == 1) return global[1];
  return global[0] + global[1];
}

/* ---------------------------------------------------------------------- */

void FixSPHImpact::grow_arrays(int nmax)
{
  memory->grow(state, nmax, Column::NCOLUMNS, "sph/impact:state");
  // the output array always exists (zeros before the first run), so a dump can read it any time
  memory->grow(peratom_output, nmax, Output::NCOLUMNS, "sph/impact:output");
  for (int i = nmax_output; i < nmax; i++)
    for (int k = 0; k < Output::NCOLUMNS; k++) peratom_output[i][k] = 0.0;
  nmax_output = nmax;
  array_atom = peratom_output;
}

void FixSPHImpact::copy_arrays(int i, int j, int)
{
  memcpy(state[j], state[i], Column::NCOLUMNS * sizeof(double));
}

// INITIALISED = 0 marks an atom without state: initialise_new_atoms() gives it its material's
void FixSPHImpact::set_arrays(int i)
{
  memset(state[i], 0, Column::NCOLUMNS * sizeof(double));
}

// the state proper, the NO_TENSION flag that the next gradient pass reads before the derived
// columns are recomputed, and the HOOP sum of the last force pass that the next state update reads
// (a restart recomputes both in setup)
int FixSPHImpact::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < Column::NPERSIST; k++) buf[k] = state[i][k];
  buf[Column::NPERSIST] = state[i][Column::NO_TENSION];
  buf[Column::NPERSIST + 1] = state[i][Column::HOOP];
  return Column::NPERSIST + 2;
}

int FixSPHImpact::unpack_exchange(int nlocal, double *buf)
{
  memset(state[nlocal], 0, Column::NCOLUMNS * sizeof(double));
  for (int k = 0; k < Column::NPERSIST; k++) state[nlocal][k] = buf[k];
  state[nlocal][Column::NO_TENSION] = buf[Column::NPERSIST];
  state[nlocal][Column::HOOP] = buf[Column::NPERSIST + 1];
  return Column::NPERSIST + 2;
}

int FixSPHImpact::pack_restart(int i, double *buf)
{
  // buf[0] is the count, as other fixes unpack it
  buf[0] = Column::NPERSIST + 1;
  for (int k = 0; k < Column::NPERSIST; k++) buf[k + 1] = state[i][k];
  return Column::NPERSIST + 1;
}

void FixSPHImpact::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  memset(state[nlocal], 0, Column::NCOLUMNS * sizeof(double));
  for (int k = 0; k < Column::NPERSIST; k++) state[nlocal][k] = extra[nlocal][m++];
}

int FixSPHImpact::size_restart(int)
{
  return Column::NPERSIST + 1;
}

int FixSPHImpact::maxsize_restart()
{
  return Column::NPERSIST + 1;
}

int FixSPHImpact::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  int m = 0;
  if (forward_mode == FORWARD_VELOCITY) {
    // what the velocity gradient pass needs of ghosts (which may be new after reneighbouring)
    double **v = atom->v;
    for (int ii = 0; ii < n; ii++) {
      const int j = list[ii];
      for (int a = 0; a < 3; a++) buf[m++] = v[j][a];
      buf[m++] = state[j][Column::RHO];
      buf[m++] = state[j][Column::H];
      buf[m++] = state[j][Column::NO_TENSION];
      if (rz()) buf[m++] = state[j][Column::SIZE0];
      // with failure, the stress: an intact ghost's normal stress along its pairs with failed
      // particles decides which it keeps in its gradient (physics/sph_interaction.h)
      if (damage) {
        for (int k = 0; k < 6; k++) buf[m++] = state[j][Column::S + k];
        buf[m++] = state[j][Column::PRESSURE];
      }
    }
    return m;
  }
  for (int ii = 0; ii < n; ii++) {
    const double *s = state[list[ii]];
    for (int k = 0; k < nforward; k++) buf[m++] = s[forward_columns[k]];
    if (rz()) {
      buf[m++] = s[Column::SIZE0];
      buf[m++] = s[Column::ETA];
      buf[m++] = s[Column::SHEPARD];
    }
  }
  return m;
}

void FixSPHImpact::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  if (forward_mode == FORWARD_VELOCITY) {
    double **v = atom->v;
    for (int i = first; i < first + n; i++) {
      for (int a = 0; a < 3; a++) v[i][a] = buf[m++];
      state[i][Column::RHO] = buf[m++];
      state[i][Column::H] = buf[m++];
      state[i][Column::NO_TENSION] = buf[m++];
      if (rz()) state[i][Column::SIZE0] = buf[m++];
      if (damage) {
        for (int k = 0; k < 6; k++) state[i][Column::S + k] = buf[m++];
        state[i][Column::PRESSURE] = buf[m++];
      }
    }
    return;
  }
  for (int i = first; i < first + n; i++) {
    double *s = state[i];
    for (int k = 0; k < nforward; k++) s[forward_columns[k]] = buf[m++];
    if (rz()) {
      s[Column::SIZE0] = buf[m++];
      s[Column::ETA] = buf[m++];
      s[Column::SHEPARD] = buf[m++];
    }
  }
}

double FixSPHImpact::memory_usage()
{
  return (double) atom->nmax * Column::NCOLUMNS * sizeof(double) +
      (double) nmax_output * Output::NCOLUMNS * sizeof(double);
}

/* ----------------------------------------------------------------------
   input checks: they stop (or warn about) a run that would otherwise give wrong answers without a
   word. None of them changes the state, the forces or the time step.
------------------------------------------------------------------------- */

// no other fix may time-integrate the atoms of this fix: they would be moved twice per step
void FixSPHImpact::check_integrators()
{
  int *mask = atom->mask;
  for (auto &ifix : modify->get_fix_list()) {
    if (ifix == this || !ifix->time_integrate) continue;
    bigint mine = 0, both = 0;
    for (int i = 0; i < atom->nlocal; i++)
      if ((mask[i] & groupbit) && (mask[i] & ifix->groupbit)) mine++;
    MPI_Allreduce(&mine, &both, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    if (both > 0)
      error->all(FLERR,
                 "Fix sph/impact: fix {} ({}) also time-integrates {} atoms of group {} of fix {} "
                 "sph/impact, which integrates positions, velocities and SPH state itself: remove "
                 "fix {} or give it a group without atoms of group {} (hold atoms with fix "
                 "setforce, move other atoms with fix move)",
                 ifix->id, ifix->style, both, group->names[igroup], id, ifix->id,
                 group->names[igroup]);
  }
}

// fixes that set the time step would replace the CFL step (see also check_timestep_unchanged)
void FixSPHImpact::check_timestep_setters()
{
  for (auto &ifix : modify->get_fix_list()) {
    if (ifix == this) continue;
    if (utils::strmatch(ifix->style, "^dt/reset") || utils::strmatch(ifix->style, "^smd/adjust_dt"))
      error->all(FLERR,
                 "Fix sph/impact sets the time step itself (CFL condition every step): fix {} ({}) "
                 "would replace it; remove fix {} (cap the step with fix sph/impact's dtmax "
                 "keyword)",
                 ifix->id, ifix->style, ifix->id);
  }
}

void FixSPHImpact::remember_timestep()
{
  dt_set = update->dt;
}

// anything that changed the time step since this fix set it (another fix's end_of_step, ...)
void FixSPHImpact::check_timestep_unchanged()
{
  if (dt_set > 0.0 && update->dt != dt_set)
    error->all(FLERR,
               "Fix sph/impact: the time step was changed from the CFL step {} it set to {} "
               "before step {} by another command (a fix that sets the time step?): fix "
               "sph/impact sets the time step itself; remove that command (cap the step with fix "
               "sph/impact's dtmax keyword)",
               dt_set, update->dt, update->ntimestep);
}

// h0 against the particle spacing (m/rho0)^(1/3) that the masses give: a factor far from 1.2 is h0
// in other units or a wrong mass (the neighbour bins and lists would fail or stay empty)
void FixSPHImpact::check_smoothing_length()
{
  int *mask = atom->mask;
  double local[2] = {0.0, 0.0};
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    local[0] += spacing_from_mass(i);
    local[1] += 1.0;
  }
  double global[2];
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, world);
  if (global[1] == 0.0) return;
  const double spacing = global[0] / global[1];
  const double ratio = h0 / spacing;
  if (!std::isfinite(ratio) || ratio < H0_MIN_ERROR || ratio > H0_MAX_ERROR)
    error->all(FLERR,
               "Fix sph/impact h0 {} is {:.3g} times the particle spacing {} = {:.6g} "
               "that the atoms' mass and their material's density give: expected {} to {} times "
               "it (h0 = 1.2 dx is usual); check h0 (a length in m) and the mass of the atoms "
               "({}; atom_style sphere's default mass is that of a sphere of diameter 1 and "
               "density 1)",
               h0, ratio, spacing_formula(), spacing, H0_MIN_WARN, H0_MAX_WARN, mass_formula());
  if ((ratio < H0_MIN_WARN || ratio > H0_MAX_WARN) && !spacing_warned && comm->me == 0)
    error->warning(FLERR,
                   "Fix sph/impact h0 {} is {:.3g} times the particle spacing {} = "
                   "{:.6g}: outside the usual {} to {} (h0 = 1.2 dx is usual); check h0 and the "
                   "mass of the atoms",
                   h0, ratio, spacing_formula(), spacing, H0_MIN_WARN, H0_MAX_WARN);
  spacing_warned = true;
}

/* ----------------------------------------------------------------------
   at the setup of a run, for the atoms without a state (all of them at the first run): the
   spacing their mass gives, (m/rho0)^(1/3), against the distance to their nearest neighbour (from
   the pair style's half list, built just before); coincident particles; atoms that see no
   neighbour at all
------------------------------------------------------------------------- */

void FixSPHImpact::check_mass_and_spacing()
{
  NeighList *list = pair->list;
  if (!list) return;
  int *mask = atom->mask;
  double **x = atom->x;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  std::vector<double> nearest(nall, BIG);
  std::vector<double> spacing(nlocal, 0.0);
  std::vector<char> fresh(nlocal, 0);
  bigint nfresh_mine = 0, nfresh_all = 0;
  for (int i = 0; i < nlocal; i++) {
    fresh[i] = (mask[i] & groupbit) && state[i][Column::INITIALISED] <= 0.0;
    spacing[i] = spacing_from_mass(i);
    if (fresh[i]) nfresh_mine++;
  }
  // nothing to check (a continued run): skip the pass over the neighbour list
  MPI_Allreduce(&nfresh_mine, &nfresh_all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (nfresh_all < 2) return;

  // nearest neighbour of every atom, leaving out coincident pairs (closer than COINCIDENT
  // spacings), which are counted
  double coincident = 0.0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = x[i][0] - x[j][0];
      const double dy = x[i][1] - x[j][1];
      const double dz = x[i][2] - x[j][2];
      const double r = sqrt(dx * dx + dy * dy + dz * dz);
      if (r < COINCIDENT * spacing[i]) {
        if (fresh[i] || (j < nlocal && fresh[j])) coincident += 1.0;
        continue;
      }
      nearest[i] = std::min(nearest[i], r);
      nearest[j] = std::min(nearest[j], r);
    }
  }

  // over the fresh atoms: count, with a neighbour, sum of the spacing from the mass, sum of the
  // nearest distance, and how many have spacing / nearest distance above or below the bounds
  enum { COUNT, WITH, SPACING, NEAREST, HIGH_ERROR, LOW_ERROR, HIGH_WARN, LOW_WARN, PAIRS, N };
  double local[N] = {0.0};
  local[PAIRS] = coincident;
  for (int i = 0; i < nlocal; i++) {
    if (!fresh[i]) continue;
    local[COUNT] += 1.0;
    local[SPACING] += spacing[i];
    if (nearest[i] >= BIG) continue;
    local[WITH] += 1.0;
    local[NEAREST] += nearest[i];
    const double ratio = spacing[i] / nearest[i];
    if (ratio > MASS_MAX_ERROR) local[HIGH_ERROR] += 1.0;
    if (ratio < MASS_MIN_ERROR) local[LOW_ERROR] += 1.0;
    if (ratio > MASS_MAX_WARN) local[HIGH_WARN] += 1.0;
    if (ratio < MASS_MIN_WARN) local[LOW_WARN] += 1.0;
  }
  double global[N];
  MPI_Allreduce(local, global, N, MPI_DOUBLE, MPI_SUM, world);
  const double nfresh = global[COUNT];
  if (nfresh < 2.0) return;
  const double mass_spacing = global[SPACING] / nfresh;
  const double isolated = nfresh - global[WITH];
  const double cutoff = 2.0 * hmax * h0;

  if (isolated > 0.5 * nfresh)
    error->all(FLERR,
               "Fix sph/impact: {} of {} atoms have no neighbour within the pair cutoff 2 hmax h0 "
               "= {:.6g} (plus the neighbor skin): h0 {} is too small for the particle spacing "
               "{} = {:.6g}, or the atoms are too far apart; expected h0 about 1.2 "
               "times the spacing",
               static_cast<bigint>(isolated), static_cast<bigint>(nfresh), cutoff, h0,
               spacing_formula(), mass_spacing);
  // the test is on the median atom: most atoms out of bounds on one side
  const double half = 0.5 * global[WITH];
  if (global[WITH] > 0.0) {
    const double nn = global[NEAREST] / global[WITH];
    const double ratio = mass_spacing / nn;
    if (global[HIGH_ERROR] > half || global[LOW_ERROR] > half)
      error->all(FLERR,
                 "Fix sph/impact: the mass of the atoms gives a particle spacing {} = "
                 "{:.6g}, {:.3g} times their mean nearest-neighbour distance {:.6g}: expected {} to "
                 "{} times it; set the mass of each atom to {} (mass command, or set type N "
                 "mass; atom_style sphere's default mass is that of a sphere of diameter 1 and "
                 "density 1)",
                 spacing_formula(), mass_spacing, ratio, nn, MASS_MIN_WARN, MASS_MAX_WARN,
                 mass_formula());
    if ((global[HIGH_WARN] > half || global[LOW_WARN] > half) && comm->me == 0)
      error->warning(FLERR,
                     "Fix sph/impact: the mass of the atoms gives a particle spacing "
                     "{} = {:.6g}, {:.3g} times their mean nearest-neighbour distance "
                     "{:.6g}: outside the usual {} to {}; the initial density rho0 and the particle "
                     "volumes then do not fill the body (check the mass: {})",
                     spacing_formula(), mass_spacing, ratio, nn, MASS_MIN_WARN, MASS_MAX_WARN,
                     mass_formula());
  }
  if (isolated > 0.0 && comm->me == 0)
    error->warning(FLERR,
                   "Fix sph/impact: {} atoms have no neighbour within the pair cutoff {:.6g}: they "
                   "feel no SPH force",
                   static_cast<bigint>(isolated), cutoff);
  if (global[PAIRS] > 0.0 && comm->me == 0)
    error->warning(FLERR,
                   "Fix sph/impact: {} pairs of atoms are closer than {} times the particle "
                   "spacing {:.6g} (coincident particles: atoms created twice at the same sites?)",
                   static_cast<bigint>(global[PAIRS]), COINCIDENT, mass_spacing);
}

/* ----------------------------------------------------------------------
   atoms without a state start from the reference state of their material: say so, as a warning
   where that loses a state (a restart under another fix ID, atoms added after a run, a data file
   of a later step)
------------------------------------------------------------------------- */

void FixSPHImpact::warn_stateless_atoms()
{
  bigint mine = 0, fresh = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if (state[i][Column::INITIALISED] <= 0.0) mine++;
  MPI_Allreduce(&mine, &fresh, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  const bool first = nsetup == 0;
  nsetup++;
  if (fresh == 0 || comm->me != 0) return;
  if (first && restart_info_pending)
    error->warning(FLERR,
                   "Fix {} sph/impact: {} of {} atoms have no SPH state: the restart file holds "
                   "per-atom state of another fix ID ('Unused restart file peratom fix info' "
                   "above), so every atom restarts from the reference state of its material "
                   "(rho0, e = 0, no stress, no plastic strain); to continue the run, define fix "
                   "sph/impact with the ID it had in the run that wrote the restart file",
                   id, fresh, atom->natoms);
  else if (!first || update->ntimestep > 0)
    error->warning(FLERR,
                   "Fix {} sph/impact: {} of {} atoms have no SPH state on step {} and start from "
                   "the reference state of their material (rho0, e = 0, no stress, no plastic "
                   "strain): atoms created after the fix, read by read_data (a data file carries "
                   "no SPH state), or a restart file without this fix ID; only write_restart and "
                   "read_restart with the same fix ID carry the state",
                   id, fresh, atom->natoms, update->ntimestep);
  else
    utils::logmesg(lmp,
                   "fix {} sph/impact: {} atoms start from the reference state of their material "
                   "(rho0, e = 0, no stress, no plastic strain)\n",
                   id, fresh);
}

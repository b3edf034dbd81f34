// SPDX-License-Identifier: GPL-2.0-only
/* ----------------------------------------------------------------------
   sph-impact: SPH for hypervelocity impacts of metals, a LAMMPS plugin.

   pair sph/impact: the SPH sums of physics/sph_interaction.h over the half neighbour list
   (newton on), each pair contributing to both atoms, in two passes per step:
     compute()                    forces (momentum equation), de/dt (stress power and dissipative
                                  heating) and the signal velocity, at x(n+1) with the state (n+1);
     compute_velocity_gradient()  the velocity gradient of the half-step velocities, called by
                                  fix sph/impact before it advances density and stress.
   The per-atom state it reads (density, pressure, stress, ...) and the sums it writes live in
   fix sph/impact, which integrates them.
------------------------------------------------------------------------- */

#include "pair_sph_impact.h"

#include "fix_sph_damage.h"
#include "fix_sph_impact.h"
#include "material_file.h"
#include "physics/material_parser.h"
#include "physics/symmetry.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <cstdlib>
#include <cstring>

using namespace LAMMPS_NS;
using namespace SPHImpact;

// y = A x for a symmetric tensor A in Voigt order xx yy zz xy xz yz
static inline void symmetricTimesVector(const double *A, const double *x, double *y)
{
  y[0] = A[0] * x[0] + A[3] * x[1] + A[4] * x[2];
  y[1] = A[3] * x[0] + A[1] * x[1] + A[5] * x[2];
  y[2] = A[4] * x[0] + A[5] * x[1] + A[2] * x[2];
}

PairSPHImpact::PairSPHImpact(LAMMPS *lmp) :
    Pair(lmp), stress_epsilon(0.3), stress_exponent(4), correction(false), xsph_epsilon(0.0),
    temperature_model(Material::TemperatureModel::Thermal),
    melt_model(Material::MeltModel::Lindemann), fix(nullptr), reverse_gradient(true),
    reverse_count(0)
{
  single_enable = 0;
  restartinfo = 0;
  one_coeff = 1;
  manybody_flag = 0;
  no_virial_fdotr_compute = 1;
}

PairSPHImpact::~PairSPHImpact()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
  memory->destroy(candidate_first);
  memory->destroy(candidate_j);
  memory->destroy(h_listed);
  memory->sfree(row_buffer);
  memory->destroy(pass_sums);
  memory->sfree(points);
  memory->sfree(geometry.block);
  memory->destroy(selected);
}

// room for the geometry of n pairs of one atom (grown, never shrunk)
void PairSPHImpact::grow_geometry(int n)
{
  if (n <= geometry.capacity) return;
  // a multiple of 8 doubles, so that every array starts on a 64-byte boundary
  const int capacity = ((n + n / 4 + 64) + 7) / 8 * 8;
  memory->sfree(geometry.block);
  geometry.block = static_cast<double *>(
      memory->smalloc(sizeof(double) * ListGeometry::NARRAYS * capacity, "pair:geometry"));
  geometry.capacity = capacity;
  double *next = geometry.block;
  for (auto *array : {&geometry.xij[0], &geometry.xij[1], &geometry.xij[2], &geometry.r2,
                      &geometry.r, &geometry.inv_r, &geometry.hij, &geometry.inv_h, &geometry.q,
                      &geometry.g[0], &geometry.g[1], &geometry.g[2]}) {
    *array = next;
    next += capacity;
  }
}

// the geometry of n pairs from their separations x_ij and h_ij, as pair_in_support computes it, in
// contiguous arrays: this loop vectorises (the compiler's report: -fopt-info-vec)
template <KernelType T, int D>
static void pairGeometryFromSeparations(int n, const double *__restrict xij0,
                                        const double *__restrict xij1,
                                        const double *__restrict xij2,
                                        const double *__restrict hij, double *__restrict r2s,
                                        double *__restrict rs, double *__restrict inv_rs,
                                        double *__restrict inv_hs, double *__restrict qs,
                                        double *__restrict g0, double *__restrict g1,
                                        double *__restrict g2)
{
  for (int k = 0; k < n; k++) {
    const double x0 = xij0[k], x1 = xij1[k], x2 = xij2[k];
    const double r2 = x0 * x0 + x1 * x1 + x2 * x2;
    const double r = std::sqrt(r2);
    const double inv_r = 1.0 / r;
    const double inv_h = 1.0 / hij[k];
    const double q = r * inv_h;
    const double dWdr_over_r = Kernel::dWdrqOf<T, D>(q, inv_h) * inv_r;
    r2s[k] = r2;
    rs[k] = r;
    inv_rs[k] = inv_r;
    inv_hs[k] = inv_h;
    qs[k] = q;
    g0[k] = dWdr_over_r * x0;
    g1[k] = dWdr_over_r * x1;
    g2[k] = dWdr_over_r * x2;
  }
}

// pair_in_support for each of jlist[0 .. n-1], into the arrays of `geometry` (room for n)
void PairSPHImpact::list_geometry(const double *xi, double hi, const int *jlist, int n)
{
  // one loop per kernel and dimension, so that the loop has no branch
  kernel.dispatch([&](auto kernel_type, auto d) { list_geometry_of<kernel_type, d>(xi, hi, jlist, n); });
}

template <KernelType T, int D>
void PairSPHImpact::list_geometry_of(const double *xi, double hi, const int *jlist, int n)
{
  ListGeometry &geo = geometry;
  double *__restrict xij0 = geo.xij[0], *__restrict xij1 = geo.xij[1], *__restrict xij2 = geo.xij[2];
  double *__restrict hijs = geo.hij;
  const double xi0 = xi[0], xi1 = xi[1], xi2 = xi[2];
  // the neighbours' positions and h gathered (without AVX2 there are no vector gathers)
  for (int k = 0; k < n; k++) {
    const SupportPoint &point = points[jlist[k]];
    xij0[k] = xi0 - point.x[0];
    xij1[k] = xi1 - point.x[1];
    xij2[k] = xi2 - point.x[2];
    hijs[k] = 0.5 * (hi + point.h);
  }
  pairGeometryFromSeparations<T, D>(n, xij0, xij1, xij2, hijs, geo.r2, geo.r, geo.inv_r, geo.inv_h,
                                    geo.q, geo.g[0], geo.g[1], geo.g[2]);
}

int PairSPHImpact::select_candidates(const double *xi, double hi, const int *jlist, int n,
                                     double factor, int *out) const
{
  int selected_count = 0;
  for (int jj = 0; jj < n; jj++) {
    const int j = jlist[jj] & NEIGHMASK;
    out[selected_count] = j;
    selected_count += may_be_in_support(xi, points[j].x, hi, points[j].h, factor) ? 1 : 0;
  }
  return selected_count;
}

// rows for nall atoms (at least atom->nmax: grown with the atom arrays, not every step); their
// content is refilled by each pass
void PairSPHImpact::grow_rows(int nall)
{
  if (nall <= max_rows) return;
  max_rows = std::max(nall, atom->nmax);
  memory->sfree(row_buffer);
  row_buffer = memory->smalloc(ROW_BYTES * max_rows, "pair:rows");
  memory->destroy(pass_sums);
  memory->create(pass_sums, (bigint) SUMS_PER_ATOM * max_rows, "pair:pass_sums");
  memory->sfree(points);
  points = static_cast<SupportPoint *>(memory->smalloc(sizeof(SupportPoint) * max_rows, "pair:points"));
}

void PairSPHImpact::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  memory->create(cutsq, n, n, "pair:cutsq");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) setflag[i][j] = 0;
}

/* ----------------------------------------------------------------------
   pair_style sph/impact keyword value ...
------------------------------------------------------------------------- */

void PairSPHImpact::settings(int narg, char **arg)
{
  int iarg = 0;
  while (iarg < narg) {
    const std::string word = arg[iarg];
    auto need = [&](int n) {
      if (iarg + n >= narg)
        error->all(FLERR, "Illegal pair_style sph/impact command: keyword {} needs {} value(s)", word,
                   n);
    };
    if (word == "kernel") {
      need(1);
      const std::string name = arg[iarg + 1];
      if (name == "cubic")
        kernel.type = KernelType::CubicSpline;
      else if (name == "wendland")
        kernel.type = KernelType::WendlandC2;
      else
        error->all(FLERR, "Pair_style sph/impact kernel {} is unknown: expected cubic or wendland",
                   name);
      iarg += 2;
    } else if (word == "viscosity") {
      need(2);
      viscosity.alpha = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      viscosity.beta = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (viscosity.alpha < 0.0 || viscosity.beta < 0.0)
        error->all(FLERR, "Pair_style sph/impact viscosity {} {}: alpha and beta must be >= 0",
                   viscosity.alpha, viscosity.beta);
      iarg += 3;
    } else if (word == "artificial_stress") {
      need(2);
      stress_epsilon = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      stress_exponent = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
      if (stress_epsilon < 0.0 || stress_epsilon > 1.0)
        error->all(FLERR, "Pair_style sph/impact artificial_stress epsilon {} must be in [0, 1]",
                   stress_epsilon);
      if (stress_exponent < 1)
        error->all(FLERR, "Pair_style sph/impact artificial_stress exponent {} must be >= 1",
                   stress_exponent);
      iarg += 3;
    } else if (word == "correction") {
      need(1);
      correction = utils::logical(FLERR, arg[iarg + 1], false, lmp) == 1;
      iarg += 2;
    } else if (word == "temperature") {
      need(1);
      const std::string name = arg[iarg + 1];
      if (name == "thermal")
        temperature_model = Material::TemperatureModel::Thermal;
      else if (name == "total")
        temperature_model = Material::TemperatureModel::TotalEnergy;
      else
        error->all(FLERR, "Pair_style sph/impact temperature {} is unknown: expected thermal or total",
                   name);
      iarg += 2;
    } else if (word == "melt") {
      need(1);
      const std::string name = arg[iarg + 1];
      if (name == "lindemann")
        melt_model = Material::MeltModel::Lindemann;
      else if (name == "constant")
        melt_model = Material::MeltModel::Constant;
      else
        error->all(FLERR, "Pair_style sph/impact melt {} is unknown: expected lindemann or constant",
                   name);
      iarg += 2;
    } else if (word == "xsph") {
      need(1);
      xsph_epsilon = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (xsph_epsilon < 0.0 || xsph_epsilon > 1.0)
        error->all(FLERR, "Pair_style sph/impact xsph {} must be in [0, 1]", xsph_epsilon);
      iarg += 2;
    } else {
      error->all(FLERR,
                 "Unknown pair_style sph/impact keyword {}: expected kernel, viscosity, "
                 "artificial_stress, correction, temperature, melt or xsph",
                 word);
    }
  }
}

/* ----------------------------------------------------------------------
   pair_coeff * * <material file> <material name for each atom type>
------------------------------------------------------------------------- */

void PairSPHImpact::coeff(int narg, char **arg)
{
  if (!allocated) allocate();
  const int ntypes = atom->ntypes;
  if (narg != 3 + ntypes)
    error->all(FLERR,
               "Incorrect args for pair_coeff sph/impact: expected * * <material file> and one "
               "material name for each of the {} atom types, got {} arguments",
               ntypes, narg);
  if (strcmp(arg[0], "*") != 0 || strcmp(arg[1], "*") != 0)
    error->all(FLERR, "Pair_coeff sph/impact must be given for * *, not {} {}", arg[0], arg[1]);

  std::vector<Material> file_materials = readMaterialFile(lmp, arg[2]);

  // keep only the materials used, in the order they are first named
  materials.clear();
  type_material.assign(ntypes + 1, -1);
  for (int itype = 1; itype <= ntypes; itype++) {
    const std::string name = arg[2 + itype];
    const Material *found = findMaterial(file_materials, name);
    if (!found)
      error->all(FLERR, "Pair_coeff sph/impact: material {} for atom type {} is not in file {} (it has:{})",
                 name, itype, arg[2], materialNames(file_materials));
    int index = -1;
    for (size_t k = 0; k < materials.size(); k++)
      if (materials[k].name == name) index = static_cast<int>(k);
    if (index < 0) {
      materials.push_back(*found);
      materials.back().temperature_model = temperature_model;
      materials.back().melt_model = melt_model;
      index = static_cast<int>(materials.size()) - 1;
    }
    type_material[itype] = index;
  }
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) setflag[i][j] = 1;
}

/* ---------------------------------------------------------------------- */

void PairSPHImpact::init_style()
{
  if (strcmp(update->unit_style, "si") != 0)
    error->all(FLERR, "Pair style sph/impact requires units si (got units {}): the material files "
               "and the kernels are written in SI", update->unit_style);
  if (force->newton_pair == 0)
    error->all(FLERR, "Pair style sph/impact requires newton pair on (got newton pair off)");
  if (!atom->rmass_flag && !atom->mass)
    error->all(FLERR, "Pair style sph/impact requires an atom style with per-type or per-atom mass");

  auto fixes = modify->get_fix_by_style("^sph/impact$");
  if (fixes.empty())
    error->all(FLERR, "Pair style sph/impact requires fix sph/impact (none is defined)");
  if (fixes.size() > 1)
    error->all(FLERR, "Pair style sph/impact works with exactly one fix sph/impact, found {}",
               fixes.size());
  fix = static_cast<FixSPHImpact *>(fixes[0]);
  fix->xsph_epsilon = xsph_epsilon;
  // dimension 2 is the r-z plane of fix sph/impact geometry rz (the fix refuses it otherwise)
  if (domain->dimension == 2 && !fix->rz())
    error->all(FLERR, "Pair style sph/impact in a 2d system needs fix sph/impact geometry rz");
  kernel.dimension = fix->rz() ? 2 : 3;
  rz_pairs = fix->rz();
  inv_h0 = 1.0 / fix->initial_smoothing_length();

  type_initial_spacing.assign(atom->ntypes + 1, 0.0);
  if (atom->mass)
    for (int itype = 1; itype <= atom->ntypes; itype++)
      type_initial_spacing[itype] = std::cbrt(atom->mass[itype] / material_of_type(itype).density);

  // reverse communication: the force pass sends heating, signal velocity, hoop sum [, XSPH]; the
  // velocity gradient pass sends L and the counts [, LV and M]
  comm_reverse = std::max<int>(ForceSum::COUNT, GradientSum::COUNT);

  // SPH_IMPACT_PAIR_CANDIDATES=off: the force pass always walks the whole neighbour list (a check
  // that the candidates change nothing: tests/decks/test_pair_candidates.py)
  const char *candidates_env = std::getenv("SPH_IMPACT_PAIR_CANDIDATES");
  candidates_enabled = !(candidates_env && std::string(candidates_env) == "off");

  neighbor->add_request(this);
}

double PairSPHImpact::init_one(int, int)
{
  return fix->cutoff();
}

/* ---------------------------------------------------------------------- */

inline double PairSPHImpact::initial_spacing(int i, double m) const
{
  if (fix->rz()) return fix->reference_spacing(i);
  const int itype = atom->type[i];
  if (!atom->rmass) return type_initial_spacing[itype];
  return std::cbrt(m / materials[type_material[itype]].density);
}

inline bool PairSPHImpact::near_symmetry_plane(int i) const
{
  const double rc = fix->cutoff();
  for (const auto &plane : fix->symmetry_planes())
    if (plane.distance(atom->x[i]) < rc) return true;
  return false;
}

/* ----------------------------------------------------------------------
   force-pass term of one pair (a, b): the force on a (b receives minus it), the energy rates of
   both sides, the signal velocity and the XSPH sums. The same arithmetic serves the real pairs of
   the neighbour list and the pairs of a particle with the mirror image of a neighbour (or of
   itself) across a symmetry plane.
------------------------------------------------------------------------- */

__attribute__((always_inline)) inline bool PairSPHImpact::force_term(ForceSide &a, ForceSide &b, ForceTerm &t)
{
  PairGeometry p;
  if (!pair_in_support(a.x, b.x, a.h, b.h, p)) return false;
  force_term(a, b, p, t);
  return true;
}

__attribute__((always_inline)) inline void PairSPHImpact::force_term(ForceSide &a, ForceSide &b,
                                                                     const PairGeometry &p,
                                                                     ForceTerm &t)
{
  const double *xij = p.xij, *g = p.g;
  const double vij[3] = {a.v[0] - b.v[0], a.v[1] - b.v[1], a.v[2] - b.v[2]};
  const double vx = vij[0] * xij[0] + vij[1] * xij[1] + vij[2] * xij[2];
  const double Pi = viscosity.Pi(vx, p.r2, p.hij, 0.5 * (a.c + b.c), 0.5 * (a.rho + b.rho));

  // pair tensor T = A_a + A_b + D with the dissipative part D = -Pi I [+ (R_a + R_b) f^n]
  double D[6] = {-Pi, -Pi, -Pi, 0.0, 0.0, 0.0};
  // no tension crosses a pair with a failed particle: for an intact side a contact, the
  // compressive normal traction along the line of centres only (contactTimesGradient); a failed
  // side acts with the compressive part of its stress; no R
  const bool failed_pair = a.failed || b.failed;
  // R is exactly zero for a particle without tension (most of them), and then so is its term:
  // skipping it saves two kernel evaluations per pair
  if (stress_epsilon > 0.0 && !failed_pair && !(a.zero_r && b.zero_r)) {
    double dp0ij = 0.5 * (a.dp0 + b.dp0);
    // RZ: the spacing that goes with the pair's h, dp0 h_ij / h0. A ring that moves out from the
    // axis thins in the r-z plane at constant density (its hoop stretch), and its h follows its
    // cross-section: against the fixed dp0, W(dp0, h_ij) would fall towards zero and f_ij^n
    // grow by orders of magnitude (measured: energy jumps of 0.3-2 % in the impact decks)
    if (rz_pairs) dp0ij *= p.hij * inv_h0;
    const double fij = artificialStressFactor(kernel.Wq(p.q, p.inv_h),
                                              kernel.Wq(dp0ij * p.inv_h, p.inv_h), stress_exponent);
    for (int k = 0; k < 6; k++) D[k] += (a.R[k] + b.R[k]) * fij;
  }
  double Aag[3], Abg[3], Dg[3];
  if (failed_pair) {
    // a failed side's A is already its compressive part (the force pass's rows)
    const double n[3] = {xij[0] * p.inv_r, xij[1] * p.inv_r, xij[2] * p.inv_r};
    if (a.failed)
      symmetricTimesVector(a.A, g, Aag);
    else
      contactTimesGradient(a.A, n, g, Aag);
    if (b.failed)
      symmetricTimesVector(b.A, g, Abg);
    else
      contactTimesGradient(b.A, n, g, Abg);
  } else {
    symmetricTimesVector(a.A, g, Aag);
    symmetricTimesVector(b.A, g, Abg);
  }
  symmetricTimesVector(D, g, Dg);
  const double mm = a.m * b.m;
  for (int k = 0; k < 3; k++) {
    t.f[k] = mm * (Aag[k] + Abg[k] + Dg[k]);
    t.xij[k] = xij[k];
  }

  // energy equation: stress power -v_ij . A . g of each side (= sigma : L / rho summed over
  // pairs), and the heating -1/2 v_ij . D . g that puts back what the dissipative terms take
  const double power_a = -(vij[0] * Aag[0] + vij[1] * Aag[1] + vij[2] * Aag[2]);
  const double power_b = -(vij[0] * Abg[0] + vij[1] * Abg[1] + vij[2] * Abg[2]);
  const double heat = -0.5 * (vij[0] * Dg[0] + vij[1] * Dg[1] + vij[2] * Dg[2]);
  t.de_a = b.m * (power_a + heat);
  t.de_b = a.m * (power_b + heat);
  t.vsig = signalVelocity(a.c, b.c, vx, p.r);
  if (rz_pairs) {
    // grad_b W_ba = -g
    t.hoop_a = Axisymmetric::hoopPairTerm(b.m, a.rho, b.rho, a.density, b.density, b.area,
                                          a.inv_shepard, b.inv_shepard, g[0]);
    t.hoop_b = -Axisymmetric::hoopPairTerm(a.m, b.rho, a.rho, b.density, a.density, a.area,
                                           b.inv_shepard, a.inv_shepard, g[0]);
  } else {
    t.hoop_a = t.hoop_b = 0.0;
  }
  if (xsph_epsilon > 0.0) {
    const double w = kernel.Wq(p.q, p.inv_h) / (0.5 * (a.rho + b.rho));
    for (int k = 0; k < 3; k++) {
      t.xsph_a[k] = -b.m * w * vij[k];
      t.xsph_b[k] = a.m * w * vij[k];
    }
  } else {
    for (int k = 0; k < 3; k++) t.xsph_a[k] = t.xsph_b[k] = 0.0;
  }
}

// the side of atom i in the force pass, from its row
__attribute__((always_inline)) inline void PairSPHImpact::force_side(int i, ForceSide &side)
{
  const ForceRow &row = force_rows()[i];
  side.x = points[i].x;
  side.v = row.v;
  side.A = row.A;
  side.R = row.R;
  side.m = row.m;
  side.rho = row.rho;
  side.c = row.c;
  side.h = row.h;
  side.density = row.density;
  side.area = row.area;
  side.inv_shepard = row.inv_shepard;
  side.dp0 = row.dp0;
  side.failed = row.failed;
  side.zero_r = row.zero_r;
}

// the mirror image of a force-pass side in a reflection, with its vectors and tensors in buffers
void PairSPHImpact::mirror_side(const ForceSide &s, const Reflection &mirror, MirrorBuffer &buf,
                                ForceSide &image)
{
  image = s;
  mirror.point(s.x, buf.x);
  mirror.vector(s.v, buf.v);
  mirror.voigt(s.A, buf.A);
  mirror.voigt(s.R, buf.R);
  image.x = buf.x;
  image.v = buf.v;
  image.A = buf.A;
  image.R = buf.R;
}

/* ----------------------------------------------------------------------
   the reflections that may bring an image of the pair (i, j) (i == j: of i itself) within the
   support: each plane the pair is close enough to, and the products of two such planes normal to
   different axes. Returns their number.
------------------------------------------------------------------------- */

int PairSPHImpact::pair_images(const double *xi, const double *xj, double rc,
                               Reflection *images) const
{
  const auto &planes = fix->symmetry_planes();
  int near[4], nnear = 0;
  for (int p = 0; p < static_cast<int>(planes.size()); p++)
    if (SymmetryPlane::mayReach(planes[p].distance(xi), planes[p].distance(xj), rc)) near[nnear++] = p;
  int n = 0;
  for (int p = 0; p < nnear; p++) {
    images[n++] = Reflection(planes[near[p]]);
    for (int q = p + 1; q < nnear; q++)
      if (planes[near[q]].axis != planes[near[p]].axis) {
        images[n] = Reflection(planes[near[p]]);
        images[n++].add(planes[near[q]]);
      }
  }
  return n;
}

void PairSPHImpact::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  double **f = atom->f;
  int *type = atom->type;
  double *rmass = atom->rmass;
  double *mass = atom->mass;
  const int nall = atom->nlocal + atom->nghost;
  const int nlocal = atom->nlocal;
  double **state = fix->state;


  const bool xsph = xsph_epsilon > 0.0;
  const bool symmetric = fix->has_symmetry();
  const FixSPHDamage *damage = fix->damage_fix();
  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  const double rc_max = fix->cutoff();
  Reflection images[MAX_IMAGES];

  // adds a term to a particle's force fi and sums si, its vectors reflected back from an image if
  // mirror is given
  // (hoop: a radial component, as the force's x)
  auto add_term = [&](double *fi, double *si, const double *force, double de, double vsig,
                      double hoop, const double *xsph_sum, const Reflection *mirror) {
    double fr[3] = {force[0], force[1], force[2]}, xr[3] = {0.0, 0.0, 0.0};
    if (mirror) mirror->vector(force, fr);
    fi[0] += fr[0];
    fi[1] += fr[1];
    fi[2] += fr[2];
    si[ForceSum::DE] += de;
    si[ForceSum::HOOP] += mirror ? mirror->sign[0] * hoop : hoop;
    if (vsig > si[ForceSum::VSIG]) si[ForceSum::VSIG] = vsig;
    if (xsph) {
      if (mirror)
        mirror->vector(xsph_sum, xr);
      else
        for (int k = 0; k < 3; k++) xr[k] = xsph_sum[k];
      for (int k = 0; k < 3; k++) si[ForceSum::XSPH + k] += xr[k];
    }
  };

  // the neighbours to visit: the gradient pass's candidates when they hold, else the whole list
  const bool use_candidates = candidates_valid();

  // the rows of owned and ghost atoms: A = sigma/rho^2 once per atom (RZ: sigma/(rho eta), and
  // the pair terms' density is eta, the kernel-summed ring density of the gradient pass:
  // physics/axisymmetric.h)
  const bool rz = fix->rz();
  double **x = atom->x;
  grow_rows(nall);
  for (int i = 0; i < nall; i++) {
    const double *s = state[i];
    ForceRow &row = force_rows()[i];
    memset(force_sums_of(i), 0, ForceSum::COUNT * sizeof(double));
    for (int a = 0; a < 3; a++) points[i].x[a] = x[i][a];
    const double rho_sph = rz ? s[Column::ETA] : s[Column::RHO];
    const double inv_rho2 = 1.0 / (s[Column::RHO] * rho_sph);
    for (int k = 0; k < 6; k++) row.A[k] = s[Column::S + k] * inv_rho2;
    for (int k = 0; k < 3; k++) row.A[k] -= s[Column::PRESSURE] * inv_rho2;
    for (int a = 0; a < 3; a++) row.v[a] = s[Column::VEST + a];
    for (int k = 0; k < 6; k++) row.R[k] = s[Column::RSTRESS + k];
    row.m = rmass ? rmass[i] : mass[type[i]];
    row.rho = rho_sph;
    row.c = s[Column::SOUND];
    row.h = s[Column::H];
    points[i].h = row.h;
    row.failed = damage && damage->failed(i);
    // a failed particle's A enters only pairs with a failed particle, and there with its
    // compressive part: taken once here, not in each of its pairs
    if (row.failed) {
      double compressive[6];
      compressivePart(row.A, compressive);
      for (int k = 0; k < 6; k++) row.A[k] = compressive[k];
    }
    row.zero_r = isZeroTensor(row.R);
    row.near_plane = symmetric && near_symmetry_plane(i);
    row.dp0 = stress_epsilon > 0.0 ? initial_spacing(i, row.m) : 0.0;
    row.density = s[Column::RHO];
    if (rz) {
      // the gradient pass's fields, refilled by it: here the ring's cross-section and 1/S
      row.area = Axisymmetric::ringArea(row.m, fix->hoop_radius(i), s[Column::RHO]);
      row.inv_shepard = 1.0 / s[Column::SHEPARD];
    }
  }

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    ForceSide side_i;
    force_side(i, side_i);
    ForceTerm t;
    // i's force and sums in local copies while its neighbours are summed: the compiler then knows
    // that the neighbours' sums (written in the same loop) are not i's. The additions come in the
    // same order as into the arrays, so the sums are the same.
    double fi[3] = {f[i][0], f[i][1], f[i][2]};
    double si[ForceSum::COUNT];
    for (int k = 0; k < ForceSum::COUNT; k++) si[k] = force_sums_of(i)[k];

    const bool i_near_plane = force_rows()[i].near_plane;
    if (i_near_plane) {
      // i and its own image(s): only i's side counts (the image's is its mirror)
      const int nimages = pair_images(side_i.x, side_i.x, Kernel::support * side_i.h, images);
      for (int k = 0; k < nimages; k++) {
        MirrorBuffer buf;
        ForceSide image;
        mirror_side(side_i, images[k], buf, image);
        if (force_term(side_i, image, t))
          add_term(fi, si, t.f, t.de_a, t.vsig, t.hoop_a, t.xsph_a, nullptr);
      }
    }

    // the neighbours that may be within the support: the gradient pass's candidates, or those
    // of the whole list; then the geometry of all of them in one vectorised loop
    const int *jlist;
    int jnum;
    if (use_candidates) {
      jlist = &candidate_j[candidate_first[ii]];
      jnum = candidate_first[ii + 1] - candidate_first[ii];
    } else {
      if (numneigh[i] > max_selected) {
        max_selected = numneigh[i] + 64;
        memory->grow(selected, max_selected, "pair:selected");
      }
      jnum = select_candidates(side_i.x, side_i.h, firstneigh[i], numneigh[i], 1.0, selected);
      jlist = selected;
    }
    grow_geometry(jnum);
    list_geometry(side_i.x, side_i.h, jlist, jnum);
    for (int jj = 0; jj < jnum; jj++) {
      // beyond the support: skip before gathering j's state. A pair beyond the support has no
      // image within it either (i and j are on the same side).
      if (!geometry.in_support(jj)) continue;
      const int j = jlist[jj];
      PairGeometry p;
      geometry.get(jj, p);
      ForceSide side_j;
      force_side(j, side_j);
      force_term(side_i, side_j, p, t);
      double *sj = force_sums_of(j);
      for (int k = 0; k < 3; k++) {
        fi[k] += t.f[k];
        f[j][k] -= t.f[k];
      }
      si[ForceSum::DE] += t.de_a;
      sj[ForceSum::DE] += t.de_b;
      si[ForceSum::HOOP] += t.hoop_a;
      sj[ForceSum::HOOP] += t.hoop_b;
      if (t.vsig > si[ForceSum::VSIG]) si[ForceSum::VSIG] = t.vsig;
      if (t.vsig > sj[ForceSum::VSIG]) sj[ForceSum::VSIG] = t.vsig;
      if (xsph)
        for (int k = 0; k < 3; k++) {
          si[ForceSum::XSPH + k] += t.xsph_a[k];
          sj[ForceSum::XSPH + k] += t.xsph_b[k];
        }
      if (evflag) ev_tally_xyz(i, j, nlocal, 1, 0.0, 0.0, t.f[0], t.f[1], t.f[2], t.xij[0], t.xij[1], t.xij[2]);
      // an image within the support needs both within the cutoff of a plane (SymmetryPlane::mayReach)
      if (!(i_near_plane && force_rows()[j].near_plane)) continue;
      // i with the image j' of j (to i), and by symmetry j with the image i' of i (the mirror of
      // what j' receives from i, to j)
      const int nimages = pair_images(side_i.x, side_j.x, rc_max, images);
      for (int k = 0; k < nimages; k++) {
        MirrorBuffer buf;
        ForceSide image;
        mirror_side(side_j, images[k], buf, image);
        if (!force_term(side_i, image, t)) continue;
        const double minus_f[3] = {-t.f[0], -t.f[1], -t.f[2]};
        add_term(fi, si, t.f, t.de_a, t.vsig, t.hoop_a, t.xsph_a, nullptr);
        add_term(f[j], sj, minus_f, t.de_b, t.vsig, t.hoop_b, t.xsph_b, &images[k]);
      }
    }
    for (int k = 0; k < 3; k++) f[i][k] = fi[k];
    for (int k = 0; k < ForceSum::COUNT; k++) force_sums_of(i)[k] = si[k];
  }

  // heating, signal velocity, the hoop sum [, XSPH] of the ghosts to their owners
  reverse_gradient = false;
  reverse_count = ForceSum::XSPH + (xsph ? 3 : 0);
  comm->reverse_comm(this);

  // RZ: the hoop force -sigma_thetatheta kappa/rho e_r of each owned ring and its power on v_r,
  // with the velocity the pair terms use, once its discrete inverse radius kappa is complete
  // (physics/axisymmetric.h)
  if (rz)
    for (int i = 0; i < nlocal; i++) {
      double *s = state[i];
      double *sums = force_sums_of(i);
      // the blended inverse radius, kept in the state for the next step's hoop strain rate
      const double kappa = Axisymmetric::hoopInverseRadius(sums[ForceSum::HOOP], fix->hoop_radius(i), s[Column::H]);
      s[Column::HOOP] = kappa;
      const double sigma_tt = s[Column::S + 2] - s[Column::PRESSURE];
      f[i][0] += force_rows()[i].m * Axisymmetric::hoopAcceleration(sigma_tt, s[Column::RHO], kappa);
      sums[ForceSum::DE] +=
          Axisymmetric::hoopPower(sigma_tt, s[Column::VEST], s[Column::RHO], kappa);
    }
}

/* ----------------------------------------------------------------------
   velocity gradient pass, called by fix sph/impact before the state update: with the velocities
   of atom->v (the half-step velocities, owned and ghost) at the current positions,
     L_i = -(1/rho_i) sum_j m_j (v_i - v_j) (x) grad_i W_ij            (continuity form)
   and for the kernel-gradient correction LV_i = sum_j V_j (v_j - v_i) (x) grad_i W_ij,
   M_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij, so that LV M^-1 is exact for linear fields.
   With symmetry planes, the images of the neighbours (and of i itself) count like neighbours.
------------------------------------------------------------------------- */

inline bool PairSPHImpact::gradient_term(const GradientSide &a, const GradientSide &b, GradientTerm &t) const
{
  PairGeometry p;
  if (!pair_in_support(a.x, b.x, a.h, b.h, p)) return false;
  gradient_term(a, b, p, t);
  return true;
}

inline void PairSPHImpact::gradient_term(const GradientSide &a, const GradientSide &b,
                                         const PairGeometry &p, GradientTerm &t) const
{
  const double *xij = p.xij, *g = p.g;
  const double vij[3] = {a.v[0] - b.v[0], a.v[1] - b.v[1], a.v[2] - b.v[2]};
  // a crack is not a stretch of the intact side: an intact particle leaves a failed neighbour out
  // of its gradient (fix sph/impact renormalises it over the neighbours it keeps, LV M^-1) where
  // its normal stress along the pair is tensile, whichever way the pair moves, and keeps it where
  // that stress is compressive, with the normal relative velocity only: the pair then does on it
  // exactly the work of its contact force (leavesOutOfGradient, contactTimesGradient). The plain
  // sum L keeps every neighbour: it is the fallback where the kept neighbours cannot renormalise
  // (|det M| <= 1e-3). The failed particle counts all its neighbours with their full relative
  // velocity (it deforms with the rubble around it).
  t.wa = -b.m * a.inv_rho;
  t.wb = -a.m * b.inv_rho;
  t.W = rz_pairs ? kernel.Wq(p.q, p.inv_h) : 0.0;
  // the intact side of a pair with a failed particle: the normal relative velocity only
  t.normal_a = !a.failed && b.failed;
  t.normal_b = !b.failed && a.failed;
  if (t.normal_a || t.normal_b) {
    const double n[3] = {xij[0] * p.inv_r, xij[1] * p.inv_r, xij[2] * p.inv_r};
    const double a_normal = (t.normal_a && a.sigma) ? normalComponent(a.sigma, n) : 0.0;
    const double b_normal = (t.normal_b && b.sigma) ? normalComponent(b.sigma, n) : 0.0;
    t.excluded_a = leavesOutOfGradient(a.failed, a_normal, b.failed);
    t.excluded_b = leavesOutOfGradient(b.failed, b_normal, a.failed);
    const double v_normal = vij[0] * n[0] + vij[1] * n[1] + vij[2] * n[2];
    for (int p = 0; p < 3; p++)
      for (int q = 0; q < 3; q++) t.vgn[3 * p + q] = v_normal * n[p] * g[q];
  } else {
    t.excluded_a = t.excluded_b = false;
  }
  // L_a += -(m_b/rho_a) v_ab (x) g,  L_b += -(m_a/rho_b) v_ab (x) g  (grad_b W_ba = -g)
  for (int p = 0; p < 3; p++)
    for (int q = 0; q < 3; q++) t.vg[3 * p + q] = vij[p] * g[q];
  if (a.wants_lvm || b.wants_lvm)
    for (int p = 0; p < 3; p++)
      for (int q = 0; q < 3; q++) t.xg[3 * p + q] = xij[p] * g[q];
  // LV_a -= V_b v_ab (x) g, M_a -= V_b x_ab (x) g; LV_b, M_b with V_a (the same products)
  t.Va = t.excluded_b ? 0.0 : a.volume;
  t.Vb = t.excluded_a ? 0.0 : b.volume;
}

inline void PairSPHImpact::add_gradient(double *s, bool lvm, double w, double V, const double *vg,
                                        const double *xg, bool excluded, const Reflection *mirror) const
{
  double vr[9], xr[9];
  if (mirror) {
    mirror->tensor(vg, vr);
    vg = vr;
    if (lvm) {
      mirror->tensor(xg, xr);
      xg = xr;
    }
  }
  s[GradientSum::NEIGHBOURS] += 1.0;
  if (excluded) s[GradientSum::EXCLUDED] += 1.0;
  for (int k = 0; k < 9; k++) s[GradientSum::L + k] += w * vg[k];
  // LV and M: for correction yes, and with failure for the particles that may leave out a
  // neighbour (fix sph/impact renormalises their gradient with them; GradientSide::wants_lvm)
  if (lvm)
    for (int k = 0; k < 9; k++) {
      s[GradientSum::LV + k] -= V * vg[k];
      s[GradientSum::M + k] -= V * xg[k];
    }
}

void PairSPHImpact::compute_velocity_gradient()
{
  double **x = atom->x;
  double **v = atom->v;
  int *type = atom->type;
  double *rmass = atom->rmass;
  double *mass = atom->mass;
  const int nall = atom->nlocal + atom->nghost;
  double **state = fix->state;

  const FixSPHDamage *damage = fix->damage_fix();
  const bool symmetric = fix->has_symmetry();
  const double rc_max = fix->cutoff();
  Reflection images[MAX_IMAGES];

  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  // room for the candidates of this step (grown, never shrunk: no allocation in most steps)
  if (inum + 1 > max_first) {
    max_first = atom->nmax + 1;
    memory->grow(candidate_first, max_first, "pair:candidate_first");
  }
  if (nall > max_h_listed) {
    max_h_listed = atom->nmax;
    memory->grow(h_listed, max_h_listed, "pair:h_listed");
  }
  int ncandidates = 0;
  const double candidate_factor = 1.0 + CANDIDATE_MARGIN;

  // the rows of owned and ghost atoms (the first cache line of each); RZ: L is summed without the
  // 1/eta, which the state update applies with the kernel sum ETA of this pass, and the volumes of
  // LV and M are the rings' cross-sections m / (2 pi r rho) (physics/axisymmetric.h)
  const bool rz = fix->rz();
  grow_rows(nall);
  for (int i = 0; i < nall; i++) {
    GradientRow &row = gradient_rows()[i];
    memset(gradient_sums_of(i), 0, GradientSum::COUNT * sizeof(double));
    for (int a = 0; a < 3; a++) points[i].x[a] = x[i][a];
    for (int a = 0; a < 3; a++) row.v[a] = v[i][a];
    row.m = rmass ? rmass[i] : mass[type[i]];
    const double rho = rz ? Axisymmetric::ringDensity(fix->hoop_radius(i), state[i][Column::RHO])
                          : state[i][Column::RHO];
    row.h = state[i][Column::H];
    points[i].h = row.h;
    row.volume = row.m / rho;
    row.inv_rho = rz ? 1.0 : 1.0 / rho;
    row.failed = damage && damage->failed(i);
    row.has_no_tension = damage && state[i][Column::NO_TENSION] > 0.0;
    row.near_plane = symmetric && near_symmetry_plane(i);
    row.sums_lvm = correction || (damage && row_wants_lvm(row));
    // the Cauchy stress S - P I of a particle that may leave out a failed neighbour, for its
    // normal stress along each pair
    if (damage && row_wants_lvm(row)) {
      for (int k = 0; k < 6; k++) row.sigma[k] = state[i][Column::S + k];
      for (int k = 0; k < 3; k++) row.sigma[k] -= state[i][Column::PRESSURE];
    }
  }

  auto side = [&](int i) {
    const GradientRow &row = gradient_rows()[i];
    GradientSide s;
    s.x = points[i].x;
    s.v = row.v;
    s.m = row.m;
    s.inv_rho = row.inv_rho;
    s.h = row.h;
    s.volume = row.volume;
    s.failed = row.failed;
    s.has_no_tension = row.has_no_tension;
    s.wants_lvm = row.sums_lvm;
    s.sigma = (damage && row_wants_lvm(row)) ? row.sigma : nullptr;
    return s;
  };
  auto mirror = [](const GradientSide &s, const Reflection &r, double *xbuf, double *vbuf,
                   double *sigma_buf) {
    GradientSide image = s;
    r.point(s.x, xbuf);
    r.vector(s.v, vbuf);
    image.x = xbuf;
    image.v = vbuf;
    if (s.sigma) {
      r.voigt(s.sigma, sigma_buf);
      image.sigma = sigma_buf;
    }
    return image;
  };

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const GradientSide side_i = side(i);
    GradientTerm t;
    double xbuf[3], vbuf[3], sigma_buf[6];

    // i's sums in a local copy while its neighbours are summed (as in the force pass: the same
    // additions in the same order, and the compiler knows they are not a neighbour's)
    double si[GradientSum::COUNT];
    for (int k = 0; k < GradientSum::COUNT; k++) si[k] = gradient_sums_of(i)[k];

    // RZ: the ring itself in the kernel sum of ring masses
    if (rz) {
      const double w0 = kernel.Wq(0.0, 1.0 / side_i.h);
      si[GradientSum::ETA] += side_i.m * w0;
      si[GradientSum::SHEPARD] += side_i.volume * w0;
    }
    const bool i_near_plane = gradient_rows()[i].near_plane;
    if (i_near_plane) {
      const int nimages = pair_images(side_i.x, side_i.x, Kernel::support * side_i.h, images);
      for (int k = 0; k < nimages; k++)
        if (gradient_term(side_i, mirror(side_i, images[k], xbuf, vbuf, sigma_buf), t)) {
          add_gradient(si, side_i.wants_lvm, t.wa, t.Vb, t.vg_of_a(), t.xg, t.excluded_a, nullptr);
          si[GradientSum::ETA] += side_i.m * t.W;
          si[GradientSum::SHEPARD] += side_i.volume * t.W;
        }
    }

    // i's candidates (the neighbours within the enlarged support), kept for the force pass; then
    // their geometry in one vectorised loop
    candidate_first[ii] = ncandidates;
    if (ncandidates + numneigh[i] > max_candidates) {
      max_candidates = static_cast<int>(1.25 * (ncandidates + numneigh[i])) + 1024;
      memory->grow(candidate_j, max_candidates, "pair:candidate_j");
    }
    const int *jlist = &candidate_j[ncandidates];
    const int jnum = select_candidates(side_i.x, side_i.h, firstneigh[i], numneigh[i],
                                       candidate_factor, &candidate_j[ncandidates]);
    ncandidates += jnum;
    grow_geometry(jnum);
    list_geometry(side_i.x, side_i.h, jlist, jnum);
    for (int jj = 0; jj < jnum; jj++) {
      if (!geometry.in_support(jj)) continue;
      const int j = jlist[jj];
      double *sj = gradient_sums_of(j);
      PairGeometry p;
      geometry.get(jj, p);
      const GradientSide side_j = side(j);
      gradient_term(side_i, side_j, p, t);
      add_gradient(si, side_i.wants_lvm, t.wa, t.Vb, t.vg_of_a(), t.xg, t.excluded_a, nullptr);
      add_gradient(sj, side_j.wants_lvm, t.wb, t.Va, t.vg_of_b(), t.xg, t.excluded_b, nullptr);
      if (rz) {
        si[GradientSum::ETA] += side_j.m * t.W;
        sj[GradientSum::ETA] += side_i.m * t.W;
        si[GradientSum::SHEPARD] += side_j.volume * t.W;
        sj[GradientSum::SHEPARD] += side_i.volume * t.W;
      }
      if (!(i_near_plane && gradient_rows()[j].near_plane)) continue;
      const int nimages = pair_images(side_i.x, side_j.x, rc_max, images);
      for (int k = 0; k < nimages; k++) {
        if (!gradient_term(side_i, mirror(side_j, images[k], xbuf, vbuf, sigma_buf), t)) continue;
        add_gradient(si, side_i.wants_lvm, t.wa, t.Vb, t.vg_of_a(), t.xg, t.excluded_a, nullptr);
        add_gradient(sj, side_j.wants_lvm, t.wb, t.Va, t.vg_of_b(), t.xg, t.excluded_b, &images[k]);
        if (rz) {
          si[GradientSum::ETA] += side_j.m * t.W;
          sj[GradientSum::ETA] += side_i.m * t.W;
          si[GradientSum::SHEPARD] += side_j.volume * t.W;
          sj[GradientSum::SHEPARD] += side_i.volume * t.W;
        }
      }
    }
    for (int k = 0; k < GradientSum::COUNT; k++) gradient_sums_of(i)[k] = si[k];
  }

  candidate_first[inum] = ncandidates;
  for (int i = 0; i < nall; i++) h_listed[i] = state[i][Column::H];
  listed_step = update->ntimestep;
  listed_build = neighbor->lastcall;
  listed_nall = nall;

  // L and the neighbour counts [, LV and M: all with correction yes, with failure those of the
  // particles that sum them]
  reverse_gradient = true;
  reverse_count = (correction || damage) ? GradientSum::COUNT : GradientSum::LV;
  comm->reverse_comm(this);

  // what the state keeps of the sums of owned atoms: the neighbour count (isolated particles)
  // and, in RZ, the kernel sums that the force pass and the state update need (sent to the
  // ghosts with the state)
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) {
    const double *sums = gradient_sums_of(i);
    state[i][Column::NEIGHBOURS] = sums[GradientSum::NEIGHBOURS];
    state[i][Column::ETA] = sums[GradientSum::ETA];
    state[i][Column::SHEPARD] = sums[GradientSum::SHEPARD];
  }
}

/* ----------------------------------------------------------------------
   the gradient pass's candidates serve the force pass of the same step, on the same neighbour
   list and atoms, if no atom's h grew by more than half the margin since (the other half absorbs
   rounding): a pair within the support 2 (h_i' + h_j')/2 then was within the candidates' reach
   (1 + margin) 2 (h_i + h_j)/2. A force evaluation without a gradient pass before it (a run's
   setup calls both; other callers of compute() may not) walks the whole list.
------------------------------------------------------------------------- */

bool PairSPHImpact::candidates_valid() const
{
  if (!candidates_enabled) return false;
  if (listed_step != update->ntimestep || listed_build != neighbor->lastcall) return false;
  const int nall = atom->nlocal + atom->nghost;
  if (nall != listed_nall || list->inum + 1 > max_first) return false;
  const double grow = 1.0 + 0.5 * CANDIDATE_MARGIN;
  double **state = fix->state;
  for (int i = 0; i < nall; i++)
    if (state[i][Column::H] > grow * h_listed[i]) return false;
  return true;
}

double PairSPHImpact::memory_usage()
{
  return (double) max_first * sizeof(int) + (double) max_candidates * sizeof(int) +
      (double) max_h_listed * sizeof(double) +
      (double) max_rows * (ROW_BYTES + SUMS_PER_ATOM * sizeof(double) + sizeof(SupportPoint)) +
      (double) geometry.capacity * ListGeometry::NARRAYS * sizeof(double) +
      (double) max_selected * sizeof(int);
}

/* ---------------------------------------------------------------------- */

// Is this the gradient pass's reverse communication with LV and M summed per particle (failure,
// no correction)? Then only the particles that sum them send them.
inline bool PairSPHImpact::reverse_lvm_by_row() const
{
  return reverse_gradient && !correction && fix->damage_fix();
}

// the columns an atom's ghost sends back (the owner and its ghosts have the same flags, so the
// receiver reads what was sent)
inline int PairSPHImpact::reverse_columns(int i, bool lvm_by_row) const
{
  if (!lvm_by_row || row_wants_lvm(gradient_rows()[i])) return reverse_count;
  return GradientSum::LV;
}

// the sums of atom i that the present reverse communication carries
inline double *PairSPHImpact::reverse_sums(int i) const
{
  return reverse_gradient ? gradient_sums_of(i) : force_sums_of(i);
}

int PairSPHImpact::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  const bool lvm_by_row = reverse_lvm_by_row();
  for (int i = first; i < first + n; i++) {
    const double *sums = reverse_sums(i);
    const int count = reverse_columns(i, lvm_by_row);
    for (int k = 0; k < count; k++) buf[m++] = sums[k];
  }
  return m;
}

void PairSPHImpact::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  const bool lvm_by_row = reverse_lvm_by_row();
  for (int ii = 0; ii < n; ii++) {
    double *sums = reverse_sums(list[ii]);
    const int count = reverse_columns(list[ii], lvm_by_row);
    for (int k = 0; k < count; k++) {
      if (!reverse_gradient && k == ForceSum::VSIG)
        sums[k] = std::max(sums[k], buf[m++]);
      else
        sums[k] += buf[m++];
    }
  }
}

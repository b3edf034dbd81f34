/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   sph-impact: SPH for hypervelocity impacts of metals, a LAMMPS plugin.
   pair sph/impact: the SPH sums (forces, velocity gradient, heating) of solids.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(sph/impact,SPHImpact::PairSPHImpact);
// clang-format on
#else

#ifndef SPH_IMPACT_PAIR_SPH_IMPACT_H
#define SPH_IMPACT_PAIR_SPH_IMPACT_H

#include "pair.h"

#include "physics/kernel.h"
#include "physics/material.h"
#include "physics/sph_interaction.h"
#include "physics/symmetry.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace SPHImpact {

class FixSPHImpact;
class FixSPHDamage;

// The sums of the velocity gradient pass for each atom (owned and ghost; the ghosts' go to their
// owners by reverse communication), read by fix sph/impact's state update of the same step.
namespace GradientSum {
  enum {
    L,                      // velocity gradient dv_a/dx_b, 9 values row-major (RZ: -sum_j m_j
                            // v_ij (x) grad W, divided by ETA in the state update)
    NEIGHBOURS = L + 9,     // number of neighbours within the kernel support
    EXCLUDED,               // failed neighbours left out of LV and M
    ETA,                    // RZ: the kernel sum of ring masses sum_j m_j W_ij (kg/m^2)
    SHEPARD,                // RZ: sum_j A_j W_ij of the rings' cross-sections A
    LV,                     // sum_j V_j (v_j - v_i) (x) grad W, 9 values
    M = LV + 9,             // sum_j V_j (x_j - x_i) (x) grad W, 9 values
    COUNT = M + 9
  };
}

// The sums of the force pass for each atom, read by fix sph/impact until the next step's kick.
namespace ForceSum {
  enum {
    DE,                     // de/dt: stress power and dissipative heating (W/kg)
    VSIG,                   // max of the pairs' signal velocities (m/s)
    HOOP,                   // RZ: the pairs' terms of kappa, the discrete 1/r of the hoop terms
    XSPH,                   // XSPH velocity correction, 3 values (m/s)
    COUNT = XSPH + 3
  };
}

class PairSPHImpact : public LAMMPS_NS::Pair {
 public:
  PairSPHImpact(class LAMMPS_NS::LAMMPS *);
  ~PairSPHImpact() override;
  void compute(int, int) override;
  void compute_velocity_gradient();
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // the pass sums of owned atom i, for fix sph/impact: those of the velocity gradient pass
  // (GradientSum) until the force pass, those of the force pass (ForceSum) until the next
  // gradient pass. Both live in this style's buffer of pass sums, not in the fix's state.
  const double *gradient_sums(int i) const { return gradient_sums_of(i); }
  const double *force_sums(int i) const { return force_sums_of(i); }

  // the material of each atom type, for fix sph/impact
  const Material &material_of_type(int itype) const { return materials[type_material[itype]]; }
  int material_index_of_type(int itype) const { return type_material[itype]; }
  bool gradient_correction() const { return correction; }
  double artificial_stress_epsilon() const { return stress_epsilon; }

 private:
  Kernel kernel;
  ArtificialViscosity viscosity;
  double stress_epsilon;    // artificial stress coefficient (0: off)
  int stress_exponent;      // n in f_ij^n
  bool rz_pairs = false;    // fix sph/impact geometry rz: the r-z plane's pair terms
  double inv_h0 = 0.0;      // 1 / fix sph/impact's h0
  bool correction;          // kernel-gradient correction of the velocity gradient
  double xsph_epsilon;
  Material::TemperatureModel temperature_model;    // temperature thermal | total
  Material::MeltModel melt_model;                  // melt lindemann | constant

  std::vector<Material> materials;    // the materials named in pair_coeff, in order
  std::vector<int> type_material;     // atom type -> index into materials
  FixSPHImpact *fix;
  bool reverse_gradient;              // the reverse communication carries the gradient pass's sums
  int reverse_count;                  // (else the force pass's): the first reverse_count of them
  int reverse_columns(int i, bool lvm_by_row) const;
  inline double *reverse_sums(int i) const;
  bool reverse_lvm_by_row() const;

  // What both passes need of a pair within the kernel support.
  struct PairGeometry {
    double xij[3];                  // x_i - x_j
    double r2, r, inv_r;
    double hij, inv_h, q;           // h_ij = (h_i + h_j)/2, 1/h_ij, r/h_ij
    double g[3];                    // grad_i W_ij
  };
  // Is j within the kernel support 2 h_ij of i? If so, also give its geometry. Two divisions per
  // pair (1/h and 1/r), the rest multiplications.
  inline bool pair_in_support(const double *xi, const double *xj, double hi, double hj,
                              PairGeometry &p) const
  {
    for (int a = 0; a < 3; a++) p.xij[a] = xi[a] - xj[a];
    p.r2 = p.xij[0] * p.xij[0] + p.xij[1] * p.xij[1] + p.xij[2] * p.xij[2];
    p.hij = 0.5 * (hi + hj);
    const double rc = Kernel::support * p.hij;
    if (p.r2 >= rc * rc || p.r2 == 0.0) return false;
    p.r = std::sqrt(p.r2);
    p.inv_r = 1.0 / p.r;
    p.inv_h = 1.0 / p.hij;
    p.q = p.r * p.inv_h;
    const double dWdr_over_r = kernel.dWdrq(p.q, p.inv_h) * p.inv_r;
    for (int a = 0; a < 3; a++) p.g[a] = dWdr_over_r * p.xij[a];
    return true;
  }

  // The geometry of atom i's pairs with a list of neighbours (k = 0 .. n-1), each quantity in its
  // own array: computed for all of them in one loop without a branch (the kernel is branch-free),
  // which the compiler vectorises, and then read by the scalar loop of the pair terms. The
  // arithmetic is that of pair_in_support, so the values are the same to the bit; a neighbour
  // beyond the support gets numbers that nothing reads (in_support is false).
  struct ListGeometry {
    double *xij[3], *r2, *r, *inv_r, *hij, *inv_h, *q, *g[3];
    static constexpr int NARRAYS = 12;
    double *block = nullptr;
    int capacity = 0;
    bool in_support(int k) const
    {
      const double rc = Kernel::support * hij[k];
      return r2[k] < rc * rc && r2[k] != 0.0;
    }
    void get(int k, PairGeometry &p) const
    {
      for (int a = 0; a < 3; a++) p.xij[a] = xij[a][k];
      p.r2 = r2[k];
      p.r = r[k];
      p.inv_r = inv_r[k];
      p.hij = hij[k];
      p.inv_h = inv_h[k];
      p.q = q[k];
      for (int a = 0; a < 3; a++) p.g[a] = g[a][k];
    }
  };
  ListGeometry geometry;
  void grow_geometry(int n);
  void list_geometry(const double *xi, double hi, const int *jlist, int n);
  template <KernelType T, int D>
  void list_geometry_of(const double *xi, double hi, const int *jlist, int n);
  // the entries of jlist[0 .. n-1] that may be within factor x the support of i, into out (room
  // for n), in order, without a branch per neighbour; returns their number
  int select_candidates(const double *xi, double hi, const int *jlist, int n, double factor,
                        int *out) const;
  int *selected = nullptr;          // force pass without candidates: the neighbours it selects
  int max_selected = 0;

  // Can j be within factor x the support of i? The cheap test that comes first in both passes.
  static inline bool may_be_in_support(const double *xi, const double *xj, double hi, double hj,
                                       double factor)
  {
    const double dx = xi[0] - xj[0], dy = xi[1] - xj[1], dz = xi[2] - xj[2];
    const double rc = factor * Kernel::support * 0.5 * (hi + hj);
    return dx * dx + dy * dy + dz * dz < rc * rc;
  }

  // initial particle spacing (m/rho0)^(1/3) of atom i of mass m, for the artificial stress;
  // per type when masses are per type (once per atom and pass, in its row)
  std::vector<double> type_initial_spacing;
  inline double initial_spacing(int i, double m) const;
  // is atom i within the cutoff of a symmetry plane?
  inline bool near_symmetry_plane(int i) const;

  // Compact copies of what each pass's neighbour loops read of each atom (owned and ghost), filled
  // at the start of the pass from the atom and fix arrays; the loops then read them instead of
  // atom->x and the state rows. The support test, which every listed neighbour gets, reads only
  // the atom's SupportPoint (32 bytes: two atoms per cache line); a pair within the support reads
  // its row. The force pass's sigma/rho^2 is computed once per atom, not per pair. Both passes'
  // rows live in one buffer, and both passes' sums in another, each pass with its own row
  // length (compact: the force pass's sums of an atom are 48 bytes): the gradient pass's sums
  // are used up by the state update before the force pass refills the buffers. (One slot per
  // atom holding the row and the sums side by side, 384 bytes, was 10-13 % slower on the
  // bench's medium size and no faster on its small one.)
  struct alignas(32) SupportPoint {
    double x[3], h;
  };
  SupportPoint *points = nullptr;
  struct alignas(32) GradientRow {
    double h;
    double v[3];                    // half-step velocity
    double m;
    double volume, inv_rho;         // m / rho and 1 / rho (RZ: rho is eta = 2 pi r rho, inv_rho 1)
    bool failed;                    // fix sph/damage's flag
    bool has_no_tension;            // Column::NO_TENSION
    bool near_plane;                // within the cutoff of a symmetry plane: its pairs may have
                                    // mirror images within the support (none if either side is not)
    bool sums_lvm;                  // sums LV and M (GradientSide::wants_lvm)
    double sigma[6];                // with failure: sigma = S - P I if row_wants_lvm (the normal
                                    // stress along a pair with a failed neighbour)
  };
  static_assert(sizeof(GradientRow) == 128, "GradientRow: two cache lines");
  struct alignas(32) ForceRow {
    double h;
    double v[3];                    // predicted velocity
    double m;
    double A[6];                    // sigma/rho^2 = (S - P I)/rho^2 (Voigt; of a failed particle
                                    // its compressive part)
    double rho, c;                  // density of the sums (RZ: eta), sound speed
    bool failed;                    // fix sph/damage's flag
    bool zero_r;                    // R is zero
    bool near_plane;                // as GradientRow::near_plane
    double dp0;                     // with artificial stress: the initial spacing
    double density;                 // RZ: rho (the sums' density rho is eta)
    double area, inv_shepard;       // RZ: the ring's cross-section, 1 / its partition of unity
    double R[6];                    // artificial stress (read only where a side has tension)
  };
  static_assert(sizeof(ForceRow) == 192, "ForceRow: three cache lines");
  static constexpr size_t ROW_BYTES = sizeof(ForceRow) > sizeof(GradientRow) ? sizeof(ForceRow)
                                                                              : sizeof(GradientRow);
  void *row_buffer = nullptr;       // max_rows rows of either pass
  GradientRow *gradient_rows() const { return static_cast<GradientRow *>(row_buffer); }
  ForceRow *force_rows() const { return static_cast<ForceRow *>(row_buffer); }
  static constexpr int SUMS_PER_ATOM = std::max<int>(GradientSum::COUNT, ForceSum::COUNT);
  double *pass_sums = nullptr;      // max_rows x SUMS_PER_ATOM: the sums of either pass
  double *gradient_sums_of(int i) const { return pass_sums + (size_t) i * GradientSum::COUNT; }
  double *force_sums_of(int i) const { return pass_sums + (size_t) i * ForceSum::COUNT; }
  // with failure (and no correction): only a particle that can leave out a neighbour sums LV and M
  static bool row_wants_lvm(const GradientRow &row)
  {
    return canLeaveOutNeighbours(row.failed, row.has_no_tension);
  }
  int max_rows = 0;
  void grow_rows(int nall);

  // One particle of a pair as the pair terms see it: a real atom (pointers into its PairRow) or
  // the mirror image of one across symmetry planes (pointers into a buffer).
  struct ForceSide {
    const double *x, *v, *A, *R;    // position, predicted velocity, sigma/rho^2 and R (Voigt)
    double m, rho, c, h;
    double density;                 // RZ: rho (rho is eta)
    double area, inv_shepard;       // RZ: the ring's cross-section, 1 / its partition of unity S
    double dp0;                     // the initial spacing, for the artificial stress
    bool failed, zero_r;
  };
  struct MirrorBuffer {
    double x[3], v[3], A[6], R[6];
  };
  struct ForceTerm {
    double f[3];                    // force on a (b: -f)
    double xij[3];
    double de_a, de_b, vsig;
    double hoop_a, hoop_b;          // RZ: the pair's terms of kappa_a and kappa_b
    double xsph_a[3], xsph_b[3];
  };
  struct GradientSide {
    const double *x, *v;
    double m, inv_rho, h, volume;
    bool failed;
    bool has_no_tension;            // no tensile principal stress (Column::NO_TENSION)
    // LV and M wanted: with correction yes for all; with failure only for an intact particle with
    // a tensile principal stress, the only one that can leave out a neighbour (leavesOutOfGradient)
    bool wants_lvm;
    const double *sigma;            // with failure: Cauchy stress (Voigt) of a particle that may
                                    // leave out a failed neighbour, else nullptr
  };
  struct GradientTerm {
    double wa, wb, Va, Vb;          // weights of v_ab (x) g in L_a, L_b; volumes for LV and M
    double W;                       // RZ: W_ab, for the kernel sum of ring masses
    bool excluded_a, excluded_b;    // the pair left out of a's / b's LV and M (a failed neighbour)
    bool normal_a, normal_b;        // a's / b's sums take vgn: the intact side with a failed neighbour
    double vg[9], xg[9];            // v_ab (x) g and x_ab (x) g, row-major
    double vgn[9];                  // ((v_ab . n) n) (x) g, n = x_ab / r_ab: the normal relative velocity
    const double *vg_of_a() const { return normal_a ? vgn : vg; }
    const double *vg_of_b() const { return normal_b ? vgn : vg; }
  };
  // planes normal to x and y, at most two each: 4 single reflections, 4 products of two
  static constexpr int MAX_IMAGES = 8;

  bool force_term(ForceSide &a, ForceSide &b, ForceTerm &t);
  void force_term(ForceSide &a, ForceSide &b, const PairGeometry &p, ForceTerm &t);
  void force_side(int i, ForceSide &side);
  static void mirror_side(const ForceSide &s, const Reflection &mirror, MirrorBuffer &buf,
                          ForceSide &image);
  bool gradient_term(const GradientSide &a, const GradientSide &b, GradientTerm &t) const;
  void gradient_term(const GradientSide &a, const GradientSide &b, const PairGeometry &p,
                     GradientTerm &t) const;
  void add_gradient(double *s, bool lvm, double w, double V, const double *vg, const double *xg,
                    bool excluded, const Reflection *mirror) const;
  int pair_images(const double *xi, const double *xj, double rc, Reflection *images) const;

  // The interacting pairs of the step (found once, by the gradient pass, and reused by the force
  // pass): for each atom of the neighbour list, in list order, the neighbours within the support
  // enlarged by CANDIDATE_MARGIN, since h changes between the passes (the state update). The force
  // pass uses them when the neighbour list and the step are those they were found in and no
  // atom's h grew by more than the margin since; otherwise it walks the whole neighbour list. The
  // pairs it evaluates, and their order, are the same either way.
  static constexpr double CANDIDATE_MARGIN = 0.02;
  int *candidate_first = nullptr;    // per ilist index ii: the first of i's candidates (inum + 1)
  int *candidate_j = nullptr;        // the candidates' atom indices
  double *h_listed = nullptr;        // h of each atom (owned and ghost) when the candidates were found
  int max_first = 0, max_candidates = 0, max_h_listed = 0;
  LAMMPS_NS::bigint listed_step = -1, listed_build = -1;
  int listed_nall = -1;
  bool candidates_enabled = true;    // environment SPH_IMPACT_PAIR_CANDIDATES=off: never used
  bool candidates_valid() const;

  void allocate();
};

}    // namespace SPHImpact

#endif
#endif

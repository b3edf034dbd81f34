/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   sph-impact: SPH for hypervelocity impacts of metals, a LAMMPS plugin.
   fix sph/impact: time integration and per-atom state of the SPH solid particles.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(sph/impact,SPHImpact::FixSPHImpact);
// clang-format on
#else

#ifndef SPH_IMPACT_FIX_SPH_IMPACT_H
#define SPH_IMPACT_FIX_SPH_IMPACT_H

#include "fix.h"

#include "physics/axisymmetric.h"
#include "physics/symmetry.h"

#include <string>
#include <vector>

namespace SPHImpact {

class PairSPHImpact;
class FixSPHDamage;
struct Material;

// Columns of the per-atom state array FixSPHImpact::state. The first NPERSIST columns are the
// state proper: they migrate with atoms and are written to restart files. The others are derived
// every step (pressure, sound speed, artificial stress) or kept from the pair style's passes
// between steps. The sums of the passes themselves (velocity gradient, heating, signal velocity,
// XSPH) live in the pair style's buffer (PairSPHImpact::gradient_sums, force_sums).
namespace Column {
  enum {
    RHO,             // mass density (kg/m^3)
    ENERGY,          // specific internal energy e (J/kg), 0 at the reference state
    S,               // deviatoric stress S, 6 values xx yy zz xy xz yz (Pa)
    EPS_P = S + 6,   // equivalent plastic strain
    EPSDOT_P,        // equivalent plastic strain rate (1/s)
    VEST,            // velocity at which the pair forces are evaluated, 3 values (m/s)
    H = VEST + 3,    // smoothing length (m)
    INITIALISED,     // 1 once the atom has a state (0: new atom, given its material's reference state)
    SIZE0,           // reference size when the state began: volume m/rho0 (3D, m^3) or the
                     // cross-section m/(2 pi r rho0) of a ring (RZ, m^2)
    NPERSIST,
    PRESSURE = NPERSIST,    // from the EOS (Pa)
    SOUND,                  // longitudinal sound speed sqrt(c_eos^2 + 4G/(3 rho)) (m/s)
    RSTRESS,                // artificial stress R, 6 values (Pa m^6/kg^2)
    NO_TENSION = RSTRESS + 6,     // 1: no tensile principal stress in S - P I (with failure: an
                                  // intact particle keeps its failed neighbours in its gradient).
                                  // Set with the pressure, used in the next step's gradient pass:
                                  // carried with migrating atoms, sent to ghosts with the
                                  // half-step velocities
    HOOP,                   // RZ: kappa, the discrete 1/r of the hoop terms (physics/
                            // axisymmetric.h) of the last force pass; used by the next step's
                            // hoop strain rate, so carried with migrating atoms
    NEIGHBOURS,             // the gradient pass's number of neighbours within the kernel support
                            // (0: an isolated particle)
    ETA,                    // RZ: the gradient pass's kernel sum of ring masses sum_j m_j W_ij
                            // with the particle itself and the axis images (kg/m^2); sent to
                            // ghosts for the force pass
    SHEPARD,                // RZ: the gradient pass's sum_j A_j W_ij of the rings' cross-sections
                            // A (the partition of unity, < 1 at free faces); sent to ghosts
    NCOLUMNS
  };
}

// Columns of the per-atom output array (f_ID[1] ... f_ID[17] in dump custom).
namespace Output {
  enum { DENSITY, PRESSURE, TEMPERATURE, PLASTIC_STRAIN, PLASTIC_STRAIN_RATE, VON_MISES, ENERGY,
         SMOOTHING_LENGTH, MATERIAL, SOUND_SPEED,
         STRESS,                  // Cauchy stress S - P I, 6 values xx yy zz xy xz yz (Pa)
         ENERGY_RATE = STRESS + 6,    // de/dt of the last force evaluation (W/kg)
         NCOLUMNS };
}

class FixSPHImpact : public LAMMPS_NS::Fix {
 public:
  FixSPHImpact(class LAMMPS_NS::LAMMPS *, int, char **);
  ~FixSPHImpact() override;
  int setmask() override;
  void init() override;
  void setup_pre_force(int) override;
  void setup(int) override;
  void initial_integrate(int) override;
  void pre_force(int) override;
  void final_integrate() override;
  void end_of_step() override;
  void reset_dt() override;
  double compute_vector(int) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  double memory_usage() override;

  // used by pair sph/impact
  double **state;                      // per-atom state, NCOLUMNS columns (owned and ghost atoms)
  double cutoff() const { return 2.0 * hmax * h0; }
  double initial_smoothing_length() const { return h0; }
  double xsph_epsilon;
  const FixSPHDamage *damage_fix() const { return damage; }
  // a particle with no neighbour within its kernel support (after the gradient pass): it moves
  // ballistically, carries no stress and does not limit the time step
  static bool isolated(const double *s) { return s[Column::NEIGHBOURS] == 0.0; }
  // symmetry planes (keyword symmetry), each with the side its particles are on
  bool has_symmetry() const { return !planes.empty(); }
  const std::vector<SymmetryPlane> &symmetry_planes() const { return planes; }
  // geometry rz: an axisymmetric model in the x = r, y = z plane (physics/axisymmetric.h); its
  // axis r = 0 is the first symmetry plane
  Geometry geometry() const { return model_geometry; }
  bool rz() const { return model_geometry == Geometry::RZ; }
  // the reference spacing dp0 of atom i (owned or ghost): cbrt(SIZE0) in 3D, sqrt(SIZE0) in RZ
  double reference_spacing(int i) const;
  // whether owned atom i has its state yet (set at the setup of the first run, or read back from
  // a restart file): before it, reference_spacing(i) is not defined
  bool has_state(int i) const { return state && state[i][Column::INITIALISED] > 0.0; }
  // the radius at which the hoop terms of atom i are evaluated (RZ)
  double hoop_radius(int i) const;

 private:
  double h0, hmin, hmax;               // initial smoothing length, bounds as factors of h0
  double cfl, dtmax;
  double dtv, dtf;
  int forward_mode;                    // what pack_forward_comm sends: FORWARD_STATE or FORWARD_VELOCITY
  int nmax_output;
  double **peratom_output;                  // per-atom output array
  PairSPHImpact *pair;
  FixSPHDamage *damage;                // fix sph/damage, if defined

  std::vector<SymmetryPlane> planes;
  Geometry model_geometry;

  void parse_symmetry(int narg, char **arg);
  void parse_geometry(const std::string &name);
  void check_axis();
  const char *spacing_formula() const;
  const char *mass_formula() const;
  double initial_size(int i) const;
  double spacing_from_mass(int i) const;
  void check_symmetry();
  void reflect_at_planes(int i);
  void initialise_new_atoms();
  void update_derived_state();
  void advance_state(double dt);
  void add_energy_rate(double dt);
  void set_timestep();
  void fill_output();
  double atom_mass(int i) const;

  // input checks (no effect on the numbers of a run)
  bool restart_info_pending;           // a restart file's per-atom fix info was unclaimed at creation
  bool spacing_warned;                 // h0 / spacing warning given once
  int nsetup;                          // setups of runs so far
  double dt_set;                       // the time step this fix set last (0: none yet)
  void check_integrators();
  void check_timestep_setters();
  void check_smoothing_length();
  void check_mass_and_spacing();
  void warn_stateless_atoms();
  void remember_timestep();
  void check_timestep_unchanged();
};

}    // namespace SPHImpact

#endif
#endif

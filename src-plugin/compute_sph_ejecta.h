/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   sph-impact: SPH for hypervelocity impacts of metals, a LAMMPS plugin.
   compute sph/ejecta: fragments (friends-of-friends) and the front and rear ejecta of a plate.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(sph/ejecta,SPHImpact::ComputeSPHEjecta);
// clang-format on
#else

#ifndef SPH_IMPACT_COMPUTE_SPH_EJECTA_H
#define SPH_IMPACT_COMPUTE_SPH_EJECTA_H

#include "compute.h"

#include "physics/fragments.h"
#include "physics/symmetry.h"

#include <vector>

namespace SPHImpact {

class PairSPHImpact;
class FixSPHImpact;

// Global vector of compute sph/ejecta (c_ID[1] ... c_ID[14]).
namespace EjectaVector {
  enum { FRONT_COUNT, FRONT_MASS, REAR_COUNT, REAR_MASS, FRAGMENTS, LARGEST_MASS,
         LARGEST_DIAMETER, MOMENTUM, KINETIC, LOST_MASS, TARGET_MASS, INITIAL_MASS,
         LODGED_COUNT, LODGED_MASS, NVALUES };
}

// Columns of its local array, one row per ejecta fragment (c_ID[1] ... c_ID[7]).
namespace EjectaLocal {
  enum { MASS, COUNT, DIAMETER, CLASS, COM, VELOCITY, ID, COPIES, NCOLUMNS };
}

class ComputeSPHEjecta : public LAMMPS_NS::Compute {
 public:
  ComputeSPHEjecta(class LAMMPS_NS::LAMMPS *, int, char **);
  ~ComputeSPHEjecta() override;
  void init() override;
  void init_list(int, class LAMMPS_NS::NeighList *) override;
  void setup() override;
  void compute_vector() override;
  void compute_peratom() override;
  void compute_local() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

 private:
  double cutoff;                 // linking length (0 until set: default from the spacing)
  bool cutoff_given;
  int targetbit;                 // group bit of the target group; 0: the target is atom type 1
  int axis;                      // plate normal: 0 x, 1 y, 2 z
  PlateSurfaces plate;
  bool surfaces_given;
  double initial_mass;
  bool initial_mass_given;
  bool full_reading;                               // symmetry full (default) | model
  std::vector<SymmetryPlane> planes;               // of fix sph/impact, at most one per axis
  SymmetryReading reading;
  double slab_speed;             // inside the slab, |v| <= it: by position (physics/fragments.h)
  double lodged_speed;           // > 0: inside the slab, |v| <= it: lodged debris (physics/fragments.h)
  std::vector<LAMMPS_NS::bigint> initial_type_count;    // per-type masses: atoms of each type
  bool first_init_done;

  class LAMMPS_NS::NeighList *list;    // occasional half list (built only where links_list needs it)
  PairSPHImpact *pair;
  const class LAMMPS_NS::NeighList *links_list();
  void check_ghosts();
  std::size_t reverse_lowered = 0;         // owned labels lowered by the last reverse comm
  int ghosts_in_run = 0;                   // ghost atoms at the last run's setup or analysis

  int nmax;
  double *label;                 // fragment label of owned and ghost atoms (forward comm)
  double **peratom;              // per-atom output: fragment ID, class
  int nlocal_rows, maxlocal;
  double **local;                // local output, one row per ejecta fragment of mine

  std::vector<FragmentPiece> fragments;    // all fragments, sorted by ID (same on all ranks)
  EjectaSummary summary;
  LAMMPS_NS::bigint analysed_step;         // time step of fragments and summary, -1: none

  bool is_target(int i) const;
  double atom_mass(int i) const;
  double reference_density(int i) const;
  // the particle spacing that atom i's mass gives at its reference density: (m/rho0)^(1/3), or
  // for a ring of an axisymmetric model (fix sph/impact geometry rz) its reference spacing
  // (m/(2 pi r0 rho0))^(1/2) at its radius of creation r0 (fix sph/impact's state; before the
  // fix has state, at the first run, the ring is at r0)
  double mass_spacing(int i) const;
  bool rz = false;    // fix sph/impact geometry rz: the atoms are rings, their masses the rings'
  const FixSPHImpact *impact = nullptr;    // fix sph/impact, if there is one

  void first_init();
  void log_symmetry() const;
  std::vector<LAMMPS_NS::bigint> type_count() const;
  double lost_mass() const;
  void analyse();
  void find_fragments();
  void merge_fragments();
  void fill_outputs();
  void check_axis_and_target();
  void warn_thin_plate();
  void check_static_groups();
};

}    // namespace SPHImpact

#endif
#endif

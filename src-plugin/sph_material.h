/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   sph-impact: SPH for hypervelocity impacts of metals, a LAMMPS plugin.
   sph_material command: a property of a material record (e.g. its reference density) as an
   internal-style LAMMPS variable, so that a deck takes it from the material file instead of
   typing it again (doc/sph_material.md).
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(sph_material,SPHImpact::SPHMaterial);
// clang-format on
#else

#ifndef SPH_IMPACT_SPH_MATERIAL_H
#define SPH_IMPACT_SPH_MATERIAL_H

#include "command.h"

namespace SPHImpact {

class SPHMaterial : public LAMMPS_NS::Command {
 public:
  SPHMaterial(class LAMMPS_NS::LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;
};

}    // namespace SPHImpact

#endif
#endif

// SPDX-License-Identifier: GPL-2.0-only
/* ----------------------------------------------------------------------
   sph-impact: registers the styles of the plugin with LAMMPS (plugin load / LAMMPS_PLUGIN_PATH).
------------------------------------------------------------------------- */

#include "lammpsplugin.h"
#include "version.h"

#include "compute_sph_ejecta.h"
#include "fix_sph_damage.h"
#include "fix_sph_impact.h"
#include "pair_sph_impact.h"
#include "sph_material.h"

using namespace LAMMPS_NS;

static Pair *pair_sph_impact_creator(LAMMPS *lmp)
{
  return new SPHImpact::PairSPHImpact(lmp);
}

static Compute *compute_sph_ejecta_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new SPHImpact::ComputeSPHEjecta(lmp, argc, argv);
}

static Fix *fix_sph_impact_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new SPHImpact::FixSPHImpact(lmp, argc, argv);
}

static Command *sph_material_creator(LAMMPS *lmp)
{
  return new SPHImpact::SPHMaterial(lmp);
}

static Fix *fix_sph_damage_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new SPHImpact::FixSPHDamage(lmp, argc, argv);
}

// The LAMMPS version this plugin was compiled against, for bin/sph-lmp's ABI check.
extern "C" __attribute__((visibility("default"))) const char *sphimpact_lammps_version()
{
  return LAMMPS_VERSION;
}

extern "C" __attribute__((visibility("default"))) void lammpsplugin_init(void *lmp, void *handle,
                                                                       void *regfunc)
{
  auto register_plugin = (lammpsplugin_regfunc) regfunc;
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.author = "sph-impact developers";
  plugin.handle = handle;

  plugin.style = "pair";
  plugin.name = "sph/impact";
  plugin.info = "sph-impact " SPH_IMPACT_VERSION ": SPH forces of elastic-plastic solids";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_sph_impact_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "sph/impact";
  plugin.info = "sph-impact " SPH_IMPACT_VERSION ": integration and state of SPH solids";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_sph_impact_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "sph/damage";
  plugin.info = "sph-impact " SPH_IMPACT_VERSION ": Johnson-Cook failure of SPH solids";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_sph_damage_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "sph/ejecta";
  plugin.info = "sph-impact " SPH_IMPACT_VERSION ": fragments and front/rear ejecta of a plate";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_sph_ejecta_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "command";
  plugin.name = "sph_material";
  plugin.info = "sph-impact " SPH_IMPACT_VERSION ": a material record's property as a variable";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &sph_material_creator;
  (*register_plugin)(&plugin, lmp);
}

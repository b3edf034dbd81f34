// SPDX-License-Identifier: GPL-2.0-only
/* ----------------------------------------------------------------------
   sph-impact: sph_material <variable> <material file> <material> <property>

   Reads the material file as pair_coeff sph/impact does (material_file.h) and sets the
   internal-style variable <variable> to the property of the record <material>, in SI units:
     sph_material rho1 potentials/Al_literature.sphimpact Al6061-T6 density    # v_rho1 = 2703
------------------------------------------------------------------------- */

#include "sph_material.h"

#include "material_file.h"
#include "physics/material_parser.h"

#include "comm.h"
#include "error.h"
#include "input.h"
#include "utils.h"
#include "variable.h"

#include <string>

using namespace LAMMPS_NS;

namespace SPHImpact {

namespace {

// The properties a deck may ask for: the scalars every record has (material_parser.h).
struct Property {
  const char *name;
  const char *unit;
  double Material::*value;
};

constexpr Property PROPERTIES[] = {
    {"density", "kg/m^3", &Material::density},
    {"shear_modulus", "Pa", &Material::shear_modulus},
    {"specific_heat", "J/(kg K)", &Material::specific_heat},
    {"room_temperature", "K", &Material::room_temperature},
    {"melt_temperature", "K", &Material::melt_temperature},
};

const Property *findProperty(const std::string &name)
{
  for (const Property &p : PROPERTIES)
    if (name == p.name) return &p;
  return nullptr;
}

std::string propertyNames()
{
  std::string names;
  for (const Property &p : PROPERTIES) names += std::string(names.empty() ? "" : ", ") + p.name;
  return names;
}


}    // namespace

void SPHMaterial::command(int narg, char **arg)
{
  if (narg != 4)
    error->all(FLERR, "Sph_material: expected 4 arguments (<variable> <material file> <material> "
               "<property>), got {}", narg);
  const std::string name = arg[0], file = arg[1], material = arg[2];

  if (!utils::is_id(name))
    error->all(FLERR, "Sph_material: variable name '{}' must have only letters, numbers or "
               "underscores", name);
  const int ivar = input->variable->find(name.c_str());
  if (ivar >= 0 && !input->variable->internalstyle(ivar))
    error->all(FLERR, "Sph_material: variable {} is already defined, not as an internal-style "
               "variable (given with -var?): sph_material defines an internal-style variable from "
               "the material file; use another name", name);
  const Property *property = findProperty(arg[3]);
  if (!property)
    error->all(FLERR, "Sph_material: unknown property {} (expected one of {})", arg[3],
               propertyNames());

  const std::vector<Material> materials = readMaterialFile(lmp, file, "Sph_material");
  const Material *found = findMaterial(materials, material);
  if (!found)
    error->all(FLERR, "Sph_material: material {} is not in file {} (it has:{})", material,
               file, materialNames(materials));

  const double value = found->*(property->value);
  if (ivar >= 0)
    input->variable->internal_set(ivar, value);
  else
    input->variable->internal_create(arg[0], value);
  if (comm->me == 0)
    utils::logmesg(lmp, "sph_material: {} = {:.15g} {}, the {} of {} in {}\n", name, value,
                   property->unit, property->name, material, file);
}

}    // namespace SPHImpact

/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   sph-impact: SPH for hypervelocity impacts of metals, a LAMMPS plugin.
   The LAMMPS side of reading a material file (physics/material_parser.h parses it): shared by
   pair_coeff sph/impact and the sph_material command, so that both read a file the same way.
------------------------------------------------------------------------- */

#ifndef SPH_IMPACT_MATERIAL_FILE_H
#define SPH_IMPACT_MATERIAL_FILE_H

#include "physics/material.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace SPHImpact {

// The material records of `file`. Rank 0 reads it through LAMMPS' potential-file reader (which
// finds it in LAMMPS_POTENTIALS too, strips comments and checks the UNITS: tag against the units
// command); all ranks parse the same lines, so a bad record gives the same error everywhere.
// `command` opens the error messages (e.g. "Sph_material"); empty: they open with the file
// ("Cannot open sph/impact material file ...", pair_coeff's).
std::vector<Material> readMaterialFile(LAMMPS_NS::LAMMPS *lmp, const std::string &file,
                                       const std::string &command = "");

// " Al6061-T6 Al2024-T3": the names of the records, for "it has:..." in an error message.
std::string materialNames(const std::vector<Material> &materials);

}    // namespace SPHImpact

#endif

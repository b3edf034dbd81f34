// SPDX-License-Identifier: GPL-2.0-only
/* ----------------------------------------------------------------------
   sph-impact: reading a material file through LAMMPS (material_file.h).
------------------------------------------------------------------------- */

#include "material_file.h"

#include "physics/material_parser.h"

#include "comm.h"
#include "error.h"
#include "lammps.h"
#include "potential_file_reader.h"
#include "utils.h"

#include <cctype>
#include <filesystem>

using namespace LAMMPS_NS;

namespace SPHImpact {

namespace {

// An error message: "<command>: <text>", or <text> with a capital first letter.
std::string lead(const std::string &command, const std::string &text)
{
  if (!command.empty()) return command + ": " + text;
  std::string s = text;
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

}    // namespace

std::vector<Material> readMaterialFile(LAMMPS *lmp, const std::string &file,
                                       const std::string &command)
{
  std::string text;
  if (lmp->comm->me == 0) {
    const std::string path = utils::get_potential_file_path(file);
    if (path.empty())
      lmp->error->one(FLERR, lead(command, "cannot open sph/impact material file {}: no such file "
                                           "(also searched in LAMMPS_POTENTIALS)"), file);
    if (std::filesystem::is_directory(path))
      lmp->error->one(FLERR, lead(command, "cannot open sph/impact material file {}: it is a "
                                           "directory, expected a file"), file);
    if (utils::get_potential_units(path, "sph/impact material").empty())
      lmp->error->one(FLERR, lead(command, "sph/impact material file {} has no UNITS: tag in its "
                                           "first line: expected '# ... UNITS: si ...'"), file);
    PotentialFileReader reader(lmp, file, "sph/impact material");
    char *line;
    while ((line = reader.next_line())) {
      text += line;
      text += '\n';
    }
  }
  int length = static_cast<int>(text.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, lmp->world);
  text.resize(length);
  MPI_Bcast(text.data(), length, MPI_CHAR, 0, lmp->world);

  std::vector<std::vector<std::string>> lines;
  for (const auto &line : utils::split_lines(text)) {
    auto words = utils::split_words(line);
    if (!words.empty()) lines.push_back(words);
  }
  try {
    return parseMaterialRecords(lines);
  } catch (MaterialError &e) {
    lmp->error->all(FLERR, lead(command, "sph/impact material file {}: {}"), file, e.what());
  }
  return {};
}

std::string materialNames(const std::vector<Material> &materials)
{
  std::string names;
  for (const auto &m : materials) names += " " + m.name;
  return names;
}

}    // namespace SPHImpact

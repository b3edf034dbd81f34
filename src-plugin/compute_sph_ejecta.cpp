// SPDX-License-Identifier: GPL-2.0-only
/* ----------------------------------------------------------------------
   sph-impact: SPH for hypervelocity impacts of metals, a LAMMPS plugin.

   compute sph/ejecta: splits the SPH particles of the group into fragments by friends-of-friends
   connectivity, names the fragment holding most of the plate the target body and sorts every
   other fragment to the front or rear ejecta (physics/fragments.h has the definitions).

   Parallel, without gathering atoms:
     1. links: every rank joins the pairs of a half neighbour list within the linking length
        (owned atoms and their neighbours, owned or ghost) into local sets (union-find). The list
        is pair sph/impact's own (its cutoff covers the default linking length), so the compute
        keeps no list of its own: an occasional list at the neighbour cutoff held 4 bytes per
        pair, a quarter of the memory of a run. A linking length beyond the pair's
        cutoff builds an occasional half list;
     2. labels: every atom starts with its atom ID; repeat { forward comm of the labels to the
        ghosts; every set takes its smallest label; reverse comm of the ghosts' labels to their
        owners, who keep the smaller } until no owned label changes on any rank. The reverse
        step is there because a half list with newton on holds a pair of atoms on two ranks on
        one of them only (compute cluster/atom needs a full list instead). The label is then the
        smallest atom ID of the fragment;
     3. sums: every rank sums its owned atoms by label into pieces; MPI_Allgatherv of the pieces
        (fragments, not atoms), merged by label in the same order on every rank, gives every rank
        the same fragments and the same answers.
------------------------------------------------------------------------- */

#include "compute_sph_ejecta.h"

#include "fix_sph_impact.h"
#include "pair_sph_impact.h"
#include "physics/symmetry.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "memory.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <cstring>
#include <unordered_map>

using namespace LAMMPS_NS;
using namespace SPHImpact;

static constexpr int MAXLOOP = 1000;            // label relaxations before giving up
static constexpr double DEFAULT_CUTOFF = 1.5;   // linking length / mean particle spacing
static constexpr double MIN_LAYERS = 8.0;       // particle layers through the plate, at least

ComputeSPHEjecta::ComputeSPHEjecta(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), cutoff(0.0), cutoff_given(false), targetbit(0), axis(2),
    surfaces_given(false), initial_mass(0.0), initial_mass_given(false), full_reading(true),
    slab_speed(0.0), lodged_speed(0.0), first_init_done(false),
    list(nullptr), pair(nullptr), nmax(0), label(nullptr), peratom(nullptr), nlocal_rows(0),
    maxlocal(0), local(nullptr), analysed_step(-1)
{
  int iarg = 3;
  while (iarg < narg) {
    const std::string word = arg[iarg];
    auto need = [&](int n) {
      if (iarg + n >= narg)
        error->all(FLERR, "Illegal compute sph/ejecta command: keyword {} needs {} value(s)", word,
                   n);
    };
    if (word == "cutoff") {
      need(1);
      cutoff = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (cutoff <= 0.0)
        error->all(FLERR, "Compute sph/ejecta cutoff {} must be > 0 (the linking length)", cutoff);
      cutoff_given = true;
      iarg += 2;
    } else if (word == "target") {
      need(1);
      const int jgroup = group->find(arg[iarg + 1]);
      if (jgroup < 0)
        error->all(FLERR, "Compute sph/ejecta target group {} does not exist: expected a group ID",
                   arg[iarg + 1]);
      targetbit = group->bitmask[jgroup];
      iarg += 2;
    } else if (word == "surfaces") {
      need(2);
      plate.rear = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      plate.front = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (!(plate.rear < plate.front))
        error->all(FLERR, "Compute sph/ejecta surfaces {} {}: expected z_rear < z_front",
                   plate.rear, plate.front);
      surfaces_given = true;
      iarg += 3;
    } else if (word == "axis") {
      need(1);
      const std::string name = arg[iarg + 1];
      if (name == "x")
        axis = 0;
      else if (name == "y")
        axis = 1;
      else if (name == "z")
        axis = 2;
      else
        error->all(FLERR, "Compute sph/ejecta axis {} is unknown: expected x, y or z", name);
      iarg += 2;
    } else if (word == "initial_mass") {
      need(1);
      initial_mass = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (initial_mass <= 0.0)
        error->all(FLERR, "Compute sph/ejecta initial_mass {} must be > 0 (a mass)", initial_mass);
      initial_mass_given = true;
      iarg += 2;
    } else if (word == "symmetry") {
      need(1);
      const std::string name = arg[iarg + 1];
      if (name == "full")
        full_reading = true;
      else if (name == "model")
        full_reading = false;
      else
        error->all(FLERR, "Compute sph/ejecta symmetry {} is unknown: expected full (full-model "
                   "equivalents) or model (the model's own sums)", name);
      iarg += 2;
    } else if (word == "slab_speed") {
      need(1);
      slab_speed = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(slab_speed >= 0.0))
        error->all(FLERR, "Compute sph/ejecta slab_speed {} must be >= 0 (a speed: fragments "
                   "inside the plate's slab moving slower than it along the axis are put by their "
                   "position)", arg[iarg + 1]);
      iarg += 2;
    } else if (word == "lodged_speed") {
      need(1);
      lodged_speed = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(lodged_speed > 0.0))
        error->all(FLERR, "Compute sph/ejecta lodged_speed {} must be > 0 (a speed: fragments "
                   "inside the plate's slab moving slower than it along the axis are lodged "
                   "debris, not ejecta)", arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR,
                 "Unknown compute sph/ejecta keyword {}: expected cutoff, target, surfaces, axis, "
                 "initial_mass, symmetry, slab_speed or lodged_speed",
                 word);
    }
  }
  if (slab_speed > 0.0 && lodged_speed > 0.0)
    error->all(FLERR, "Compute sph/ejecta slab_speed {} and lodged_speed {}: give one of them (both "
               "decide the class of slow fragments inside the plate's slab)", slab_speed,
               lodged_speed);

  vector_flag = 1;
  size_vector = EjectaVector::NVALUES;
  extvector = -1;
  extlist = new int[EjectaVector::NVALUES];
  // masses, momentum and energy are sums over atoms (extensive); counts and sizes are not
  for (int k = 0; k < EjectaVector::NVALUES; k++) extlist[k] = 1;
  for (int k : {EjectaVector::FRONT_COUNT, EjectaVector::REAR_COUNT, EjectaVector::FRAGMENTS,
                EjectaVector::LARGEST_MASS, EjectaVector::LARGEST_DIAMETER,
                EjectaVector::LODGED_COUNT})
    extlist[k] = 0;
  vector = new double[EjectaVector::NVALUES];
  for (int k = 0; k < EjectaVector::NVALUES; k++) vector[k] = 0.0;

  peratom_flag = 1;
  size_peratom_cols = 2;
  local_flag = 1;
  size_local_cols = EjectaLocal::NCOLUMNS;
  size_local_rows = 0;
  comm_forward = 1;
  comm_reverse = 1;
  dynamic_group_allow = 0;
  check_static_groups();
}

ComputeSPHEjecta::~ComputeSPHEjecta()
{
  delete[] vector;
  delete[] extlist;
  memory->destroy(label);
  memory->destroy(peratom);
  memory->destroy(local);
}

/* ---------------------------------------------------------------------- */

void ComputeSPHEjecta::init()
{
  if (atom->tag_enable == 0)
    error->all(FLERR, "Compute sph/ejecta requires atom IDs (atom_modify id yes)");
  pair = dynamic_cast<PairSPHImpact *>(force->pair_match("^sph/impact$", 0, 0));
  if (!pair)
    error->all(FLERR, "Compute sph/ejecta requires pair_style sph/impact (got {}): its particles "
               "carry the reference densities",
               force->pair_style ? force->pair_style : "none");

  // symmetry planes of fix sph/impact: a fragment touching one is one with its image
  planes.clear();
  reading = SymmetryReading();
  auto fixes = modify->get_fix_by_style("^sph/impact$");
  rz = false;
  impact = nullptr;
  if (fixes.size() == 1) {
    const auto *fix = static_cast<FixSPHImpact *>(fixes[0]);
    impact = fix;
    planes = fix->symmetry_planes();
    // RZ: the axis is no symmetry plane of the masses (a ring's mass is the whole ring's), and
    // the plate normal is the axis of symmetry
    rz = fix->rz();
    if (rz) {
      planes.erase(planes.begin());
      if (axis != 1)
        error->all(FLERR, "Compute sph/ejecta axis {}: with fix sph/impact geometry rz the plate "
                   "normal is the axis of symmetry, y (axis y)", "xyz"[axis]);
    }
  }
  if (!planes.empty()) {
    static const char *names = "xyz";
    for (size_t p = 0; p < planes.size(); p++) {
      if (planes[p].axis == axis)
        error->all(FLERR, "Compute sph/ejecta axis {}: fix sph/impact has a symmetry plane normal "
                   "to it ({} {}): the planes of a symmetric impact contain the plate normal",
                   names[axis], names[planes[p].axis], planes[p].position);
      for (size_t q = p + 1; q < planes.size(); q++)
        if (planes[q].axis == planes[p].axis)
          error->all(FLERR, "Compute sph/ejecta: fix sph/impact has two symmetry planes normal to "
                     "{} ({} and {}): a half or quarter model has at most one per axis",
                     names[planes[p].axis], planes[p].position, planes[q].position);
    }
    reading.planes = static_cast<int>(planes.size());
    reading.full = full_reading;
  }

  // first_init sets the default linking length from the masses
  if (!first_init_done) first_init();

  // the neighbour list of the linking length needs ghosts that far (as compute rdf checks)
  const double skin = neighbor->skin;
  const double cutghost = std::max(force->pair->cutforce + skin, comm->cutghostuser);
  if (cutoff + skin > cutghost && !cutoff_given)
    error->all(FLERR,
               "Compute sph/ejecta default linking length {} (1.5 times the particle spacing "
               "(m/rho0)^(1/3) that the atoms' masses give) plus skin {} exceeds the ghost atom "
               "range {}: the masses do not fit the particle spacing (expected mass rho0 dx^3; "
               "atom_style sphere's default mass is that of a sphere of diameter 1 and density 1), "
               "or give the cutoff keyword",
               cutoff, skin, cutghost);
  if (cutoff + skin > cutghost)
    error->all(FLERR,
               "Compute sph/ejecta cutoff {} plus skin {} exceeds the ghost atom range {}: use "
               "comm_modify cutoff to increase it",
               cutoff, skin, cutghost);
  if (neighbor->style == Neighbor::MULTI)
    error->all(FLERR, "Compute sph/ejecta requires neighbor style bin or nsq (got multi)");

  // built only where the pair's list cannot serve (links_list): unbuilt, it holds one page (400
  // kB) and no per-atom arrays. LAMMPS keeps a custom cutoff only above the pair's (a shorter one
  // gives the pair's cutoff)
  auto *request = neighbor->add_request(this, NeighConst::REQ_OCCASIONAL);
  request->set_cutoff(cutoff + skin);

  analysed_step = -1;
}

/* ----------------------------------------------------------------------
   once, at the first init (the first run) after the compute is defined: the linking length,
   the initial mass and the plate surfaces that are not given, from the atoms as they are then
------------------------------------------------------------------------- */

void ComputeSPHEjecta::first_init()
{
  const bigint count = group->count(igroup);
  if (count == 0)
    error->all(FLERR, "Compute sph/ejecta group {} has no atoms: expected the SPH particles of "
               "the impact", group->names[igroup]);

  int *mask = atom->mask;
  double **x = atom->x;
  double local_sums[3] = {0.0, 0.0, 0.0};         // spacing, mass, target atoms
  double local_extent[2] = {1.0e300, 1.0e300};    // min x and min -x (= -max x) of the target
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double m = atom_mass(i);
    local_sums[0] += mass_spacing(i);
    local_sums[1] += m;
    if (is_target(i)) {
      local_sums[2] += 1.0;
      local_extent[0] = std::min(local_extent[0], x[i][axis]);
      local_extent[1] = std::min(local_extent[1], -x[i][axis]);
    }
  }
  double sums[3], global_extent[2];
  MPI_Allreduce(local_sums, sums, 3, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(local_extent, global_extent, 2, MPI_DOUBLE, MPI_MIN, world);

  if (!cutoff_given) cutoff = DEFAULT_CUTOFF * sums[0] / static_cast<double>(count);
  if (!initial_mass_given) {
    initial_mass = sums[1];
    if (!atom->rmass) initial_type_count = type_count();
  }
  if (!surfaces_given) {
    if (sums[2] == 0.0)
      error->all(FLERR, "Compute sph/ejecta: the target ({}) has no atoms in group {}: expected "
                 "plate atoms, or give surfaces <z_rear> <z_front>",
                 targetbit ? "target group" : "atom type 1", group->names[igroup]);
    plate.rear = global_extent[0];
    plate.front = -global_extent[1];
  }
  check_axis_and_target();
  warn_thin_plate();
  first_init_done = true;
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "compute {} sph/ejecta: linking length {:.8g}, plate surfaces {:.8g} {:.8g}, "
                   "initial mass {:.10g}\n",
                   id, cutoff, plate.rear, plate.front, initial_mass);
  if (comm->me == 0 && slab_speed > 0.0)
    utils::logmesg(lmp, "compute {} sph/ejecta: slab speed {:.8g}: fragments inside the plate's "
                   "slab with |v| <= it along the axis are put by their position\n", id,
                   slab_speed);
  if (comm->me == 0 && lodged_speed > 0.0)
    utils::logmesg(lmp, "compute {} sph/ejecta: lodged speed {:.8g}: fragments inside the plate's "
                   "slab with |v| <= it along the axis are lodged debris, not ejecta\n", id,
                   lodged_speed);
  log_symmetry();
}

// the symmetry line that the analysis reads (analysis/lammps_log.py):
//   compute ID sph/ejecta: symmetry quarter (planes x 0 y 0), outputs full-model equivalents (x4)
void ComputeSPHEjecta::log_symmetry() const
{
  if (comm->me == 0 && rz)
    utils::logmesg(lmp, "compute {} sph/ejecta: geometry rz, the fragments are rings: masses of "
                   "the whole body, no fragment diameters (NaN)\n", id);
  if (comm->me != 0 || planes.empty()) return;
  std::string list;
  for (const auto &p : planes) list += fmt::format("{}{} {:.10g}", list.empty() ? "" : " ", "xy"[p.axis], p.position);
  utils::logmesg(lmp, "compute {} sph/ejecta: symmetry {} (planes {}), outputs {} (x{})\n", id,
                 planes.size() == 1 ? "half" : "quarter", list,
                 full_reading ? "full-model equivalents" : "of the model",
                 full_reading ? (1 << planes.size()) : 1);
}

// atoms of the group of each type (index 1..ntypes), summed over ranks
std::vector<bigint> ComputeSPHEjecta::type_count() const
{
  std::vector<bigint> mine(atom->ntypes + 1, 0), all(atom->ntypes + 1, 0);
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) mine[atom->type[i]]++;
  MPI_Allreduce(mine.data(), all.data(), atom->ntypes + 1, MPI_LMP_BIGINT, MPI_SUM, world);
  return all;
}

/* ----------------------------------------------------------------------
   initial mass - the group's mass now. With per-type masses it is counted by type, so that it is
   exactly 0 while no atom is lost (a sum of atom masses would depend on the order of the atoms);
   with per-atom masses (rmass) it is the difference of the sums.
------------------------------------------------------------------------- */

double ComputeSPHEjecta::lost_mass() const
{
  if (!atom->rmass) {
    const std::vector<bigint> now = type_count();
    if (!initial_type_count.empty() && initial_type_count.size() == now.size()) {
      double lost = 0.0;
      for (int t = 1; t <= atom->ntypes; t++)
        lost += static_cast<double>(initial_type_count[t] - now[t]) * atom->mass[t];
      return lost;
    }
    double mass_now = 0.0;
    for (int t = 1; t <= atom->ntypes; t++) mass_now += static_cast<double>(now[t]) * atom->mass[t];
    return initial_mass - mass_now;
  }
  double mine = 0.0, mass_now = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) mine += atom->rmass[i];
  MPI_Allreduce(&mine, &mass_now, 1, MPI_DOUBLE, MPI_SUM, world);
  return initial_mass - mass_now;
}

void ComputeSPHEjecta::init_list(int, NeighList *ptr)
{
  list = ptr;
}

void ComputeSPHEjecta::setup()
{
  analysed_step = -1;
  ghosts_in_run = atom->nghost;
}

/* ---------------------------------------------------------------------- */

bool ComputeSPHEjecta::is_target(int i) const
{
  return targetbit ? (atom->mask[i] & targetbit) != 0 : atom->type[i] == 1;
}

double ComputeSPHEjecta::mass_spacing(int i) const
{
  if (!rz) return std::cbrt(atom_mass(i) / reference_density(i));
  // RZ: the ring's reference spacing, which fix sph/impact keeps (in restart files too). The
  // spacing of its mass at its present radius changes as the ring moves: a run resumed from a
  // restart file took a default linking length 4-5 % shorter than the original run's in the
  // axisymmetric impact matrix, and split off more rings from the target body
  if (impact && impact->has_state(i)) return impact->reference_spacing(i);
  return std::sqrt(Axisymmetric::ringArea(atom_mass(i), atom->x[i][0], reference_density(i)));
}

double ComputeSPHEjecta::atom_mass(int i) const
{
  return atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
}

double ComputeSPHEjecta::reference_density(int i) const
{
  return pair->material_of_type(atom->type[i]).density;
}

/* ---------------------------------------------------------------------- */

void ComputeSPHEjecta::analyse()
{
  if (analysed_step == update->ntimestep) return;
  find_fragments();
  merge_fragments();
  fill_outputs();
  analysed_step = update->ntimestep;
}

// label of every atom of the group := the smallest atom ID of its fragment (0 outside the group)
void ComputeSPHEjecta::find_fragments()
{
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(label);
    memory->destroy(peratom);
    memory->create(label, nmax, "sph/ejecta:label");
    memory->create(peratom, nmax, 2, "sph/ejecta:peratom");
  }

  check_ghosts();
  comm->forward_comm();    // current ghost positions
  const NeighList *links_list = this->links_list();

  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  double **x = atom->x;
  int *mask = atom->mask;
  tagint *tag = atom->tag;

  std::vector<char> in_group(nall);
  for (int i = 0; i < nall; i++) in_group[i] = (mask[i] & groupbit) ? 1 : 0;
  for (int i = 0; i < nlocal; i++) label[i] = in_group[i] ? static_cast<double>(tag[i]) : 0.0;

  // 1. local links within the linking length
  const double cutsq = cutoff * cutoff;
  UnionFind links(nall);
  for (int ii = 0; ii < links_list->inum; ii++) {
    const int i = links_list->ilist[ii];
    if (!in_group[i]) continue;
    const int *jlist = links_list->firstneigh[i];
    for (int jj = 0; jj < links_list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (!in_group[j]) continue;
      const double dx = x[i][0] - x[j][0];
      const double dy = x[i][1] - x[j][1];
      const double dz = x[i][2] - x[j][2];
      if (dx * dx + dy * dy + dz * dz < cutsq) links.unite(i, j);
    }
  }

  // 2. smallest label over links and ranks
  int loop = 0;
  for (; loop < MAXLOOP; loop++) {
    comm->forward_comm(this);
    std::size_t lowered = relaxLabels(links, label, in_group, nlocal);
    reverse_lowered = 0;
    comm->reverse_comm(this);
    lowered += reverse_lowered;
    const int changed = lowered > 0 ? 1 : 0;
    int anychanged = 0;
    MPI_Allreduce(&changed, &anychanged, 1, MPI_INT, MPI_MAX, world);
    if (!anychanged) break;
  }
  if (loop == MAXLOOP && comm->me == 0)
    error->warning(FLERR, "Compute sph/ejecta fragment labels did not converge after {} "
                   "exchanges: fragments split over ranks may be counted twice", MAXLOOP);
}

// 3. the fragments: owned pieces summed by label, gathered and merged on every rank
void ComputeSPHEjecta::merge_fragments()
{
  double **x = atom->x;
  double **v = atom->v;
  int *mask = atom->mask;
  imageint *image = atom->image;

  std::vector<FragmentPiece> mine;
  std::unordered_map<tagint, std::size_t> index;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const tagint id = static_cast<tagint>(label[i]);
    auto found = index.find(id);
    if (found == index.end()) {
      found = index.emplace(id, mine.size()).first;
      mine.emplace_back();
      mine.back().id = id;
    }
    FragmentPiece &piece = mine[found->second];
    const double m = atom_mass(i);
    double unwrapped[3];
    domain->unmap(x[i], image[i], unwrapped);
    piece.count += 1.0;
    piece.mass += m;
    if (is_target(i)) piece.target_mass += m;
    piece.volume += m / reference_density(i);
    piece.mz += m * unwrapped[axis];
    for (int a = 0; a < 3; a++) piece.p[a] += m * v[i][a];
    piece.kinetic += 0.5 * m * (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
    // within the linking length of a plane: linked to its own image
    for (size_t p = 0; p < planes.size(); p++)
      if (planes[p].distance(x[i]) < 0.5 * cutoff) piece.touched |= 1u << p;
  }

  constexpr int width = FragmentPiece::NDOUBLE;
  std::vector<double> send(mine.size() * width);
  for (std::size_t k = 0; k < mine.size(); k++) mine[k].pack(&send[k * width]);
  const int nprocs = comm->nprocs;
  int nsend = static_cast<int>(send.size());
  std::vector<int> counts(nprocs), displs(nprocs, 0);
  MPI_Allgather(&nsend, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < nprocs; p++) displs[p] = displs[p - 1] + counts[p - 1];
  std::vector<double> all(static_cast<std::size_t>(displs[nprocs - 1]) + counts[nprocs - 1]);
  MPI_Allgatherv(send.data(), nsend, MPI_DOUBLE, all.data(), counts.data(), displs.data(),
                 MPI_DOUBLE, world);

  std::vector<FragmentPiece> pieces(all.size() / width);
  for (std::size_t k = 0; k < pieces.size(); k++)
    pieces[k] = FragmentPiece::unpack(&all[k * width]);
  fragments = mergePieces(std::move(pieces));
  summary = classifyFragments(fragments, plate, axis, reading, slab_speed, lodged_speed);
}

void ComputeSPHEjecta::fill_outputs()
{
  int *mask = atom->mask;
  tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;

  using namespace EjectaVector;
  vector[FRONT_COUNT] = summary.front_count;
  vector[FRONT_MASS] = summary.front_mass;
  vector[REAR_COUNT] = summary.rear_count;
  vector[REAR_MASS] = summary.rear_mass;
  vector[FRAGMENTS] = summary.fragments;
  vector[LARGEST_MASS] = summary.largest_mass;
  // RZ: a fragment is a set of rings, which has no size of its own (it breaks up around the
  // azimuth in reality): no diameter
  vector[LARGEST_DIAMETER] = rz ? std::nan("") : summary.largest_diameter;
  vector[MOMENTUM] = summary.momentum;
  vector[KINETIC] = summary.kinetic * force->mvv2e;
  // counted over atoms, independently of the fragments; x 2^planes in the full-model reading
  vector[LOST_MASS] = reading.total() * lost_mass();
  vector[TARGET_MASS] = summary.target_mass;
  vector[INITIAL_MASS] = reading.total() * initial_mass;
  vector[LODGED_COUNT] = summary.lodged_count;
  vector[LODGED_MASS] = summary.lodged_mass;

  // per-atom: fragment ID and class; local: the ejecta fragments (front and rear, not lodged
  // debris) whose smallest-ID atom is mine
  nlocal_rows = 0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) {
      peratom[i][0] = 0.0;
      peratom[i][1] = -1.0;
      continue;
    }
    const tagint id = static_cast<tagint>(label[i]);
    const FragmentPiece *f = findFragment(fragments, id);
    const FragmentClass c = f ? summary.classes[f - fragments.data()] : TARGET;
    peratom[i][0] = label[i];
    peratom[i][1] = c;
    if (f && (c == FRONT || c == REAR) && tag[i] == id) {
      if (nlocal_rows == maxlocal) {
        maxlocal = std::max(2 * maxlocal, 16);
        memory->grow(local, maxlocal, EjectaLocal::NCOLUMNS, "sph/ejecta:local");
      }
      double *row = local[nlocal_rows++];
      const double factor = reading.massFactor(*f);
      row[EjectaLocal::MASS] = factor * f->mass;
      row[EjectaLocal::COUNT] = factor * f->count;
      row[EjectaLocal::DIAMETER] = rz ? std::nan("") : equivalentDiameter(factor * f->volume);
      row[EjectaLocal::COPIES] = reading.copies(*f);
      row[EjectaLocal::CLASS] = c;
      row[EjectaLocal::COM] = centreOfMass(*f);
      row[EjectaLocal::VELOCITY] = comVelocity(*f, axis);
      row[EjectaLocal::ID] = static_cast<double>(id);
    }
  }
}

/* ---------------------------------------------------------------------- */

void ComputeSPHEjecta::compute_vector()
{
  invoked_vector = update->ntimestep;
  analyse();
}

void ComputeSPHEjecta::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  analyse();
  array_atom = peratom;
}

void ComputeSPHEjecta::compute_local()
{
  invoked_local = update->ntimestep;
  analyse();
  size_local_rows = nlocal_rows;
  array_local = local;
}

int ComputeSPHEjecta::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  for (int k = 0; k < n; k++) buf[k] = label[list[k]];
  return n;
}

void ComputeSPHEjecta::unpack_forward_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; k++) label[first + k] = buf[k];
}

int ComputeSPHEjecta::pack_reverse_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; k++) buf[k] = label[first + k];
  return n;
}

// an owner takes its ghost's label where it is smaller; 0 is the label of an atom outside the
// group, whose ghosts are outside it too
void ComputeSPHEjecta::unpack_reverse_comm(int n, int *list, double *buf)
{
  for (int k = 0; k < n; k++) {
    double &mine = label[list[k]];
    if (buf[k] > 0.0 && buf[k] < mine) {
      mine = buf[k];
      reverse_lowered++;
    }
  }
}

// commands that move atoms between ranks (displace_atoms, change_box, ...) drop the ghost atoms
// until the next run sets them up again: outside a run the compute's communication would then
// write past the atoms
void ComputeSPHEjecta::check_ghosts()
{
  if (update->whichflag != 0) {
    ghosts_in_run = atom->nghost;
    return;
  }
  const int dropped = (ghosts_in_run > 0 && atom->nghost == 0) ? 1 : 0;
  int anydropped = 0;
  MPI_Allreduce(&dropped, &anydropped, 1, MPI_INT, MPI_MAX, world);
  if (anydropped)
    error->all(FLERR, "Compute sph/ejecta {} invoked outside a run after the ghost atoms were "
               "dropped by a command that moves atoms between ranks (such as displace_atoms): "
               "use run 0 before it", id);
}

/* ----------------------------------------------------------------------
   the half list of the links: pair sph/impact's where its cutoff covers the linking length, else
   the compute's occasional list. Either holds the pairs of the last neighbour list build (LAMMPS
   builds an occasional list once per build, from the same bins): a pair within the linking
   length now was within it plus the skin then, as for the pair's own sums
------------------------------------------------------------------------- */

const NeighList *ComputeSPHEjecta::links_list()
{
  if (cutoff <= force->pair->cutforce) return pair->list;
  neighbor->build_one(list);
  return list;
}

double ComputeSPHEjecta::memory_usage()
{
  return 3.0 * nmax * sizeof(double) + (double) maxlocal * EjectaLocal::NCOLUMNS * sizeof(double) +
      (double) fragments.size() * sizeof(FragmentPiece);
}

/* ----------------------------------------------------------------------
   warnings at the first init: an empty target (every fragment, the plate too, becomes ejecta),
   and a projectile that does not move along the axis (front and rear are told apart by the sign
   of the velocity along it)
------------------------------------------------------------------------- */

void ComputeSPHEjecta::check_axis_and_target()
{
  static const char *names[3] = {"x", "y", "z"};
  int *mask = atom->mask;
  double **v = atom->v;
  double local[5] = {0.0, 0.0, 0.0, 0.0, 0.0};    // target atoms, projectile mass, momentum
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (is_target(i)) {
      local[0] += 1.0;
      continue;
    }
    const double m = atom_mass(i);
    local[1] += m;
    for (int a = 0; a < 3; a++) local[2 + a] += m * v[i][a];
  }
  double global[5];
  MPI_Allreduce(local, global, 5, MPI_DOUBLE, MPI_SUM, world);
  if (comm->me != 0) return;
  const char *target = targetbit ? "target group" : "atom type 1";
  if (global[0] == 0.0)
    error->warning(FLERR,
                   "Compute sph/ejecta: the target ({}) has no atoms in group {}: with no target "
                   "body every fragment, the whole plate included, is counted as front or rear "
                   "ejecta; expected the plate's atoms (target keyword or atom type 1)",
                   target, group->names[igroup]);
  if (global[1] <= 0.0) return;
  double vel[3], speed2 = 0.0;
  int along = 0;
  for (int a = 0; a < 3; a++) {
    vel[a] = global[2 + a] / global[1];
    speed2 += vel[a] * vel[a];
    if (std::fabs(vel[a]) > std::fabs(vel[along])) along = a;
  }
  if (speed2 > 0.0 && std::fabs(vel[axis]) < 0.5 * std::sqrt(speed2))
    error->warning(FLERR,
                   "Compute sph/ejecta axis {}: the projectile (the atoms of group {} outside the "
                   "target) moves at ({:.4g}, {:.4g}, {:.4g}), mostly across {}: front and rear "
                   "ejecta are told apart by their position and velocity along {}; expected axis "
                   "{}, the plate normal along which the projectile moves",
                   names[axis], group->names[igroup], vel[0], vel[1], vel[2], names[axis],
                   names[axis], names[along]);
}

// the failure model and the ejecta need the plate resolved through its thickness
void ComputeSPHEjecta::warn_thin_plate()
{
  static const char *names[3] = {"x", "y", "z"};
  int *mask = atom->mask;
  double **x = atom->x;
  double sums[2] = {0.0, 0.0};              // target atoms, their spacing (m/rho0)^(1/3)
  double extent[2] = {1.0e300, 1.0e300};    // min and -max along the axis
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit) || !is_target(i)) continue;
    sums[0] += 1.0;
    sums[1] += mass_spacing(i);
    extent[0] = std::min(extent[0], x[i][axis]);
    extent[1] = std::min(extent[1], -x[i][axis]);
  }
  double gsums[2], gextent[2];
  MPI_Allreduce(sums, gsums, 2, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(extent, gextent, 2, MPI_DOUBLE, MPI_MIN, world);
  if (gsums[0] == 0.0 || comm->me != 0) return;
  const double spacing = gsums[1] / gsums[0];
  const double thickness = -gextent[1] - gextent[0];
  const double layers = thickness / spacing + 1.0;
  if (layers < MIN_LAYERS - 0.5)
    error->warning(FLERR,
                   "Compute sph/ejecta: the target is {:.3g} particle layers thick along {} ({:.6g} "
                   "between its outer layers at the spacing {:.6g}): the failure model and the "
                   "ejecta masses need at least {} layers through the plate (with 5, most of the "
                   "plate fails within a microsecond); use a smaller spacing",
                   layers, names[axis], thickness, spacing, MIN_LAYERS);
}

// LAMMPS checks dynamic groups only after the computes' init, where an empty dynamic group would
// give "has no atoms" first
void ComputeSPHEjecta::check_static_groups()
{
  if (group->dynamic[igroup])
    error->all(FLERR, "Compute sph/ejecta group {} is dynamic: expected a static group (the "
               "fragments, their classes and the initial mass are of a fixed set of atoms)",
               group->names[igroup]);
  for (int g = 0; g < 32; g++)    // LAMMPS' group bitmasks are 32-bit
    if (targetbit && group->bitmask[g] == targetbit && group->dynamic[g])
      error->all(FLERR, "Compute sph/ejecta target group {} is dynamic: expected a static group",
                 group->names[g]);
}

// SPDX-License-Identifier: GPL-2.0-only
// Fragments and ejecta: friends-of-friends connectivity and the classification of fragments into
// the target body, front ejecta and rear ejecta (the pure part of compute sph/ejecta).
//
// Friends-of-friends (Davis, Efstathiou, Frenk & White, ApJ 292 (1985) 371): two particles belong
// to the same fragment if a chain of pairs, each closer than the linking length, joins them. A
// fragment is named by the smallest atom ID it holds, which does not depend on how the atoms are
// distributed over MPI ranks.
//
// Each rank sums its own atoms of a fragment into a FragmentPiece; the pieces of all ranks, merged
// by fragment ID (mergePieces), are the fragments. classifyFragments then names the target body
// (the fragment with the most target mass) and sorts every other fragment to the front (impact
// side, +axis) or the rear of the plate, whose original surfaces are z_rear < z_front:
//
//     com_z > z_front                          -> front
//     com_z < z_rear                           -> rear
//     z_rear <= com_z <= z_front:  |v_z| > V:   v_z > 0 -> front,  v_z < 0 -> rear,
//                                  |v_z| <= V:  front if com_z >= (z_rear + z_front)/2, else rear
//
// (z is the axis of the plate's normal, com_z and v_z the fragment's centre of mass and its
// velocity along it, V >= 0 the slab speed). Inside the slab a fragment in flight leaves through
// the surface it moves towards; one slower than V is put by its position, at the surface it is
// nearer to. V = 0 leaves only a fragment exactly at rest to its position.
//
// With a lodged speed V_l > 0 a fragment inside the slab with |v_z| <= V_l is neither: it is
// lodged debris (class LODGED), loose in the crater or the hole and not (yet) ejected, counted
// apart. Debris lodged in a hole moves back and forth at a few m/s for as long as a run lasts (its
// velocity reverses, and its position may sit at the mid-plane), so that no rule of sides holds
// for it; it is counted as ejecta once it has left the slab, or while it leaves it faster than V_l.
//
// Symmetric models (symmetry planes normal to other axes, at most one per axis, physics/symmetry.h):
// a fragment that touches k of the P planes is one fragment of the full model with 2^k times its
// mass, and the full model holds 2^(P - k) copies of it (its images in the other planes are
// separate fragments). The full-model reading (SymmetryReading with full = true) counts each
// fragment 2^(P - k) times with 2^k times its mass, count and volume; the masses, momentum and
// energy sums are then exactly 2^P times the model's (a power of two scales without rounding), so
// that the bookkeeping target + front + rear + lost = initial stays exact in both readings.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

namespace SPHImpact {

// Disjoint sets over the indices 0..n-1 (union by size, path halving).
class UnionFind {
 public:
  explicit UnionFind(std::size_t n = 0) { reset(n); }

  void reset(std::size_t n)
  {
    parent.resize(n);
    size.assign(n, 1);
    std::iota(parent.begin(), parent.end(), std::size_t(0));
  }

  std::size_t find(std::size_t i)
  {
    while (parent[i] != i) {
      parent[i] = parent[parent[i]];
      i = parent[i];
    }
    return i;
  }

  // joins the sets of a and b; true if they were different sets
  bool unite(std::size_t a, std::size_t b)
  {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    if (size[a] < size[b]) std::swap(a, b);
    parent[b] = a;
    size[a] += size[b];
    return true;
  }

  std::size_t count() const { return parent.size(); }

 private:
  std::vector<std::size_t> parent, size;
};

// One relaxation of fragment labels: every member i of a set (in_set[i] != 0) takes the smallest
// label of the members of its set. The sets are the local friends-of-friends links of one rank;
// repeated with the labels of ghost atoms refreshed from their owners in between, this converges
// to the smallest atom ID of each fragment. Returns the number of labels that changed among the
// first nowned indices.
template <class Label>
std::size_t relaxLabels(UnionFind &sets, Label *label, const std::vector<char> &in_set,
                        std::size_t nowned)
{
  const std::size_t n = sets.count();
  std::vector<Label> smallest(n);
  std::vector<char> seen(n, 0);
  for (std::size_t i = 0; i < n; i++) {
    if (!in_set[i]) continue;
    const std::size_t root = sets.find(i);
    if (!seen[root] || label[i] < smallest[root]) smallest[root] = label[i];
    seen[root] = 1;
  }
  std::size_t changed = 0;
  for (std::size_t i = 0; i < n; i++) {
    if (!in_set[i]) continue;
    const Label value = smallest[sets.find(i)];
    if (value != label[i] && i < nowned) changed++;
    label[i] = value;
  }
  return changed;
}

// The sums of one fragment over some of its atoms (one rank's atoms, or all of them).
struct FragmentPiece {
  std::int64_t id = 0;          // fragment ID = smallest atom ID of the fragment
  double count = 0.0;           // number of atoms
  double mass = 0.0;            // sum m
  double target_mass = 0.0;     // sum m of the atoms of the target (plate) group
  double volume = 0.0;          // sum m / rho0 (reference volume)
  double mz = 0.0;              // sum m z (z along the axis)
  double p[3] = {0.0, 0.0, 0.0};  // momentum sum m v
  double kinetic = 0.0;         // sum m v^2 / 2 (mass x velocity^2 units)
  unsigned touched = 0;         // bit p: an atom of the fragment is within the linking length of
                                // symmetry plane p

  static constexpr int NDOUBLE = 11;    // doubles in pack()/unpack()

  void add(const FragmentPiece &o)
  {
    count += o.count;
    mass += o.mass;
    target_mass += o.target_mass;
    volume += o.volume;
    mz += o.mz;
    for (int a = 0; a < 3; a++) p[a] += o.p[a];
    kinetic += o.kinetic;
    touched |= o.touched;
  }

  // as doubles, for MPI (atom IDs up to 2^53 are exact)
  void pack(double *buf) const
  {
    buf[0] = static_cast<double>(id);
    buf[1] = count;
    buf[2] = mass;
    buf[3] = target_mass;
    buf[4] = volume;
    buf[5] = mz;
    buf[6] = p[0];
    buf[7] = p[1];
    buf[8] = p[2];
    buf[9] = kinetic;
    buf[10] = static_cast<double>(touched);
  }

  static FragmentPiece unpack(const double *buf)
  {
    FragmentPiece f;
    f.id = static_cast<std::int64_t>(buf[0]);
    f.count = buf[1];
    f.mass = buf[2];
    f.target_mass = buf[3];
    f.volume = buf[4];
    f.mz = buf[5];
    f.p[0] = buf[6];
    f.p[1] = buf[7];
    f.p[2] = buf[8];
    f.kinetic = buf[9];
    f.touched = static_cast<unsigned>(buf[10]);
    return f;
  }
};

// The pieces merged by fragment ID, sorted by ID. Pieces of one ID are summed in the order they
// come (stable), so the same input gives bit-identical sums on every rank.
inline std::vector<FragmentPiece> mergePieces(std::vector<FragmentPiece> pieces)
{
  std::stable_sort(pieces.begin(), pieces.end(),
                   [](const FragmentPiece &a, const FragmentPiece &b) { return a.id < b.id; });
  std::vector<FragmentPiece> merged;
  for (const auto &piece : pieces) {
    if (!merged.empty() && merged.back().id == piece.id)
      merged.back().add(piece);
    else
      merged.push_back(piece);
  }
  return merged;
}

// The merged fragment of ID id in fragments sorted by ID, or nullptr.
inline const FragmentPiece *findFragment(const std::vector<FragmentPiece> &fragments,
                                         std::int64_t id)
{
  auto it = std::lower_bound(fragments.begin(), fragments.end(), id,
                             [](const FragmentPiece &f, std::int64_t v) { return f.id < v; });
  return it != fragments.end() && it->id == id ? &*it : nullptr;
}

// The per-atom and local codes of the classes.
enum FragmentClass { TARGET = 0, FRONT = 1, REAR = 2, LODGED = 3 };

// The plate's original rear and front surfaces along the axis (rear < front).
struct PlateSurfaces {
  double rear = 0.0;
  double front = 0.0;
};

// Front or rear ejecta, or lodged debris, from the centre of mass com and its velocity v along the
// axis. Inside the slab: lodged if lodged_speed > 0 and |v| <= lodged_speed; else by the sign of v
// if |v| > slab_speed (>= 0), else by the nearer surface (the mid-plane counts as front).
inline FragmentClass classifyEjecta(double com, double v, const PlateSurfaces &plate,
                                    double slab_speed = 0.0, double lodged_speed = 0.0)
{
  if (com > plate.front) return FRONT;
  if (com < plate.rear) return REAR;
  if (lodged_speed > 0.0 && std::fabs(v) <= lodged_speed) return LODGED;
  if (std::fabs(v) > slab_speed) return v > 0.0 ? FRONT : REAR;
  return com >= 0.5 * (plate.rear + plate.front) ? FRONT : REAR;
}

// Index of the target body in fragments: the most target mass, the smaller ID on a tie; -1 if no
// fragment holds target mass.
inline int targetFragment(const std::vector<FragmentPiece> &fragments)
{
  int best = -1;
  for (std::size_t k = 0; k < fragments.size(); k++) {
    const FragmentPiece &f = fragments[k];
    if (f.target_mass <= 0.0) continue;
    if (best < 0 || f.target_mass > fragments[best].target_mass ||
        (f.target_mass == fragments[best].target_mass && f.id < fragments[best].id))
      best = static_cast<int>(k);
  }
  return best;
}

// Diameter of the sphere of volume V.
inline double equivalentDiameter(double volume)
{
  return std::cbrt(6.0 * volume / 3.14159265358979323846);
}

// Centre of mass and its velocity along the axis (0 = x, 1 = y, 2 = z) of a merged fragment.
inline double centreOfMass(const FragmentPiece &f) { return f.mass > 0.0 ? f.mz / f.mass : 0.0; }
inline double comVelocity(const FragmentPiece &f, int axis)
{
  return f.mass > 0.0 ? f.p[axis] / f.mass : 0.0;
}

// What compute sph/ejecta reports of the fragments.
struct EjectaSummary {
  std::vector<FragmentClass> classes;    // class of each fragment, same order
  int target = -1;                       // index of the target body, -1 if none
  double front_count = 0.0, front_mass = 0.0;
  double rear_count = 0.0, rear_mass = 0.0;
  double lodged_count = 0.0, lodged_mass = 0.0;  // lodged debris: not ejecta, none of the sums below
  double fragments = 0.0;                // all fragments, the target body included
  double largest_mass = 0.0;             // the most massive ejecta fragment (smaller ID on a tie)
  double largest_diameter = 0.0;         // its equivalent-sphere diameter
  double momentum = 0.0;                 // sum over ejecta of m v along the axis
  double kinetic = 0.0;                  // sum over ejecta of m v^2 / 2
  double target_mass = 0.0;              // mass of the target body
};

// How the fragments of a symmetric model are read: planes = number of symmetry planes (0: a full
// model), full = as full-model equivalents (else the model's own sums).
struct SymmetryReading {
  int planes = 0;
  bool full = false;

  int touchedPlanes(const FragmentPiece &f) const
  {
    int k = 0;
    for (int p = 0; p < planes; p++) k += (f.touched >> p) & 1u;
    return k;
  }
  // copies of f in the full model, and the factor of its mass (count, volume) in each copy
  double copies(const FragmentPiece &f) const
  {
    return full ? static_cast<double>(1 << (planes - touchedPlanes(f))) : 1.0;
  }
  double massFactor(const FragmentPiece &f) const
  {
    return full ? static_cast<double>(1 << touchedPlanes(f)) : 1.0;
  }
  // the factor of every extensive sum (mass, momentum along the axis, energy): 2^planes
  double total() const { return full ? static_cast<double>(1 << planes) : 1.0; }
};

// The target body and the class of every other fragment (classifyEjecta with slab_speed and
// lodged_speed), and the sums of EjectaSummary.
inline EjectaSummary classifyFragments(const std::vector<FragmentPiece> &fragments,
                                       const PlateSurfaces &plate, int axis,
                                       const SymmetryReading &symmetry = SymmetryReading(),
                                       double slab_speed = 0.0, double lodged_speed = 0.0)
{
  EjectaSummary s;
  s.target = targetFragment(fragments);
  s.classes.resize(fragments.size(), TARGET);
  const double total = symmetry.total();
  int largest = -1;
  double largest_factor = 1.0;
  for (std::size_t k = 0; k < fragments.size(); k++) {
    const FragmentPiece &f = fragments[k];
    const double copies = symmetry.copies(f), factor = symmetry.massFactor(f);
    s.fragments += copies;
    if (static_cast<int>(k) == s.target) {
      s.target_mass = total * f.mass;    // its copies, if it touches not all planes, included
      continue;
    }
    const FragmentClass c = classifyEjecta(centreOfMass(f), comVelocity(f, axis), plate,
                                             slab_speed, lodged_speed);
    s.classes[k] = c;
    if (c == LODGED) {
      s.lodged_count += copies;
      s.lodged_mass += total * f.mass;
      continue;
    }
    if (c == FRONT) {
      s.front_count += copies;
      s.front_mass += total * f.mass;
    } else {
      s.rear_count += copies;
      s.rear_mass += total * f.mass;
    }
    s.momentum += total * f.p[axis];
    s.kinetic += total * f.kinetic;
    // fragments are sorted by ID: a strictly larger mass keeps the smaller ID on a tie
    if (largest < 0 || factor * f.mass > largest_factor * fragments[largest].mass) {
      largest = static_cast<int>(k);
      largest_factor = factor;
    }
  }
  if (largest >= 0) {
    s.largest_mass = largest_factor * fragments[largest].mass;
    s.largest_diameter = equivalentDiameter(largest_factor * fragments[largest].volume);
  }
  return s;
}

}  // namespace SPHImpact

// Tests of fragments.h: union-find, label relaxation over "ranks", merging of fragment pieces and
// the classification into target body, front and rear ejecta.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "physics/fragments.h"

using namespace SPHImpact;

namespace {

FragmentPiece piece(std::int64_t id, double mass, double z = 0.0, double vz = 0.0,
                    double target_mass = 0.0)
{
  FragmentPiece f;
  f.id = id;
  f.count = 1.0;
  f.mass = mass;
  f.target_mass = target_mass;
  f.volume = mass / 2700.0;
  f.mz = mass * z;
  f.p[2] = mass * vz;
  f.kinetic = 0.5 * mass * vz * vz;
  return f;
}

const PlateSurfaces plate{-1.0e-3, 0.0};

}  // namespace

// ------------------------------------------------------------------------ union-find

TEST(UnionFind, JoinsChainsAndKeepsOthersApart)
{
  UnionFind sets(6);
  EXPECT_TRUE(sets.unite(0, 1));
  EXPECT_TRUE(sets.unite(1, 2));
  EXPECT_FALSE(sets.unite(2, 0));    // already one set
  EXPECT_TRUE(sets.unite(4, 5));
  EXPECT_EQ(sets.find(0), sets.find(2));
  EXPECT_EQ(sets.find(4), sets.find(5));
  EXPECT_NE(sets.find(0), sets.find(3));
  EXPECT_NE(sets.find(0), sets.find(4));
  EXPECT_EQ(sets.find(3), 3u);
}

TEST(UnionFind, LongChainInAnyOrder)
{
  const std::size_t n = 1000;
  std::vector<std::size_t> order(n - 1);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::shuffle(order.begin(), order.end(), std::mt19937(7));
  UnionFind sets(n);
  for (std::size_t k : order) sets.unite(k, k + 1);
  for (std::size_t i = 0; i < n; i++) EXPECT_EQ(sets.find(i), sets.find(0));
}

TEST(RelaxLabels, EachSetTakesItsSmallestLabel)
{
  UnionFind sets(5);
  sets.unite(0, 3);
  sets.unite(3, 4);
  double label[5] = {7, 2, 9, 5, 3};
  std::vector<char> in_set = {1, 1, 1, 1, 1};
  const std::size_t changed = relaxLabels(sets, label, in_set, 5);
  EXPECT_EQ(label[0], 3);
  EXPECT_EQ(label[3], 3);
  EXPECT_EQ(label[4], 3);
  EXPECT_EQ(label[1], 2);
  EXPECT_EQ(label[2], 9);
  EXPECT_EQ(changed, 2u);    // 0 and 3
  EXPECT_EQ(relaxLabels(sets, label, in_set, 5), 0u);
}

TEST(RelaxLabels, SkipsAtomsOutsideTheGroup)
{
  UnionFind sets(3);
  sets.unite(0, 1);
  sets.unite(1, 2);
  double label[3] = {5, 1, 8};
  std::vector<char> in_set = {1, 0, 1};    // 1 is linked but not in the group
  relaxLabels(sets, label, in_set, 3);
  EXPECT_EQ(label[0], 5);
  EXPECT_EQ(label[1], 1);
  EXPECT_EQ(label[2], 5);
}

// The parallel algorithm of compute sph/ejecta on a chain of atoms split over "ranks": each rank
// links its owned atoms to their neighbours (owned or ghost copies of the next rank's atoms),
// ghosts take their owner's label, every rank relaxes; repeated until nothing changes. The result
// must be the smallest atom ID of each connected piece, whatever the IDs and the split.
TEST(RelaxLabels, DistributedChainConvergesToTheSmallestId)
{
  std::mt19937 random(11);
  const int natoms = 60, nranks = 5;
  // positions on a line, spacing 1 with two gaps (> linking length 1.5) => three fragments
  std::vector<double> x(natoms);
  for (int i = 0; i < natoms; i++) x[i] = i + (i >= 20 ? 5.0 : 0.0) + (i >= 45 ? 5.0 : 0.0);
  std::vector<std::int64_t> id(natoms);
  std::iota(id.begin(), id.end(), 1);
  std::shuffle(id.begin(), id.end(), random);
  const double cut = 1.5;

  // the expected answer from one global union-find
  UnionFind global(natoms);
  for (int i = 0; i + 1 < natoms; i++)
    if (x[i + 1] - x[i] < cut) global.unite(i, i + 1);
  std::vector<std::int64_t> expected(natoms, INT64_MAX);
  for (int i = 0; i < natoms; i++)
    expected[global.find(i)] = std::min(expected[global.find(i)], id[i]);

  // rank r owns atoms [r*12, r*12+12); its ghosts are the atoms of other ranks within cut
  struct Rank {
    std::vector<int> atoms;    // global index of owned then ghost atoms
    int nowned = 0;
    UnionFind links;
    std::vector<double> label;
  };
  std::vector<Rank> ranks(nranks);
  for (int r = 0; r < nranks; r++) {
    Rank &rank = ranks[r];
    for (int i = 0; i < natoms; i++)
      if (i / 12 == r) rank.atoms.push_back(i);
    rank.nowned = static_cast<int>(rank.atoms.size());
    for (int i = 0; i < natoms; i++) {
      if (i / 12 == r) continue;
      for (int k = 0; k < rank.nowned; k++)
        if (std::abs(x[i] - x[rank.atoms[k]]) < cut + 0.5) {
          rank.atoms.push_back(i);
          break;
        }
    }
    rank.links.reset(rank.atoms.size());
    for (int k = 0; k < rank.nowned; k++)
      for (std::size_t l = 0; l < rank.atoms.size(); l++)
        if (static_cast<int>(l) != k && std::abs(x[rank.atoms[k]] - x[rank.atoms[l]]) < cut)
          rank.links.unite(k, l);
    rank.label.assign(rank.atoms.size(), 0.0);
    for (int k = 0; k < rank.nowned; k++) rank.label[k] = static_cast<double>(id[rank.atoms[k]]);
  }

  int iterations = 0;
  for (; iterations < 100; iterations++) {
    std::vector<double> owned_label(natoms);
    for (auto &rank : ranks)
      for (int k = 0; k < rank.nowned; k++) owned_label[rank.atoms[k]] = rank.label[k];
    std::size_t changed = 0;
    for (auto &rank : ranks) {
      for (std::size_t l = rank.nowned; l < rank.atoms.size(); l++)
        rank.label[l] = owned_label[rank.atoms[l]];    // forward comm
      std::vector<char> in_set(rank.atoms.size(), 1);
      changed += relaxLabels(rank.links, rank.label.data(), in_set, rank.nowned);
    }
    if (changed == 0) break;
  }
  EXPECT_LT(iterations, 100);
  EXPECT_GE(iterations, 2);    // the smallest IDs had to cross ranks
  for (auto &rank : ranks)
    for (int k = 0; k < rank.nowned; k++)
      EXPECT_EQ(static_cast<std::int64_t>(rank.label[k]), expected[global.find(rank.atoms[k])]);
}

// ------------------------------------------------------------------------ pieces

TEST(FragmentPiece, PackUnpackRoundTrip)
{
  FragmentPiece f = piece(123456789012LL, 2.5e-9, -3.0e-4, 41.0, 1.0e-9);
  f.p[0] = 1.0;
  f.p[1] = -2.0;
  std::vector<double> buf(FragmentPiece::NDOUBLE);
  f.pack(buf.data());
  const FragmentPiece g = FragmentPiece::unpack(buf.data());
  EXPECT_EQ(g.id, f.id);
  EXPECT_EQ(g.count, f.count);
  EXPECT_EQ(g.mass, f.mass);
  EXPECT_EQ(g.target_mass, f.target_mass);
  EXPECT_EQ(g.volume, f.volume);
  EXPECT_EQ(g.mz, f.mz);
  for (int a = 0; a < 3; a++) EXPECT_EQ(g.p[a], f.p[a]);
  EXPECT_EQ(g.kinetic, f.kinetic);
}

TEST(MergePieces, SumsPiecesOfOneIdAndSortsById)
{
  // fragment 3 split over three ranks, fragment 1 over two, fragment 8 on one
  std::vector<FragmentPiece> pieces = {piece(8, 1.0), piece(3, 2.0, 1.0), piece(1, 4.0),
                                       piece(3, 3.0, 2.0), piece(1, 0.5), piece(3, 5.0, 3.0)};
  const auto merged = mergePieces(pieces);
  ASSERT_EQ(merged.size(), 3u);
  EXPECT_EQ(merged[0].id, 1);
  EXPECT_EQ(merged[1].id, 3);
  EXPECT_EQ(merged[2].id, 8);
  EXPECT_DOUBLE_EQ(merged[0].mass, 4.5);
  EXPECT_DOUBLE_EQ(merged[0].count, 2.0);
  EXPECT_DOUBLE_EQ(merged[1].mass, 10.0);
  EXPECT_DOUBLE_EQ(merged[1].count, 3.0);
  EXPECT_DOUBLE_EQ(centreOfMass(merged[1]), (2.0 * 1 + 3.0 * 2 + 5.0 * 3) / 10.0);
  EXPECT_DOUBLE_EQ(merged[2].mass, 1.0);

  ASSERT_NE(findFragment(merged, 3), nullptr);
  EXPECT_EQ(findFragment(merged, 3)->id, 3);
  EXPECT_EQ(findFragment(merged, 2), nullptr);
  EXPECT_EQ(findFragment(merged, 9), nullptr);
  EXPECT_EQ(findFragment(merged, 0), nullptr);
}

TEST(MergePieces, SameSumsWhateverTheSplit)
{
  // the totals of a fragment do not depend on how its atoms are split into pieces (to round-off)
  std::mt19937 random(3);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  std::vector<FragmentPiece> atoms;
  for (int k = 0; k < 200; k++) atoms.push_back(piece(1 + k % 4, u(random) * 1e-9, u(random)));
  const auto one = mergePieces(atoms);
  std::shuffle(atoms.begin(), atoms.end(), random);
  const auto other = mergePieces(atoms);
  ASSERT_EQ(one.size(), 4u);
  ASSERT_EQ(other.size(), 4u);
  for (int k = 0; k < 4; k++) {
    EXPECT_EQ(one[k].count, other[k].count);
    EXPECT_NEAR(one[k].mass, other[k].mass, 1e-14 * one[k].mass);
    EXPECT_NEAR(one[k].mz, other[k].mz, 1e-14 * std::abs(one[k].mz));
  }
}

// ------------------------------------------------------------------------ classification

TEST(ClassifyEjecta, BeyondTheSurfaces)
{
  EXPECT_EQ(classifyEjecta(1e-4, -500.0, plate), FRONT);    // above the front, even falling back
  EXPECT_EQ(classifyEjecta(-2e-3, 500.0, plate), REAR);     // below the rear, even moving up
}

TEST(ClassifyEjecta, InsideTheSlabByVelocity)
{
  EXPECT_EQ(classifyEjecta(-0.9e-3, 1.0, plate), FRONT);
  EXPECT_EQ(classifyEjecta(-0.1e-3, -1.0, plate), REAR);
  // on a surface counts as inside
  EXPECT_EQ(classifyEjecta(0.0, -1.0, plate), REAR);
  EXPECT_EQ(classifyEjecta(-1.0e-3, 1.0, plate), FRONT);
}

TEST(ClassifyEjecta, AtRestInsideTheSlabByTheNearerSurface)
{
  EXPECT_EQ(classifyEjecta(-0.4e-3, 0.0, plate), FRONT);
  EXPECT_EQ(classifyEjecta(-0.5e-3, 0.0, plate), FRONT);    // midplane: front
  EXPECT_EQ(classifyEjecta(-0.6e-3, 0.0, plate), REAR);
}

// Debris lodged in the hole of a perforated plate rattles at a fraction of a m/s: the
// axisymmetric v3_t1 run at 0.05 mm (plate atoms at z = -1.0 ... -0.05 mm) has a 0.046 mg ring at
// z_c = -0.22 mm whose v_c goes -0.03, +0.21, -0.17, +0.46 m/s between 17 and 25 us.
const PlateSurfaces lodged_plate{-1.0e-3, -0.05e-3};
const double lodged_z = -0.22e-3;

TEST(ClassifyEjecta, LodgedDebrisFlipsWithTheSignOfItsRattle)
{
  // without a slab speed (the default, and V = 0) its class follows the sign: four flips
  const std::vector<double> rattle = {-0.03, 0.21, -0.17, 0.46};
  const std::vector<FragmentClass> flips = {REAR, FRONT, REAR, FRONT};
  for (std::size_t k = 0; k < rattle.size(); k++) {
    EXPECT_EQ(classifyEjecta(lodged_z, rattle[k], lodged_plate), flips[k]) << rattle[k];
    EXPECT_EQ(classifyEjecta(lodged_z, rattle[k], lodged_plate, 0.0), flips[k]) << rattle[k];
  }
}

TEST(ClassifyEjecta, LodgedDebrisSlowerThanTheSlabSpeedByItsPosition)
{
  // V = 1 m/s: always front, the surface it is nearer to (mid-plane -0.525 mm)
  EXPECT_EQ(classifyEjecta(lodged_z, 0.21, lodged_plate, 1.0), FRONT);
  EXPECT_EQ(classifyEjecta(lodged_z, -0.17, lodged_plate, 1.0), FRONT);
  for (double v : {-0.03, 0.21, -0.17, 0.46})
    EXPECT_EQ(classifyEjecta(lodged_z, v, lodged_plate, 1.0), FRONT) << v;
  // the v5_t2 lump: 2 mm plate (-2.0 ... -0.05 mm, mid-plane -1.025 mm), z_c = -1.074 mm,
  // v_c = -0.01 m/s: rear, by position, whatever the sign of its rattle
  const PlateSurfaces thick{-2.0e-3, -0.05e-3};
  EXPECT_EQ(classifyEjecta(-1.074e-3, -0.01, thick, 1.0), REAR);
  EXPECT_EQ(classifyEjecta(-1.074e-3, 0.01, thick, 1.0), REAR);
  EXPECT_EQ(classifyEjecta(-1.074e-3, 0.01, thick), FRONT);
  // faster than V: by the sign as before (slow debris leaving through the slab, 5-19 m/s)
  EXPECT_EQ(classifyEjecta(lodged_z, -5.0, lodged_plate, 1.0), REAR);
  EXPECT_EQ(classifyEjecta(-0.9e-3, 19.0, lodged_plate, 1.0), FRONT);
  // outside the slab the speed does not matter
  EXPECT_EQ(classifyEjecta(1e-4, -0.1, lodged_plate, 1.0), FRONT);
  EXPECT_EQ(classifyEjecta(-2e-3, 0.1, lodged_plate, 1.0), REAR);
}

TEST(ClassifyEjecta, AtTheSlabSpeedByPositionJustAboveBySign)
{
  // |v_c| = V is slow: by position; the next double above V goes by its sign
  const double v = 1.0, above = std::nextafter(1.0, 2.0);
  EXPECT_EQ(classifyEjecta(-0.9e-3, v, plate, v), REAR);       // rear half, moving up at V
  EXPECT_EQ(classifyEjecta(-0.1e-3, -v, plate, v), FRONT);     // front half, moving down at V
  EXPECT_EQ(classifyEjecta(-0.9e-3, above, plate, v), FRONT);
  EXPECT_EQ(classifyEjecta(-0.1e-3, -above, plate, v), REAR);
  // the mid-plane is front, as at rest
  EXPECT_EQ(classifyEjecta(-0.5e-3, -v, plate, v), FRONT);
  EXPECT_EQ(classifyEjecta(std::nextafter(-0.5e-3, -1.0), v, plate, v), REAR);
}

// The v5_t2 lump of the axisymmetric model (0.05 mm, 2 mm plate: atoms at z = -2.0 ... -0.05 mm,
// mid-plane -1.025 mm): 57 failed rings at z_c = -1.074 mm moving at +7.7 to -2.6 m/s over the
// last 10 us of its 30 us; the slab speed 1 m/s still lets it change side. With the lodged speed
// 100 m/s it is lodged whatever the sign and size of its rattle, and neither front nor rear.
TEST(ClassifyEjecta, DebrisSlowerThanTheLodgedSpeedInsideTheSlabIsLodged)
{
  const PlateSurfaces thick{-2.0e-3, -0.05e-3};
  for (double v : {7.7, 2.1, 0.0, -0.01, -2.6, 99.0, -100.0})
    EXPECT_EQ(classifyEjecta(-1.074e-3, v, thick, 0.0, 100.0), LODGED) << v;
  for (double v : {7.7, -2.6}) EXPECT_NE(classifyEjecta(-1.074e-3, v, thick, 1.0), LODGED) << v;
  // the same lump on either side of the mid-plane, at the surfaces: lodged
  for (double z : {-1.0e-3, -1.025e-3, -1.1e-3, -2.0e-3, -0.05e-3})
    EXPECT_EQ(classifyEjecta(z, 3.0, thick, 0.0, 100.0), LODGED) << z;
  // leaving the slab faster than the lodged speed: by the sign of its velocity
  const double above = std::nextafter(100.0, 200.0);
  EXPECT_EQ(classifyEjecta(-1.074e-3, above, thick, 0.0, 100.0), FRONT);
  EXPECT_EQ(classifyEjecta(-1.074e-3, -above, thick, 0.0, 100.0), REAR);
  EXPECT_EQ(classifyEjecta(-0.1e-3, -450.0, thick, 0.0, 100.0), REAR);
  // outside the slab: by position whatever its speed (a scab creeping off the rear at 2 m/s)
  EXPECT_EQ(classifyEjecta(-2.1e-3, 2.0, thick, 0.0, 100.0), REAR);
  EXPECT_EQ(classifyEjecta(0.1e-3, -2.0, thick, 0.0, 100.0), FRONT);
  // lodged speed 0 (the default): no fragment is lodged, at rest or not
  for (double v : {0.0, -0.0, 1.0, -1.0})
    EXPECT_NE(classifyEjecta(-1.074e-3, v, thick, 0.0, 0.0), LODGED) << v;
}

TEST(ClassifyEjecta, ZeroSlabSpeedIsTheSignRule)
{
  // V = 0 (and the default) gives exactly the classes of the rule before the slab speed, at rest,
  // moving, +-0, NaN and on the surfaces
  auto sign_rule = [](double com, double v, const PlateSurfaces &p) {
    if (com > p.front) return FRONT;
    if (com < p.rear) return REAR;
    if (v > 0.0) return FRONT;
    if (v < 0.0) return REAR;
    return com >= 0.5 * (p.rear + p.front) ? FRONT : REAR;
  };
  const std::vector<double> coms = {1e-4, 0.0, -0.1e-3, -0.4e-3, -0.5e-3, -0.6e-3, -1.0e-3, -2e-3};
  const std::vector<double> speeds = {-500.0, -1.0, -1e-300, -0.0, 0.0, 1e-300, 1.0, 500.0,
                                      std::nan("")};
  for (double com : coms)
    for (double v : speeds) {
      EXPECT_EQ(classifyEjecta(com, v, plate, 0.0), sign_rule(com, v, plate)) << com << " " << v;
      EXPECT_EQ(classifyEjecta(com, v, plate), sign_rule(com, v, plate)) << com << " " << v;
    }
  EXPECT_EQ(classifyEjecta(-0.1e-3, -1e-300, plate, 0.0), REAR);
  EXPECT_EQ(classifyEjecta(-0.9e-3, 1e-300, plate, 0.0), FRONT);
  EXPECT_EQ(classifyEjecta(-0.9e-3, -0.0, plate, 0.0), REAR);      // at rest: rear half
}

TEST(TargetFragment, MostTargetMassNotMostMass)
{
  // fragment 1: big projectile chunk with a little plate; fragment 5: most of the plate
  std::vector<FragmentPiece> fragments = {piece(1, 10.0, 0, 0, 1.0), piece(5, 6.0, 0, 0, 6.0),
                                          piece(9, 2.0, 0, 0, 2.0)};
  EXPECT_EQ(targetFragment(fragments), 1);
}

TEST(TargetFragment, TieGoesToTheSmallerId)
{
  std::vector<FragmentPiece> fragments = {piece(2, 3.0, 0, 0, 3.0), piece(4, 3.0, 0, 0, 3.0)};
  EXPECT_EQ(targetFragment(fragments), 0);
}

TEST(TargetFragment, NoneWithoutTargetMass)
{
  std::vector<FragmentPiece> fragments = {piece(2, 3.0), piece(4, 3.0)};
  EXPECT_EQ(targetFragment(fragments), -1);
  EXPECT_EQ(targetFragment({}), -1);
}

TEST(EquivalentDiameter, SphereOfThatVolume)
{
  const double d = 1.0e-3;
  const double volume = 3.14159265358979323846 / 6.0 * d * d * d;
  EXPECT_NEAR(equivalentDiameter(volume), d, 1e-15);
  EXPECT_EQ(equivalentDiameter(0.0), 0.0);
}

TEST(ClassifyFragments, ConstructedImpact)
{
  // plate z in [-1 mm, 0]: target body (id 1), two front ejecta, one rear ejecta (spall), one
  // piece inside the plate moving down (rear), one at rest inside near the front (front)
  std::vector<FragmentPiece> fragments = {
      piece(1, 100.0, -0.5e-3, 0.0, 95.0),    // target body
      piece(7, 2.0, 1.0e-3, 300.0),           // front, from the projectile
      piece(12, 4.0, 0.5e-3, 100.0, 4.0),     // front, plate material
      piece(20, 3.0, -1.5e-3, -200.0, 3.0),   // rear spall
      piece(31, 0.5, -0.6e-3, -50.0, 0.5),    // inside, moving down: rear
      piece(40, 0.25, -0.2e-3, 0.0),          // inside, at rest, front half: front
  };
  const EjectaSummary s = classifyFragments(fragments, plate, 2);
  EXPECT_EQ(s.target, 0);
  const std::vector<FragmentClass> expected = {TARGET, FRONT, FRONT, REAR, REAR, FRONT};
  EXPECT_EQ(s.classes, expected);
  EXPECT_EQ(s.fragments, 6.0);
  EXPECT_EQ(s.front_count, 3.0);
  EXPECT_DOUBLE_EQ(s.front_mass, 6.25);
  EXPECT_EQ(s.rear_count, 2.0);
  EXPECT_DOUBLE_EQ(s.rear_mass, 3.5);
  EXPECT_DOUBLE_EQ(s.target_mass, 100.0);
  // bookkeeping: every fragment is target, front or rear
  double total = 0.0;
  for (const auto &f : fragments) total += f.mass;
  EXPECT_DOUBLE_EQ(s.target_mass + s.front_mass + s.rear_mass, total);
  EXPECT_DOUBLE_EQ(s.largest_mass, 4.0);
  EXPECT_DOUBLE_EQ(s.largest_diameter, equivalentDiameter(4.0 / 2700.0));
  EXPECT_DOUBLE_EQ(s.momentum, 2.0 * 300 + 4.0 * 100 - 3.0 * 200 - 0.5 * 50);
  EXPECT_DOUBLE_EQ(s.kinetic, 0.5 * (2.0 * 9e4 + 4.0 * 1e4 + 3.0 * 4e4 + 0.5 * 2500));
}

// The slab speed in the sums: the lodged ring rattling in the hole of v3_t1 stays front ejecta at
// V = 1 m/s (front + rear unchanged), while without it its mass goes to and fro.
TEST(ClassifyFragments, SlabSpeedKeepsLodgedDebrisInOneClass)
{
  const double ring = 0.046e-6;    // kg
  for (double v : {-0.03, 0.21, -0.17, 0.46}) {
    const std::vector<FragmentPiece> fragments = {piece(1, 1.0e-3, -0.5e-3, 0.0, 1.0e-3),
                                                  piece(5, ring, lodged_z, v, ring),
                                                  piece(9, 2.0e-6, -3.0e-3, -2000.0, 2.0e-6)};
    const EjectaSummary s = classifyFragments(fragments, lodged_plate, 2, SymmetryReading(), 1.0);
    EXPECT_EQ(s.classes[1], FRONT) << v;
    EXPECT_DOUBLE_EQ(s.front_mass, ring) << v;
    EXPECT_DOUBLE_EQ(s.rear_mass, 2.0e-6) << v;
    const EjectaSummary old = classifyFragments(fragments, lodged_plate, 2);
    EXPECT_EQ(old.classes[1], v > 0 ? FRONT : REAR) << v;
    EXPECT_DOUBLE_EQ(old.front_mass + old.rear_mass, s.front_mass + s.rear_mass) << v;
    // V = 0 is the default, class by class and sum by sum
    const EjectaSummary zero = classifyFragments(fragments, lodged_plate, 2, SymmetryReading(), 0.0);
    EXPECT_EQ(zero.classes, old.classes);
    EXPECT_EQ(zero.front_mass, old.front_mass);
    EXPECT_EQ(zero.rear_mass, old.rear_mass);
    EXPECT_EQ(zero.front_count, old.front_count);
  }
}

// Lodged debris in the sums: not front, not rear, not in the ejecta's momentum, energy or largest
// fragment; target + front + rear + lodged is the mass of all fragments.
TEST(ClassifyFragments, LodgedDebrisIsCountedApart)
{
  const PlateSurfaces thick{-2.0e-3, -0.05e-3};
  const double lump = 1.6e-6;    // kg, larger than any ejecta fragment
  for (double v : {7.7, -2.6}) {
    const std::vector<FragmentPiece> fragments = {
        piece(1, 1.0e-3, -1.0e-3, 0.0, 1.0e-3),     // target body
        piece(4, lump, -1.074e-3, v, lump),         // lodged lump
        piece(6, 0.2e-6, -1.5e-3, -300.0, 0.2e-6),  // inside, leaving to the rear at 300 m/s
        piece(8, 0.1e-6, -0.5e-3, 1.5, 0.1e-6),     // lodged, front half
        piece(9, 0.5e-6, 1.0e-3, 800.0, 0.5e-6),    // front ejecta
        piece(11, 0.3e-6, -3.0e-3, -2.0, 0.3e-6)};  // rear, out of the slab, slow
    const EjectaSummary s = classifyFragments(fragments, thick, 2, SymmetryReading(), 0.0, 100.0);
    const std::vector<FragmentClass> expected = {TARGET, LODGED, REAR, LODGED, FRONT, REAR};
    EXPECT_EQ(s.classes, expected) << v;
    EXPECT_EQ(s.lodged_count, 2.0);
    EXPECT_DOUBLE_EQ(s.lodged_mass, lump + 0.1e-6);
    EXPECT_DOUBLE_EQ(s.front_mass, 0.5e-6);
    EXPECT_DOUBLE_EQ(s.rear_mass, 0.5e-6);
    EXPECT_EQ(s.front_count, 1.0);
    EXPECT_EQ(s.rear_count, 2.0);
    EXPECT_EQ(s.fragments, 6.0);
    double total = 0.0;
    for (const auto &f : fragments) total += f.mass;
    EXPECT_DOUBLE_EQ(s.target_mass + s.front_mass + s.rear_mass + s.lodged_mass, total);
    EXPECT_DOUBLE_EQ(s.largest_mass, 0.5e-6);    // the lump is not an ejecta fragment
    EXPECT_DOUBLE_EQ(s.momentum, 0.2e-6 * -300.0 + 0.5e-6 * 800.0 + 0.3e-6 * -2.0);
    EXPECT_DOUBLE_EQ(s.kinetic, 0.5 * (0.2e-6 * 9e4 + 0.5e-6 * 6.4e5 + 0.3e-6 * 4.0));
  }
  // without the lodged speed every fragment is front or rear, none lodged
  const std::vector<FragmentPiece> two = {piece(1, 1.0e-3, -1.0e-3, 0.0, 1.0e-3),
                                          piece(4, lump, -1.074e-3, 7.7, lump)};
  const EjectaSummary none = classifyFragments(two, thick, 2);
  EXPECT_EQ(none.lodged_count, 0.0);
  EXPECT_EQ(none.lodged_mass, 0.0);
  EXPECT_DOUBLE_EQ(none.front_mass, lump);
}

TEST(ClassifyFragments, LargestEjectaTieGoesToTheSmallerId)
{
  std::vector<FragmentPiece> fragments = {piece(1, 10.0, -0.5e-3, 0.0, 10.0), piece(3, 2.0, 1e-3),
                                          piece(5, 2.0, -2e-3)};
  fragments[2].volume = 1.0;    // would give a different diameter
  const EjectaSummary s = classifyFragments(fragments, plate, 2);
  EXPECT_DOUBLE_EQ(s.largest_mass, 2.0);
  EXPECT_DOUBLE_EQ(s.largest_diameter, equivalentDiameter(2.0 / 2700.0));
}

TEST(ClassifyFragments, AlongAnotherAxis)
{
  FragmentPiece f = piece(4, 1.0);
  f.mz = 5.0;    // com 5 along the axis
  f.p[0] = -3.0;
  f.p[2] = 7.0;
  std::vector<FragmentPiece> fragments = {piece(1, 10.0, 0.0, 0.0, 10.0), f};
  const EjectaSummary s = classifyFragments(fragments, PlateSurfaces{-1.0, 1.0}, 0);
  EXPECT_EQ(s.classes[1], FRONT);
  EXPECT_DOUBLE_EQ(s.momentum, -3.0);
}

TEST(ClassifyFragments, WithoutTargetEverythingIsEjecta)
{
  std::vector<FragmentPiece> fragments = {piece(1, 1.0, 1e-3), piece(2, 1.0, -2e-3)};
  const EjectaSummary s = classifyFragments(fragments, plate, 2);
  EXPECT_EQ(s.target, -1);
  EXPECT_EQ(s.target_mass, 0.0);
  EXPECT_EQ(s.front_count, 1.0);
  EXPECT_EQ(s.rear_count, 1.0);
}

// A quarter model read as the full model: the same answers as the full model's own fragments,
// built here by replicating each fragment with its images (a fragment touching plane x is one
// fragment with its x image, of twice the mass; one touching no plane has 4 separate copies).
TEST(ClassifyFragments, QuarterModelReadsAsTheFullModel)
{
  std::vector<FragmentPiece> quarter = {
      piece(1, 100.0, -0.5e-3, 0.0, 95.0),    // target body, on both planes
      piece(7, 2.0, 1.0e-3, 300.0),           // front jet on the axis: both planes
      piece(12, 4.0, 0.5e-3, 100.0, 4.0),     // front, touching plane x only
      piece(20, 3.0, -1.5e-3, -200.0, 3.0),   // rear, touching plane y only
      piece(31, 1.5, -2.0e-3, -50.0, 1.5),    // rear, off both planes
  };
  quarter[0].touched = quarter[1].touched = 3u;
  quarter[2].touched = 1u;
  quarter[3].touched = 2u;
  std::vector<FragmentPiece> full;
  for (const auto &f : quarter) {
    const int k = ((f.touched & 1u) ? 1 : 0) + ((f.touched & 2u) ? 1 : 0);
    const double factor = k == 2 ? 4.0 : (k == 1 ? 2.0 : 1.0);
    const int copies = k == 2 ? 1 : (k == 1 ? 2 : 4);
    for (int c = 0; c < copies; c++) {
      FragmentPiece g = f;
      g.id = 10 * f.id + c;
      g.count *= factor;
      g.mass *= factor;
      g.target_mass *= factor;
      g.volume *= factor;
      g.mz *= factor;
      for (double &p : g.p) p *= factor;
      g.kinetic *= factor;
      g.touched = 0;
      full.push_back(g);
    }
  }
  const EjectaSummary expected = classifyFragments(full, plate, 2);
  SymmetryReading reading;
  reading.planes = 2;
  reading.full = true;
  const EjectaSummary s = classifyFragments(quarter, plate, 2, reading);
  EXPECT_EQ(s.fragments, expected.fragments);    // 1 + 1 + 2 + 2 + 4
  EXPECT_EQ(s.fragments, 10.0);
  EXPECT_EQ(s.front_count, expected.front_count);
  EXPECT_EQ(s.rear_count, expected.rear_count);
  EXPECT_DOUBLE_EQ(s.front_mass, expected.front_mass);
  EXPECT_DOUBLE_EQ(s.rear_mass, expected.rear_mass);
  EXPECT_DOUBLE_EQ(s.target_mass, expected.target_mass);
  EXPECT_DOUBLE_EQ(s.largest_mass, expected.largest_mass);    // the x-plane fragment: 8
  EXPECT_DOUBLE_EQ(s.largest_mass, 8.0);
  EXPECT_DOUBLE_EQ(s.largest_diameter, expected.largest_diameter);
  EXPECT_DOUBLE_EQ(s.momentum, expected.momentum);
  EXPECT_DOUBLE_EQ(s.kinetic, expected.kinetic);
  // exactly 4 times the model's sums: the bookkeeping stays exact
  const EjectaSummary model = classifyFragments(quarter, plate, 2);
  EXPECT_EQ(s.front_mass, 4.0 * model.front_mass);
  EXPECT_EQ(s.rear_mass, 4.0 * model.rear_mass);
  EXPECT_EQ(s.target_mass, 4.0 * model.target_mass);
  EXPECT_EQ(model.fragments, 5.0);
  EXPECT_EQ(model.largest_mass, 4.0);
}

TEST(FragmentPiece, TouchedPlanesAreMergedAndPacked)
{
  FragmentPiece a = piece(3, 1.0), b = piece(3, 2.0);
  a.touched = 1u;
  b.touched = 2u;
  const auto merged = mergePieces({a, b});
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_EQ(merged[0].touched, 3u);
  std::vector<double> buf(FragmentPiece::NDOUBLE);
  merged[0].pack(buf.data());
  EXPECT_EQ(FragmentPiece::unpack(buf.data()).touched, 3u);
}

// SPDX-License-Identifier: GPL-2.0-only
// A spatial order of particles along a Morton (Z-order) curve: the particles close in space get
// close indices in all three directions, so that the neighbours of consecutive particles share
// cache lines. LAMMPS' own atom sorting orders its bins with x varying fastest: the neighbours of
// a particle in a thin plate then lie a whole x-y layer of particles away in memory.
//   G.M. Morton, "A computer oriented geodetic data base and a new technique in file sequencing",
//   IBM report (1966); in SPH e.g. M.S. Warren & J.K. Salmon, Supercomputing '93 (hashed oct-tree).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace SPHImpact {
namespace SpatialOrder {

// the 21 low bits of v, each moved to bit 3k (the others zero)
inline std::uint64_t spreadBits(std::uint64_t v)
{
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

// the Morton key of cell (ix, iy, iz), each < 2^21: the bits interleaved, x lowest
inline std::uint64_t mortonKey(std::uint32_t ix, std::uint32_t iy, std::uint32_t iz)
{
  return spreadBits(ix) | spreadBits(iy) << 1 | spreadBits(iz) << 2;
}

static constexpr std::uint32_t MAX_CELL = (1u << 21) - 1;

// the cell index of coordinate x on a grid of cells of size `cell` starting at lo, clamped to
// [0, MAX_CELL]
inline std::uint32_t cellIndex(double x, double lo, double inv_cell)
{
  const double c = std::floor((x - lo) * inv_cell);
  if (!(c > 0.0)) return 0;    // also NaN
  return c >= MAX_CELL ? MAX_CELL : static_cast<std::uint32_t>(c);
}

// The Morton order of n points x[i] (dimension 2: z ignored) on cells of size `cell`:
// order[k] = the index of the point that comes k-th. Points in one cell keep their order (the
// sort is stable), so sorting a sorted set changes nothing. keys is scratch (no allocation once
// it has room).
template <class Points>
void mortonOrder(const Points &x, int n, int dimension, double cell,
                 std::vector<std::pair<std::uint64_t, int>> &keys, std::vector<int> &order)
{
  order.resize(n);
  keys.resize(n);
  if (n == 0) return;
  double lo[3] = {x[0][0], x[0][1], x[0][2]};
  for (int i = 1; i < n; i++)
    for (int a = 0; a < 3; a++) lo[a] = std::min(lo[a], static_cast<double>(x[i][a]));
  const double inv_cell = 1.0 / cell;
  for (int i = 0; i < n; i++) {
    const std::uint32_t iz = dimension == 2 ? 0u : cellIndex(x[i][2], lo[2], inv_cell);
    keys[i] = {mortonKey(cellIndex(x[i][0], lo[0], inv_cell), cellIndex(x[i][1], lo[1], inv_cell), iz),
               i};
  }
  // (key, index) pairs are distinct, so an unstable sort of them is stable in the key
  std::sort(keys.begin(), keys.end());
  for (int k = 0; k < n; k++) order[k] = keys[k].second;
}

}    // namespace SpatialOrder
}    // namespace SPHImpact

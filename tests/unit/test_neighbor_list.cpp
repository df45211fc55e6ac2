// Cell sort + Verlet list against a brute-force O(n^2) search, and the
// transfer of contact histories across a rebuild in which particles are
// reordered, moved a little and some removed.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "grist/neighbor/cell_grid.hpp"
#include "grist/neighbor/neighbor_list.hpp"

using namespace grist;

namespace {

constexpr std::uint32_t kGone = std::numeric_limits<std::uint32_t>::max();
constexpr double kRMin = 0.5e-3, kRMax = 1.5e-3;  // polydisperse, size ratio 3
constexpr double kSkin = 0.2e-3;
constexpr double kBox = 0.02;  // m: ~1000 particles give a few thousand candidate pairs

// Particles in cell order, as the simulation keeps them.
struct Packing {
  std::vector<Vec3> pos;
  std::vector<double> radius;
  std::vector<std::uint32_t> id;    // identity across rebuilds
  std::vector<std::uint32_t> cell;  // cell of each particle
  std::vector<std::uint32_t> cellStart;
};

CellGrid makeGrid() {
  // As Simulation does: cells one largest interaction range wide (2 r_max + skin).
  return CellGrid({0, 0, 0}, {kBox, kBox, kBox}, 2 * kRMax + kSkin);
}

// Sort unsorted particles by cell; `order` (new -> unsorted) is returned too.
Packing sortedPacking(const CellGrid& grid, const std::vector<Vec3>& pos, const std::vector<double>& rad,
                      const std::vector<std::uint32_t>& id, std::vector<std::uint32_t>& order) {
  std::vector<std::uint32_t> cells(pos.size());
  for (std::size_t k = 0; k < pos.size(); ++k) cells[k] = grid.cellOf(pos[k]);
  Packing p;
  grid.sortByCell(cells, order, p.cellStart);
  for (std::uint32_t o : order) {
    p.pos.push_back(pos[o]);
    p.radius.push_back(rad[o]);
    p.id.push_back(id[o]);
    p.cell.push_back(cells[o]);
  }
  return p;
}

// Uniform positions in the box, a few up to half a cell outside it (the grid
// clamps those into border cells).
void randomParticles(std::mt19937_64& rng, std::size_t n, std::vector<Vec3>& pos, std::vector<double>& rad) {
  std::uniform_real_distribution<double> u(0, kBox), r(kRMin, kRMax), out(-1.5e-3, kBox + 1.5e-3);
  for (std::size_t k = 0; k < n; ++k) {
    pos.push_back(k % 50 == 0 ? Vec3{out(rng), out(rng), out(rng)} : Vec3{u(rng), u(rng), u(rng)});
    rad.push_back(r(rng));
  }
}

std::set<std::pair<std::uint32_t, std::uint32_t>> bruteForcePairs(const Packing& p) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> s;
  for (std::uint32_t i = 0; i < p.pos.size(); ++i)
    for (std::uint32_t j = i + 1; j < p.pos.size(); ++j) {
      const double cut = p.radius[i] + p.radius[j] + kSkin;
      if (norm2(p.pos[i] - p.pos[j]) < cut * cut) s.insert({i, j});
    }
  return s;
}

NeighborList build(const CellGrid& grid, const Packing& p, bool keepsExtra = false) {
  NeighborList list;
  list.keepsExtra = keepsExtra;
  buildNeighborList(grid, p.cellStart, p.cell, p.pos, p.radius, kSkin, list);
  return list;
}

bool same(const ContactHistory& a, const ContactHistory& b) {
  return a.shear == b.shear && a.roll == b.roll && a.maxOverlap == b.maxOverlap && a.sliding == b.sliding;
}

}  // namespace

TEST(CellGrid, SortByCellIsAStableCountingSort) {
  std::mt19937_64 rng(11);
  std::vector<Vec3> pos;
  std::vector<double> rad;
  randomParticles(rng, 800, pos, rad);
  std::vector<std::uint32_t> id(pos.size());
  std::iota(id.begin(), id.end(), 0u);
  const CellGrid grid = makeGrid();
  ASSERT_GT(grid.cellCount(), 27u);  // enough cells for the stencil to matter
  for (int a = 0; a < 3; ++a) EXPECT_GE(grid.cellSize(a), 2 * kRMax + kSkin);
  std::vector<std::uint32_t> order;
  const Packing p = sortedPacking(grid, pos, rad, id, order);
  std::vector<std::uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::uint32_t k = 0; k < sorted.size(); ++k) ASSERT_EQ(sorted[k], k);  // a permutation
  ASSERT_EQ(p.cellStart.size(), grid.cellCount() + 1);
  EXPECT_EQ(p.cellStart.front(), 0u);
  EXPECT_EQ(p.cellStart.back(), pos.size());
  for (std::uint32_t c = 0; c < grid.cellCount(); ++c)
    for (std::uint32_t k = p.cellStart[c]; k < p.cellStart[c + 1]; ++k) {
      EXPECT_EQ(p.cell[k], c);
      if (k > p.cellStart[c]) {
        EXPECT_LT(order[k - 1], order[k]);  // stable within a cell
      }
    }
}

TEST(NeighborList, MatchesBruteForceWithSortedRowsAndReverseIndex) {
  std::mt19937_64 rng(2024);
  std::vector<Vec3> pos;
  std::vector<double> rad;
  randomParticles(rng, 1000, pos, rad);
  std::vector<std::uint32_t> id(pos.size()), order;
  std::iota(id.begin(), id.end(), 0u);
  const CellGrid grid = makeGrid();
  const Packing p = sortedPacking(grid, pos, rad, id, order);
  const std::uint32_t n = static_cast<std::uint32_t>(p.pos.size());

  omp_set_num_threads(1);
  const NeighborList list = build(grid, p);
  const auto expected = bruteForcePairs(p);
  ASSERT_GT(expected.size(), 1000u);  // a non-trivial test

  ASSERT_EQ(list.start.size(), n + 1);
  EXPECT_EQ(list.start[0], 0u);
  ASSERT_EQ(list.start[n], list.pairs());
  std::set<std::pair<std::uint32_t, std::uint32_t>> got;
  for (std::uint32_t i = 0; i < n; ++i) {
    ASSERT_LE(list.start[i], list.start[i + 1]);
    for (std::uint32_t q = list.start[i]; q < list.start[i + 1]; ++q) {
      EXPECT_GT(list.partner[q], i);
      if (q > list.start[i]) {
        EXPECT_LT(list.partner[q - 1], list.partner[q]) << "row " << i << " not sorted";
      }
      got.insert({i, list.partner[q]});
    }
  }
  EXPECT_EQ(got.size(), list.pairs());  // no duplicates
  EXPECT_TRUE(got == expected) << "list has " << got.size() << " pairs, brute force " << expected.size();

  // Reverse index: for each j, the pairs (i, j) in increasing pair order, each pair once.
  ASSERT_EQ(list.reverseStart.size(), n + 1);
  ASSERT_EQ(list.reversePair.size(), list.pairs());
  EXPECT_EQ(list.reverseStart[0], 0u);
  EXPECT_EQ(list.reverseStart[n], list.pairs());
  std::vector<int> seen(list.pairs(), 0);
  for (std::uint32_t j = 0; j < n; ++j)
    for (std::uint32_t k = list.reverseStart[j]; k < list.reverseStart[j + 1]; ++k) {
      const std::uint32_t q = list.reversePair[k];
      ASSERT_LT(q, list.pairs());
      EXPECT_EQ(list.partner[q], j);
      if (k > list.reverseStart[j]) {
        EXPECT_LT(list.reversePair[k - 1], q);
      }
      ++seen[q];
    }
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int c) { return c == 1; }));

  ASSERT_EQ(list.history.size(), list.pairs());
  EXPECT_TRUE(std::all_of(list.history.begin(), list.history.end(), [](const PairHistory& h) { return h.empty(); }));
  EXPECT_TRUE(list.historyExtra.empty());  // no model of this list owns the rolling spring

  // The list does not depend on the thread count.
  omp_set_num_threads(4);
  const NeighborList list4 = build(grid, p);
  omp_set_num_threads(1);
  EXPECT_EQ(list4.start, list.start);
  EXPECT_EQ(list4.partner, list.partner);
  EXPECT_EQ(list4.reverseStart, list.reverseStart);
  EXPECT_EQ(list4.reversePair, list.reversePair);
}

// keepsExtra: the list stores the rolling spring and the loading history
// too; without, only the tangential spring and the flags (and refuses the rest).
static void checkHistorySurvivesReorderRemovalAndSmallMoves(bool keepsExtra) {
  std::mt19937_64 rng(77);
  std::vector<Vec3> pos;
  std::vector<double> rad;
  randomParticles(rng, 1000, pos, rad);
  std::vector<std::uint32_t> id(pos.size()), order;
  std::iota(id.begin(), id.end(), 0u);
  const CellGrid grid = makeGrid();
  const Packing p1 = sortedPacking(grid, pos, rad, id, order);
  const std::uint32_t n = static_cast<std::uint32_t>(p1.pos.size());
  NeighborList list1 = build(grid, p1, keepsExtra);

  // Distinct histories on about two thirds of the pairs (the rest stay empty),
  // remembered by particle identity in the orientation they were written.
  std::map<std::pair<std::uint32_t, std::uint32_t>, ContactHistory> written;
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t q = list1.start[i]; q < list1.start[i + 1]; ++q) {
      if (q % 3 == 2) continue;
      const double v = 1.0 + q;
      ContactHistory h{{v, -2 * v, 0.5 * v}, {3 * v, v * v, -v}, 1e-6 * v, q % 2 ? 1u : 0u};
      if (!keepsExtra) {
        ASSERT_FALSE(list1.setHistory(q, h));  // a rolling spring this list has no room for
        h.roll = Vec3{};
        h.maxOverlap = 0;
      }
      ASSERT_TRUE(list1.setHistory(q, h));
      written[{p1.id[i], p1.id[list1.partner[q]]}] = h;
    }
  SavedHistory saved;
  collectHistory(list1, saved);
  EXPECT_EQ(saved.records.size(), written.size());

  // Shuffle, drop 10 %, move each survivor by up to 0.05 mm (some cross cell
  // boundaries), then sort by cell again and rebuild.
  std::vector<std::uint32_t> keep(n);
  std::iota(keep.begin(), keep.end(), 0u);
  std::shuffle(keep.begin(), keep.end(), rng);
  keep.resize(n * 9 / 10);
  std::uniform_real_distribution<double> jig(-0.05e-3, 0.05e-3);
  std::vector<Vec3> pos2;
  std::vector<double> rad2;
  std::vector<std::uint32_t> id2;
  for (std::uint32_t k : keep) {
    pos2.push_back(p1.pos[k] + Vec3{jig(rng), jig(rng), jig(rng)});
    rad2.push_back(p1.radius[k]);
    id2.push_back(p1.id[k]);
  }
  std::vector<std::uint32_t> order2;
  const Packing p2 = sortedPacking(grid, pos2, rad2, id2, order2);
  std::vector<std::uint32_t> oldToNew(n, kGone);
  for (std::uint32_t m = 0; m < order2.size(); ++m) oldToNew[keep[order2[m]]] = m;

  NeighborList list2 = build(grid, p2, keepsExtra);
  restoreHistory(saved, oldToNew, list2);

  int kept = 0, swapped = 0, fresh = 0;
  for (std::uint32_t i = 0; i < p2.pos.size(); ++i)
    for (std::uint32_t q = list2.start[i]; q < list2.start[i + 1]; ++q) {
      const std::uint32_t a = p2.id[i], b = p2.id[list2.partner[q]];
      const ContactHistory h = list2.historyAt(q);
      if (auto it = written.find({a, b}); it != written.end()) {
        EXPECT_TRUE(same(h, it->second)) << "pair " << a << "-" << b << " lost its history";
        ++kept;
      } else if (auto jt = written.find({b, a}); jt != written.end()) {
        EXPECT_TRUE(same(h, jt->second.mirrored())) << "pair " << a << "-" << b << " not mirrored";
        ++swapped;
      } else {
        EXPECT_TRUE(h.empty()) << "pair " << a << "-" << b << " got a history it never had";
        ++fresh;
      }
    }
  // Both orientations and new pairs must actually occur for the test to mean anything.
  EXPECT_GT(kept, 100);
  EXPECT_GT(swapped, 100);
  EXPECT_GT(fresh, 100);
}

TEST(NeighborList, HistorySurvivesReorderRemovalAndSmallMoves) { checkHistorySurvivesReorderRemovalAndSmallMoves(true); }

TEST(NeighborList, ShearOnlyHistorySurvivesReorderRemovalAndSmallMoves) {
  checkHistorySurvivesReorderRemovalAndSmallMoves(false);
}

#include "grist/core/parallel.hpp"
#include "grist/neighbor/neighbor_list.hpp"

#include <algorithm>
#include <limits>

#include <omp.h>

namespace grist {

namespace {
// Room for a quarter more pairs than this build needs: the pair count
// creeps up as a bed compacts, and sizing the per-pair arrays exactly made
// almost every rebuild allocate them afresh (and page-fault them in).
template <class T>
void reserveWithRoom(std::vector<T>& v, std::size_t n) {
  if (v.capacity() < n) v.reserve(n + n / 4);
}

// Forward half stencil: the own cell (partners j > i) and the 13 neighbours
// with a larger linear cell index, visited in increasing index order so each
// partner list comes out sorted by j.
template <class Visit>
void forEachForwardCell(const CellGrid& g, std::uint32_t c, Visit&& visit) {
  int cx, cy, cz;
  g.coords(c, cx, cy, cz);
  visit(c, true);
  if (cx + 1 < g.nx()) visit(g.index(cx + 1, cy, cz), false);
  if (cy + 1 < g.ny())
    for (int dx = -1; dx <= 1; ++dx) {
      const int x = cx + dx;
      if (x >= 0 && x < g.nx()) visit(g.index(x, cy + 1, cz), false);
    }
  if (cz + 1 < g.nz())
    for (int dy = -1; dy <= 1; ++dy) {
      const int y = cy + dy;
      if (y < 0 || y >= g.ny()) continue;
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = cx + dx;
        if (x >= 0 && x < g.nx()) visit(g.index(x, y, cz + 1), false);
      }
    }
}

// Reverse index (in increasing pair order for each j) and the per-pair
// arrays, for the partners in `list`.
void finishList(NeighborList& list, std::uint32_t n) {
  const std::size_t np = list.partner.size();
  // Reverse index, in increasing pair order for each j.
  list.reverseStart.assign(n + 1, 0);
  for (std::uint32_t j : list.partner) ++list.reverseStart[j + 1];
  for (std::uint32_t i = 0; i < n; ++i) list.reverseStart[i + 1] += list.reverseStart[i];
  list.reversePair.resize(np);
  std::vector<std::uint32_t>& fill = list.scratch.fill;
  fill.assign(list.reverseStart.begin(), list.reverseStart.end() - 1);
  list.reverseSlot.resize(np);
  for (std::uint32_t p = 0; p < np; ++p) {
    const std::uint32_t k = fill[list.partner[p]]++;
    list.reversePair[k] = p;
    list.reverseSlot[p] = k;
  }

  list.history.assign(np, PairHistory{});
  if (list.keepsExtra) list.historyExtra.assign(np, PairHistoryExtra{});
  else list.historyExtra.clear();
  list.firstSum.resize(n);
  list.onSecond.resize(np);
  list.mayHold.assign(np, 1);  // the slots hold the old layout's forces
}
}  // namespace

void buildNeighborList(const CellGrid& grid, const std::vector<std::uint32_t>& cellStart,
                       const std::vector<std::uint32_t>& cellOfParticle, const std::vector<Vec3>& pos,
                       const std::vector<double>& radius, double skin, NeighborList& list,
                       const std::uint32_t* body) {
  const std::uint32_t n = static_cast<std::uint32_t>(pos.size());
  std::vector<std::uint32_t>& count = list.scratch.count;
  count.assign(n + 1, 0);

  auto scan = [&](std::uint32_t i, auto&& emit) {
    const Vec3 xi = pos[i];
    const double ri = radius[i] + skin;
    forEachForwardCell(grid, cellOfParticle[i], [&](std::uint32_t c, bool own) {
      std::uint32_t b = own ? i + 1 : cellStart[c];
      const std::uint32_t e = cellStart[c + 1];
      for (std::uint32_t j = b; j < e; ++j) {
        const double cut = ri + radius[j];
        if (norm2(xi - pos[j]) < cut * cut && (!body || body[i] != body[j])) emit(j);
      }
    });
  };

  // One pass: each thread scans a contiguous block of particles into its own
  // buffer; blocks are concatenated in particle order, so the list is the
  // same for any thread count.
  list.start.assign(n + 1, 0);
  std::vector<std::vector<std::uint32_t>>& chunks = list.scratch.chunks;
#pragma omp parallel if (worthThreads(n))
  {
#pragma omp single
    chunks.resize(static_cast<std::size_t>(omp_get_num_threads()));
    std::vector<std::uint32_t>& mine = chunks[static_cast<std::size_t>(omp_get_thread_num())];
    mine.clear();
    mine.reserve(static_cast<std::size_t>(8) * n / chunks.size() + 16);
#pragma omp for schedule(static)
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::size_t before = mine.size();
      scan(i, [&](std::uint32_t j) { mine.push_back(j); });
      count[i + 1] = static_cast<std::uint32_t>(mine.size() - before);
    }
  }
  for (std::uint32_t i = 0; i < n; ++i) list.start[i + 1] = list.start[i] + count[i + 1];
  const std::size_t np = list.start[n];
  list.partner.clear();
  reserveWithRoom(list.partner, np);
  reserveWithRoom(list.reversePair, np);
  reserveWithRoom(list.reverseSlot, np);
  reserveWithRoom(list.history, np);
  if (list.keepsExtra) reserveWithRoom(list.historyExtra, np);
  reserveWithRoom(list.onSecond, np);
  reserveWithRoom(list.mayHold, np);
  // chunks holds exactly this build's threads (resized in the region).
  for (const auto& c : chunks) list.partner.insert(list.partner.end(), c.begin(), c.end());
  finishList(list, n);
}

void dropPairs(NeighborList& list, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs) {
  if (pairs.empty()) return;
  const std::uint32_t n = static_cast<std::uint32_t>(list.start.size() - 1);
  std::vector<std::uint8_t> drop(list.partner.size(), 0);
  for (const auto& [i, j] : pairs) {
    // Partners of i are sorted by j.
    const auto b = list.partner.begin() + list.start[i], e = list.partner.begin() + list.start[i + 1];
    const auto it = std::lower_bound(b, e, j);
    if (it != e && *it == j) drop[static_cast<std::size_t>(it - list.partner.begin())] = 1;
  }
  std::uint32_t out = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t b = list.start[i], e = list.start[i + 1];
    list.start[i] = out;
    for (std::uint32_t p = b; p < e; ++p)
      if (!drop[p]) list.partner[out++] = list.partner[p];
  }
  list.start[n] = out;
  list.partner.resize(out);
  finishList(list, n);
}


void collectHistory(NeighborList& list, SavedHistory& out) {
  out.records.clear();
  out.keepsExtra = list.keepsExtra;
  const std::uint32_t n = list.start.empty() ? 0 : static_cast<std::uint32_t>(list.start.size() - 1);
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t p = list.start[i]; p < list.start[i + 1]; ++p)
      if (!list.historyEmpty(p)) out.records.push_back({i, list.partner[p], p});
  // Moved, not copied: the list's next build refills the arrays it gets back.
  std::swap(out.history, list.history);
  std::swap(out.historyExtra, list.historyExtra);
}

void restoreHistory(const SavedHistory& saved, const std::vector<std::uint32_t>& oldToNew, NeighborList& list) {
  constexpr std::uint32_t kGone = std::numeric_limits<std::uint32_t>::max();
  const std::uint32_t n = static_cast<std::uint32_t>(list.start.size() - 1);
  // Re-key each record by (min, max) of the new indices; the history is
  // defined from the first member's side, so a swap mirrors it.
  auto& rekeyed = list.scratch.rekeyed;
  rekeyed.clear();
  rekeyed.reserve(saved.records.size());
  for (const HistoryRecord& r : saved.records) {
    const std::uint32_t a = oldToNew[r.i], b = oldToNew[r.j];
    if (a == kGone || b == kGone) continue;
    if (a < b) rekeyed.push_back({a, b, r.pair, 0});
    else rekeyed.push_back({b, a, r.pair, 1});
  }
  // Bucket by first index (counting sort), then match against each sorted partner list.
  std::vector<std::uint32_t>& bstart = list.scratch.bucketStart;
  bstart.assign(n + 1, 0);
  for (const auto& r : rekeyed) ++bstart[r.i + 1];
  for (std::uint32_t i = 0; i < n; ++i) bstart[i + 1] += bstart[i];
  std::vector<std::uint32_t>& fill = list.scratch.fill;
  fill.assign(bstart.begin(), bstart.end() - 1);
  std::vector<std::uint32_t>& bucket = list.scratch.bucket;
  bucket.resize(rekeyed.size());
  for (std::uint32_t k = 0; k < rekeyed.size(); ++k) bucket[fill[rekeyed[k].i]++] = k;
#pragma omp parallel for schedule(static) if (worthThreads(n))
  for (std::uint32_t i = 0; i < n; ++i) {
    for (std::uint32_t k = bstart[i]; k < bstart[i + 1]; ++k) {
      const NeighborList::Scratch::Rekeyed& r = rekeyed[bucket[k]];
      const auto first = list.partner.begin() + list.start[i];
      const auto last = list.partner.begin() + list.start[i + 1];
      const auto it = std::lower_bound(first, last, r.j);
      // A contact no longer in the candidate list has separated by more than
      // the skin: its history ends, as it would at separation.
      if (it == last || *it != r.j) continue;
      const std::size_t q = static_cast<std::size_t>(it - list.partner.begin());
      PairHistory c = saved.history[r.pair];
      if (r.mirrored) c.shear = -c.shear;
      list.history[q] = c;
      if (list.keepsExtra && saved.keepsExtra) {
        PairHistoryExtra e = saved.historyExtra[r.pair];
        if (r.mirrored) e.roll = -e.roll;
        list.historyExtra[q] = e;
      }
    }
  }
}

}  // namespace grist

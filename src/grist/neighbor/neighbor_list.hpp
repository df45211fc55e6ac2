// Verlet neighbour list: for each particle i the partners j > i within
// r_i + r_j + skin, in CSR form, sorted by j. Each candidate pair owns a
// slot for its contact history and for the force it produced this step, so
// threads never write to shared particle data; a reverse index lets each
// particle gather the pairs in which it is the second member, in a fixed
// order (results do not depend on the thread count).
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "grist/contact/contact_history.hpp"
#include "grist/core/vec3.hpp"
#include "grist/neighbor/cell_grid.hpp"

namespace grist {

/// Force and torque one pair puts on one of its members this step.
struct ForceTorque {
  Vec3 force, torque;
};

/// A contact's history detached from the list, keyed by particle indices.
struct HistoryRecord {
  std::uint32_t i, j;
  ContactHistory h;
};

struct NeighborList {
  std::vector<std::uint32_t> start;    ///< n+1 offsets
  std::vector<std::uint32_t> partner;  ///< j of each pair
  std::vector<std::uint32_t> reverseStart, reversePair;  ///< pairs in which a particle is j
  std::vector<std::uint32_t> reverseSlot;  ///< position of pair p in the reverse order
  std::vector<ContactHistory> history;
  /// What i's own pairs put on it, summed in pair order (one per particle),
  /// and what pair p puts on j (reverse order, slot reverseSlot[p]), so j
  /// gathers contiguous memory, no indirection.
  std::vector<ForceTorque> firstSum, onSecond;

  /// Work arrays of the build and the history transfer, kept between
  /// rebuilds: allocated afresh, they went back to the OS and page-faulted in
  /// again at every rebuild (docs/performance.md). Not part of the state.
  struct Scratch {
    std::vector<std::uint32_t> count, fill, bucketStart;
    std::vector<std::vector<std::uint32_t>> chunks;
    std::vector<HistoryRecord> rekeyed;
    std::vector<const HistoryRecord*> bucket;
  } scratch;

  std::size_t pairs() const { return partner.size(); }
};

/// Build the list for particles already sorted by cell (cellStart from CellGrid::sortByCell).
/// With `body` (one index per particle), spheres of the same rigid body are never paired.
void buildNeighborList(const CellGrid& grid, const std::vector<std::uint32_t>& cellStart,
                       const std::vector<std::uint32_t>& cellOfParticle, const std::vector<Vec3>& pos,
                       const std::vector<double>& radius, double skin, NeighborList& list,
                       const std::uint32_t* body = nullptr);

/// Remove the pairs (i < j, current indices) from a freshly built list
/// (before its histories are restored): bonded spheres, held by their bond
/// instead of the contact law. Pairs not in the list are ignored.
void dropPairs(NeighborList& list, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs);

/// Non-empty histories of `list`, keyed by the current indices, into `out`
/// (cleared first; its capacity is reused).
void collectHistory(const NeighborList& list, std::vector<HistoryRecord>& out);
inline std::vector<HistoryRecord> collectHistory(const NeighborList& list) {
  std::vector<HistoryRecord> out;
  collectHistory(list, out);
  return out;
}

/// Put saved histories back into a freshly built list. `oldToNew` maps the
/// indices of the records to the new ones (UINT32_MAX: particle removed).
void restoreHistory(const std::vector<HistoryRecord>& saved, const std::vector<std::uint32_t>& oldToNew,
                    NeighborList& list);

}  // namespace grist

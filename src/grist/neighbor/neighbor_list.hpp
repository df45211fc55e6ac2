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
#include "grist/core/inline.hpp"
#include "grist/core/vec3.hpp"
#include "grist/neighbor/cell_grid.hpp"

namespace grist {

/// Force and torque one pair puts on one of its members this step.
struct ForceTorque {
  Vec3 force, torque;
};

/// The part of a pair's contact history that every run keeps, 32 bytes: the
/// tangential spring and the two flags. The rolling spring and the loading
/// history live apart (PairHistoryExtra), stored only when a model of the run
/// owns them, so a run without them reads and writes half the bytes per pair.
struct PairHistory {
  Vec3 shear;
  std::uint32_t sliding = 0, engaged = 0;
  GRIST_ALWAYS_INLINE bool empty() const {
    return shear.x == 0 && shear.y == 0 && shear.z == 0 && sliding == 0 && engaged == 0;
  }
};
struct PairHistoryExtra {
  Vec3 roll;
  double maxOverlap = 0;
  GRIST_ALWAYS_INLINE bool empty() const { return roll.x == 0 && roll.y == 0 && roll.z == 0 && maxOverlap == 0; }
};
static_assert(sizeof(PairHistory) == 32 && sizeof(PairHistoryExtra) == 32);

/// The models' whole history from its two parts (`extra` null: those
/// fields are not kept and read as zero), and back.
GRIST_ALWAYS_INLINE ContactHistory joinHistory(const PairHistory& c, const PairHistoryExtra* extra) {
  ContactHistory h;
  h.shear = c.shear;
  h.sliding = c.sliding;
  h.engaged = c.engaged;
  if (extra) h.roll = extra->roll, h.maxOverlap = extra->maxOverlap;
  return h;
}
GRIST_ALWAYS_INLINE void splitHistory(const ContactHistory& h, PairHistory& c, PairHistoryExtra* extra) {
  c = {h.shear, h.sliding, h.engaged};
  if (extra) *extra = {h.roll, h.maxOverlap};
}

/// A non-empty pair history at a rebuild: the pair by its particle indices
/// and where its history sits in the detached arrays (SavedHistory).
struct HistoryRecord {
  std::uint32_t i, j, pair;
};

struct NeighborList {
  std::vector<std::uint32_t> start;    ///< n+1 offsets
  std::vector<std::uint32_t> partner;  ///< j of each pair
  std::vector<std::uint32_t> reverseStart, reversePair;  ///< pairs in which a particle is j
  std::vector<std::uint32_t> reverseSlot;  ///< position of pair p in the reverse order
  std::vector<PairHistory> history;
  std::vector<PairHistoryExtra> historyExtra;  ///< one per pair when keepsExtra, else empty
  /// Whether a model of the run owns the rolling spring or the loading
  /// history (set before the first build; pairHistoryExtraNeeded).
  bool keepsExtra = false;
  /// What i's own pairs put on it, summed in pair order (one per particle),
  /// and what pair p puts on j (reverse order, slot reverseSlot[p]), so j
  /// gathers contiguous memory, no indirection.
  std::vector<ForceTorque> firstSum, onSecond;
  /// 0 where pair p's slot in onSecond is zero and its history empty, so the
  /// pair loop may pass over it while it stays apart; 1 where either may not
  /// be (set for every pair by a build and by setHistory, and while
  /// skipApart by the pair loop for a pair in range). A bed of multi-sphere
  /// grains has twenty apart candidates to each contact (docs/performance.md).
  std::vector<std::uint8_t> mayHold;
  /// Whether the pair loop reads and keeps mayHold (Simulation::rebuild
  /// decides; a build sets every mayHold, so either choice is valid).
  bool skipApart = false;

  /// Work arrays of the build and the history transfer, kept between
  /// rebuilds: allocated afresh, they went back to the OS and page-faulted in
  /// again at every rebuild (docs/performance.md). Not part of the state.
  struct Scratch {
    std::vector<std::uint32_t> count, fill, bucketStart;
    std::vector<std::vector<std::uint32_t>> chunks;
    /// A saved record under the new indices (i < j); mirrored when the
    /// reorder swapped its members, so the history is seen from the other side.
    struct Rekeyed {
      std::uint32_t i, j, pair, mirrored;
    };
    std::vector<Rekeyed> rekeyed;
    std::vector<std::uint32_t> bucket;
  } scratch;

  std::size_t pairs() const { return partner.size(); }

  bool historyEmpty(std::size_t p) const { return history[p].empty() && (!keepsExtra || historyExtra[p].empty()); }
  /// Pair p's whole history (the fields not kept read as zero).
  ContactHistory historyAt(std::size_t p) const {
    return joinHistory(history[p], keepsExtra ? &historyExtra[p] : nullptr);
  }
  /// Set pair p's history. False (nothing set) when it holds a field this
  /// list does not keep.
  bool setHistory(std::size_t p, const ContactHistory& h) {
    if (!keepsExtra && !PairHistoryExtra{h.roll, h.maxOverlap}.empty()) return false;
    splitHistory(h, history[p], keepsExtra ? &historyExtra[p] : nullptr);
    mayHold[p] = 1;
    return true;
  }
};

/// The pair histories detached from a list at a rebuild (collectHistory):
/// the list's own arrays moved here, not copied, and a record per non-empty
/// history. Its arrays' capacity goes back to the list at the next build.
struct SavedHistory {
  std::vector<HistoryRecord> records;
  std::vector<PairHistory> history;
  std::vector<PairHistoryExtra> historyExtra;
  bool keepsExtra = false;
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

/// Detach the histories of `list` into `out`: its history arrays are
/// swapped out (the list keeps `out`'s old ones as room for the next build)
/// and each non-empty one is recorded with its pair's current indices.
void collectHistory(NeighborList& list, SavedHistory& out);

/// Put saved histories back into a freshly built list. `oldToNew` maps the
/// indices of the records to the new ones (UINT32_MAX: particle removed).
void restoreHistory(const SavedHistory& saved, const std::vector<std::uint32_t>& oldToNew, NeighborList& list);

}  // namespace grist

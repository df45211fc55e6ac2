// When to fork OpenMP threads. Each step opens a few parallel regions; for
// small systems their fork/join cost exceeds the work, and on a loaded
// machine a descheduled thread stalls every barrier. Below the threshold the
// loops run on the calling thread. Results do not depend on it: every
// parallel loop writes per-item slots only (DESIGN.md, step loop), which the
// determinism test checks with the threshold set to 0.
#pragma once
#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>

namespace grist {
inline constexpr std::size_t kDefaultParallelThreshold = 4096;
inline std::size_t& parallelThreshold() {
  static std::size_t threshold = kDefaultParallelThreshold;
  return threshold;
}
inline bool worthThreads(std::size_t items) { return items >= parallelThreshold(); }

/// Items per block of the step loop's reductions (kinetic energy, wall
/// forces): each block is summed in item order and the blocks in block
/// order, so a sum does not depend on the thread count.
inline constexpr std::size_t kReductionBlock = 1024;
inline std::size_t reductionBlocks(std::size_t items) { return (items + kReductionBlock - 1) / kReductionBlock; }

/// The calling thread's share of `groups` groups of `size` items, as one
/// contiguous run [begin, end) of groups: the thread's equal share of the
/// work counted by the prefix sums `offset` (n + 1 of them, offset[i] the
/// work before item i). Called inside a parallel region; outside one, all.
inline std::pair<long long, long long> shareOfGroups(const std::uint32_t* offset, long long n, long long size,
                                                     long long groups) {
  const long long threads = omp_get_num_threads(), t = omp_get_thread_num();
  if (threads == 1) return {0, groups};
  const double total = static_cast<double>(offset[n]);
  // The first group whose work starts at or after thread t's share.
  const auto firstAt = [&](long long share) -> long long {
    if (share <= 0) return 0;
    if (share >= threads) return groups;
    const double target = total * static_cast<double>(share) / static_cast<double>(threads);
    long long lo = 0, hi = groups;
    while (lo < hi) {
      const long long mid = (lo + hi) / 2;
      if (static_cast<double>(offset[std::min(n, mid * size)]) < target) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  };
  return {firstAt(t), firstAt(t + 1)};
}
}  // namespace grist

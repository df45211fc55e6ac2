// When to fork OpenMP threads. Each step opens a few parallel regions; for
// small systems their fork/join cost exceeds the work, and on a loaded
// machine a descheduled thread stalls every barrier. Below the threshold the
// loops run on the calling thread. Results do not depend on it: every
// parallel loop writes per-item slots only (DESIGN.md, step loop), which the
// determinism test checks with the threshold set to 0.
#pragma once
#include <cstddef>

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
}  // namespace grist

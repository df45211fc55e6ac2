#include "grist/core/memory_policy.hpp"

#include <malloc.h>

namespace grist {

void returnLargeBlocksToTheSystem() {
  // The step loop allocates nothing (its work arrays are kept between
  // rebuilds), so a mapping per large block costs page faults only when an
  // array grows.
  constexpr int kLargeBlock = 128 * 1024;  // glibc's own starting value
  mallopt(M_MMAP_THRESHOLD, kLargeBlock);
}

}  // namespace grist

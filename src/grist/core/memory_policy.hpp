// How the process's heap hands memory back. glibc serves a large block from
// its own mapping until the first such block is freed; from then on it
// raises that threshold to the freed size (up to 32 MiB), so the pair
// arrays a compacting bed outgrows are carved out of the main heap, and the
// outgrown ones stay resident there as holes: 3.7 MiB of the settle
// benchmark's 30.8 MiB (docs/performance.md, "Memory").
#pragma once

namespace grist {

/// Blocks of 128 KiB and more each in their own mapping, returned to the
/// system when freed (glibc M_MMAP_THRESHOLD fixed, which also ends its
/// dynamic raise). Call first in main.
void returnLargeBlocksToTheSystem();

}  // namespace grist

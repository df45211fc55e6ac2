// shareOfGroups (grist/core/parallel.hpp): the threads of a region split the
// groups into contiguous runs that tile them exactly, in thread order, each
// holding its share of the work within one group's worth. The work here is
// uneven on purpose, a dense bed under sparse falling grains: 12 pairs a
// particle for the first third, 1 for the rest, so an equal count of groups
// would hand the first thread most of it.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstdint>
#include <utility>
#include <vector>

#include "grist/core/parallel.hpp"

using namespace grist;

namespace {

std::vector<std::uint32_t> prefixOfWork(long long n) {
  std::vector<std::uint32_t> offset(static_cast<std::size_t>(n) + 1, 0);
  for (long long i = 0; i < n; ++i) offset[i + 1] = offset[i] + (i < n / 3 ? 12 : 1);
  return offset;
}

void checkSplit(int threads, long long n, long long size) {
  const std::vector<std::uint32_t> offset = prefixOfWork(n);
  const long long groups = (n + size - 1) / size;
  std::vector<std::pair<long long, long long>> runs(static_cast<std::size_t>(threads));
  int team = 0;
#pragma omp parallel num_threads(threads)
  {
#pragma omp single
    team = omp_get_num_threads();
    runs[static_cast<std::size_t>(omp_get_thread_num())] = shareOfGroups(offset.data(), n, size, groups);
  }
  ASSERT_EQ(team, threads) << "the runtime gave fewer threads than asked";
  const double fair = static_cast<double>(offset[n]) / threads;
  const double groupWork = 12.0 * static_cast<double>(size);  // the most one group holds
  long long next = 0;
  for (int t = 0; t < threads; ++t) {
    const auto [begin, end] = runs[static_cast<std::size_t>(t)];
    EXPECT_EQ(begin, next) << "thread " << t << " of " << threads << " does not start where the previous ended";
    EXPECT_LE(begin, end) << "thread " << t;
    next = end;
    const auto at = [&](long long g) { return static_cast<double>(offset[std::min(n, g * size)]); };
    EXPECT_NEAR(at(end) - at(begin), fair, groupWork) << "thread " << t << " of " << threads << ": its work";
  }
  EXPECT_EQ(next, groups) << threads << " threads leave groups out";
}

}  // namespace

TEST(ShareOfGroups, ContiguousRunsThatTileTheGroupsWithEqualWork) {
  for (int threads : {2, 3, 4, 7})
    for (long long n : {1000LL, 4096LL, 20000LL}) checkSplit(threads, n, 64);
  checkSplit(2, 20000, 1024);  // the gather's blocks
}

TEST(ShareOfGroups, MoreThreadsThanGroupsLeaveSomeEmpty) { checkSplit(5, 100, 64); }

TEST(ShareOfGroups, OutsideARegionOneThreadTakesAll) {
  const std::vector<std::uint32_t> offset = prefixOfWork(500);
  EXPECT_EQ(shareOfGroups(offset.data(), 500, 64, 8), (std::pair<long long, long long>{0, 8}));
}

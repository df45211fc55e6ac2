// Seed derivation: SplitMix64 against the published reference outputs of
// Vigna's splitmix64.c, and the repeat seeds (docs/output.md, "Repeats") as
// the top 53 bits of its outputs 1, 2, 3, ... from the scenario's seed.
#include <gtest/gtest.h>

#include <cstdint>

#include "grist/core/random.hpp"

using namespace grist;

TEST(SplitMix64, MatchesTheReferenceSequenceFrom1234567) {
  // The first five outputs of the reference splitmix64.c from state 1234567
  // (also the Rosetta Code task "Pseudo-random numbers/Splitmix64").
  SplitMix64 g(1234567);
  EXPECT_EQ(g.next(), 6457827717110365317ull);
  EXPECT_EQ(g.next(), 3203168211198807973ull);
  EXPECT_EQ(g.next(), 9817491932198370423ull);
  EXPECT_EQ(g.next(), 4593380528125082431ull);
  EXPECT_EQ(g.next(), 16408922859458223821ull);
}

TEST(SplitMix64, MatchesTheReferenceSequenceFromZero) {
  SplitMix64 g(0);
  EXPECT_EQ(g.next(), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(g.next(), 0x6E789E6AA1B965F4ull);
  EXPECT_EQ(g.next(), 0x06C45D188009454Full);
}

TEST(RepeatSeed, RunKGetsTheTop53BitsOfOutputKPlusOneOfSplitMix64FromTheScenarioSeed) {
  // The reference outputs above divided by 2^11 (floor), worked separately:
  // 6457827717110365317 / 2048 = 3153236189995295.56...
  EXPECT_EQ(repeatSeed(1234567, 0), 3153236189995295ull);
  EXPECT_EQ(repeatSeed(1234567, 1), 3203168211198807973ull / 2048);
  EXPECT_EQ(repeatSeed(1234567, 4), 16408922859458223821ull / 2048);
  EXPECT_EQ(repeatSeed(0, 2), 0x06C45D188009454Full / 2048);
  EXPECT_LT(repeatSeed(1234567, 4), 1ull << 53);  // exact in a double
}

// Contact force statistics (analysis/contact_force_stats.hpp) of hand-made
// samples with known mean, population standard deviation, strong fraction
// (above the mean, Radjai et al. 1998) and orientation counts.
#include <gtest/gtest.h>

#include <cmath>

#include "grist/analysis/contact_force_stats.hpp"
#include "grist/core/error.hpp"

using namespace grist;

namespace {
// Forces 1, 2, 3, 6 N: mean 3, population std sqrt((4 + 1 + 0 + 9)/4).
// Normals at 0, 90, 45 and 180 deg from the vertical (the last folds to 0).
std::vector<ContactForceSample> samples(const Vec3& vertical, const Vec3& side) {
  return {{{}, vertical, 1.0}, {{}, side, 2.0}, {{}, side - vertical, 3.0}, {{}, vertical * -2.0, 6.0}};
}
}  // namespace

TEST(ContactForceStats, MeanStdStrongAndOrientation) {
  for (const auto& [g, side] : {std::pair{Vec3{0, 0, -9.81}, Vec3{1, 0, 0}}, std::pair{Vec3{4, 0, 0}, Vec3{0, 1, 0}}}) {
    const ContactForceStats s = contactForceStats(samples(normalized(g), side), g, 3);
    EXPECT_EQ(s.count, 4u);
    EXPECT_NEAR(s.mean, 3.0, 1e-15);
    EXPECT_NEAR(s.std, std::sqrt(3.5), 1e-15);
    EXPECT_EQ(s.max, 6.0);
    EXPECT_NEAR(s.strongFraction, 0.25, 1e-15);  // only 6 N is above the mean; 3 N equals it
    ASSERT_EQ(s.orientationEdgesDeg.size(), 4u);
    EXPECT_NEAR(s.orientationEdgesDeg[1], 30.0, 1e-12);
    EXPECT_EQ(s.orientationAll, (std::vector<long long>{2, 1, 1}));    // 0 and 180 -> 0; 45; 90
    EXPECT_EQ(s.orientationStrong, (std::vector<long long>{1, 0, 0}));  // the 6 N contact, vertical
  }
}

TEST(ContactForceStats, HistogramOfForceOverMean) {
  const ContactForceStats s = contactForceStats(samples({0, 0, 1}, {1, 0, 0}), {0, 0, -1}, 4);
  // F/mean = 1/3, 2/3, 1, 2 in 4 bins over [0, 2]: one in each, the maximum in the last.
  ASSERT_EQ(s.histogramEdges.size(), 5u);
  EXPECT_NEAR(s.histogramEdges[1], 0.5, 1e-15);
  EXPECT_NEAR(s.histogramEdges[4], 2.0, 1e-15);
  EXPECT_EQ(s.histogram, (std::vector<long long>{1, 1, 1, 1}));
}

TEST(ContactForceStats, EmptyZeroGravityAndBadBins) {
  const ContactForceStats none = contactForceStats({}, {0, 0, -9.81});
  EXPECT_EQ(none.count, 0u);
  EXPECT_TRUE(none.histogram.empty());
  const ContactForceStats noG = contactForceStats(samples({0, 0, 1}, {1, 0, 0}), {0, 0, 0});
  EXPECT_TRUE(noG.orientationAll.empty());
  EXPECT_NEAR(noG.mean, 3.0, 1e-15);
  EXPECT_THROW(contactForceStats({}, {0, 0, -9.81}, 0), Error);
}

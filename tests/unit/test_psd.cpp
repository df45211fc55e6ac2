// Cumulative passing from (size, mass) lists and the PSD relative error of
// seed 001 eq. (13), on cases worked by hand.
#include <gtest/gtest.h>

#include "grist/breakage/psd.hpp"
#include "grist/core/error.hpp"

using namespace grist;

TEST(CumulativePassing, HandCase) {
  // 0.5 kg fines, 1 kg at 1 mm, 2 kg at 2 mm, 3 kg at 3 mm: 6.5 kg in all.
  const std::vector<SizedMass> items{{0, 0.5}, {1e-3, 1}, {2e-3, 2}, {3e-3, 3}};
  const std::vector<double> p = cumulativePassing(items, {0.5e-3, 1.5e-3, 2e-3, 2.5e-3, 4e-3});
  ASSERT_EQ(p.size(), 5u);
  EXPECT_DOUBLE_EQ(p[0], 0.5 / 6.5);
  EXPECT_DOUBLE_EQ(p[1], 1.5 / 6.5);
  EXPECT_DOUBLE_EQ(p[2], 1.5 / 6.5);  // a 2 mm item does not pass a 2 mm opening
  EXPECT_DOUBLE_EQ(p[3], 3.5 / 6.5);
  EXPECT_DOUBLE_EQ(p[4], 1.0);
}

TEST(CumulativePassing, BadInputIsAnError) {
  EXPECT_THROW(cumulativePassing({}, {1e-3}), Error);
  EXPECT_THROW(cumulativePassing({{1e-3, -1}}, {1e-3}), Error);
  EXPECT_THROW(cumulativePassing({{1e-3, 1}}, {0}), Error);
}

TEST(PsdError, Eq13ByHand) {
  // |0.5 - 0.4| / 0.4 = 0.25, |0.8 - 1.0| / 1.0 = 0.2; mean 0.225.
  const std::vector<double> e = psdRelativeErrors({0.5, 0.8}, {0.4, 1.0});
  ASSERT_EQ(e.size(), 2u);
  EXPECT_DOUBLE_EQ(e[0], 0.25);
  EXPECT_DOUBLE_EQ(e[1], 0.2);
  EXPECT_DOUBLE_EQ(meanPsdRelativeError({0.5, 0.8}, {0.4, 1.0}), 0.225);
  EXPECT_THROW(psdRelativeErrors({0.5}, {0.0}), Error);
  EXPECT_THROW(psdRelativeErrors({0.5, 0.6}, {0.5}), Error);
}

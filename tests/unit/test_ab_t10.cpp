// Ab-T10 breakage probability (seed 001 eq. 1) with the Table 4 rice values
// and t10 (seed 001 eq. 12) with its cap, against values worked by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "grist/breakage/ab_t10.hpp"
#include "grist/core/error.hpp"

using namespace grist;

namespace {
AbT10Params table4() {
  AbT10Params p;
  p.l_ref = 1.91e-3;
  p.e_min_ref = 5410;
  p.s = 0.000184573;
  p.a = 0.3;
  p.b = 2e-4;
  p.t10_max = 0.04;
  return p;
}
}  // namespace

TEST(AbT10Probability, Table4RiceByHand) {
  const AbT10Params p = table4();
  // L = L_ref, e_cum = 10,000 J/kg: 1 - exp(-0.000184573 * 10000) = 0.8420900
  EXPECT_NEAR(breakageProbability(p, 10000, 1.91e-3), 0.8420899954989988, 1e-14);
  // Twice the reference size doubles the exponent: 1 - exp(-3.69146) = 0.9750646
  EXPECT_NEAR(breakageProbability(p, 10000, 3.82e-3), 1 - std::exp(-3.69146), 1e-14);
  // Below the minimum specific energy nothing breaks: 5410 J/kg at L_ref, 2705 at 2 L_ref.
  EXPECT_EQ(breakageProbability(p, 5409, 1.91e-3), 0.0);
  EXPECT_GT(breakageProbability(p, 5411, 1.91e-3), 0.0);
  EXPECT_NEAR(minimumSpecificEnergy(p, 3.82e-3), 2705, 1e-9);
  EXPECT_GT(breakageProbability(p, 3000, 3.82e-3), 0.0);
}

TEST(AbT10T10, Eq12AndTheCap) {
  AbT10Params p = table4();
  // 0.3 (1 - exp(-2e-4 * 100)) = 0.0059404
  EXPECT_NEAR(t10(p, 100), 0.005940398007973424, 1e-15);
  // 0.3 (1 - exp(-2)) = 0.2594 is above the 4 % cap of Table 4.
  EXPECT_EQ(t10(p, 1e4), 0.04);
  EXPECT_EQ(t10(p, 0), 0.0);
  p.t10_max = 1.0;
  EXPECT_NEAR(t10(p, 1e4), 0.3 * (1 - std::exp(-2.0)), 1e-15);
  // eq. (12) states E in kWh/t: b = 0.72 t/kWh is 2e-4 kg/J.
  EXPECT_NEAR(0.72 / kJoulePerKgPerKwhPerTonne, 2e-4, 1e-18);
}

TEST(AbT10Params, InvalidFieldIsNamed) {
  AbT10Params p = table4();
  EXPECT_NO_THROW(validate(p));
  p.t10_max = 4;  // a percentage where a fraction is expected
  try {
    validate(p);
    FAIL() << "t10_max = 4 accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().key, "breakage.ab_t10.t10_max");
  }
}

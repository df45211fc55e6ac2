// t10 = A (1 - exp(-b E)) (seed 001 eq. 12) fitted to exact and noisy data.
#include <gtest/gtest.h>

#include <cmath>

#include "grist/breakage/t10_fit.hpp"
#include "grist/core/random.hpp"

using namespace grist;

TEST(T10Fit, ExactDataRecoversAAndB) {
  const double A = 0.42, b = 0.0125;  // b in kg/J
  std::vector<double> E, t;
  for (double e : {10.0, 25.0, 50.0, 100.0, 200.0, 400.0}) E.push_back(e), t.push_back(A * (1 - std::exp(-b * e)));
  const T10Fit f = fitT10(E, t);
  EXPECT_NEAR(f.A.value / A, 1, 1e-8);
  EXPECT_NEAR(f.b.value / b, 1, 1e-8);
  EXPECT_NEAR(f.rSquared, 1, 1e-12);
}

TEST(T10Fit, NoisyDataInsideConfidenceIntervals) {
  const double A = 0.42, b = 0.0125, noise = 0.005;
  RandomStream rng(7);
  std::vector<double> E, t;
  for (int i = 0; i < 30; ++i) {
    const double e = 5.0 + 15.0 * i;
    // Box-Muller normal deviate.
    const double z = std::sqrt(-2 * std::log(rng.open01())) * std::cos(2 * M_PI * rng.uniform());
    E.push_back(e), t.push_back(A * (1 - std::exp(-b * e)) + noise * z);
  }
  const T10Fit f = fitT10(E, t);
  EXPECT_TRUE(f.A.lower <= A && A <= f.A.upper) << f.A.lower << " " << f.A.upper;
  EXPECT_TRUE(f.b.lower <= b && b <= f.b.upper) << f.b.lower << " " << f.b.upper;
  EXPECT_LT(std::abs(f.A.value - A), 3 * f.A.standardError);
  EXPECT_GT(f.rSquared, 0.95);
}

// The 95 % intervals of `grist fit breakage` (bootstrap percentile
// intervals of the log-normal fit to Hazen plotting positions, seed 000
// eq. 3 and 7; docs/fit.md) must cover the true e50 and sigma in about 95 %
// of data sets. 200 synthetic classes of 100 grains each (the calibration
// issue's acceptance test), drawn from a known log-normal (e50 400 J/kg,
// sigma 0.6, near Kruszelnicka et al.'s Table 5), each fitted; the share of
// intervals holding the truth must be at least 90 % (the bound) and
// within 3.5 binomial standard errors of 0.95 (sqrt(0.95 x 0.05 / 200) =
// 0.0154, so 0.896 or more). A symmetric +-1 standard error interval
// would cover about 68 %, an interval from the regression covariance (about
// 40 times too narrow, docs/fit.md) almost never.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "grist/breakage/fracture_energy_fit.hpp"

using namespace grist;

TEST(FitIntervalCoverage, BootstrapIntervalsCoverTheTruthNinetyFivePercent) {
  const int sets = 200, grains = 100;
  const double e50 = 400, sigma = 0.6;
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> z(0, 1);
  int coverE = 0, coverS = 0;
  for (int s = 0; s < sets; ++s) {
    std::vector<double> e(grains);
    for (auto& x : e) x = e50 * std::exp(sigma * z(rng));
    const FractureEnergyFit f = fitLogNormal(e);
    ASSERT_TRUE(f.converged);
    coverE += f.e50.lower <= e50 && e50 <= f.e50.upper;
    coverS += f.sigma.lower <= sigma && sigma <= f.sigma.upper;
  }
  const double ce = double(coverE) / sets, cs = double(coverS) / sets;
  const double se = std::sqrt(0.95 * 0.05 / sets);
  std::printf("coverage over %d classes of %d grains: e50 %.3f, sigma %.3f (binomial se %.4f)\n", sets, grains, ce, cs,
              se);
  EXPECT_GE(ce, 0.90);
  EXPECT_GE(cs, 0.90);
  EXPECT_GE(ce, 0.95 - 3.5 * se);
  EXPECT_GE(cs, 0.95 - 3.5 * se);
  EXPECT_LT(ce, 0.995) << "intervals that nearly always cover are too wide to be 95 %";
  EXPECT_LT(cs, 0.995);
}

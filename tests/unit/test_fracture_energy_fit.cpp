// The log-normal fits of a class's fracture energies (seed 000 eq. 3, 7):
// exact quantile data, and synthetic tests drawn from known parameters
// (those of seed 000 Table 5, corn) with a fixed seed.
#include <gtest/gtest.h>

#include <cmath>

#include "grist/breakage/fracture_energy_fit.hpp"
#include "grist/breakage/tavares.hpp"
#include "grist/core/random.hpp"

using namespace grist;

namespace {

TavaresParams singleSize(double e50, double sigma, double factor = INFINITY) {
  TavaresParams p;
  p.e_inf = e50, p.d0 = 0, p.phi = 1, p.sigma = sigma, p.e_max_factor = factor, p.k_p = 0;
  return p;
}

std::vector<double> draw(const TavaresParams& p, int n, RandomStream& rng) {
  std::vector<double> e;
  for (int i = 0; i < n; ++i) e.push_back(sampleFractureEnergy(p, 1.0, rng));
  return e;
}

bool covers(const FittedParameter& p, double truth) { return p.lower <= truth && truth <= p.upper; }

}  // namespace

TEST(HazenPositions, AreIMinusHalfOverN) {
  const auto p = hazenPlottingPositions(4);  // seed 000 eq. (7)
  ASSERT_EQ(p.size(), 4u);
  EXPECT_DOUBLE_EQ(p[0], 0.125);
  EXPECT_DOUBLE_EQ(p[3], 0.875);
}

TEST(LogNormalFit, ExactQuantilesRecoverParameters) {
  // Energies at the Hazen quantiles of a known log-normal lie on its CDF:
  // the fit must return it to round-off, with R^2 = 1.
  const TavaresParams t = singleSize(527.93, 0.94494);
  std::vector<double> e;
  for (double u : hazenPlottingPositions(25)) e.push_back(fractureEnergyQuantile(t, u, 1.0));
  const FractureEnergyFit f = fitLogNormal(e);
  EXPECT_NEAR(f.e50.value / 527.93, 1, 1e-8);
  EXPECT_NEAR(f.sigma.value, 0.94494, 1e-8);
  EXPECT_NEAR(f.rSquared, 1, 1e-12);
}

TEST(LogNormalFit, SyntheticClassesWithinThreeStandardErrors) {
  // The four corn classes of seed 000 Table 5, 300 tests each.
  const double e50[] = {527.93, 396.41, 341.21, 220.79}, sigma[] = {0.94494, 0.685, 0.60124, 0.65947};
  RandomStream rng(20240613);
  for (int c = 0; c < 4; ++c) {
    const FractureEnergyFit f = fitLogNormal(draw(singleSize(e50[c], sigma[c]), 300, rng));
    EXPECT_TRUE(f.converged);
    EXPECT_LT(std::abs(std::log(f.e50.value / e50[c])), 3 * f.e50.standardError / f.e50.value) << c;
    EXPECT_LT(std::abs(f.sigma.value - sigma[c]), 3 * f.sigma.standardError) << c;
    EXPECT_TRUE(covers(f.e50, e50[c])) << c << " " << f.e50.lower << " " << f.e50.upper;
    EXPECT_TRUE(covers(f.sigma, sigma[c])) << c << " " << f.sigma.lower << " " << f.sigma.upper;
    EXPECT_GT(f.rSquared, 0.99);
  }
}

TEST(TruncatedLogNormalFit, ExactQuantilesRecoverTruncation) {
  const TavaresParams t = singleSize(400, 0.7, 3.0);
  std::vector<double> e;
  for (double u : hazenPlottingPositions(40)) e.push_back(fractureEnergyQuantile(t, u, 1.0));
  const FractureEnergyFit f = fitTruncatedLogNormal(e);
  EXPECT_NEAR(f.e50.value / 400, 1, 1e-7);
  EXPECT_NEAR(f.sigma.value, 0.7, 1e-7);
  EXPECT_NEAR(f.eMaxFactor.value, 3.0, 1e-6);
  EXPECT_NEAR(f.eMax.value, 1200, 1e-3);
}

// Fragment size distributions: the incomplete beta function against closed
// forms, Gaudin-Schumann and the t10-tn family against their definitions, and
// sampled fragments over many breakages against the requested t10 and
// Gaudin-Schumann slope (issue 12, verification item 4), with every
// breakage's mass conserved to 1e-12.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "grist/breakage/fragment_sizes.hpp"
#include "grist/breakage/incomplete_beta.hpp"
#include "grist/core/error.hpp"
#include "grist/core/random.hpp"

using namespace grist;

TEST(IncompleteBeta, ClosedForms) {
  for (double x : {0.01, 0.1, 0.37, 0.5, 0.8, 0.99}) {
    EXPECT_NEAR(regularizedIncompleteBeta(1, 3.5, x), 1 - std::pow(1 - x, 3.5), 1e-14) << x;  // a = 1
    EXPECT_NEAR(regularizedIncompleteBeta(2.5, 1, x), std::pow(x, 2.5), 1e-14) << x;          // b = 1
    // I_x(2, 3) = 12 (x^2/2 - 2x^3/3 + x^4/4) = 6x^2 - 8x^3 + 3x^4
    EXPECT_NEAR(regularizedIncompleteBeta(2, 3, x), 6 * x * x - 8 * x * x * x + 3 * x * x * x * x, 1e-14) << x;
  }
  EXPECT_NEAR(regularizedIncompleteBeta(7.3, 7.3, 0.5), 0.5, 1e-14);  // symmetry
}

TEST(GaudinSchumann, PassesT10AtATenthAndFollowsThePowerLaw) {
  const FragmentSizeDistribution gs = FragmentSizeDistribution::gaudinSchumann(0.04);
  const double alpha = std::log(0.04) / std::log(0.1);  // 1.39794
  EXPECT_NEAR(gs.t10(), 0.04, 1e-15);
  for (double x : {1e-4, 0.003, 0.05, 0.3, 0.9}) EXPECT_NEAR(gs.passing(x), std::pow(x, alpha), 1e-14) << x;
  EXPECT_EQ(gs.passing(1.0), 1.0);
  EXPECT_THROW(FragmentSizeDistribution::gaudinSchumann(0.0), Error);
}

TEST(IncompleteBetaTn, KnotsAreIncompleteBetaFunctionsOfT10) {
  // alpha = 1 gives t_n = 1 - (1 - t10)^beta: t10 = 0.2, beta 3 at n = 2 and
  // 0.5 at n = 25: t_2 = 1 - 0.8^3 = 0.488, t_25 = 1 - 0.8^0.5 = 0.105573.
  const FragmentSizeDistribution f =
      FragmentSizeDistribution::incompleteBetaTn(0.2, {{2, 1, 3}, {25, 1, 0.5}});
  EXPECT_NEAR(f.passing(0.5), 0.488, 1e-14);
  EXPECT_NEAR(f.passing(0.04), 1 - std::sqrt(0.8), 1e-14);
  EXPECT_NEAR(f.t10(), 0.2, 1e-15);
  // Between knots a power law: at sqrt(0.1 * 0.5), the geometric mean of t10 and t_2.
  EXPECT_NEAR(f.passing(std::sqrt(0.05)), std::sqrt(0.2 * 0.488), 1e-14);
  // t_25 above t10 is not a size distribution.
  EXPECT_THROW(FragmentSizeDistribution::incompleteBetaTn(0.2, {{25, 1, 3}}), Error);
}

namespace {
struct Aggregate {
  std::vector<double> sieves, passed;
  double total = 0;
  double countMid = 0;  // fragments with 0.02 L <= x < 0.05 L
};
// Breaks `count` parents and sums the progeny mass below each sieve (x/L).
Aggregate breakMany(const FragmentSizeDistribution& psd, double minRel, int count, std::vector<double> sieves) {
  Aggregate a;
  a.sieves = sieves;
  a.passed.assign(sieves.size(), 0.0);
  RandomStream rng(streamSeed(12, 4));
  const double L = 2e-3, M = 4e-6;
  for (int i = 0; i < count; ++i) {
    const FragmentSet set = sampleFragments(psd, L, M, minRel * L, rng);
    double sum = set.finesMass;
    for (const Fragment& f : set.fragments) {
      EXPECT_GE(f.size, minRel * L);
      EXPECT_NEAR(f.mass, M * std::pow(f.size / L, 3), 1e-12 * f.mass);
      sum += f.mass;
      if (f.size >= 0.02 * L && f.size < 0.05 * L) a.countMid += 1;
      for (std::size_t k = 0; k < sieves.size(); ++k)
        if (f.size < sieves[k] * L) a.passed[k] += f.mass;
    }
    for (std::size_t k = 0; k < sieves.size(); ++k) a.passed[k] += set.finesMass;
    // Every breakage conserves the parent's mass to round-off.
    EXPECT_NEAR(sum, M, 1e-12 * M) << "breakage " << i;
    a.total += sum;
  }
  return a;
}
}  // namespace

TEST(SampleFragments, ManyBreakagesReproduceT10AndTheGaudinSchumannSlope) {
  // Table 4's t10 = 4 %: fragments over 2,000 breakages pass L/10 with 4 % of
  // the mass, and the log-log slope of their passing curve from 1/50 to 1/10
  // of the parent is alpha = -log10(0.04), both within 2 %.
  const double t10 = 0.04, alpha = -std::log10(t10);
  const std::vector<double> sieves{0.02, 0.035, 0.05, 0.07, 0.1};
  const Aggregate a = breakMany(FragmentSizeDistribution::gaudinSchumann(t10), 0.01, 2000, sieves);
  const double sampledT10 = a.passed.back() / a.total;
  EXPECT_NEAR(sampledT10 / t10, 1.0, 0.02);
  // Least-squares slope of ln P on ln x.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(sieves.size());
  for (std::size_t k = 0; k < sieves.size(); ++k) {
    const double x = std::log(sieves[k]), y = std::log(a.passed[k] / a.total);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  EXPECT_NEAR(slope / alpha, 1.0, 0.02);
  // The number of fragments: per unit parent mass, M p(x) / m(x) integrates
  // to alpha / (alpha - 3) [x^(alpha - 3)] between 0.02 and 0.05 (x in L).
  const double perBreakage = alpha / (alpha - 3) * (std::pow(0.05, alpha - 3) - std::pow(0.02, alpha - 3));
  EXPECT_NEAR(a.countMid / 2000 / perBreakage, 1.0, 0.02);
}

TEST(SampleFragments, FinesAreTheMassBelowTheMinimumSize) {
  // Table 4 has a 0.212 mm minimum for a 1.91 mm parent: everything below
  // 0.111 L is fines, on average P(0.111) of the mass.
  const double minRel = 0.212 / 1.91;
  const FragmentSizeDistribution gs = FragmentSizeDistribution::gaudinSchumann(0.04);
  RandomStream rng(3);
  double fines = 0, total = 0;
  for (int i = 0; i < 4000; ++i) {
    const FragmentSet s = sampleFragments(gs, 1.91e-3, 1.0, 0.212e-3, rng);
    fines += s.finesMass;
    total += 1.0;
  }
  EXPECT_NEAR(fines / total / gs.passing(minRel), 1.0, 0.02);
  EXPECT_THROW(sampleFragments(gs, 1e-3, 1.0, 2e-3, rng), Error);
}

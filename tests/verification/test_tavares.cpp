// Tavares breakage model: the e50 size model (seed 000 eq. 4) against the
// paper's own Tables 5-6, the upper-truncated log-normal P0 (seed 000 eq. 3)
// against values worked by hand, sampling fracture energies against P0, and
// the damage law (Tavares 2009) against closed-form sequences.
#include <gtest/gtest.h>

#include <cmath>

#include "grist/breakage/tavares.hpp"
#include "grist/core/error.hpp"
#include "grist/core/random.hpp"

using namespace grist;

namespace {
TavaresParams rice() {  // seed 000 Table 6 (sizes in m, stiffnesses in Pa)
  TavaresParams p;
  p.e_inf = 31.81;
  p.d0 = 3.65e-3;
  p.phi = 4.22;
  p.sigma = 0.8;
  p.e_max_factor = INFINITY;
  p.k_p = 110.48e6;
  p.k_st = 230e9;
  p.gamma = 3.0;
  return p;
}
TavaresParams corn() {
  TavaresParams p = rice();
  p.e_inf = 26.87;
  p.d0 = 12.56e-3;
  p.phi = 2.75;
  p.k_p = 53.43e6;
  return p;
}
// e50 = 1000 J/kg at every size (d0 = 0, k_p = 0), sigma 0.8, e_max = 4 e50.
TavaresParams simple() {
  TavaresParams p = rice();
  p.e_inf = 1000;
  p.d0 = 0;
  p.k_p = 0;
  p.e_max_factor = 4;
  return p;
}
}  // namespace

TEST(TavaresMedian, Eq4WithTable6RiceValuesByHand) {
  // 31.81 / (1 + 110.48e6 / 230e9) * (1 + (3.65 / 1.5)^4.22) = 1387.377 J/kg
  EXPECT_NEAR(medianFractureEnergy(rice(), 1.5e-3), 1387.3770025267, 1e-9);
}

TEST(TavaresMedian, Table6FitReproducesTable5ClassMediansWithinTheFitScatter) {
  // Size-class midpoints and fitted medians of seed 000 Table 5; the paper's
  // eq. (4) fit (Table 6, R^2 high but not 1) passes within 10 % of each.
  const double riceD[] = {1.365e-3, 1.465e-3, 1.55e-3, 1.675e-3}, riceE[] = {1959.4, 1403.8, 1334.2, 903.3};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(medianFractureEnergy(rice(), riceD[i]) / riceE[i], 1.0, 0.10) << i;
  const double cornD[] = {4.25e-3, 4.75e-3, 5.25e-3}, cornE[] = {527.93, 396.41, 341.21};
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(medianFractureEnergy(corn(), cornD[i]) / cornE[i], 1.0, 0.10) << i;
}

TEST(TavaresP0, UpperTruncatedLognormalByHand) {
  const TavaresParams p = simple();
  // e = 1000: e* = 1000 * 4000 / 3000 = 1333.33; z = ln(1.3333)/0.8 = 0.359603; Phi(z) = 0.6404278
  EXPECT_NEAR(breakageProbability(p, 1000, 1e-3), 0.6404278269892788, 1e-13);
  // e = 2000: e* = 4000; z = ln 4 / 0.8 = 1.732868; Phi(z) = 0.9584404
  EXPECT_NEAR(breakageProbability(p, 2000, 1e-3), 0.9584404291295915, 1e-13);
  EXPECT_EQ(breakageProbability(p, 4000, 1e-3), 1.0);  // at and above e_max every particle breaks
  EXPECT_EQ(breakageProbability(p, 0, 1e-3), 0.0);
  // Untruncated, e50 is the median.
  TavaresParams u = p;
  u.e_max_factor = INFINITY;
  EXPECT_NEAR(breakageProbability(u, 1000, 1e-3), 0.5, 1e-15);
}

TEST(TavaresP0, QuantileInvertsP0) {
  const TavaresParams p = simple();
  for (double u : {1e-6, 0.01, 0.3, 0.5, 0.7, 0.99, 1 - 1e-9}) {
    const double e = fractureEnergyQuantile(p, u, 1e-3);
    EXPECT_LT(e, 4000.0);
    EXPECT_NEAR(breakageProbability(p, e, 1e-3), u, 1e-12) << u;
  }
}

TEST(TavaresSampling, TwoThousandParticlesReproduceP0WithinThreeStandardErrors) {
  // Issue 12, verification item 2 (statistics): the empirical CDF of 2,000
  // sampled fracture energies at three energies against P0, within 3 SE.
  const TavaresParams p = simple();
  const int n = 2000;
  RandomStream rng(streamSeed(12, 2));
  const double probes[] = {600, 1000, 2000};
  int below[3] = {0, 0, 0};
  for (int i = 0; i < n; ++i) {
    const double e = sampleFractureEnergy(p, 1e-3, rng);
    for (int k = 0; k < 3; ++k) below[k] += e < probes[k];
  }
  for (int k = 0; k < 3; ++k) {
    const double P = breakageProbability(p, probes[k], 1e-3);
    const double se = std::sqrt(P * (1 - P) / n);
    EXPECT_NEAR(static_cast<double>(below[k]) / n, P, 3 * se) << probes[k];
  }
}

TEST(TavaresSampling, OneDrawPerParticleSoAStreamGivesTheSameEnergies) {
  RandomStream a(7), b(7);
  const double e = sampleFractureEnergy(simple(), 1e-3, a);
  EXPECT_EQ(e, fractureEnergyQuantile(simple(), b.open01(), 1e-3));
  EXPECT_EQ(a.next(), b.next());
}

TEST(TavaresDamage, GammaTwoAndAHalfHasAClosedForm) {
  // 2 gamma / 5 = 1: D (10 - 5 D) = 5 r, so D = 1 - sqrt(1 - r) and
  // E_n = sqrt(E_{n-1} (E_{n-1} - e)): 1000 -> 707.10678 -> 382.68343 -> broken.
  DamageStep s1 = applyStressing(1000, 500, 2.5);
  EXPECT_FALSE(s1.broken);
  EXPECT_NEAR(s1.damage, 1 - std::sqrt(0.5), 1e-14);
  EXPECT_NEAR(s1.fractureEnergy, 707.1067811865476, 1e-10);
  DamageStep s2 = applyStressing(s1.fractureEnergy, 500, 2.5);
  EXPECT_NEAR(s2.fractureEnergy, 382.6834323650898, 1e-10);
  DamageStep s3 = applyStressing(s2.fractureEnergy, 500, 2.5);
  EXPECT_TRUE(s3.broken);
  EXPECT_EQ(s3.damage, 1.0);
}

TEST(TavaresDamage, GammaFiveSolvesTheCubic) {
  // 2 gamma / 5 = 2, r = 1/2: D = [10 (1/2) / (15 - 5 D)]^2, i.e. D (3 - D)^2 = 1,
  // root 0.1206147584 (bisected separately); E_1 = 1000 (1 - D).
  DamageStep s = applyStressing(1000, 500, 5.0);
  EXPECT_NEAR(s.damage, 0.12061475842818321, 1e-13);
  EXPECT_NEAR(s.fractureEnergy, 1000 * (1 - 0.12061475842818321), 1e-10);
  EXPECT_FALSE(applyStressing(1000, 0, 5.0).broken);
  EXPECT_EQ(applyStressing(1000, 0, 5.0).fractureEnergy, 1000);
}

TEST(TavaresParams, InvalidFieldIsNamed) {
  TavaresParams p = simple();
  EXPECT_NO_THROW(validate(p));
  p.sigma = 0;
  try {
    validate(p);
    FAIL() << "sigma = 0 accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().key, "breakage.tavares.sigma");
  }
  p = simple();
  p.e_max_factor = 1.0;
  EXPECT_THROW(validate(p), Error);
}

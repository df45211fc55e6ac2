// The e50 size model (seed 000 eq. 4) refit from the class medians of
// seed 000 Table 5 against the parameters of Table 6. Class sizes are the
// midpoints of the size ranges (the paper gives no representative size;
// the open class ">5.5 mm" is taken as 5.5-6.0 mm).
#include <gtest/gtest.h>

#include <cmath>

#include "grist/breakage/median_energy_fit.hpp"
#include "grist/breakage/tavares.hpp"

using namespace grist;

namespace {
const std::vector<double> kCornSize = {4.25e-3, 4.75e-3, 5.25e-3, 5.75e-3};
const std::vector<double> kCornE50 = {527.93, 396.41, 341.21, 220.79};  // Table 5
}  // namespace

TEST(MedianEnergyFit, ExactModelRecovered) {
  // Medians computed from eq. (4) itself at 6 sizes: all three free
  // parameters are recovered to round-off.
  TavaresParams p;
  p.e_inf = 26.87, p.d0 = 12.56e-3, p.phi = 2.75, p.k_p = 53.43e6, p.k_st = 230e9;
  std::vector<double> d, e;
  for (double s : {2e-3, 3e-3, 4.5e-3, 6e-3, 9e-3, 14e-3}) d.push_back(s), e.push_back(medianFractureEnergy(p, s));
  const MedianEnergyFit f = fitMedianEnergy(d, e, {53.43e6, 230e9, {}, {}, {}});
  EXPECT_NEAR(f.e_inf.value / 26.87, 1, 1e-7);
  EXPECT_NEAR(f.d0.value / 12.56e-3, 1, 1e-7);
  EXPECT_NEAR(f.phi.value / 2.75, 1, 1e-7);
  EXPECT_TRUE(f.identifiable);
}

TEST(MedianEnergyFit, CornTable5ReproducesTable6WithEInfGiven) {
  // With e_inf fixed at Table 6's 26.87 J/kg (k_p 53.43 MPa, k_st 230 GPa),
  // the two-parameter fit to Table 5's medians gives d0 = 12.39 mm and
  // phi = 2.743: Table 6's 12.56 mm and 2.75 within 2 % and 0.5 %. The
  // remaining difference is the assumed class sizes: Table 6's own
  // parameters miss Table 5's medians by up to 16 %, so the paper's fit
  // cannot have used exactly these points.
  const MedianEnergyFit f = fitMedianEnergy(kCornSize, kCornE50, {53.43e6, 230e9, 26.87, {}, {}});
  EXPECT_NEAR(f.d0.value / 12.56e-3, 1, 0.02);
  EXPECT_NEAR(f.phi.value / 2.75, 1, 0.005);
  EXPECT_GE(f.rSquared, 0.9);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(f.predicted[i] / kCornE50[i], 1, 0.13) << i;
  // The intervals cover Table 6.
  EXPECT_LT(f.d0.lower, 12.56e-3);
  EXPECT_GT(f.d0.upper, 12.56e-3);
  EXPECT_LT(f.phi.lower, 2.75);
  EXPECT_GT(f.phi.upper, 2.75);
}

TEST(MedianEnergyFit, CornAllFreeFitsBetterButIsNotIdentifiable) {
  // Three free parameters on four medians: the least-squares optimum has a
  // smaller SSE than Table 6's parameters, but lies on the power-law ridge
  // (d0 >> d), which the fit must say.
  const MedianEnergyFit f = fitMedianEnergy(kCornSize, kCornE50, {53.43e6, 230e9, {}, {}, {}});
  TavaresParams t6;
  t6.e_inf = 26.87, t6.d0 = 12.56e-3, t6.phi = 2.75, t6.k_p = 53.43e6, t6.k_st = 230e9;
  double sse6 = 0;
  for (std::size_t i = 0; i < 4; ++i) sse6 += std::pow(medianFractureEnergy(t6, kCornSize[i]) - kCornE50[i], 2);
  EXPECT_LT(f.sse, sse6);
  EXPECT_GE(f.rSquared, 0.9);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(f.predicted[i] / kCornE50[i], 1, 0.12) << i;  // measured 11.4 % at worst
  EXPECT_FALSE(f.identifiable);
}

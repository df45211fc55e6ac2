// grist::calibrate::GaussianProcess (issue 13): interpolation, prediction of
// smooth closed-form functions, the predictive variance, and the fitted noise.
#include <gtest/gtest.h>

#include <cmath>

#include "grist/calibrate/gaussian_process.hpp"
#include "grist/core/error.hpp"
#include "grist/core/random.hpp"

using namespace grist::calibrate;

namespace {
double f1(double x) { return std::sin(2 * M_PI * x) + 0.5 * x; }
double f2(const std::vector<double>& x) { return std::sin(3 * x[0]) * std::cos(2 * x[1]) + x[0] * x[1]; }
double gaussian(grist::RandomStream& r) {  // Box-Muller
  return std::sqrt(-2 * std::log(r.open01())) * std::cos(2 * M_PI * r.uniform());
}
}  // namespace

TEST(Matern52, ClosedForm) {
  EXPECT_DOUBLE_EQ(matern52(0), 1);
  const double r = 0.7, s = std::sqrt(5.0) * r;
  EXPECT_NEAR(matern52(r), (1 + s + 5 * r * r / 3) * std::exp(-s), 1e-15);
}

TEST(GaussianProcess, InterpolatesNoiseFreeDataAndPredictsASmooth1DFunction) {
  std::vector<std::vector<double>> x;
  std::vector<double> y;
  for (int i = 0; i <= 12; ++i) x.push_back({i / 12.0}), y.push_back(f1(i / 12.0));
  const GaussianProcess gp = GaussianProcess::fit(x, y);
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_NEAR(gp.predict(x[i]).mean, y[i], 1e-4);  // range of f1 is ~2.4
    EXPECT_LT(gp.predict(x[i]).variance, 1e-6);
  }
  double worst = 0;
  for (int i = 0; i <= 200; ++i) worst = std::max(worst, std::abs(gp.predict({i / 200.0}).mean - f1(i / 200.0)));
  EXPECT_LT(worst, 5e-3);  // 0.2 % of the range between nodes 1/12 apart
}

TEST(GaussianProcess, PredictsASmooth2DFunctionAwayFromData) {
  std::vector<std::vector<double>> x;
  std::vector<double> y;
  for (int i = 0; i <= 6; ++i)
    for (int j = 0; j <= 6; ++j) x.push_back({i / 6.0, j / 6.0}), y.push_back(f2(x.back()));
  const GaussianProcess gp = GaussianProcess::fit(x, y);
  grist::RandomStream r(3);
  double worst = 0;
  for (int k = 0; k < 300; ++k) {
    const std::vector<double> p = {r.uniform(), r.uniform()};
    worst = std::max(worst, std::abs(gp.predict(p).mean - f2(p)));
  }
  EXPECT_LT(worst, 1e-2);  // 0.6 % of the range (~1.7) on a 7 x 7 grid; 6.8e-3 measured
}

TEST(GaussianProcess, VarianceIsTheNoiseAtDataAndGrowsAwayFromIt) {
  // Noisy data with a gap in [0.4, 0.6]: a new run at a training point
  // scatters by about the noise, the latent variance is largest in the gap.
  grist::RandomStream r(11);
  std::vector<std::vector<double>> x;
  std::vector<double> y;
  const double sigma = 0.05;
  for (int i = 0; i <= 30; ++i) {
    const double xi = i / 30.0;
    if (xi > 0.4 && xi < 0.6) continue;
    x.push_back({xi}), y.push_back(f1(xi) + sigma * gaussian(r));
  }
  const GaussianProcess gp = GaussianProcess::fit(x, y);
  const double noise = gp.hyperparameters().noiseVariance;
  const GpPrediction atData = gp.predict({0.2}), inGap = gp.predict({0.5});
  EXPECT_GE(atData.noisyVariance, noise);
  EXPECT_LT(atData.noisyVariance, 1.5 * noise);  // the latent part is a fraction of the noise there
  EXPECT_GT(inGap.variance, 3 * atData.variance);
  EXPECT_NEAR(gp.covariance({0.5}, {0.5}), inGap.variance, 1e-12 + 1e-9 * inGap.variance);
}

TEST(GaussianProcess, FittedNoiseMatchesTheKnownScatter) {
  // 20 points, 3 repeats each, Gaussian scatter of sd 0.1 on a smooth function.
  for (double sigma : {0.1, 0.02}) {
    grist::RandomStream r(5);
    std::vector<std::vector<double>> x;
    std::vector<double> y;
    for (int i = 0; i < 20; ++i)
      for (int k = 0; k < 3; ++k) x.push_back({i / 19.0}), y.push_back(f1(i / 19.0) + sigma * gaussian(r));
    const GaussianProcess gp = GaussianProcess::fit(x, y);
    const double fitted = std::sqrt(gp.hyperparameters().noiseVariance);
    SCOPED_TRACE(sigma);
    EXPECT_GT(fitted, sigma / 1.3);
    EXPECT_LT(fitted, sigma * 1.3);
  }
}

TEST(GaussianProcess, BadDataIsAnError) {
  EXPECT_THROW(GaussianProcess::fit({{0.1}}, {1.0}), grist::Error);
  EXPECT_THROW(GaussianProcess::fit({{0.1}, {0.2}}, {1.0, std::nan("")}), grist::Error);
  EXPECT_THROW(GaussianProcess::fit({{0.1}, {0.2, 0.3}}, {1.0, 2.0}), grist::Error);
}

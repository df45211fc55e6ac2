// Levenberg-Marquardt with covariance, the Student-t quantile and the shared
// rupture rule (grist/analysis/least_squares.hpp, rupture_point.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "grist/analysis/least_squares.hpp"
#include "grist/analysis/rupture_point.hpp"

using namespace grist;

TEST(StudentT, QuantilesMatchPublishedTables) {
  // Two-sided 95 % critical values (Abramowitz & Stegun Table 26.10).
  EXPECT_NEAR(studentTQuantile(0.975, 1), 12.7062047, 1e-6);
  EXPECT_NEAR(studentTQuantile(0.975, 2), 4.30265273, 1e-7);
  EXPECT_NEAR(studentTQuantile(0.975, 10), 2.22813885, 1e-7);
  EXPECT_NEAR(studentTQuantile(0.975, 1000), 1.96233908, 1e-7);
  EXPECT_NEAR(studentTQuantile(0.025, 10), -2.22813885, 1e-7);
}

TEST(LeastSquares, StraightLineMatchesClosedForm) {
  // y = a + b x: the least-squares estimates and their standard errors have
  // closed forms (ordinary linear regression), which LM must reproduce.
  const std::vector<double> x = {0, 1, 2, 3, 4, 5}, y = {1.1, 2.9, 5.2, 7.1, 8.8, 11.2};
  const ResidualFunction r = [&](const std::vector<double>& p, std::vector<double>& res) {
    for (std::size_t i = 0; i < x.size(); ++i) res[i] = p[0] + p[1] * x[i] - y[i];
  };
  const LeastSquaresResult f = levenbergMarquardt(r, x.size(), {0, 0});
  double n = 6, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i];
  const double b = (n * sxy - sx * sy) / (n * sxx - sx * sx), a = (sy - b * sx) / n;
  double sse = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sse += std::pow(a + b * x[i] - y[i], 2);
  const double s2 = sse / (n - 2), sxxc = sxx - sx * sx / n;
  EXPECT_NEAR(f.x[0], a, 1e-7);  // LM stops on the relative SSE reduction; 1e-7 << the standard errors (~0.1)
  EXPECT_NEAR(f.x[1], b, 1e-7);  // LM stops on the relative SSE reduction; 1e-7 << the standard errors (~0.1)
  EXPECT_NEAR(f.sse, sse, 1e-12);
  EXPECT_EQ(f.dof, 4);
  EXPECT_NEAR(f.standardError[1], std::sqrt(s2 / sxxc), 1e-7);
  EXPECT_NEAR(f.standardError[0], std::sqrt(s2 * (1 / n + sx * sx / n / n / sxxc)), 1e-7);
  const FittedParameter p = fittedParameter(f, 1);
  EXPECT_NEAR(p.upper - p.value, 2.77644511 * std::sqrt(s2 / sxxc), 1e-6);  // t_{0.975, 4}
}

TEST(RupturePoint, FirstDropBelowRunningPeak) {
  // Peak 10 at index 2; 8 is above 0.7 x 10, 6.5 below: rupture at the peak.
  const std::vector<double> f = {0, 5, 10, 8, 9, 6.5, 12};
  EXPECT_EQ(rupturePoint(f, 0, 0.3), 2u);
  EXPECT_EQ(rupturePoint(f, 0, 0.5), f.size());  // never below 5
  const std::vector<double> d = {0, 1, 2, 3, 4, 5, 6};
  EXPECT_DOUBLE_EQ(workIntegral(d, f, 0, 2), 2.5 + 7.5);
}

// grist::calibrate::bayesianCalibrate (issue 13) against linear "simulators"
// whose posterior is Gaussian in closed form (uniform prior on the box, a
// Gaussian lab uncertainty, a surrogate that reproduces a linear response).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "grist/calibrate/bayesian.hpp"
#include "grist/core/error.hpp"

using namespace grist::calibrate;

namespace {

// y1 = x1 + 0.2 x2 + 0.1 (lab 0.7 +- 0.02): z = x1 + 0.2 x2 is N(0.6, 0.02^2)
// a posteriori, and the lines z = const cross the whole box for z within
// 0.6 +- 0.08, so the uniform prior does not truncate it. One target cannot
// tell x1 from x2 along those lines (the ridge): x2 stays uniform.
// y2 = x2 (lab 0.3 +- 0.02) breaks the ridge: x2 ~ N(0.3, 0.02^2) and
// x1 = z - 0.2 x2 ~ N(0.54, 0.02^2 + 0.2^2 0.02^2).
std::vector<double> linear(const std::vector<double>& x) { return {x[0] + 0.2 * x[1] + 0.1, x[1]}; }

struct Counting {
  int calls = 0;
  std::size_t targets = 2;
  BatchMeasure measure() {
    return [this](const std::vector<std::vector<double>>& points) {
      std::vector<std::vector<double>> out;
      for (const auto& p : points) {
        std::vector<double> y = linear(p);
        y.resize(targets);
        out.push_back(y), ++calls;
      }
      return out;
    };
  }
};

double meanOf(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / v.size();
}
double sdOf(const std::vector<double>& v) {
  const double m = meanOf(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / (v.size() - 1));
}

}  // namespace

TEST(Bayesian, OneTargetIdentifiesOnlyItsCombinationOfParameters) {
  Counting sim;
  sim.targets = 1;
  BayesianOptions o;
  o.initialPoints = 12;
  o.maxPoints = 20;
  o.posteriorSamples = 4000;
  const BayesianResult r = bayesianCalibrate(2, {{0.7, 0.02}}, sim.measure(), o);
  std::vector<double> z, x2;
  for (const auto& p : r.posterior.sample) z.push_back(p[0] + 0.2 * p[1]), x2.push_back(p[1]);
  EXPECT_NEAR(meanOf(z), 0.6, 0.1 * 0.02);        // the mean to a tenth of the sd
  EXPECT_NEAR(sdOf(z), 0.02, 0.05 * 0.02);        // the sd to 5 %
  EXPECT_GT(r.posterior.sd[1], 0.25);             // uniform on [0,1]: 0.289
  EXPECT_GT(r.posterior.upper95[1] - r.posterior.lower95[1], 0.85);  // uniform: 0.95
  // Along the ridge x1 and x2 trade off: x1 = z - 0.2 x2, correlation -0.2 * 0.289 / sd(x1)
  EXPECT_LT(r.posterior.correlation[0][1], -0.8);
}

TEST(Bayesian, ASecondTargetBreaksTheRidge) {
  Counting sim;
  BayesianOptions o;
  o.initialPoints = 12;
  o.maxPoints = 24;
  o.posteriorSamples = 4000;
  const BayesianResult r = bayesianCalibrate(2, {{0.7, 0.02}, {0.3, 0.02}}, sim.measure(), o);
  const std::vector<double> truth = {0.54, 0.3}, sd = {std::sqrt(0.02 * 0.02 + 0.04 * 0.04 * 0.02 * 0.02 / 0.04), 0.02};
  for (int j = 0; j < 2; ++j) {
    SCOPED_TRACE(j);
    EXPECT_LT(r.posterior.lower95[j], truth[j]);
    EXPECT_GT(r.posterior.upper95[j], truth[j]);
    // Width of a Gaussian 95 % interval, 3.92 sd, to 15 % (importance sampling of a 0.1 x 0.1 spot).
    EXPECT_NEAR(r.posterior.upper95[j] - r.posterior.lower95[j], 3.92 * sd[j], 0.15 * 3.92 * sd[j]);
    EXPECT_NEAR(r.posterior.mean[j], truth[j], 0.2 * sd[j]);
  }
  EXPECT_LE(sim.calls, 24);
}

TEST(Bayesian, RefinementNarrowsTheIntervalsAndStopsOnTolerance) {
  // A curved response that 4 initial points cannot pin down; the truth is
  // x = (0.5, 0.3), where y1 = sin(1.5) + 0.045 and y2 = 1.15 exp(0.3).
  int calls = 0;
  const BatchMeasure m = [&](const std::vector<std::vector<double>>& points) {
    std::vector<std::vector<double>> out;
    for (const auto& x : points)
      out.push_back({std::sin(3 * x[0]) + 0.5 * x[1] * x[1], std::exp(x[1]) * (1 + 0.3 * x[0])}), ++calls;
    return out;
  };
  BayesianOptions o;
  o.initialPoints = 4;
  o.batch = 3;
  o.maxPoints = 60;
  o.tolerance = 0.01;
  const std::vector<Target> t = {{std::sin(1.5) + 0.045, 0.02}, {1.15 * std::exp(0.3), 0.02}};
  const BayesianResult r = bayesianCalibrate(2, t, m, o);
  ASSERT_GE(r.rounds.size(), 3u);
  EXPECT_EQ(r.stop, "tolerance");
  EXPECT_LT(calls, 60);
  EXPECT_EQ(r.rounds.back().totalPoints, calls);
  const std::vector<double> truth = {0.5, 0.3};
  for (int j = 0; j < 2; ++j) {
    EXPECT_LT(r.rounds.back().intervalWidths[j], 0.5 * r.rounds.front().intervalWidths[j]);
    EXPECT_LT(r.posterior.lower95[j], truth[j]);
    EXPECT_GT(r.posterior.upper95[j], truth[j]);
  }
  // The stop rule: the last two rounds' interval ends within the tolerance,
  // and the round before them moved more (else it would have stopped there).
  const BayesianRound &a = r.rounds[r.rounds.size() - 2], &b = r.rounds.back();
  for (int j = 0; j < 2; ++j) {
    EXPECT_LT(std::abs(a.lower95[j] - b.lower95[j]), o.tolerance);
    EXPECT_LT(std::abs(a.upper95[j] - b.upper95[j]), o.tolerance);
  }
  const BayesianRound& c = r.rounds[r.rounds.size() - 3];
  double moved = 0;
  for (int j = 0; j < 2; ++j)
    moved = std::max({moved, std::abs(c.lower95[j] - a.lower95[j]), std::abs(c.upper95[j] - a.upper95[j])});
  EXPECT_GE(moved, o.tolerance);
}

TEST(Bayesian, SameSeedSameResultAndResumeRetracesWithoutRemeasuring) {
  BayesianOptions o;
  o.initialPoints = 6;
  o.batch = 3;
  o.maxPoints = 15;
  o.posteriorSamples = 500;
  Counting a, b, c;
  const BayesianResult ra = bayesianCalibrate(2, {{0.7, 0.02}, {0.3, 0.02}}, a.measure(), o);
  const BayesianResult rb = bayesianCalibrate(2, {{0.7, 0.02}, {0.3, 0.02}}, b.measure(), o);
  EXPECT_EQ(ra.posterior.sample, rb.posterior.sample);  // bit for bit
  EXPECT_EQ(ra.posterior.mean, rb.posterior.mean);
  ASSERT_EQ(ra.data.size(), rb.data.size());
  for (std::size_t i = 0; i < ra.data.size(); ++i) EXPECT_EQ(ra.data[i].point, rb.data[i].point);
  // Resumed from the first 9 points, it measures only the rest and ends the same.
  const std::vector<MeasuredPoint> first(ra.data.begin(), ra.data.begin() + 9);
  const BayesianResult rc = bayesianCalibrate(2, {{0.7, 0.02}, {0.3, 0.02}}, c.measure(), o, first);
  EXPECT_EQ(c.calls, a.calls - 9);
  EXPECT_EQ(rc.posterior.sample, ra.posterior.sample);
  // A different seed is a different design.
  o.seed = 2;
  Counting e;
  const BayesianResult re = bayesianCalibrate(2, {{0.7, 0.02}, {0.3, 0.02}}, e.measure(), o);
  EXPECT_NE(re.data[0].point, ra.data[0].point);
}

TEST(Bayesian, BadOptionsAreErrorsNamingTheKey) {
  auto keyOf = [](BayesianOptions o) -> std::string {
    try {
      checkBayesianOptions(o, 2);
    } catch (const grist::Error& e) {
      return e.where().key;
    }
    return "no error";
  };
  BayesianOptions o;
  o.initialPoints = 1;
  EXPECT_EQ(keyOf(o), "method.initial_points");
  o = {};
  o.maxPoints = 5;
  EXPECT_EQ(keyOf(o), "method.max_points");
  o = {};
  o.tolerance = 0;
  EXPECT_EQ(keyOf(o), "method.tolerance");
  o = {};
  o.batch = 0;
  EXPECT_EQ(keyOf(o), "method.batch");
  EXPECT_EQ(keyOf(BayesianOptions{}), "no error");
}

// grist::calibrate::optimise (issue 13): closed-form "simulators" whose
// misfit minimum is known, the run budget, NaN runs, resume and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "grist/calibrate/optimise.hpp"
#include "grist/core/error.hpp"

using namespace grist::calibrate;

namespace {

// A simulator evaluated point by point; counts the points it is asked for.
struct Simulator {
  std::function<std::vector<double>(const std::vector<double>&)> y;
  int calls = 0;
  BatchMeasure measure() {
    return [this](const std::vector<std::vector<double>>& points) {
      std::vector<std::vector<double>> out;
      for (const auto& p : points) out.push_back(y(p)), ++calls;
      return out;
    };
  }
};

// Rosenbrock as a two-target misfit: y1 = 10 (b - a^2), y2 = 1 - a with lab
// values 0 +- 1 gives 100 (b - a^2)^2 + (1 - a)^2, minimum 0 at a = b = 1;
// (a, b) = 3 x - 1.5 puts it at x = (5/6, 5/6) in the unit box.
Simulator rosenbrock() {
  return {[](const std::vector<double>& x) {
            const double a = 3 * x[0] - 1.5, b = 3 * x[1] - 1.5;
            return std::vector<double>{10 * (b - a * a), 1 - a};
          },
          0};
}
const std::vector<Target> kRosenbrockTargets = {{0, 1, 1}, {0, 1, 1}};

}  // namespace

TEST(Misfit, WeightedSquaresAndMissingPenalty) {
  const std::vector<Target> t = {{1.0, 0.5, 2.0}, {10.0, 2.0, 1.0}};
  // 2 ((2 - 1)/0.5)^2 + 1 ((6 - 10)/2)^2 = 8 + 4
  EXPECT_DOUBLE_EQ(weightedMisfit({2.0, 6.0}, t), 12.0);
  EXPECT_DOUBLE_EQ(weightedMisfit({2.0, std::nan("")}, t), 8.0 + kMissingTargetPenalty);
}

TEST(Optimise, QuadraticRecoversItsMinimumWithEachAlgorithm) {
  // y_i = x_i against lab values c_i: misfit sum ((x_i - c_i)/u)^2, minimum at c.
  const std::vector<double> c = {0.23, 0.71, 0.55};
  for (OptimiseAlgorithm a : {OptimiseAlgorithm::Bobyqa, OptimiseAlgorithm::NelderMead, OptimiseAlgorithm::Global}) {
    Simulator sim{[](const std::vector<double>& x) { return x; }, 0};
    OptimiseOptions o;
    o.algorithm = a;
    o.maxRuns = a == OptimiseAlgorithm::Global ? 1500 : 400;
    o.xtolRel = 1e-7;
    o.ftolAbs = 0;
    const OptimiseResult r = optimise(3, {{c[0], 0.1}, {c[1], 0.1}, {c[2], 0.1}}, sim.measure(), o);
    SCOPED_TRACE(optimiseAlgorithmName(a));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.bestPoint[i], c[i], 1e-4);
    EXPECT_LT(r.bestMisfit, 1e-5);
    EXPECT_EQ(r.runsUsed, static_cast<int>(r.history.size()));
    EXPECT_LE(r.runsUsed, o.maxRuns);
    EXPECT_EQ(r.bestValues, r.bestPoint);  // the measurements at the best point
  }
}

TEST(Optimise, RosenbrockRecoversItsMinimum) {
  for (OptimiseAlgorithm a : {OptimiseAlgorithm::Bobyqa, OptimiseAlgorithm::Global}) {
    Simulator sim = rosenbrock();
    OptimiseOptions o;
    o.algorithm = a;
    o.maxRuns = 3000;
    o.xtolRel = 1e-9;
    o.ftolAbs = 1e-14;
    const OptimiseResult r = optimise(2, kRosenbrockTargets, sim.measure(), o);
    SCOPED_TRACE(optimiseAlgorithmName(a));
    EXPECT_NEAR(r.bestPoint[0], 5.0 / 6.0, 1e-4);
    EXPECT_NEAR(r.bestPoint[1], 5.0 / 6.0, 1e-4);
    EXPECT_LT(r.bestMisfit, 1e-6);
    EXPECT_NE(r.stop, OptimiseStop::MaxRuns);
  }
}

TEST(Optimise, StopsOnTheRunBudget) {
  Simulator sim = rosenbrock();
  OptimiseOptions o;
  o.maxRuns = 17;
  o.xtolRel = 0;
  o.ftolAbs = 0;
  for (OptimiseAlgorithm a : {OptimiseAlgorithm::Bobyqa, OptimiseAlgorithm::NelderMead, OptimiseAlgorithm::Global}) {
    sim.calls = 0;
    o.algorithm = a;
    const OptimiseResult r = optimise(2, kRosenbrockTargets, sim.measure(), o);
    SCOPED_TRACE(optimiseAlgorithmName(a));
    EXPECT_EQ(r.runsUsed, 17);
    EXPECT_LE(sim.calls, 17);
    EXPECT_EQ(r.stop, OptimiseStop::MaxRuns);
  }
}

TEST(Optimise, ResumeFromHalfTheHistoryRetracesThePath) {
  for (OptimiseAlgorithm a : {OptimiseAlgorithm::Bobyqa, OptimiseAlgorithm::Global}) {
    SCOPED_TRACE(optimiseAlgorithmName(a));
    OptimiseOptions o;
    o.algorithm = a;
    o.maxRuns = 80;
    o.seed = 42;
    Simulator first = rosenbrock();
    const OptimiseResult full = optimise(2, kRosenbrockTargets, first.measure(), o);
    ASSERT_EQ(full.runsUsed, 80);
    const std::vector<OptimiseEvaluation> half(full.history.begin(), full.history.begin() + 40);
    Simulator second = rosenbrock();
    const OptimiseResult resumed = optimise(2, kRosenbrockTargets, second.measure(), o, half);
    ASSERT_EQ(resumed.history.size(), full.history.size());
    for (std::size_t i = 0; i < full.history.size(); ++i) {
      EXPECT_EQ(resumed.history[i].point, full.history[i].point) << i;  // bit for bit
      EXPECT_EQ(resumed.history[i].misfit, full.history[i].misfit) << i;
    }
    // Only the distinct points that the first half does not hold were measured.
    std::set<std::vector<double>> seen;
    for (std::size_t i = 0; i < 40; ++i) seen.insert(full.history[i].point);
    int fresh = 0;
    for (std::size_t i = 40; i < full.history.size(); ++i) fresh += seen.insert(full.history[i].point).second;
    EXPECT_EQ(second.calls, fresh);
    EXPECT_EQ(resumed.runsMeasured, second.calls);
    EXPECT_GE(second.calls, 30);  // the second half is mostly new points, so the count above tests something
  }
}

TEST(Optimise, RunsWithoutAValueArePenalisedNotFatal) {
  // The "simulation" fails (NaN) for x > 0.6, where BOBYQA's first steps from
  // the centre go; the minimum at 0.3 is still found, and every failed point
  // carries exactly the documented penalty.
  Simulator sim{[](const std::vector<double>& x) {
                  return std::vector<double>{x[0] > 0.6 ? std::nan("") : x[0]};
                },
                0};
  OptimiseOptions o;
  o.maxRuns = 200;
  const OptimiseResult r = optimise(1, {{0.3, 0.1, 1}}, sim.measure(), o);
  EXPECT_NEAR(r.bestPoint[0], 0.3, 1e-3);
  int failed = 0;
  for (const OptimiseEvaluation& e : r.history)
    if (std::isnan(e.values[0])) {
      ++failed;
      EXPECT_DOUBLE_EQ(e.misfit, kMissingTargetPenalty);
    }
  EXPECT_GE(failed, 1);
}

TEST(Optimise, AnAbortFromTheMeasurementPropagates) {
  int n = 0;
  const BatchMeasure m = [&](const std::vector<std::vector<double>>& p) {
    if (++n == 5) throw std::runtime_error("study interrupted");
    return std::vector<std::vector<double>>(p.size(), std::vector<double>{p[0][0]});
  };
  EXPECT_THROW(
      {
        try {
          optimise(1, {{0.3, 0.1}}, m, OptimiseOptions{});
        } catch (const std::runtime_error& e) {
          EXPECT_STREQ(e.what(), "study interrupted");
          throw;
        }
      },
      std::runtime_error);
}

TEST(Optimise, BadOptionsAreErrorsNamingTheKey) {
  auto keyOf = [](auto f) -> std::string {
    try {
      f();
    } catch (const grist::Error& e) {
      return e.where().key;
    }
    return "no error";
  };
  EXPECT_EQ(keyOf([] { optimiseAlgorithmFromName("newton"); }), "method.algorithm");
  OptimiseOptions o;
  o.maxRuns = 0;
  EXPECT_EQ(keyOf([&] { checkOptimiseOptions(o, 2); }), "method.max_runs");
  o = {};
  o.start = {0.5};
  EXPECT_EQ(keyOf([&] { checkOptimiseOptions(o, 2); }), "method.start");
  o.start = {0.5, 1.5};
  EXPECT_EQ(keyOf([&] { checkOptimiseOptions(o, 2); }), "method.start");
  o = {};
  o.xtolRel = -1;
  EXPECT_EQ(keyOf([&] { checkOptimiseOptions(o, 2); }), "method.xtol_rel");
  const BatchMeasure m = [](const std::vector<std::vector<double>>& p) {
    return std::vector<std::vector<double>>(p.size(), std::vector<double>{0.0});
  };
  EXPECT_EQ(keyOf([&] { optimise(1, {{0.3, 0.0}}, m, OptimiseOptions{}); }), "targets[0].uncertainty");
  // A measurement of the wrong shape (2 values for 1 target) is an error too.
  const BatchMeasure wrong = [](const std::vector<std::vector<double>>& p) {
    return std::vector<std::vector<double>>(p.size(), std::vector<double>{0.0, 1.0});
  };
  EXPECT_EQ(keyOf([&] { optimise(1, {{0.3, 0.1}}, wrong, OptimiseOptions{}); }), "method");
}

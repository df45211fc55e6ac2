#include "grist/calibrate/objective.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace grist::calibrate {

double normalisedDeviation(double y, const LabValue& t) { return std::abs(y - t.value) / t.uncertainty; }

double weightedSquares(const std::vector<double>& y, const std::vector<LabValue>& targets) {
  double s = 0;
  for (std::size_t t = 0; t < targets.size(); ++t) {
    if (std::isnan(y[t])) return std::numeric_limits<double>::quiet_NaN();
    s += weightedSquare(y[t], targets[t]);
  }
  return s;
}

std::vector<double> multiplicativeCriterion(const std::vector<std::vector<double>>& y,
                                            const std::vector<LabValue>& targets) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::size_t m = targets.size();
  std::vector<double> lo(m, std::numeric_limits<double>::infinity()), hi(m, -std::numeric_limits<double>::infinity());
  const auto complete = [&](const std::vector<double>& p) {
    return std::none_of(p.begin(), p.end(), [](double v) { return std::isnan(v); });
  };
  for (const auto& p : y)
    if (complete(p))
      for (std::size_t t = 0; t < m; ++t) {
        const double d = normalisedDeviation(p[t], targets[t]);
        lo[t] = std::min(lo[t], d), hi[t] = std::max(hi[t], d);
      }
  std::vector<double> k;
  for (const auto& p : y) {
    if (!complete(p)) {
      k.push_back(nan);
      continue;
    }
    double prod = 1;
    for (std::size_t t = 0; t < m; ++t) {
      const double span = hi[t] - lo[t];
      // seed 002 eq. (24): (F - F_min) / (F_max - F_min), one factor per criterion
      const double f = span > 0 ? (normalisedDeviation(p[t], targets[t]) - lo[t]) / span : 1.0;
      prod *= std::pow(f, targets[t].weight);
    }
    k.push_back(prod);
  }
  return k;
}

std::vector<double> objectiveValues(const std::vector<std::vector<double>>& y, const std::vector<LabValue>& targets,
                                    ObjectiveKind kind) {
  if (kind == ObjectiveKind::Multiplicative) return multiplicativeCriterion(y, targets);
  std::vector<double> r;
  for (const auto& p : y) r.push_back(weightedSquares(p, targets));
  return r;
}

}  // namespace grist::calibrate

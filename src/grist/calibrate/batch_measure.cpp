#include "grist/calibrate/batch_measure.hpp"

#include <cmath>
#include <fmt/format.h>

#include "grist/core/error.hpp"

namespace grist::calibrate {

std::vector<std::vector<double>> measureChecked(const BatchMeasure& measure,
                                                const std::vector<std::vector<double>>& points,
                                                std::size_t targets, const std::string& method) {
  std::vector<std::vector<double>> rows = measure(points);
  if (rows.size() != points.size())
    throw Error(SourceLocation{"", 0, "method"}, fmt::format("{} measurements for {} points", points.size(), method),
                fmt::format("{} rows", rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i].size() != targets)
      throw Error(SourceLocation{"", 0, "method"}, fmt::format("{} values per point for {}", targets, method),
                  fmt::format("{} values for point {}", rows[i].size(), i));
  return rows;
}

void checkTargets(const std::vector<Target>& targets) {
  if (targets.empty()) throw Error(SourceLocation{"", 0, "targets"}, "one target at least", "none");
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const Target& t = targets[i];
    if (!std::isfinite(t.value))
      throw Error(SourceLocation{"", 0, fmt::format("targets[{}].value", i)}, "a finite number", fmt::format("{}", t.value));
    if (!(std::isfinite(t.uncertainty) && t.uncertainty > 0))
      throw Error(SourceLocation{"", 0, fmt::format("targets[{}].uncertainty", i)}, "a finite number > 0",
                  fmt::format("{}", t.uncertainty));
    if (!(std::isfinite(t.weight) && t.weight >= 0))
      throw Error(SourceLocation{"", 0, fmt::format("targets[{}].weight", i)}, "a finite number >= 0",
                  fmt::format("{}", t.weight));
  }
}

}  // namespace grist::calibrate

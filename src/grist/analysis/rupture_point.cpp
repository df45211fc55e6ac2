#include "grist/analysis/rupture_point.hpp"

namespace grist {

std::size_t rupturePoint(const std::vector<double>& force, std::size_t from, double dropFraction) {
  if (from >= force.size()) return force.size();
  std::size_t peakAt = from;
  double run = force[from];
  for (std::size_t k = from; k < force.size(); ++k) {
    if (force[k] > run) run = force[k], peakAt = k;
    if (force[k] < (1 - dropFraction) * run) return peakAt;
  }
  return force.size();
}

double workIntegral(const std::vector<double>& displacement, const std::vector<double>& force, std::size_t from,
                    std::size_t to) {
  double w = 0;
  for (std::size_t k = from + 1; k <= to && k < force.size(); ++k)
    w += 0.5 * (force[k] + force[k - 1]) * (displacement[k] - displacement[k - 1]);
  return w;
}

}  // namespace grist

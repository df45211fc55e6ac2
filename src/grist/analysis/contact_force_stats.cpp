#include "grist/analysis/contact_force_stats.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "grist/core/constants.hpp"
#include "grist/core/error.hpp"

namespace grist {

namespace {
// Bin of value v among `bins` equal bins on [lo, hi]; hi itself falls in
// the last bin (it is the maximum, which must be counted).
int binOf(double v, double lo, double hi, int bins) {
  if (!(hi > lo)) return 0;
  const int b = static_cast<int>(std::floor((v - lo) / (hi - lo) * bins));
  return std::clamp(b, 0, bins - 1);
}
}  // namespace

ContactForceStats contactForceStats(const std::vector<ContactForceSample>& samples, const Vec3& gravity,
                                    int bins) {
  if (bins < 1) throw Error(fmt::format("contact_forces: bins must be at least 1, found {}", bins));
  ContactForceStats s;
  const Vec3 vertical = directionOf(gravity);
  const bool haveVertical = isFinite(gravity) && norm2(vertical) > 0;
  if (haveVertical) {
    s.orientationEdgesDeg.resize(bins + 1);
    for (int b = 0; b <= bins; ++b) s.orientationEdgesDeg[b] = 90.0 * b / bins;
    s.orientationAll.assign(bins, 0);
    s.orientationStrong.assign(bins, 0);
  }
  s.count = samples.size();
  if (s.count == 0) return s;

  double fmin = samples.front().normalForce;
  s.max = fmin;
  for (const ContactForceSample& c : samples) {
    s.mean += c.normalForce;
    s.max = std::max(s.max, c.normalForce);
    fmin = std::min(fmin, c.normalForce);
  }
  s.mean /= static_cast<double>(s.count);
  double ss = 0;
  std::size_t strong = 0;
  for (const ContactForceSample& c : samples) {
    ss += (c.normalForce - s.mean) * (c.normalForce - s.mean);
    if (c.normalForce > s.mean) ++strong;
  }
  s.std = std::sqrt(ss / static_cast<double>(s.count));
  s.strongFraction = static_cast<double>(strong) / static_cast<double>(s.count);

  if (s.mean > 0) {
    const double lo = std::min(0.0, fmin / s.mean), hi = s.max / s.mean;
    s.histogramEdges.resize(bins + 1);
    for (int b = 0; b <= bins; ++b) s.histogramEdges[b] = lo + (hi - lo) * b / bins;
    s.histogram.assign(bins, 0);
    for (const ContactForceSample& c : samples) ++s.histogram[binOf(c.normalForce / s.mean, lo, hi, bins)];
  }
  if (haveVertical)
    for (const ContactForceSample& c : samples) {
      const Vec3 nrm = directionOf(c.normal);
      if (norm2(nrm) == 0) continue;  // no direction to bin (a degenerate sample)
      // Folded: a normal and its opposite are the same contact direction.
      const double theta = std::acos(std::clamp(std::abs(dot(nrm, vertical)), 0.0, 1.0)) * 180.0 / kPi;
      const int b = binOf(theta, 0.0, 90.0, bins);
      ++s.orientationAll[b];
      if (c.normalForce > s.mean) ++s.orientationStrong[b];
    }
  return s;
}

}  // namespace grist

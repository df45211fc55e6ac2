// Statistics of the normal contact forces of a packing, one frame: mean,
// spread, the strong network (contacts above the mean force, after Radjai et
// al. 1998) and the orientation of contact normals from the vertical, for
// all contacts and for the strong ones (the force-chain analysis of seed
// 003). docs/physics.md "Measurements".
#pragma once
#include <cstddef>
#include <vector>

#include "grist/core/vec3.hpp"

namespace grist {

struct ContactForceSample {
  Vec3 point, normal;  ///< contact point (m) and normal (any length, any sign)
  double normalForce;  ///< N, repulsive positive
};

struct ContactForceStats {
  std::size_t count = 0;
  double mean = 0, std = 0, max = 0;  ///< N; std in the population form (divides by count)
  double strongFraction = 0;          ///< share of contacts with a force above the mean
  /// Histogram of F / mean over `bins` equal bins from min(0, F_min/mean) to
  /// F_max/mean (the last bin closed); empty when count is 0 or mean <= 0.
  std::vector<double> histogramEdges;
  std::vector<long long> histogram;
  /// Angle of the normal from the gravity axis, folded to 0-90 deg, `bins`
  /// equal bins (the last closed at 90). Empty for a zero gravity.
  std::vector<double> orientationEdgesDeg;
  std::vector<long long> orientationAll, orientationStrong;
};

/// Throws grist::Error for bins < 1.
ContactForceStats contactForceStats(const std::vector<ContactForceSample>&, const Vec3& gravity, int bins = 20);

}  // namespace grist

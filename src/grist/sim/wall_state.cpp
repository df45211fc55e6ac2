#include "grist/sim/wall_state.hpp"

#include <algorithm>

namespace grist {

double wallDisplacementSinceBuild(const WallState& w, const Vec3& lo, const Vec3& hi) {
  double worst = 0;
  for (int c = 0; c < 8; ++c) {
    const Vec3 x{(c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z};
    // The material point now at x was at poseAtBuild(pose^-1(x)).
    const Vec3 before = w.poseAtBuild.apply(w.pose.applyInverse(x));
    worst = std::max(worst, norm(x - before));
  }
  return worst;
}

}  // namespace grist

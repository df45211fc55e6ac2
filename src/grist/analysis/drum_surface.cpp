#include "grist/analysis/drum_surface.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>

#include "grist/core/constants.hpp"
#include "grist/core/error.hpp"

namespace grist {

namespace {

void validate(const DrumSurfaceOptions& o) {
  auto bad = [](const std::string& what) { throw Error("dynamic_repose_angle: " + what); };
  if (!isFinite(o.axisPoint)) bad("axis point must be finite");
  if (!isFinite(o.axisDirection) || norm2(directionOf(o.axisDirection)) == 0)
    bad("axis direction must be a finite non-zero vector");
  if (!(std::isfinite(o.slab) && o.slab >= 0))
    bad(fmt::format("slab must be a finite thickness >= 0 (0 = 3 mean diameters), found {}", o.slab));
  if (!(std::isfinite(o.binWidth) && o.binWidth >= 0))
    bad(fmt::format("bin width must be a finite length >= 0 (0 = mean diameter), found {}", o.binWidth));
  if (!(o.lowerFraction >= 0 && o.lowerFraction < o.upperFraction && o.upperFraction <= 1))
    bad(fmt::format("fit band fractions must satisfy 0 <= lower < upper <= 1, found lower {} upper {}",
                    o.lowerFraction, o.upperFraction));
}

}  // namespace

SurfaceAngle drumSurfaceAngle(const ParticleStore& p, const Vec3& gravity, const DrumSurfaceOptions& o) {
  validate(o);
  const GravityFrame F = gravityFrame(gravity);
  const Vec3 a = directionOf(o.axisDirection);
  // "Up" within the drum's cross-section: gravity's part perpendicular to
  // the axis (all of it for a horizontal drum).
  const Vec3 upInPlane = F.up - dot(F.up, a) * a;
  if (norm(upInPlane) < 1e-6)
    throw Error("dynamic_repose_angle: the drum axis is along gravity; a drum turning about the vertical has no "
                "inclined free surface");
  SurfaceAngle res;
  res.zDirection = normalized(upInPlane);
  res.xDirection = cross(a, res.zDirection);
  const std::size_t n = p.size();
  if (n == 0) {
    res.reason = "no particles";
    return res;
  }
  Vec3 mean;
  double diameterSum = 0;
  for (std::size_t i = 0; i < n; ++i) mean += p.position[i], diameterSum += 2 * p.radius[i];
  mean = mean / static_cast<double>(n);
  const double meanDiameter = diameterSum / static_cast<double>(n);
  res.slabCentre = dot(mean - o.axisPoint, a);
  const double half = 0.5 * (o.slab > 0 ? o.slab : 3 * meanDiameter);
  const double bin = o.binWidth > 0 ? o.binWidth : meanDiameter;

  // Highest sphere top per bin across the drum, spheres centred in the slab.
  std::map<long long, ProfilePoint> top;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 w = p.position[i] - o.axisPoint;
    if (std::abs(dot(w, a) - res.slabCentre) > half) continue;
    const double x = dot(w, res.xDirection), z = dot(w, res.zDirection) + p.radius[i];
    const auto b = static_cast<long long>(std::floor(x / bin));
    auto [it, fresh] = top.try_emplace(b, ProfilePoint{x, z, false});
    if (!fresh && z > it->second.z) it->second = {x, z, false};
  }
  // The point is the top itself, at its own x (a bin centre would add a
  // staircase of up to half a bin times the slope).
  for (const auto& [b, q] : top) res.profile.push_back(q);
  if (res.profile.empty()) {
    res.reason = "no particle centre lies in the slab about the drum's mid-plane";
    return res;
  }
  const double x0 = res.profile.front().r, x1 = res.profile.back().r;
  const double lo = x0 + o.lowerFraction * (x1 - x0), hi = x0 + o.upperFraction * (x1 - x0);
  for (ProfilePoint& q : res.profile) q.fitted = q.r >= lo && q.r <= hi;
  res.fit = fitLine(res.profile);
  if (res.fit.points < kDrumMinFitPoints) {
    res.reason = fmt::format("only {} surface points in the fit band (x from {:.6g} to {:.6g} m across the drum); "
                             "at least {} are needed",
                             res.fit.points, lo, hi, kDrumMinFitPoints);
    return res;
  }
  res.angle = slopeAngleDeg(res.fit.slope);
  res.found = true;
  return res;
}

}  // namespace grist

#include "grist/analysis/surface_profile.hpp"

#include <cmath>
#include <fmt/format.h>

#include "grist/core/constants.hpp"
#include "grist/core/error.hpp"

namespace grist {

LineFit fitLine(const std::vector<ProfilePoint>& profile) {
  LineFit f;
  // Centred sums (about the means): the plain sum-of-squares formula loses
  // digits when r is far from the origin compared with its spread.
  double mr = 0, mz = 0;
  for (const ProfilePoint& p : profile)
    if (p.fitted) mr += p.r, mz += p.z, ++f.points;
  if (f.points == 0) return f;
  mr /= f.points;
  mz /= f.points;
  double srr = 0, srz = 0, szz = 0;
  for (const ProfilePoint& p : profile)
    if (p.fitted) {
      const double dr = p.r - mr, dz = p.z - mz;
      srr += dr * dr, srz += dr * dz, szz += dz * dz;
    }
  f.intercept = mz;
  if (f.points < 2 || !(srr > 0)) return f;
  f.slope = srz / srr;
  f.intercept = mz - f.slope * mr;
  // SS_res = szz - slope * srz for the least-squares line.
  const double ssRes = std::max(0.0, szz - f.slope * srz);
  f.r2 = szz > 0 ? 1.0 - ssRes / szz : 1.0;
  return f;
}

GravityFrame gravityFrame(const Vec3& gravity) {
  const Vec3 up = -directionOf(gravity);
  if (!isFinite(gravity) || norm2(up) == 0)
    throw Error(fmt::format("surface measurement: gravity must be a finite non-zero vector, found [{}, {}, {}]",
                            gravity.x, gravity.y, gravity.z));
  int best = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(up[a]) < std::abs(up[best])) best = a;
  Vec3 axis;
  axis[best] = 1;
  GravityFrame f;
  f.up = up;
  f.e1 = normalized(axis - dot(axis, up) * up);
  f.e2 = cross(up, f.e1);
  return f;
}

MeanStd meanAndStd(const std::vector<double>& values) {
  MeanStd m;
  if (values.empty()) return m;
  for (double v : values) m.mean += v;
  m.mean /= static_cast<double>(values.size());
  double ss = 0;
  for (double v : values) ss += (v - m.mean) * (v - m.mean);
  m.std = std::sqrt(ss / static_cast<double>(values.size()));
  return m;
}

double slopeAngleDeg(double slope) { return std::atan(std::abs(slope)) * 180.0 / kPi; }

}  // namespace grist

#include "grist/geometry/surface.hpp"

#include <algorithm>
#include <cmath>

namespace grist {

namespace {

// Below this fraction of the surface's radius a centre counts as on the axis:
// the radial direction is then undefined, and any perpendicular is as close
// as any other, so we pick the deterministic anyPerpendicular(axis).
constexpr double kOnAxisTolerance = 1e-12;

// Split `v` into its component along unit `axis` and a unit radial direction.
// Returns the radial distance rho; `e` is the unit radial direction.
inline double radialFrame(const Vec3& v, const Vec3& axis, double scale, double& along, Vec3& e) {
  along = dot(v, axis);
  const Vec3 radial = v - along * axis;
  const double rho = norm(radial);
  e = rho > kOnAxisTolerance * scale ? radial / rho : anyPerpendicular(axis);
  return rho;
}

// Shared by cylinder and cone: in the meridian plane (rho, z) the lateral
// surface is the generator segment P0 = (rb, 0) -> P1 = (rt, L) of length
// segLen. A cylinder is the special case rb == rt, segLen == L.
bool lateral(const Vec3& base, const Vec3& axis, double rb, double rt, double L, double segLen, int side,
             const Vec3& centre, double reach, SurfaceHit& hit) {
  double z = 0;
  Vec3 e;
  const double rho = radialFrame(centre - base, axis, std::max(rb, rt), z, e);
  const double dr = rt - rb;
  const double invLen = 1.0 / segLen;
  // Parameter of the foot of the perpendicular on the generator.
  const double t = ((rho - rb) * dr + z * L) * invLen * invLen;

  if (t > 0 && t < 1) {
    // Unit meridian normal of the generator pointing towards the axis, and the
    // signed distance of the centre along it (> 0 on the axis side).
    const double nr = -L * invLen, nz = dr * invLen;
    const double s = (rho - rb) * nr + z * nz;
    double sign = 1;  // +1: push towards the axis
    if (side == kSideOutside || (side == kSideBoth && s < 0)) sign = -1;
    const double dist = sign * s;
    if (dist > reach) return false;
    hit.distance = dist;
    hit.normal = sign * (nr * e + nz * axis);
    hit.point = base + (t * L) * axis + (rb + t * dr) * e;
    return true;
  }

  // Beyond an end: the closest point is on the rim circle. Its distance is the
  // true 3D one and always positive, so a centre past an open end is pushed
  // away from the rim edge rather than pulled through it.
  const bool top = t >= 1;
  const double pr = top ? rt : rb, pz = top ? L : 0.0;
  const double dR = rho - pr, dZ = z - pz;
  const double dist = std::sqrt(dR * dR + dZ * dZ);
  if (dist > reach) return false;
  hit.distance = dist;
  hit.point = base + pz * axis + pr * e;
  if (dist > 0) {
    hit.normal = (dR * e + dZ * axis) / dist;
  } else {
    // Centre exactly on the rim: fall back to the lateral normal.
    const double sign = side == kSideOutside ? -1.0 : 1.0;
    hit.normal = sign * (-L * invLen * e + dr * invLen * axis);
  }
  return true;
}

}  // namespace

bool closestPoint(const PlaneSurface& s, const Vec3& centre, double reach, SurfaceHit& hit) {
  const double d = dot(centre - s.point, s.normal);
  if (d > reach) return false;
  hit.distance = d;
  hit.normal = s.normal;
  hit.point = centre - d * s.normal;
  return true;
}

bool closestPoint(const DiscSurface& s, const Vec3& centre, double reach, SurfaceHit& hit) {
  double h = 0;
  Vec3 e;
  const double rho = radialFrame(centre - s.centre, s.normal, s.radius, h, e);
  const Vec3 faceNormal = h >= 0 ? s.normal : -s.normal;  // two-sided: face the centre

  if (rho >= s.innerRadius && rho <= s.radius) {  // above the flat face
    const double dist = std::abs(h);
    if (dist > reach) return false;
    hit.distance = dist;
    hit.normal = faceNormal;
    hit.point = centre - h * s.normal;
    return true;
  }

  // Beside the annulus: closest point on the outer or the inner rim.
  const double rc = rho > s.radius ? s.radius : s.innerRadius;
  const double dR = rho - rc;
  const double dist = std::sqrt(dR * dR + h * h);
  if (dist > reach) return false;
  hit.distance = dist;
  hit.point = s.centre + rc * e;
  hit.normal = dist > 0 ? (dR * e + h * s.normal) / dist : faceNormal;
  return true;
}

bool closestPoint(const CylinderSurface& s, const Vec3& centre, double reach, SurfaceHit& hit) {
  return lateral(s.base, s.axis, s.radius, s.radius, s.length, s.length, s.side, centre, reach, hit);
}

bool closestPoint(const ConeSurface& s, const Vec3& centre, double reach, SurfaceHit& hit) {
  const double dr = s.radiusTop - s.radiusBase;
  const double segLen = std::sqrt(dr * dr + s.length * s.length);
  return lateral(s.base, s.axis, s.radiusBase, s.radiusTop, s.length, segLen, s.side, centre, reach, hit);
}

bool closestPoint(const Surface& s, const Vec3& centre, double reach, SurfaceHit& hit) {
  // A switch on the index with get_if compiles to a jump table with no
  // exception path (std::visit may keep a bad_variant_access branch).
  switch (s.index()) {
    case 0: return closestPoint(*std::get_if<PlaneSurface>(&s), centre, reach, hit);
    case 1: return closestPoint(*std::get_if<DiscSurface>(&s), centre, reach, hit);
    case 2: return closestPoint(*std::get_if<CylinderSurface>(&s), centre, reach, hit);
    case 3: return closestPoint(*std::get_if<ConeSurface>(&s), centre, reach, hit);
    default: return false;
  }
}

}  // namespace grist

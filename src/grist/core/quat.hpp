// Unit quaternion for body orientation: q maps body-frame vectors to the
// world frame, v_world = q v_body q*.
#pragma once
#include <cmath>

#include "grist/core/vec3.hpp"

namespace grist {

struct Quat {
  double w = 1, x = 0, y = 0, z = 0;

  static Quat fromAxisAngle(const Vec3& axis, double angle) {
    const Vec3 a = grist::normalized(axis);
    const double s = std::sin(0.5 * angle);
    return {std::cos(0.5 * angle), a.x * s, a.y * s, a.z * s};
  }
  Vec3 vec() const { return {x, y, z}; }
  Quat conjugate() const { return {w, -x, -y, -z}; }
  double norm() const { return std::sqrt(w * w + x * x + y * y + z * z); }
  Quat normalized() const {
    const double n = norm();
    return {w / n, x / n, y / n, z / n};
  }
  /// Body to world.
  Vec3 rotate(const Vec3& v) const {
    // v' = v + 2 q_v x (q_v x v + w v)
    const Vec3 qv{x, y, z};
    const Vec3 t = cross(qv, v) * 2.0;
    return v + t * w + cross(qv, t);
  }
  /// World to body.
  Vec3 rotateInverse(const Vec3& v) const { return conjugate().rotate(v); }
  /// Column a of the rotation matrix: the body axis a in world coordinates.
  Vec3 axis(int a) const { return rotate(a == 0 ? Vec3{1, 0, 0} : (a == 1 ? Vec3{0, 1, 0} : Vec3{0, 0, 1})); }
};

inline Quat operator*(const Quat& a, const Quat& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

}  // namespace grist

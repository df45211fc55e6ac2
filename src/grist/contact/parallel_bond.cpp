#include "grist/contact/parallel_bond.hpp"

#include <cmath>

#include "grist/core/constants.hpp"

namespace grist {

namespace {
// The part of v in the plane normal to n, scaled back to |v|: the history
// turns with the bond as the contact's tangential spring does.
Vec3 turnInto(const Vec3& v, const Vec3& n) {
  const double before = norm2(v);
  if (before == 0) return v;
  const Vec3 t = v - n * dot(v, n);
  const double after = norm2(t);
  return after > 0 ? t * std::sqrt(before / after) : Vec3{};
}
}  // namespace

BondSection bondSection(double radius) {
  BondSection s;
  s.radius = radius;
  const double r2 = radius * radius;
  s.area = kPi * r2;               // seed 002: A* = pi R*^2
  s.inertia = 0.25 * kPi * r2 * r2;  // I* = pi R*^4 / 4
  s.polar = 0.5 * kPi * r2 * r2;     // J* = pi R*^4 / 2
  return s;
}

void advanceBond(BondLoad& load, const BondMotion& m, const BondSection& s, const BondParams& p, double length0) {
  const Vec3& n = m.normal;
  load.normalForce = p.normalStiffness * s.area * (length0 - m.length);
  load.shearForce = turnInto(load.shearForce, n) - m.shearVelocity * (p.shearStiffness * s.area * m.dt);
  const double twistRate = dot(m.relativeOmega, n);
  const Vec3 bendRate = m.relativeOmega - n * twistRate;
  load.twistMoment -= p.shearStiffness * s.polar * twistRate * m.dt;
  load.bendingMoment = turnInto(load.bendingMoment, n) - bendRate * (p.normalStiffness * s.inertia * m.dt);
}

BondStress bondStress(const BondLoad& load, const BondSection& s) {
  BondStress st;
  st.tensile = -load.normalForce / s.area + norm(load.bendingMoment) * s.radius / s.inertia;  // seed 002 eq. (13)
  st.shear = norm(load.shearForce) / s.area + std::abs(load.twistMoment) * s.radius / s.polar;  // eq. (14)
  return st;
}

BondForces bondForces(const BondLoad& load, const Vec3& normal, double armA, double armB) {
  BondForces f;
  const Vec3 onB = normal * load.normalForce + load.shearForce;
  const Vec3 moment = normal * load.twistMoment + load.bendingMoment;
  f.forceB = onB;
  f.forceA = -onB;
  // The shear force acts at the bond's centre: arm -d_b n from b, +d_a n from a.
  f.torqueB = cross(normal * (-armB), load.shearForce) + moment;
  f.torqueA = cross(normal * armA, -load.shearForce) - moment;
  return f;
}

}  // namespace grist

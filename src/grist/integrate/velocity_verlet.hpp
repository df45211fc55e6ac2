// Velocity Verlet (kick-drift-kick) for spheres: the half kicks of velocity
// and angular velocity by force and torque, and the drift of the position.
// The Simulation's step loop fuses them with its blow-up and skin checks;
// multi-sphere bodies use rigid_rotation.hpp for their rotation.
#pragma once
#include "grist/core/inline.hpp"
#include "grist/core/vec3.hpp"

namespace grist {

/// Half kick: v += F h / m, w += T h / I with h = dt / 2.
GRIST_ALWAYS_INLINE void halfKick(Vec3& v, Vec3& w, const Vec3& f, const Vec3& t, double halfStep, double invMass,
                                  double invInertia) {
  v += f * (halfStep * invMass);
  w += t * (halfStep * invInertia);
}

/// A sphere's kinetic energy, translational and rotational (J).
GRIST_ALWAYS_INLINE double kineticEnergy(const Vec3& v, const Vec3& w, double mass, double inertia) {
  return 0.5 * mass * norm2(v) + 0.5 * norm2(w) * inertia;
}

/// Drift by v dt; returns the displacement.
GRIST_ALWAYS_INLINE Vec3 drift(Vec3& x, const Vec3& v, double dt) {
  const Vec3 dx = v * dt;
  x += dx;
  return dx;
}

}  // namespace grist

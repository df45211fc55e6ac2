// Free rotation of a rigid body by the symplectic splitting of Dullweber,
// Leimkuhler & McLachlan (1997), J. Chem. Phys. 107, 5840 ("DLM"): the
// kinetic energy L_x^2/2I_x + L_y^2/2I_y + L_z^2/2I_z is split into its three
// terms, each an exact rotation about one principal axis, composed
// symmetrically (x/2, y/2, z, y/2, x/2). Second order, time reversible, and
// the world angular momentum is conserved exactly (each sub-step rotates the
// body-frame momentum and the orientation by the same angle); the energy
// error stays bounded, O(dt^2), with no drift.
#pragma once
#include <cmath>

#include "grist/core/quat.hpp"

namespace grist {

/// Rotate about principal axis a for time tau. lb: body-frame angular momentum.
/// sin x and cos x. A sub-step turns a grain by far less than 0.02 rad (a
/// grain spinning at 1,000 rad/s turns 0.01 rad in a 1e-5 s step), where
/// the Taylor series through x^7 and x^8 is exact to the double rounding
/// (the first dropped terms, x^9/9! and x^10/10!, are below 1e-19 of the
/// result): a few multiplications instead of the library's sin and cos,
/// which took a tenth of a multi-sphere run (docs/performance.md).
inline void smallAngleSinCos(double x, double& s, double& c) {
  if (std::abs(x) < 0.02) {
    const double x2 = x * x;
    // Horner form with the coefficients as constants (a division each
    // would cost more than the library call saved).
    s = x * (1 + x2 * (-1.0 / 6 + x2 * (1.0 / 120 + x2 * (-1.0 / 5040))));
    c = 1 + x2 * (-0.5 + x2 * (1.0 / 24 + x2 * (-1.0 / 720 + x2 * (1.0 / 40320))));
  } else {
    s = std::sin(x);
    c = std::cos(x);
  }
}

inline void rotateAboutPrincipal(int a, double tau, Quat& q, Vec3& lb, const Vec3& invI) {
  const double phi = tau * lb[a] * invI[a];
  // The half angle turns the body; the full angle, by the double-angle
  // formulas, the momentum.
  double sh, ch;
  smallAngleSinCos(0.5 * phi, sh, ch);
  const double c = 1 - 2 * sh * sh, s = 2 * sh * ch;
  const int b = (a + 1) % 3, d = (a + 2) % 3;
  // dL_body/dt = L_body x w: the momentum turns by -phi about the axis ...
  const double lbb = lb[b], lbd = lb[d];
  lb[b] = c * lbb + s * lbd;
  lb[d] = -s * lbb + c * lbd;
  // ... and the body by +phi: q <- q * (cos phi/2, sin phi/2 e_a)
  Quat r{ch, 0, 0, 0};
  (a == 0 ? r.x : a == 1 ? r.y : r.z) = sh;
  q = q * r;
}

/// Advance orientation q over dt under zero torque, with world angular momentum l.
inline void freeRotation(Quat& q, const Vec3& l, const Vec3& invI, double dt) {
  Vec3 lb = q.rotateInverse(l);
  rotateAboutPrincipal(0, 0.5 * dt, q, lb, invI);
  rotateAboutPrincipal(1, 0.5 * dt, q, lb, invI);
  rotateAboutPrincipal(2, dt, q, lb, invI);
  rotateAboutPrincipal(1, 0.5 * dt, q, lb, invI);
  rotateAboutPrincipal(0, 0.5 * dt, q, lb, invI);
  q = q.normalized();
}

}  // namespace grist

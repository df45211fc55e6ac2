// One contact evaluated from its geometry, the pair parameters and its
// history: the slots normal (with damping), tangential and rolling composed
// at compile time. Pure function of its inputs apart from the history it owns.
#pragma once
#include <algorithm>
#include <cmath>

#include "grist/contact/contact_history.hpp"
#include "grist/core/inline.hpp"
#include "grist/contact/contact_model.hpp"

namespace grist {

/// Kinematics of one contact between body i and body j (or a wall).
struct ContactGeometry {
  Vec3 normal;         ///< unit, from j towards i: the direction j pushes i
  double overlap = 0;  ///< delta > 0, m
  double overlapRate = 0;  ///< d delta / dt, > 0 while approaching, m/s
  Vec3 tangentialVelocity;  ///< of i relative to j at the contact point, m/s
  Vec3 relativeOmega;  ///< omega_i - omega_j, rad/s
  double radius = 0;   ///< R*, m
  double rollingRadius = 0;  ///< lever arm of rolling resistance, m
  double mass = 0;     ///< m*, kg
  double rollingInertia = 0;  ///< EPSD I_r (Ai et al. 2011 eq. 21), kg m2
  double spinInertia = 0;  ///< (1/I_i + 1/I_j)^-1, kg m2: limits the constant torque
  double dt = 0;
  double invDt = 0;  ///< 1 / dt (a multiply in the hot path instead of a division)
};

struct ContactResult {
  double normalForce = 0;  ///< signed magnitude along `normal` (> 0 repulsive)
  Vec3 tangentialForce;    ///< on i, N
  Vec3 rollingTorque;      ///< on i, N m (j gets the opposite)
};

inline constexpr double kTwoSqrtFiveSixths = 1.8257418583505538;  // 2 sqrt(5/6), seed 002 eq. (1)

/// Rotate a history vector into the current tangent plane, keeping its length,
/// so the spring follows the contact as the pair rotates (LIGGGHTS/LAMMPS practice).
GRIST_ALWAYS_INLINE Vec3 projectKeepLength(const Vec3& h, const Vec3& n) {
  const double before = norm2(h);
  if (before == 0) return h;
  Vec3 p = h - n * dot(h, n);
  const double after = norm2(p);
  if (after == 0) return {};
  return p * std::sqrt(before / after);
}

/// Linear stiffness for the linear models: given, or from the collision time
/// of an undamped-equivalent contact, k = m* (pi^2 + ln^2 e) / t_c^2.
inline double linearStiffness(const PairParams& p, double mEff) {
  if (p.normalStiffness > 0) return p.normalStiffness;
  const double le = std::log(p.restitution);
  return mEff * (9.869604401089358 + le * le) / (p.collisionTime * p.collisionTime);
}

template <NormalModel N, TangentialModel T, RollingModel R>
GRIST_ALWAYS_INLINE ContactResult evaluateContact(const ContactGeometry& g, const PairParams& p, ContactHistory& h) {
  ContactResult out;
  const double d = g.overlap;
  double fn = 0;
  double kn = 0;        // current normal (tangent) stiffness, for EPSD's k_r and the tangential spring
  double dampKind = 0;  // damping parameter used again by the tangential slot
  double sqrtKnM = 0;   // sqrt(S_n m*), Hertz only
  // sqrt(R* d): Hertz's stiffness and Mindlin's share it (one root; the
  // roots and divisions bound the speed of this function).
  [[maybe_unused]] double sqrtRd = 0;
  if constexpr (N == NormalModel::HertzMindlin || T == TangentialModel::Mindlin) sqrtRd = std::sqrt(g.radius * d);
  if constexpr (N == NormalModel::HertzMindlin) {
    // seed 002 eq. (1), (6): F = 4/3 E* sqrt(R*) d^3/2 + 2 sqrt(5/6) beta sqrt(S_n m*) d'
    kn = 2.0 * p.youngsStar * sqrtRd;
    sqrtKnM = p.sqrtTwoYoungsStar * std::sqrt(sqrtRd * g.mass);  // sqrt(S_n m*) with one root
    fn = (2.0 / 3.0) * kn * d + kTwoSqrtFiveSixths * p.beta * sqrtKnM * g.overlapRate;
    dampKind = p.beta;
  } else if constexpr (N == NormalModel::LinearSpringDashpot) {
    // seed 001 eq. (11): F = k d + 2 zeta sqrt(k m*) d'
    kn = linearStiffness(p, g.mass);
    fn = kn * d + 2.0 * p.zeta * std::sqrt(kn * g.mass) * g.overlapRate;
    dampKind = p.zeta;
  } else {
    // Walton & Braun (1986): load along k1, unload along k2 = k1 / e^2 from
    // the largest overlap; no dashpot, the restitution is sqrt(k1/k2) exactly.
    const double k1 = linearStiffness(p, g.mass);
    const double k2 = k1 * p.hystereticRatio;
    if (d >= h.maxOverlap) {
      h.maxOverlap = d;
      fn = k1 * d;
      kn = k1;
    } else {
      const double d0 = h.maxOverlap * (1.0 - k1 / k2);
      const double unload = k2 * (d - d0);
      fn = std::min(k1 * d, unload);
      kn = fn == unload ? k2 : k1;
      // Below d0 the bodies have separated: the law never pulls, whatever the
      // damping mapping (it has no dashpot for `tsuji` to set).
      fn = std::max(fn, 0.0);
    }
  }
  if (p.clipAttraction && fn < 0) fn = 0;
  out.normalForce = fn;
  const double fnCap = fn > 0 ? fn : 0.0;

  if constexpr (T != TangentialModel::None) {
    double kt, gammaT;
    if constexpr (T == TangentialModel::Mindlin) {
      kt = 8.0 * p.shearStar * sqrtRd;  // seed 002 eq. (8)
    } else {
      kt = p.tangentialRatio * kn;
    }
    if constexpr (N == NormalModel::HertzMindlin && T == TangentialModel::Mindlin) {
      // seed 002 eq. (2); sqrt(S_t m*) = sqrt(S_n m*) sqrt(8 G* / 2 E*)
      gammaT = kTwoSqrtFiveSixths * dampKind * sqrtKnM * p.sqrtMindlinRatio;
    } else if constexpr (N == NormalModel::HertzMindlin) {
      gammaT = kTwoSqrtFiveSixths * dampKind * std::sqrt(kt * g.mass);
    } else if constexpr (N == NormalModel::LinearSpringDashpot) {
      gammaT = 2.0 * dampKind * std::sqrt(kt * g.mass);
    } else {
      gammaT = 0;
    }
    Vec3 xi = projectKeepLength(h.shear, g.normal) + g.tangentialVelocity * g.dt;
    Vec3 ft = -(xi * kt) - g.tangentialVelocity * gammaT;
    // Coulomb: the static coefficient caps a sticking spring; once it slides
    // the dynamic one applies until the spring force falls below it again.
    const double mu = h.sliding != 0 ? p.muDynamic : p.muStatic;
    const double ftMag2 = norm2(ft);
    const double cap = mu * fnCap;
    if (ftMag2 > cap * cap) {
      const double ftMag = std::sqrt(ftMag2);
      const double slide = p.muDynamic * fnCap;
      ft = ftMag > 0 ? ft * (slide / ftMag) : Vec3{};
      xi = kt > 0 ? ft * (-1.0 / kt) : Vec3{};  // the spring holds the sliding force
      h.sliding = 1;
    } else {
      h.sliding = 0;
    }
    h.shear = xi;
    out.tangentialForce = ft;
  }

  if constexpr (R == RollingModel::ConstantTorque) {
    // seed 003 Table 1: T = -mu_r F_n R w_rel/|w_rel|. Limited so that it can
    // at most stop the relative rotation within one step: a resistance, never
    // a drive (removes the sign-flip chatter of a body at rest).
    const double w = norm(g.relativeOmega);
    if (w > 0) {
      const double tMax = p.muRolling * fnCap * g.rollingRadius;
      const double tStop = g.spinInertia * w * g.invDt;
      out.rollingTorque = g.relativeOmega * (-std::min(tMax, tStop) / w);
    }
  } else if constexpr (R == RollingModel::Epsd) {
    // Ai et al. (2011) model C, seed 004 eq. (1)-(2): an elastic rolling spring
    // k_r = 2.25 k_n mu_r^2 R*^2 capped at mu_r R F_n, with viscous damping
    // eta_r * 2 sqrt(I_r k_r) while the spring is below its cap.
    const Vec3 wr = g.relativeOmega - g.normal * dot(g.relativeOmega, g.normal);
    const double kr = 2.25 * kn * p.muRolling * p.muRolling * g.radius * g.radius;
    Vec3 mk = projectKeepLength(h.roll, g.normal) - wr * (kr * g.dt);
    const double cap = p.muRolling * fnCap * g.rollingRadius;
    const double mk2 = norm2(mk);
    Vec3 md;
    if (mk2 > cap * cap) {
      mk = mk * (cap / std::sqrt(mk2));
    } else {
      md = wr * (-p.rollingDamping * 2.0 * std::sqrt(g.rollingInertia * kr));
    }
    h.roll = mk;
    out.rollingTorque = mk + md;
  }
  return out;
}

}  // namespace grist

// The parallel bond of a bonded-sphere grain: an elastic beam of circular
// cross-section (radius R) between two spheres that carries a normal force,
// a shear force, a twisting and a bending moment, each built up
// incrementally from the relative motion of the two spheres (Potyondy and
// Cundall 2004, the parallel-bond increments), and that fails at once when
// its largest tensile or shear stress by beam theory passes the material's
// strength (seed 002 eq. (12)-(14)).
//
// Conventions: the bond joins sphere a to sphere b; n is the unit vector
// from a's centre to b's. The normal force is positive in compression; the
// shear force and the moments are the ones on b (a gets their negatives).
// Stiffnesses are per unit area of the bond's cross-section (Pa/m).
#pragma once
#include "grist/core/vec3.hpp"

namespace grist {

/// Cross-section of a bond of radius R: area pi R^2, second moment pi R^4/4,
/// polar moment pi R^4/2 (seed 002, after eq. (14)).
struct BondSection {
  double radius = 0, area = 0, inertia = 0, polar = 0;
};
BondSection bondSection(double radius);

struct BondParams {
  double normalStiffness = 0;  ///< k_n, Pa/m
  double shearStiffness = 0;   ///< k_s, Pa/m
  double tensileStrength = 0;  ///< Pa (seed 002 Table 1)
  double shearStrength = 0;    ///< Pa
};

/// What the bond carries, kept from step to step (the bond's history).
struct BondLoad {
  double normalForce = 0;  ///< N, positive in compression
  Vec3 shearForce;         ///< N, on b, perpendicular to n
  double twistMoment = 0;  ///< N m, on b, about n
  Vec3 bendingMoment;      ///< N m, on b, perpendicular to n
};

/// The relative motion over one step, at the bond's centre.
struct BondMotion {
  Vec3 normal;          ///< unit, a -> b, this step
  double length = 0;    ///< centre distance this step, m
  Vec3 shearVelocity;   ///< of b's bond point relative to a's, perpendicular to n, m/s
  Vec3 relativeOmega;   ///< omega_b - omega_a, rad/s
  double dt = 0;        ///< s
};

/// Advance the load by one step: the normal force from the stretch against
/// the reference length L0 (F_n = k_n A (L0 - L): total, so it cannot
/// drift), the shear force and moments turned with the bond into the new
/// plane normal to n (magnitude kept), then the increments
///   dF_s = -k_s A v_s dt,  dM_t = -k_s J (w_rel . n) dt,
///   dM_b = -k_n I (w_rel - (w_rel . n) n) dt.
void advanceBond(BondLoad& load, const BondMotion& m, const BondSection& s, const BondParams& p, double length0);

/// The largest tensile and shear stress in the bond by beam theory (seed 002
/// eq. (13)-(14)): sigma = -F_n/A + |M_b| R / I, tau = |F_s|/A + |M_t| R / J.
struct BondStress {
  double tensile = 0, shear = 0;  ///< Pa
};
BondStress bondStress(const BondLoad& load, const BondSection& s);

/// Instant failure (seed 002 eq. (12)): either stress above its strength.
inline bool bondFails(const BondStress& st, const BondParams& p) {
  return st.tensile > p.tensileStrength || st.shear > p.shearStrength;
}

/// Force and torque the bond puts on each sphere, given its load, normal and
/// the arms from each centre to the bond's centre (c_a = +d_a n, c_b = -d_b n).
struct BondForces {
  Vec3 forceA, torqueA, forceB, torqueB;
};
BondForces bondForces(const BondLoad& load, const Vec3& normal, double armA, double armB);

}  // namespace grist

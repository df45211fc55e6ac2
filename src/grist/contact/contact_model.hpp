// The contact law as fixed slots (DESIGN.md "Contact models as slots"):
// normal (with its damping), tangential, rolling. The model is chosen once per
// run; the kernel is a template over the slot types, so no per-contact
// dispatch happens in the inner loop.
#pragma once
#include <string>
#include <vector>

#include "grist/material/material.hpp"

namespace grist {

enum class NormalModel { HertzMindlin, LinearSpringDashpot, HystereticLinear };
enum class TangentialModel { Mindlin, Linear, None };
enum class RollingModel { None, ConstantTorque, Epsd };
/// How restitution becomes a damping coefficient. `exact`: the inverse of the
/// clipped contact (force never pulls). `tsuji`: seed 002 eq. (5) with an
/// unclipped normal force, as LIGGGHTS and EDEM do.
enum class DampingMapping { Exact, Tsuji };
/// Lever arm of rolling resistance: R* (seed 003 Table 1) or min(R_k, R_l) (seed 004 eq. 2).
enum class RollingRadius { Effective, Minimum };

struct ContactModelConfig {
  NormalModel normal = NormalModel::HertzMindlin;
  TangentialModel tangential = TangentialModel::Mindlin;
  RollingModel rolling = RollingModel::None;
  DampingMapping damping = DampingMapping::Exact;
  RollingRadius rollingRadius = RollingRadius::Effective;
  double normalStiffness = 0;          ///< N/m, linear models (or collisionTime)
  double collisionTime = 0;            ///< s, linear models: k = m* (pi^2 + ln^2 e) / t_c^2
  double tangentialStiffnessRatio = 2.0 / 7.0;  ///< k_t / k_n for tangential: linear
};

const char* toString(NormalModel m);
const char* toString(TangentialModel m);
const char* toString(RollingModel m);

/// Everything the kernel needs for one material pair, derived once.
struct PairParams {
  double youngsStar = 0;   ///< E*, Pa
  double shearStar = 0;    ///< G*, Pa
  double restitution = 1;
  double beta = 0;         ///< Hertz damping parameter of seed 002 eq. (1)-(2)
  double zeta = 0;         ///< linear damping ratio, F_d = 2 zeta sqrt(k m*) v
  double hystereticRatio = 1;  ///< k_unload / k_load = 1/e^2 (Walton-Braun)
  double muStatic = 0, muDynamic = 0, muRolling = 0;
  double rollingDamping = 0;   ///< eta_r
  double normalStiffness = 0;  ///< N/m, 0 = from collision time
  double collisionTime = 0;    ///< s
  double tangentialRatio = 2.0 / 7.0;
  bool clipAttraction = true;  ///< normal force never pulls
  double sqrtTwoYoungsStar = 0;  ///< sqrt(2 E*), saves a root per contact
  double sqrtMindlinRatio = 0;   ///< sqrt(8 G* / (2 E*)) = sqrt(S_t / S_n)
};

/// Derive the pair parameters for materials a, b under `model`.
PairParams derivePairParams(const Material& a, const Material& b, const Interaction& in,
                            const ContactModelConfig& model);

}  // namespace grist

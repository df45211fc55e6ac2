#include "grist/contact/contact_model.hpp"

#include <cmath>

#include "grist/contact/restitution_map.hpp"

namespace grist {

const char* toString(NormalModel m) {
  switch (m) {
    case NormalModel::HertzMindlin: return "hertz_mindlin";
    case NormalModel::LinearSpringDashpot: return "linear_spring_dashpot";
    case NormalModel::HystereticLinear: return "hysteretic_linear";
  }
  return "?";
}
const char* toString(TangentialModel m) {
  switch (m) {
    case TangentialModel::Mindlin: return "mindlin";
    case TangentialModel::Linear: return "linear";
    case TangentialModel::None: return "none";
  }
  return "?";
}
const char* toString(RollingModel m) {
  switch (m) {
    case RollingModel::None: return "none";
    case RollingModel::ConstantTorque: return "constant_torque";
    case RollingModel::Epsd: return "epsd";
  }
  return "?";
}

PairParams derivePairParams(const Material& a, const Material& b, const Interaction& in,
                            const ContactModelConfig& model) {
  PairParams p;
  p.youngsStar = equivalentYoungs(a, b);
  p.shearStar = equivalentShear(a, b);
  p.restitution = in.restitution;
  p.muStatic = in.staticFriction;
  p.muDynamic = in.dynamicFriction;
  p.muRolling = in.rollingFriction;
  p.rollingDamping = in.rollingDamping;
  p.normalStiffness = in.normalStiffness > 0 ? in.normalStiffness : model.normalStiffness;
  p.collisionTime = model.collisionTime;
  p.tangentialRatio = model.tangentialStiffnessRatio;
  const double e = in.restitution;
  if (model.damping == DampingMapping::Tsuji) {
    // seed 002 eq. (5); exact for the unclipped linear model, the peers'
    // convention for Hertz. The force may turn attractive at the end.
    p.beta = tsujiBeta(e);
    p.zeta = tsujiBeta(e);
    p.clipAttraction = false;
  } else {
    p.beta = hertzBetaForRestitution(e);
    p.zeta = linearZetaForRestitution(e);
    p.clipAttraction = true;
  }
  p.hystereticRatio = 1.0 / (e * e);
  p.sqrtTwoYoungsStar = std::sqrt(2.0 * p.youngsStar);
  p.sqrtMindlinRatio = std::sqrt(8.0 * p.shearStar / (2.0 * p.youngsStar));
  return p;
}

}  // namespace grist

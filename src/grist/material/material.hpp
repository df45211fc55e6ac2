// Materials and their pair interactions. A material is a bulk solid; an
// interaction holds what only a pair of surfaces has (restitution, friction,
// rolling friction). Both particles and walls have a material.
#pragma once
#include <string>
#include <vector>

#include "grist/core/error.hpp"

namespace grist {

struct Material {
  std::string name;
  double density = 0;       ///< kg/m3
  double youngsModulus = 0; ///< Pa
  double shearModulus = 0;  ///< Pa, G = E / (2 (1 + nu)) when E is given
  double poissonRatio = 0;  ///< -
};

struct Interaction {
  int a = -1, b = -1;             ///< material indices (symmetric)
  double restitution = 0;         ///< normal coefficient of restitution, (0, 1]
  double staticFriction = 0;      ///< caps the tangential spring while sticking
  double dynamicFriction = 0;     ///< applies while sliding (default = static)
  double rollingFriction = 0;     ///< mu_r, dimensionless (torque arm ratio)
  double rollingDamping = 0.3;    ///< EPSD viscous damping ratio eta_r (Ai et al. 2011)
  double normalStiffness = 0;     ///< N/m, linear models only; 0 = from contact_model
  SourceLocation where;           ///< for error messages
};

/// Equivalent Young's modulus E*, seed 002 eq. (4).
double equivalentYoungs(const Material& a, const Material& b);
/// Equivalent shear modulus G*, seed 002 eq. (9) (Mindlin), with G = E / (2 (1 + nu)):
/// 1/G* = 2 (2 - nu_a)(1 + nu_a)/E_a + 2 (2 - nu_b)(1 + nu_b)/E_b = (2 - nu_a)/G_a + (2 - nu_b)/G_b.
double equivalentShear(const Material& a, const Material& b);

}  // namespace grist

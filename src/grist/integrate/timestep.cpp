#include "grist/integrate/timestep.hpp"

#include <cmath>

#include "grist/core/constants.hpp"

namespace grist {

double rayleighTimestep(double radius, double density, double shearModulus, double poisson) {
  return kPi * radius * std::sqrt(density / shearModulus) / (0.1631 * poisson + 0.8766);
}

double hertzCollisionTime(double m, double r, double e, double v) {
  // t_c = 2 (delta_max / v) int_0^1 dx / sqrt(1 - x^(5/2)) = (4/5) B(2/5, 1/2) delta_max / v
  const double integral = 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  return 2.0 * integral * hertzMaxOverlap(m, r, e, v) / v;
}

double hertzMaxOverlap(double m, double r, double e, double v) {
  return std::pow(15.0 * m * v * v / (16.0 * e * std::sqrt(r)), 0.4);
}

}  // namespace grist

// Time-step estimates. Rayleigh: the period of a Rayleigh surface wave across
// a particle (Li et al. 2005, the estimate EDEM and Rocky report);
// Hertz: the duration of an elastic Hertz impact (Johnson 1985, eq. 11.24).
#pragma once

namespace grist {

/// T_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766), s.
double rayleighTimestep(double radius, double density, double shearModulus, double poisson);

/// Hertz contact duration t_c = 2.943 delta_max / v (elastic, head-on), s.
double hertzCollisionTime(double effectiveMass, double effectiveRadius, double youngsStar, double speed);

/// Maximum Hertz overlap delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), m.
double hertzMaxOverlap(double effectiveMass, double effectiveRadius, double youngsStar, double speed);

}  // namespace grist

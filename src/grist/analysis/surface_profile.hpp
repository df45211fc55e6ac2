// The shared bits of the free-surface measurements (repose_angle.hpp,
// drum_surface.hpp): a profile of surface points in a vertical plane, the
// least-squares line through the part of it inside a fit band, and the
// frame that gravity defines.
#pragma once
#include <vector>

#include "grist/core/vec3.hpp"

namespace grist {

/// One point of a free-surface profile: r along the profile axis (m), z up,
/// against gravity (m); fitted = inside the fit band.
struct ProfilePoint {
  double r, z;
  bool fitted;
};

/// z = slope r + intercept over the fitted points. r2 is the coefficient of
/// determination 1 - SS_res/SS_tot (1 where the points lie exactly on the
/// line, SS_tot = SS_res = 0 included); fewer than two points or all at one
/// r give slope 0, intercept the mean z (0 for none) and r2 0.
struct LineFit {
  double slope = 0, intercept = 0, r2 = 0;
  int points = 0;
};
LineFit fitLine(const std::vector<ProfilePoint>&);

/// A right-handed orthonormal frame (e1, e2, up) with up = -gravity/|gravity|.
/// e1 is the world axis most nearly perpendicular to up (the first of x, y, z
/// on a tie), projected onto the horizontal plane; e2 = up x e1. For gravity
/// along -z that is (x, y, z) itself, so azimuths are measured from +x
/// towards +y.
struct GravityFrame {
  Vec3 e1, e2, up;
};
/// Throws grist::Error for a zero or non-finite gravity (no "up" to measure along).
GravityFrame gravityFrame(const Vec3& gravity);

/// Mean and standard deviation of a set of values. The standard deviation
/// divides by n (population form): the rice-stacking paper's 31.29 +/- 0.41
/// deg over five simulated heaps is this form (seed 003, after eq. 3; the
/// n - 1 form gives 0.46). Empty input gives {0, 0}.
struct MeanStd {
  double mean = 0, std = 0;
};
MeanStd meanAndStd(const std::vector<double>& values);

/// Angle in degrees of a line of slope dz/dr to the horizontal: atan(|k|)
/// (seed 003 eq. 3).
double slopeAngleDeg(double slope);

}  // namespace grist

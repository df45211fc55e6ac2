// Static angle of repose of a heap, from the particles themselves: the free
// surface in K vertical half-planes through the heap axis, a straight line
// fitted to each between two heights, the mean and spread of their angles
// (seed 003 eq. 3, arctan|k| of a linear fit of the heap's slope boundary),
// and beside it the geometric arctan(2h/D) of seed 001 eq. 4 and the angle
// of the cone with the heap's mass moments.
// docs/physics.md "Measurements" gives the method and its defaults.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "grist/analysis/surface_profile.hpp"
#include "grist/core/vec3.hpp"
#include "grist/particles/particle_store.hpp"

namespace grist {

struct ReposeAngleOptions {
  int halfPlanes = 8;        ///< K vertical half-planes through the heap axis, at azimuths 360 k/K deg
  std::optional<Vec3> axis;  ///< a point on the vertical heap axis; none = the heap's mass centre
  /// The fit band, as fractions of the surface's relief (lowest profile point
  /// = 0, apex = 1): the radial range where the fitted line lies between
  /// these heights. The toe (where grains rolled out) and the rounded apex
  /// stay out of the fit. A relief under two mean diameters (a flat bed) is
  /// fitted whole.
  double lowerFraction = 0.2, upperFraction = 0.8;
  double binWidth = 0;        ///< radial bin width, m; 0 = the mean sphere diameter
  std::optional<double> base; ///< the floor level (m along -gravity); none = lowest sphere bottom
};

struct HalfPlaneProfile {
  double azimuth = 0;  ///< deg, from the frame's e1 towards e2 (gravityFrame)
  double angle = 0;    ///< deg, atan(-slope): positive where the surface falls outwards
  double rMin = 0, rMax = 0;  ///< the fitted segment's radial extent, m
  LineFit fit;
  /// One point per occupied radial bin: the highest surface point in it, r its
  /// distance from the axis (not the bin centre: on a slope that would add a
  /// staircase of up to half a bin times the slope), z along up.
  std::vector<ProfilePoint> profile;
  bool ok = false;                    ///< at least kMinFitPoints points in the band
};

struct ReposeAngle {
  bool found = false;
  std::string reason;      ///< why not found
  double mean = 0, std = 0;  ///< deg, over the ok half-planes (std in the population form, see meanAndStd)
  double height = 0;         ///< m, highest sphere top above the base
  double baseDiameter = 0;   ///< m, twice the mean over half-planes of the outermost surface point's r
  double angleFromHeight = 0;  ///< deg, atan(2 height / baseDiameter) (seed 001 eq. 4)
  /// The cone with the heap's mass moments: a solid cone of height H and base
  /// radius R has its mass centre H/4 above the base and a mean squared
  /// distance from the axis of 3 R^2 / 10, so the heap's z_c and <r^2> give
  /// tan(angle) = 4 z_c / sqrt(10/3 <r^2>). Every grain counts, so it moves
  /// smoothly with the heap (the apex and the toe are one grain each).
  double centroidHeight = 0;   ///< m, z_c: the mass centre above the base
  double radialRms = 0;        ///< m, sqrt(<r^2>) about the axis, mass-weighted
  double angleFromMoments = 0; ///< deg, atan(4 z_c / sqrt(10/3 <r^2>))
  double base = 0;             ///< m along up (the frame's up coordinate of the floor)
  Vec3 axis;                   ///< the axis point used, on the base level
  std::vector<HalfPlaneProfile> planes;
};

/// A half-plane needs this many points in the fit band to give an angle.
inline constexpr int kMinFitPoints = 3;

/// weight: one per sphere (may be null = the spheres' masses), the weight of
/// each sphere in the mass centre that places the axis when none is given
/// (a multi-sphere grain's elements carry the body mass; pass its share).
/// Throws grist::Error for options out of range or a zero gravity.
ReposeAngle reposeAngle(const ParticleStore& p, const Vec3& gravity, const ReposeAngleOptions& o,
                        const std::vector<double>* weight = nullptr);

}  // namespace grist

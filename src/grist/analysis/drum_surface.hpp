// Dynamic angle of repose in a rotating drum, one frame: the free surface of
// the flowing layer in a slab about the drum's mid-plane, a straight line
// fitted to its middle part, the angle of that line to the horizontal
// (arctan|k|, seed 003 eq. 3, applied to the drum's surface; seed 000
// Sec. 2.4 calibrates against this angle in a 140 mm drum without saying how
// it is read). docs/physics.md "Measurements".
#pragma once
#include <string>
#include <vector>

#include "grist/analysis/surface_profile.hpp"
#include "grist/core/vec3.hpp"
#include "grist/particles/particle_store.hpp"

namespace grist {

struct DrumSurfaceOptions {
  Vec3 axisPoint, axisDirection;  ///< the drum's rotation axis (direction need not be unit)
  double slab = 0;                ///< m, full thickness of the slab along the axis; 0 = 3 mean diameters
  double binWidth = 0;            ///< m, across the drum; 0 = the mean sphere diameter
  /// The fit band, as fractions of the surface's horizontal extent (first
  /// occupied bin = 0, last = 1): the middle half, away from the ends where
  /// the surface curves up the rising wall and down to the toe.
  double lowerFraction = 0.25, upperFraction = 0.75;
};

struct SurfaceAngle {
  bool found = false;
  std::string reason;
  double angle = 0;  ///< deg, of the fitted surface to the horizontal, atan(|slope|)
  LineFit fit;       ///< z against x in the slab (ProfilePoint.r = x)
  std::vector<ProfilePoint> profile;  ///< one point per occupied bin: the highest sphere top in it (x of that sphere, z)
  /// The slab frame: x across the drum (horizontal, perpendicular to the
  /// axis), z up within the mid-plane, origin at the axis point; slabCentre
  /// is the slab's mid-plane position along the unit axis from axisPoint.
  Vec3 xDirection, zDirection;
  double slabCentre = 0;
};

/// The fit needs this many surface points in the band.
inline constexpr int kDrumMinFitPoints = 3;

/// Throws grist::Error for options out of range, a zero gravity, or an axis
/// along gravity (a drum turning about the vertical has no such surface).
SurfaceAngle drumSurfaceAngle(const ParticleStore& p, const Vec3& gravity, const DrumSurfaceOptions& o);

}  // namespace grist

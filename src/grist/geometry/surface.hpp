// Analytic wall surfaces for sphere-wall contact detection. Each surface
// answers one question per particle per step: where is the closest point to a
// sphere centre, how far is it, and which way does the wall push. Surfaces are
// plain aggregates in a std::variant so a wall is a flat list the contact loop
// can scan without allocation or virtual calls.
#pragma once
#include <variant>

#include "grist/core/vec3.hpp"

namespace grist {

/// Result of a closest-point query.
struct SurfaceHit {
  /// Signed distance from the sphere centre to the surface along `normal`;
  /// overlap of a sphere of radius r is r - distance. Negative only for
  /// one-sided surfaces, when the centre is past the surface on the wrong side.
  double distance = 0;
  Vec3 normal;  ///< unit, from the surface towards the centre (the push direction)
  Vec3 point;   ///< closest point on the surface
};

/// Values of the `side` field of the curved surfaces.
inline constexpr int kSideInside = 1;    ///< particles inside, normal towards the axis
inline constexpr int kSideOutside = -1;  ///< particles outside, normal away from the axis
inline constexpr int kSideBoth = 0;      ///< two-sided thin shell

// All direction vectors (normal, axis) must be unit vectors; parseWall
// normalises them, code that builds surfaces by hand must do the same.

/// Infinite one-sided plane; particles live on the +normal side.
struct PlaneSurface {
  Vec3 point;
  Vec3 normal;
};

/// Flat annulus (a full disc when innerRadius == 0), two-sided; its rims are
/// part of it, so a centre beside the disc touches the rim edge.
struct DiscSurface {
  Vec3 centre;
  Vec3 normal;
  double radius = 0;
  double innerRadius = 0;
};

/// Lateral surface of the finite cylinder from base to base + length * axis.
/// side +1: distance = R - rho (may go negative); -1: rho - R; 0: |rho - R|.
/// Beyond the ends the closest point is on the rim circle (true 3D distance).
struct CylinderSurface {
  Vec3 base;
  Vec3 axis;
  double radius = 0;
  double length = 0;
  int side = kSideInside;
};

/// Lateral surface of a frustum, radiusBase at base, radiusTop at
/// base + length * axis. Same side convention as CylinderSurface; the closest
/// point lies on the slanted generator segment, clamped to its rims.
struct ConeSurface {
  Vec3 base;
  Vec3 axis;
  double radiusBase = 0;
  double radiusTop = 0;
  double length = 0;
  int side = kSideInside;
};

using Surface = std::variant<PlaneSurface, DiscSurface, CylinderSurface, ConeSurface>;

/// True and fills `hit` when the surface is within `reach` of `centre`
/// (distance <= reach; for one-sided surfaces this includes negative distance).
/// `hit` is left untouched when false is returned.
bool closestPoint(const Surface& s, const Vec3& centre, double reach, SurfaceHit& hit);

// Per-type queries, for callers that already know the type.
bool closestPoint(const PlaneSurface& s, const Vec3& centre, double reach, SurfaceHit& hit);
bool closestPoint(const DiscSurface& s, const Vec3& centre, double reach, SurfaceHit& hit);
bool closestPoint(const CylinderSurface& s, const Vec3& centre, double reach, SurfaceHit& hit);
bool closestPoint(const ConeSurface& s, const Vec3& centre, double reach, SurfaceHit& hit);

}  // namespace grist

// Walls at run time: the current pose and velocity field of each wall
// (kinematic motion or force-driven travel), contact tests in the wall's
// reference frame, and the accounting of force, torque, power, work and the
// mass of particles a wall has worked on.
#pragma once
#include <memory>
#include <vector>

#include "grist/geometry/mesh_contact.hpp"
#include "grist/geometry/motion.hpp"
#include "grist/geometry/surface.hpp"
#include "grist/geometry/wall.hpp"

namespace grist {

/// One analytic surface, or a whole triangle mesh, in the flat list the
/// contact loop walks.
struct SurfaceRef {
  Surface surface;
  int wall = -1;
  int material = -1;
  const MeshIndex* mesh = nullptr;  ///< mesh walls: candidates are triangles
};

struct WallState {
  WallPose pose;           ///< reference -> world, now
  WallVelocity velocity;   ///< velocity field, now
  Vec3 surfaceVelocity;    ///< conveyor belt velocity, now
  bool moving = false;     ///< the pose may differ from the reference
  WallPose poseAtBuild;    ///< when the wall candidates were last built
  double stageStart = -1;  ///< start of motion_stage, < 0 until it begins
  // Force-driven travel along Wall::Driven::axis.
  double travel = 0, speed = 0, drivenForce = 0;
  // Accounting, updated every step.
  Vec3 force;          ///< exerted by the particles on the wall, N
  Vec3 torque;         ///< about velocity.point, N m
  double power = 0;    ///< W, rate of work done by the wall on the particles
  double work = 0;     ///< J, cumulative
  double lastPower = 0;
  double massProcessed = 0;  ///< kg of particles that touched the wall
};

/// Contact of a sphere with an analytic surface of a (possibly moving) wall:
/// the sphere centre goes to the reference frame, the hit comes back.
inline bool wallSurfaceHit(const SurfaceRef& s, const WallState& w, const Vec3& centre, double reach,
                           SurfaceHit& hit) {
  if (!w.moving) return closestPoint(s.surface, centre, reach, hit);
  if (!closestPoint(s.surface, w.pose.applyInverse(centre), reach, hit)) return false;
  hit.point = w.pose.apply(hit.point);
  hit.normal = w.pose.applyToDirection(hit.normal);
  return true;
}

/// Velocity of the wall's material at a world point, with the belt velocity.
inline Vec3 wallVelocityAt(const WallState& w, const Vec3& x) {
  return w.velocity.linear + cross(w.velocity.angular, x - w.velocity.point) + w.surfaceVelocity;
}

/// The largest displacement of any wall point inside the box [lo, hi] since
/// poseAtBuild (a rigid motion's displacement is largest at a corner).
double wallDisplacementSinceBuild(const WallState& w, const Vec3& lo, const Vec3& hi);

}  // namespace grist

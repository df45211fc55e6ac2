// Rigid bodies (multi-sphere clumps): pose, momenta and mass properties in
// the principal frame. Their spheres ("elements") live in the ParticleStore,
// which the contact loops walk exactly as they walk plain spheres; each
// element knows its body and its offset in the body frame.
#pragma once
#include <cstdint>
#include <vector>

#include "grist/core/quat.hpp"
#include "grist/core/vec3.hpp"

namespace grist {

struct BodyStore {
  std::vector<std::int64_t> id;
  std::vector<int> templateId;
  std::vector<double> mass, invMass;
  std::vector<Vec3> inertia, invInertia;  ///< principal moments, body frame
  std::vector<Vec3> position, velocity;   ///< centre of mass, world
  std::vector<Quat> orientation;          ///< principal frame -> world
  std::vector<Vec3> angularMomentum;      ///< world frame
  std::vector<Vec3> omega;                ///< world frame, derived from the above
  std::vector<Vec3> force, torque;        ///< about the centre of mass, world
  std::vector<std::uint64_t> touched;     ///< bit w: has touched wall w
  /// Elements of each body in the current element order (CSR), rebuilt when elements are re-sorted.
  std::vector<std::uint32_t> elementStart, elements;

  std::size_t size() const { return id.size(); }
  /// Every per-body state array, in checkpoint order, as f(name, array): the
  /// one list that compact() and the checkpoint walk.
  template <class Self, class F>
  static void forEachArray(Self& s, F&& f) {
    f("body ids", s.id);
    f("body templates", s.templateId);
    f("body masses", s.mass);
    f("body inverse masses", s.invMass);
    f("body inertias", s.inertia);
    f("body inverse inertias", s.invInertia);
    f("body positions", s.position);
    f("body velocities", s.velocity);
    f("body orientations", s.orientation);
    f("body angular momenta", s.angularMomentum);
    f("body angular velocities", s.omega);
    f("body forces", s.force);
    f("body torques", s.torque);
    f("body wall marks", s.touched);
  }
  std::size_t add(std::int64_t bid, int templ, double m, const Vec3& principal, const Vec3& x, const Quat& q,
                  const Vec3& v, const Vec3& w);
  /// Keep bodies with keep[b] != 0 in order; returns old -> new index (UINT32_MAX when dropped).
  std::vector<std::uint32_t> compact(const std::vector<std::uint8_t>& keep);
  /// Angular velocity in the world frame from the angular momentum: w = R I^-1 R^T L.
  Vec3 angularVelocity(std::size_t b) const;
  /// Rotational kinetic energy split about the principal axes: 0.5 L_a^2 / I_a.
  Vec3 rotationalEnergyByAxis(std::size_t b) const;
};

}  // namespace grist

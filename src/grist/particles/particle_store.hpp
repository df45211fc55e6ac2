// Structure-of-arrays storage of spherical particles. Arrays are re-sorted by
// cell at each neighbour rebuild (permute), so particles that are neighbours
// in space are neighbours in memory; `id` keeps the identity a user sees.
#pragma once
#include <cstdint>
#include <tuple>
#include <vector>

#include "grist/core/vec3.hpp"

namespace grist {

struct ParticleStore {
  std::vector<std::int64_t> id;
  std::vector<int> templateId;
  std::vector<int> material;
  std::vector<double> radius, mass, invMass, inertia, invInertia;
  std::vector<Vec3> position, velocity, omega, force, torque;
  std::vector<std::uint64_t> touched;  ///< bit w: has touched wall w (spheres; bodies keep their own)
  // Multi-sphere runs only (empty otherwise): the owning body and the
  // element's centre in the body's principal frame.
  std::vector<std::uint32_t> body;
  std::vector<Vec3> offset;

  std::size_t size() const { return id.size(); }
  /// Append one solid sphere of uniform density; returns its index.
  std::size_t add(std::int64_t pid, int templ, int mat, double r, double density, const Vec3& x,
                  const Vec3& v, const Vec3& w);
  /// Append one element of a rigid body: mass and inertia are the body's
  /// (what the contact law needs for m* and the rolling limits).
  std::size_t addElement(std::int64_t bodyId, int templ, int mat, double r, double bodyMass, double bodyInertia,
                         std::uint32_t bodyIndex, const Vec3& offsetInBody, const Vec3& x);
  /// Reorder so that new index k holds old element order[k] (order may drop elements).
  void permute(const std::vector<std::uint32_t>& order);

  /// Every per-sphere array, in checkpoint order, as f(name, array,
  /// multiSphereOnly): the one list that permute() and the checkpoint walk,
  /// so a new field cannot be left out of either. Multi-sphere-only arrays
  /// are empty in a run of spheres.
  template <class Self, class F>
  static void forEachArray(Self& s, F&& f) {
    f("ids", s.id, false);
    f("templates", s.templateId, false);
    f("materials", s.material, false);
    f("radii", s.radius, false);
    f("masses", s.mass, false);
    f("inverse masses", s.invMass, false);
    f("inertias", s.inertia, false);
    f("inverse inertias", s.invInertia, false);
    f("positions", s.position, false);
    f("velocities", s.velocity, false);
    f("angular velocities", s.omega, false);
    f("forces", s.force, false);
    f("torques", s.torque, false);
    f("wall marks", s.touched, false);
    f("body indices", s.body, true);
    f("body offsets", s.offset, true);
  }

 private:
  // permute's gather buffers, one per element type, swapped with the fields
  // and kept: a fresh allocation each rebuild went back to the OS and
  // page-faulted in again, a fifth of a settling run's time
  // (docs/performance.md).
  std::tuple<std::vector<std::int64_t>, std::vector<int>, std::vector<double>, std::vector<std::uint32_t>,
             std::vector<std::uint64_t>, std::vector<Vec3>>
      scratch_;
};

}  // namespace grist

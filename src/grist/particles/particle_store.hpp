// Structure-of-arrays storage of spherical particles. Arrays are re-sorted by
// cell at each neighbour rebuild (permute), so particles that are neighbours
// in space are neighbours in memory; `id` keeps the identity a user sees.
#pragma once
#include <cstdint>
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

 private:
  // permute's gather buffers, swapped with the fields and kept: a fresh
  // allocation each rebuild went back to the OS and page-faulted in again,
  // a fifth of a settling run's time (docs/performance.md).
  struct Scratch {
    std::vector<std::int64_t> i64;
    std::vector<int> i32;
    std::vector<double> f64;
    std::vector<std::uint32_t> u32;
    std::vector<std::uint64_t> u64;
    std::vector<Vec3> vec;
  } scratch_;
};

}  // namespace grist

// The grains of a run as a lab test sees them: rigid bodies when the run has
// multi-sphere templates, else its spheres. Measurements follow grains, not
// the spheres a grain is built of.
#pragma once
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "grist/sim/simulation.hpp"

namespace grist {

class Grains {
 public:
  explicit Grains(const Simulation& sim)
      : sim_(sim), P_(sim.particles()), B_(sim.bodies()), rigid_(sim.rigidBodies()) {}
  std::size_t size() const { return rigid_ ? B_.size() : P_.size(); }
  std::int64_t id(std::size_t k) const { return rigid_ ? B_.id[k] : P_.id[k]; }
  const Vec3& position(std::size_t k) const { return rigid_ ? B_.position[k] : P_.position[k]; }
  const Vec3& velocity(std::size_t k) const { return rigid_ ? B_.velocity[k] : P_.velocity[k]; }
  const Vec3& omega(std::size_t k) const { return rigid_ ? B_.omega[k] : P_.omega[k]; }
  double mass(std::size_t k) const { return rigid_ ? B_.mass[k] : P_.mass[k]; }
  /// Force from contacts only (the stores' force includes gravity).
  Vec3 contactForce(std::size_t k) const {
    return (rigid_ ? B_.force[k] : P_.force[k]) - sim_.scenario().gravity * mass(k);
  }
  /// Index of the grain with this id, or -1.
  long long indexOf(std::int64_t id) const { return rigid_ ? sim_.bodyIndexOf(id) : sim_.indexOf(id); }
  /// The index of each id (-1 for one that is gone) in one pass over the
  /// grains: what a recorder calls every step (indexOf is a linear search).
  template <class Id>
  std::vector<long long> indicesOf(const std::vector<Id>& ids) const {
    std::unordered_map<std::int64_t, std::size_t> slot;
    for (std::size_t k = 0; k < ids.size(); ++k) slot.emplace(static_cast<std::int64_t>(ids[k]), k);
    std::vector<long long> out(ids.size(), -1);
    for (std::size_t k = 0; k < size(); ++k)
      if (const auto it = slot.find(id(k)); it != slot.end()) out[it->second] = static_cast<long long>(k);
    return out;
  }

 private:
  const Simulation& sim_;
  const ParticleStore& P_;
  const BodyStore& B_;
  bool rigid_;
};

}  // namespace grist

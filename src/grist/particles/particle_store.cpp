#include "grist/particles/particle_store.hpp"

#include <tuple>
#include <type_traits>

#include "grist/core/constants.hpp"

namespace grist {

std::size_t ParticleStore::add(std::int64_t pid, int templ, int mat, double r, double density, const Vec3& x,
                               const Vec3& v, const Vec3& w) {
  const double m = density * sphereVolume(r);
  id.push_back(pid);
  templateId.push_back(templ);
  material.push_back(mat);
  radius.push_back(r);
  mass.push_back(m);
  invMass.push_back(1.0 / m);
  inertia.push_back(0.4 * m * r * r);  // solid sphere I = 2/5 m r^2
  invInertia.push_back(1.0 / inertia.back());
  position.push_back(x);
  velocity.push_back(v);
  omega.push_back(w);
  force.push_back({});
  torque.push_back({});
  touched.push_back(0);
  return id.size() - 1;
}

std::size_t ParticleStore::addElement(std::int64_t bodyId, int templ, int mat, double r, double bodyMass,
                                      double bodyInertia, std::uint32_t bodyIndex, const Vec3& offsetInBody,
                                      const Vec3& x) {
  id.push_back(bodyId);
  templateId.push_back(templ);
  material.push_back(mat);
  radius.push_back(r);
  mass.push_back(bodyMass);
  invMass.push_back(1.0 / bodyMass);
  inertia.push_back(bodyInertia);
  invInertia.push_back(1.0 / bodyInertia);
  position.push_back(x);
  velocity.push_back({});
  omega.push_back({});
  force.push_back({});
  torque.push_back({});
  touched.push_back(0);
  body.push_back(bodyIndex);
  offset.push_back(offsetInBody);
  return id.size() - 1;
}

namespace {
template <class T>
void applyOrder(std::vector<T>& v, const std::vector<std::uint32_t>& order, std::vector<T>& scratch) {
  scratch.resize(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) scratch[k] = v[order[k]];
  v.swap(scratch);
}
}  // namespace

void ParticleStore::permute(const std::vector<std::uint32_t>& order) {
  const std::size_t n = size();
  forEachArray(*this, [&](const char*, auto& v, bool) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    if (v.size() == n) applyOrder(v, order, std::get<std::vector<T>>(scratch_));  // empty when not used
  });
}

}  // namespace grist

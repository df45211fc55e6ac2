#include "grist/particles/body_store.hpp"

#include <limits>

namespace grist {

std::size_t BodyStore::add(std::int64_t bid, int templ, double m, const Vec3& principal, const Vec3& x,
                           const Quat& q, const Vec3& v, const Vec3& w) {
  id.push_back(bid);
  templateId.push_back(templ);
  mass.push_back(m);
  invMass.push_back(1.0 / m);
  inertia.push_back(principal);
  invInertia.push_back({1.0 / principal.x, 1.0 / principal.y, 1.0 / principal.z});
  position.push_back(x);
  velocity.push_back(v);
  orientation.push_back(q);
  // L = R I R^T w
  const Vec3 wb = q.rotateInverse(w);
  angularMomentum.push_back(q.rotate({principal.x * wb.x, principal.y * wb.y, principal.z * wb.z}));
  omega.push_back(w);
  force.push_back({});
  torque.push_back({});
  touched.push_back(0);
  return id.size() - 1;
}

Vec3 BodyStore::angularVelocity(std::size_t b) const {
  const Quat& q = orientation[b];
  const Vec3 lb = q.rotateInverse(angularMomentum[b]);
  const Vec3& ii = invInertia[b];
  return q.rotate({lb.x * ii.x, lb.y * ii.y, lb.z * ii.z});
}

Vec3 BodyStore::rotationalEnergyByAxis(std::size_t b) const {
  const Vec3 lb = orientation[b].rotateInverse(angularMomentum[b]);
  const Vec3& ii = invInertia[b];
  return {0.5 * lb.x * lb.x * ii.x, 0.5 * lb.y * lb.y * ii.y, 0.5 * lb.z * lb.z * ii.z};
}

namespace {
template <class T>
void keepOnly(std::vector<T>& v, const std::vector<std::uint8_t>& keep) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (keep[i]) v[k++] = v[i];
  v.resize(k);
}
}  // namespace

std::vector<std::uint32_t> BodyStore::compact(const std::vector<std::uint8_t>& keep) {
  std::vector<std::uint32_t> map(size(), std::numeric_limits<std::uint32_t>::max());
  std::uint32_t k = 0;
  for (std::size_t b = 0; b < size(); ++b)
    if (keep[b]) map[b] = k++;
  forEachArray(*this, [&](const char*, auto& v) { keepOnly(v, keep); });
  return map;
}

}  // namespace grist

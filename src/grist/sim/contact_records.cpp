// This step's contacts as records: the force kernels leave each pair's force
// on its second member in the list's reverse order (NeighborList::onSecond)
// and each wall contact's force on the sphere (WallContactList::force).
#include "grist/sim/simulation.hpp"

namespace grist {

std::vector<ContactRecord> Simulation::contactRecords() const {
  std::vector<ContactRecord> out;
  const ParticleStore& P = particles_;
  const NeighborList& L = neighbors_;
  if (!L.start.empty())
    for (std::size_t i = 0; i + 1 < L.start.size() && i < P.size(); ++i)
      for (std::uint32_t p = L.start[i]; p < L.start[i + 1]; ++p) {
        const std::uint32_t j = L.partner[p];
        const Vec3 fi = -L.onSecond[L.reverseSlot[p]].force;  // on i
        if (fi.x == 0 && fi.y == 0 && fi.z == 0) continue;
        const Vec3 d = P.position[i] - P.position[j];
        const double dist = norm(d);
        if (!(dist > 0)) continue;
        const Vec3 n = d / dist;
        const double overlap = P.radius[i] + P.radius[j] - dist;
        ContactRecord c;
        c.normal = n;
        c.force = fi;
        c.point = P.position[j] + n * (P.radius[j] - 0.5 * overlap);
        c.from = P.position[i];
        c.to = P.position[j];
        out.push_back(c);
      }
  const WallContactList& W = wallContacts_;
  if (!W.start.empty())
    for (std::size_t i = 0; i + 1 < W.start.size() && i < P.size(); ++i)
      for (std::uint32_t k = W.start[i]; k < W.start[i + 1]; ++k) {
        if (!W.active[k]) continue;
        const Vec3& f = W.force[k];
        if (f.x == 0 && f.y == 0 && f.z == 0) continue;
        ContactRecord c;
        c.normal = W.normal[k];
        c.force = f;
        c.point = W.point[k];
        c.from = P.position[i];
        c.to = W.point[k];
        c.wall = true;
        out.push_back(c);
      }
  return out;
}

}  // namespace grist

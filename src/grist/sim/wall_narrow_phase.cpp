// The wall narrow phase: for each particle's wall candidates, whether they
// touch this step (or lie within adhesive reach), with the contact normal,
// point and distance, for the force pass to consume as it consumes pairs.
// Mesh contacts are deduplicated per mesh (MeshIndex::closestOnTriangles)
// and carry their history across triangle edges by the one hand-over rule,
// handOverMeshHistory. Parallel over particles; each particle writes only
// its own candidate slots.
#include <vector>

#include "grist/core/parallel.hpp"
#include "grist/sim/simulation.hpp"

namespace grist {

void Simulation::wallNarrowPhase() {
  const long long n = static_cast<long long>(particles_.size());
  const long long blocks = static_cast<long long>(reductionBlocks(static_cast<std::size_t>(n)));
#pragma omp parallel for schedule(static) if (worthThreads(static_cast<std::size_t>(n)))
  for (long long b = 0; b < blocks; ++b) {
    const std::size_t i0 = static_cast<std::size_t>(b) * kReductionBlock;
    wallNarrowPhase(i0, std::min(particles_.size(), i0 + kReductionBlock));
  }
}

void Simulation::wallNarrowPhase(std::size_t i0, std::size_t i1) {
  const ParticleStore& P = particles_;
  WallContactList& W = wallContacts_;
  const double reachExtra = adhesionReach_;
  for (std::size_t i = i0; i < i1; ++i) {
    const double ri = P.radius[i];
    const double reach = ri + reachExtra;
    const Vec3 xi = P.position[i];
    auto inactive = [&](std::uint32_t k) {
      W.active[k] = 0;
      W.force[k] = Vec3{};
      if (!W.history[k].empty()) W.history[k] = ContactHistory{};
    };
    auto activate = [&](std::uint32_t k, const Vec3& normal, const Vec3& point, double distance) {
      W.active[k] = 1;
      W.normal[k] = normal;
      W.point[k] = point;
      W.distance[k] = distance;
    };
    for (std::uint32_t k = W.start[i]; k < W.start[i + 1];) {
      const SurfaceRef& s = surfaces_[W.surface[k]];
      const WallState& ws = walls_[s.wall];
      if (!s.mesh) {
        SurfaceHit hit;
        if (wallSurfaceHit(s, ws, xi, reach, hit) && hit.distance < reach)
          activate(k, hit.normal, hit.point, hit.distance);
        else inactive(k);
        ++k;
        continue;
      }
      // A mesh: its candidate triangles form one run, sorted by triangle.
      std::uint32_t end = k;
      while (end < W.start[i + 1] && W.surface[end] == W.surface[k]) ++end;
      thread_local std::vector<MeshHit> hits;
      thread_local std::vector<MeshContactMemo> previous;
      thread_local std::vector<std::uint32_t> handed;
      thread_local std::vector<std::uint8_t> isHit;
      const Vec3 local = ws.moving ? ws.pose.applyInverse(xi) : xi;
      s.mesh->closestOnTriangles(W.triangle.data() + k, end - k, local, reach, hits);
      // Keep the contacts within reach (the query may return a little more).
      std::size_t kept = 0;
      for (const MeshHit& mh : hits)
        if (mh.distance < reach) hits[kept++] = mh;
      hits.resize(kept);
      previous.clear();
      for (std::uint32_t q = k; q < end; ++q)
        if (!W.history[q].empty())
          previous.push_back({W.triangle[q], ws.moving ? ws.pose.applyInverse(W.point[q]) : W.point[q], q});
      handOverMeshHistory(*s.mesh, previous, hits, handed, ri);
      isHit.assign(end - k, 0);
      for (std::size_t h = 0; h < hits.size(); ++h) {
        const MeshHit& mh = hits[h];
        const auto j = static_cast<std::uint32_t>(
            std::lower_bound(W.triangle.begin() + k, W.triangle.begin() + end, mh.triangle) - W.triangle.begin());
        isHit[j - k] = 1;
        // A contact that moved onto this triangle from a neighbour keeps its
        // history (its own triangle's slot held none: same-triangle memos go first).
        if (handed[h] != kNoMeshHistory && handed[h] != j) {
          W.history[j] = W.history[handed[h]];
          W.history[handed[h]] = ContactHistory{};
        }
        const Vec3 point = ws.moving ? ws.pose.apply(mh.point) : mh.point;
        const Vec3 normal = ws.moving ? ws.pose.applyToDirection(mh.normal) : mh.normal;
        activate(j, normal, point, mh.distance);
      }
      for (std::uint32_t q = k; q < end; ++q)
        if (!isHit[q - k]) inactive(q);
      k = end;
    }
  }
}

}  // namespace grist

// The contact force pass. Two loops, both parallel over particles with no
// shared writes: (1) each pair in i's half of the neighbour list evaluates its
// contact, adds what it puts on i to i's running sum (in pair order) and
// writes what it puts on j into j's slot in reverse order; (2) each particle
// adds its contiguous run of reverse slots to that sum (always in the same
// order, so the sum does not depend on the thread count), evaluates its wall
// contacts and adds gravity.
#include "grist/core/parallel.hpp"
#include "grist/sim/force_loops.hpp"

#include <algorithm>

#include "grist/contact/contact_kernel.hpp"
#include "grist/sim/simulation.hpp"

namespace grist {

struct ForceLoops {
  template <NormalModel N, TangentialModel T, RollingModel R>
  static void run(Simulation& sim) {
    ParticleStore& P = sim.particles_;
    NeighborList& L = sim.neighbors_;
    WallContactList& W = sim.wallContacts_;
    const long long n = static_cast<long long>(P.size());
    const double dt = sim.dt_, invDt = 1.0 / sim.dt_;
    const int nm = sim.materialCount_;
    const PairParams* pairs = sim.pairs_.data();
    const bool minRadius = sim.scenario_.contactModel.rollingRadius == RollingRadius::Minimum;
    // Multi-sphere bodies take gravity at their centre of mass (reduceToBodies).
    const Vec3 g = sim.rigid_ ? Vec3{} : sim.scenario_.gravity;

    const Vec3* __restrict pos = P.position.data();
    const Vec3* __restrict vel = P.velocity.data();
    const Vec3* __restrict omg = P.omega.data();
    const double* __restrict rad = P.radius.data();
    const double* __restrict mass = P.mass.data();
    const double* __restrict inertia = P.inertia.data();
    const int* __restrict material = P.material.data();
    const std::uint32_t* __restrict start = L.start.data();
    const std::uint32_t* __restrict partner = L.partner.data();
    const std::uint32_t* __restrict slot = L.reverseSlot.data();
    ContactHistory* __restrict hist = L.history.data();
    ForceTorque* __restrict firstSum = L.firstSum.data();
    ForceTorque* __restrict onSecond = L.onSecond.data();
    std::uint32_t* __restrict contactsOf = sim.pairContactsOf_.data();

    // Dynamic: the pairs per particle vary (a bed's bottom against falling
    // grains), and every item writes only its own slots, so the schedule
    // cannot change the result.
#pragma omp parallel for schedule(dynamic, 512) if (worthThreads(static_cast<std::size_t>(n)))
    for (long long i = 0; i < n; ++i) {
      const Vec3 xi = pos[i], vi = vel[i], wi = omg[i];
      const double ri = rad[i], mi = mass[i], Ii = inertia[i];
      const int mati = material[i];
      std::uint32_t touching = 0;
      Vec3 fi, ti;  // what i's own pairs put on it
      for (std::uint32_t p = start[i]; p < start[i + 1]; ++p) {
        const std::uint32_t j = partner[p];
        const Vec3 d = xi - pos[j];
        const double rj = rad[j];
        const double rs = ri + rj;
        const double dist2 = norm2(d);
        ContactHistory& h = hist[p];
        if (dist2 >= rs * rs) {
          onSecond[slot[p]] = ForceTorque{};
          if (!h.empty()) h = ContactHistory{};
          continue;
        }
        ++touching;
        const double dist = std::sqrt(dist2);
        const double mj = mass[j], Ij = inertia[j];
        // 1/dist and the harmonic means R*, m* and I* share one division
        // (the roots and divisions bound this loop's speed): with
        // r = 1/(dist rs msum isum), each reciprocal is r times the other
        // factors. Coincident centres take dist = 1 here and the normal +z.
        const double msum = mi + mj, isum = Ii + Ij;
        const double rsmi = rs * msum * isum;
        const double dd = dist > 0 ? dist : 1.0;
        const double r = 1.0 / (dd * rsmi);
        const double q = r * dd;  // 1/(rs msum isum)
        ContactGeometry cg;
        cg.normal = dist > 0 ? d * (r * rsmi) : Vec3{0, 0, 1};
        cg.overlap = rs - dist;
        const double ci = ri - 0.5 * cg.overlap, cj = rj - 0.5 * cg.overlap;
        const Vec3 wj = omg[j];
        // Velocity of i's contact point relative to j's (arms -ci n and +cj n).
        const Vec3 vrel = vi - vel[j] - cross(wi * ci + wj * cj, cg.normal);
        const double vn = dot(vrel, cg.normal);
        cg.overlapRate = -vn;
        cg.tangentialVelocity = vrel - cg.normal * vn;
        cg.relativeOmega = wi - wj;
        cg.radius = ri * rj * (q * msum * isum);
        cg.mass = mi * mj * (q * rs * isum);
        if constexpr (R == RollingModel::ConstantTorque) cg.spinInertia = Ii * Ij * (q * rs * msum);
        cg.rollingRadius = minRadius ? std::min(ri, rj) : cg.radius;
        if constexpr (R == RollingModel::Epsd) {
          const double Iri = Ii + mi * ri * ri, Irj = Ij + mj * rj * rj;
          cg.rollingInertia = Iri * Irj / (Iri + Irj);  // Ai et al. (2011) eq. (21)
        }
        cg.dt = dt;
        cg.invDt = invDt;
        const ContactResult res = evaluateContact<N, T, R>(cg, pairs[mati * nm + material[j]], h);
        const Vec3 nxft = cross(cg.normal, res.tangentialForce);
        const Vec3 f = cg.normal * res.normalForce + res.tangentialForce;
        fi += f;
        ti += nxft * (-ci) + res.rollingTorque;
        onSecond[slot[p]] = {-f, nxft * (-cj) - res.rollingTorque};
      }
      firstSum[i] = {fi, ti};
      contactsOf[i] = touching;
    }

#pragma omp parallel for schedule(static) if (worthThreads(static_cast<std::size_t>(n)))
    for (long long i = 0; i < n; ++i) {
      Vec3 f = g * mass[i] + firstSum[i].force;
      Vec3 t = firstSum[i].torque;
      const std::uint32_t r0 = L.reverseStart[i], r1 = L.reverseStart[i + 1];
      for (std::uint32_t k = r0; k < r1; ++k) {
        f += onSecond[k].force;
        t += onSecond[k].torque;
      }
      std::uint32_t touching = 0;
      const double ri = P.radius[i], mi = P.mass[i], Ii = P.inertia[i];
      const Vec3 xi = pos[i];
      // One wall contact in world coordinates, with its own history slot k.
      auto wallContact = [&](std::uint32_t k, const SurfaceHit& hit, const SurfaceRef& s, const WallState& ws) {
        ++touching;
        ContactGeometry cg;
        cg.normal = hit.normal;
        cg.overlap = ri - hit.distance;
        const double ci = ri - 0.5 * cg.overlap;
        const Vec3 wi = P.omega[i];
        const Vec3 vrel = P.velocity[i] - wallVelocityAt(ws, hit.point) - cross(wi * ci, cg.normal);
        const double vn = dot(vrel, cg.normal);
        cg.overlapRate = -vn;
        cg.tangentialVelocity = vrel - cg.normal * vn;
        cg.relativeOmega = wi - ws.velocity.angular;
        cg.radius = ri;
        cg.rollingRadius = ri;
        cg.mass = mi;
        cg.rollingInertia = Ii + mi * ri * ri;
        cg.spinInertia = Ii;
        cg.dt = dt;
        cg.invDt = invDt;
        const ContactResult res = evaluateContact<N, T, R>(cg, pairs[P.material[i] * nm + s.material], W.history[k]);
        const Vec3 fw = cg.normal * res.normalForce + res.tangentialForce;
        W.force[k] = fw;
        W.point[k] = hit.point;
        f += fw;
        t += cross(cg.normal, res.tangentialForce) * (-ci) + res.rollingTorque;
      };
      auto noContact = [&](std::uint32_t k) {
        if (!W.history[k].empty()) W.history[k] = ContactHistory{};
        W.force[k] = Vec3{};
      };
      for (std::uint32_t k = W.start[i]; k < W.start[i + 1];) {
        const SurfaceRef& s = sim.surfaces_[W.surface[k]];
        const WallState& ws = sim.walls_[s.wall];
        if (!s.mesh) {
          SurfaceHit hit;
          if (wallSurfaceHit(s, ws, xi, ri, hit) && hit.distance < ri) wallContact(k, hit, s, ws);
          else noContact(k);
          ++k;
          continue;
        }
        // A mesh: its candidate triangles form one run, sorted by triangle.
        std::uint32_t end = k;
        while (end < W.start[i + 1] && W.surface[end] == W.surface[k]) ++end;
        thread_local std::vector<MeshHit> hits;
        thread_local std::vector<std::uint8_t> hitSlot;
        s.mesh->closestOnTriangles(W.triangle.data() + k, end - k, ws.moving ? ws.pose.applyInverse(xi) : xi, ri,
                                   hits);
        hitSlot.assign(end - k, 0);
        for (const MeshHit& mh : hits)
          if (mh.distance < ri) {
            const auto it = std::lower_bound(W.triangle.begin() + k, W.triangle.begin() + end, mh.triangle);
            hitSlot[static_cast<std::size_t>(it - W.triangle.begin()) - k] = 1;
          }
        for (const MeshHit& mh : hits) {
          if (!(mh.distance < ri)) continue;
          const auto j = static_cast<std::uint32_t>(
              std::lower_bound(W.triangle.begin() + k, W.triangle.begin() + end, mh.triangle) - W.triangle.begin());
          // Hand-over: a contact that moved onto this triangle from a
          // neighbour keeps its history (tangential spring, rolling spring).
          if (W.history[j].empty())
            for (std::uint32_t q = k; q < end; ++q)
              if (!hitSlot[q - k] && !W.history[q].empty() && s.mesh->adjacent(W.triangle[q], mh.triangle)) {
                W.history[j] = W.history[q];
                W.history[q] = ContactHistory{};
                break;
              }
          SurfaceHit hit{mh.distance, mh.normal, mh.point};
          if (ws.moving) {
            hit.point = ws.pose.apply(hit.point);
            hit.normal = ws.pose.applyToDirection(hit.normal);
          }
          wallContact(j, hit, s, ws);
        }
        for (std::uint32_t q = k; q < end; ++q)
          if (!hitSlot[q - k]) noContact(q);
        k = end;
      }
      sim.wallContactsOf_[i] = touching;
      P.force[i] = f;
      P.torque[i] = t;
    }
  }
};

namespace {
template <NormalModel N, TangentialModel T>
ForceKernel pickRolling(RollingModel r) {
  switch (r) {
    case RollingModel::None: return &ForceLoops::run<N, T, RollingModel::None>;
    case RollingModel::ConstantTorque: return &ForceLoops::run<N, T, RollingModel::ConstantTorque>;
    case RollingModel::Epsd: return &ForceLoops::run<N, T, RollingModel::Epsd>;
  }
  return nullptr;
}
template <NormalModel N>
ForceKernel pickTangential(TangentialModel t, RollingModel r) {
  switch (t) {
    case TangentialModel::Mindlin: return pickRolling<N, TangentialModel::Mindlin>(r);
    case TangentialModel::Linear: return pickRolling<N, TangentialModel::Linear>(r);
    case TangentialModel::None: return pickRolling<N, TangentialModel::None>(r);
  }
  return nullptr;
}
}  // namespace

ForceKernel selectForceKernel(const ContactModelConfig& m) {
  switch (m.normal) {
    case NormalModel::HertzMindlin: return pickTangential<NormalModel::HertzMindlin>(m.tangential, m.rolling);
    case NormalModel::LinearSpringDashpot:
      return pickTangential<NormalModel::LinearSpringDashpot>(m.tangential, m.rolling);
    case NormalModel::HystereticLinear:
      return pickTangential<NormalModel::HystereticLinear>(m.tangential, m.rolling);
  }
  return nullptr;
}

}  // namespace grist

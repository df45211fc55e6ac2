// The contact force pass. Two loops, both parallel over particles with no
// shared writes: (1) each pair in i's half of the neighbour list evaluates its
// contact into its own output slot; (2) each particle gathers its pair slots
// (as first member, then as second member through the reverse index, always in
// the same order), evaluates its wall contacts and adds gravity.
#include "grist/core/parallel.hpp"
#include "grist/sim/force_loops.hpp"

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
    const double dt = sim.dt_;
    const int nm = sim.materialCount_;
    const PairParams* pairs = sim.pairs_.data();
    const bool minRadius = sim.scenario_.contactModel.rollingRadius == RollingRadius::Minimum;
    const Vec3 g = sim.scenario_.gravity;

#pragma omp parallel for schedule(static) if (worthThreads(static_cast<std::size_t>(n)))
    for (long long i = 0; i < n; ++i) {
      const Vec3 xi = P.position[i], vi = P.velocity[i], wi = P.omega[i];
      const double ri = P.radius[i], mi = P.mass[i], Ii = P.inertia[i];
      const int mati = P.material[i];
      std::uint32_t touching = 0;
      for (std::uint32_t p = L.start[i]; p < L.start[i + 1]; ++p) {
        const std::uint32_t j = L.partner[p];
        const Vec3 d = xi - P.position[j];
        const double rj = P.radius[j];
        const double rs = ri + rj;
        const double dist2 = norm2(d);
        ContactHistory& h = L.history[p];
        PairOutput& out = L.output[p];
        if (dist2 >= rs * rs) {
          L.touching[p] = 0;
          if (!h.empty()) h = ContactHistory{};
          continue;
        }
        L.touching[p] = 1;
        ++touching;
        const double dist = std::sqrt(dist2);
        ContactGeometry cg;
        cg.normal = dist > 0 ? d * (1.0 / dist) : Vec3{0, 0, 1};
        cg.overlap = rs - dist;
        const double ci = ri - 0.5 * cg.overlap, cj = rj - 0.5 * cg.overlap;
        const Vec3 wj = P.omega[j];
        // Velocity of i's contact point relative to j's (arms -ci n and +cj n).
        const Vec3 vrel = vi - P.velocity[j] - cross(wi * ci + wj * cj, cg.normal);
        const double vn = dot(vrel, cg.normal);
        cg.overlapRate = -vn;
        cg.tangentialVelocity = vrel - cg.normal * vn;
        cg.relativeOmega = wi - wj;
        cg.radius = ri * rj / rs;
        cg.rollingRadius = minRadius ? std::min(ri, rj) : cg.radius;
        const double mj = P.mass[j], Ij = P.inertia[j];
        cg.mass = mi * mj / (mi + mj);
        const double Iri = Ii + mi * ri * ri, Irj = Ij + mj * rj * rj;
        cg.rollingInertia = Iri * Irj / (Iri + Irj);  // Ai et al. (2011) eq. (21)
        cg.spinInertia = Ii * Ij / (Ii + Ij);
        cg.dt = dt;
        const ContactResult res = evaluateContact<N, T, R>(cg, pairs[mati * nm + P.material[j]], h);
        const Vec3 nxft = cross(cg.normal, res.tangentialForce);
        out.force = cg.normal * res.normalForce + res.tangentialForce;
        out.torqueI = nxft * (-ci) + res.rollingTorque;
        out.torqueJ = nxft * (-cj) - res.rollingTorque;
      }
      sim.pairContactsOf_[i] = touching;
    }

#pragma omp parallel for schedule(static) if (worthThreads(static_cast<std::size_t>(n)))
    for (long long i = 0; i < n; ++i) {
      Vec3 f = g * P.mass[i];
      Vec3 t;
      for (std::uint32_t p = L.start[i]; p < L.start[i + 1]; ++p) {
        if (!L.touching[p]) continue;
        f += L.output[p].force;
        t += L.output[p].torqueI;
      }
      for (std::uint32_t k = L.reverseStart[i]; k < L.reverseStart[i + 1]; ++k) {
        const std::uint32_t p = L.reversePair[k];
        if (!L.touching[p]) continue;
        const PairOutput& o = L.output[p];
        f -= o.force;
        t += o.torqueJ;
      }
      std::uint32_t touching = 0;
      const double ri = P.radius[i], mi = P.mass[i], Ii = P.inertia[i];
      for (std::uint32_t k = W.start[i]; k < W.start[i + 1]; ++k) {
        const SurfaceRef& s = sim.surfaces_[W.surface[k]];
        ContactHistory& h = W.history[k];
        SurfaceHit hit;
        if (!closestPoint(s.surface, P.position[i], ri, hit) || hit.distance >= ri) {
          if (!h.empty()) h = ContactHistory{};
          W.force[k] = Vec3{};
          continue;
        }
        ++touching;
        ContactGeometry cg;
        cg.normal = hit.normal;
        cg.overlap = ri - hit.distance;
        const double ci = ri - 0.5 * cg.overlap;
        const Vec3 wi = P.omega[i];
        const Vec3 vwall = sim.scenario_.walls[s.wall].velocityAt(hit.point);
        const Vec3 vrel = P.velocity[i] - vwall - cross(wi * ci, cg.normal);
        const double vn = dot(vrel, cg.normal);
        cg.overlapRate = -vn;
        cg.tangentialVelocity = vrel - cg.normal * vn;
        cg.relativeOmega = wi;
        cg.radius = ri;
        cg.rollingRadius = ri;
        cg.mass = mi;
        cg.rollingInertia = Ii + mi * ri * ri;
        cg.spinInertia = Ii;
        cg.dt = dt;
        const ContactResult res = evaluateContact<N, T, R>(cg, pairs[P.material[i] * nm + s.material], h);
        const Vec3 fw = cg.normal * res.normalForce + res.tangentialForce;
        W.force[k] = fw;
        f += fw;
        t += cross(cg.normal, res.tangentialForce) * (-ci) + res.rollingTorque;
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

// The contact force pass. Two loops, both parallel over particles with no
// shared writes: (1) each pair in i's half of the neighbour list evaluates its
// contact, adds what it puts on i to i's running sum (in pair order) and
// writes what it puts on j into j's slot in reverse order; (2) each particle
// adds its contiguous run of reverse slots to that sum (always in the same
// order, so the sum does not depend on the thread count), evaluates the wall
// contacts the wall narrow phase found for it (wall_narrow_phase.cpp), and
// adds gravity. Included only by the force_kernels_*.cpp files that
// instantiate it.
#pragma once
#include <algorithm>
#include <type_traits>
#include <vector>

#include "grist/contact/contact_kernel.hpp"
#include "grist/core/parallel.hpp"
#include "grist/integrate/velocity_verlet.hpp"
#include "grist/sim/force_loops.hpp"
#include "grist/sim/hertz_mindlin_lanes.hpp"
#include "grist/sim/simulation.hpp"

namespace grist {

struct ForceLoops {
  template <class N, class T, class R, class A>
  static void run(Simulation& sim, bool finish) {
    ParticleStore& P = sim.particles_;
    NeighborList& L = sim.neighbors_;
    WallContactList& W = sim.wallContacts_;
    const long long n = static_cast<long long>(P.size());
    const double dt = sim.dt_;
    const int nm = sim.materialCount_;
    const PairParams* pairs = sim.pairs_.data();
    constexpr bool atDistance = detail::mayActAtDistance<A>();
    const double reach = atDistance ? sim.adhesionReach_ : 0.0;
    // Multi-sphere bodies take gravity at their centre of mass (reduceToBodies).
    const Vec3 g = sim.rigid_ ? Vec3{} : sim.scenario_.gravity;

    const Vec3* __restrict pos = P.position.data();
    const double* __restrict rad = P.radius.data();
    const double* __restrict mass = P.mass.data();
    const double* __restrict inertia = P.inertia.data();
    const int* __restrict material = P.material.data();
    const std::uint32_t* __restrict start = L.start.data();
    const std::uint32_t* __restrict partner = L.partner.data();
    const std::uint32_t* __restrict slot = L.reverseSlot.data();
    PairHistory* __restrict hist = L.history.data();
    PairHistoryExtra* __restrict histExtra = L.historyExtra.data();
    // The rolling spring and the loading history are read and written only
    // where a model of the run owns them (NeighborList::keepsExtra).
    const bool extra = detail::ownsExtraHistory<N, T, R, A>() && L.keepsExtra;
    ForceTorque* __restrict firstSum = L.firstSum.data();
    ForceTorque* __restrict onSecond = L.onSecond.data();
    std::uint8_t* __restrict mayHold = L.mayHold.data();
    std::uint32_t* __restrict contactsOf = sim.pairContactsOf_.data();
    // Hertz-Mindlin without adhesion, without rolling resistance or with the
    // constant-torque or EPSD spring: eight contacts at a time where the
    // build has AVX-512 (hertz_mindlin_lanes.hpp). The rolling springs must
    // be kept (they are in any run that has the model).
    constexpr bool kRollingLanes = kLaneRolling<R> && !std::is_same_v<R, NoRolling>;
    constexpr bool kLanes = GRIST_HERTZ_LANES && std::is_same_v<N, HertzMindlinNormal> &&
                            std::is_same_v<T, MindlinTangential> && kLaneRolling<R> && std::is_same_v<A, NoAdhesion>;
    [[maybe_unused]] const bool lanes = kLanes && (!kRollingLanes || extra);

    // In groups of kGroup particles, three passes. (1) Each candidate pair
    // is sorted, without a branch, into in range or apart. (2) The contact
    // law runs over the group's pairs in range as one flat loop, what each
    // puts on its first member into onFirst. (3) Each particle sums its run of
    // onFirst in pair order: the same sums as one loop per particle. Per
    // particle, a loop over its three or four candidates ends on a branch the
    // predictor misses, and each miss cost the overlap of one contact's
    // evaluation with the next (the law alone: 17 ns a contact when contacts
    // overlap in the core, 28 ns one after another; docs/performance.md).
    // Every group writes only its own slots, so how the groups are shared
    // among the threads (below) cannot change the result.
    constexpr long long kGroup = 64;
    constexpr std::uint32_t kAhead = 6;  // pairs in range fetched ahead (skipApart)
    const long long groups = (n + kGroup - 1) / kGroup;
    // One group; Skip: whether the list's mayHold flags are read and kept
    // (NeighborList::skipApart), a compile-time choice so the dense bed's
    // loop stays as tight as without them. The pointers are captured by
    // value (by reference each use loads them through the closure), the
    // stores by reference (by value they would be copied).
    auto group = [=, &sim, &P, &L, &W](long long gi, auto skipTag) {
      constexpr bool Skip = decltype(skipTag)::value;
      const long long g0 = gi * kGroup, g1 = std::min(n, g0 + kGroup);
      // Velocities are read-only here (restrict); the gather below writes them.
      const Vec3* __restrict vel = P.velocity.data();
      const Vec3* __restrict omg = P.omega.data();
      // This thread's work arrays, grown to the largest group and kept.
      static thread_local std::vector<std::uint32_t> nearPair, nearFirst, apartPair;
      static thread_local std::vector<ForceTorque> firstOf;
      static thread_local std::vector<double> firstLanes;  // the lane loop's onFirst, six component arrays
      const std::size_t candidates = start[g1] - start[g0];
      if (nearPair.size() < candidates) {
        nearPair.resize(candidates);
        nearFirst.resize(candidates);
        apartPair.resize(candidates);
        if constexpr (kLanes) firstLanes.resize(6 * candidates);
        firstOf.resize(candidates);
      }
      std::uint32_t nearStart[kGroup + 1];  // each particle's first contact in nearPair
      std::uint32_t* __restrict nearP = nearPair.data();
      std::uint32_t* __restrict nearI = nearFirst.data();
      std::uint32_t* __restrict apartP = apartPair.data();
      ForceTorque* __restrict onFirst = firstOf.data();
      std::uint32_t nNear = 0, nApart = 0;
      for (long long i = g0; i < g1; ++i) {
        nearStart[static_cast<std::size_t>(i - g0)] = nNear;
        contactsOf[i] = 0;
        const Vec3 xi = pos[i];
        const double ri = rad[i];
        for (std::uint32_t p = start[i]; p < start[i + 1]; ++p) {
          const std::uint32_t j = partner[p];
          const double range = ri + rad[j] + reach;
          const bool inRange = norm2(xi - pos[j]) < range * range;
          // A pair apart whose slot and history are already zero needs
          // nothing (mayHold): only those that have just parted are listed.
          std::uint32_t held = 1;
          if constexpr (Skip) held = mayHold[p];
          nearP[nNear] = p;
          nearI[nNear] = static_cast<std::uint32_t>(i);
          apartP[nApart] = p;
          nNear += inRange ? 1 : 0;
          nApart += inRange ? 0 : held;
        }
      }
      nearStart[static_cast<std::size_t>(g1 - g0)] = nNear;
      // (3) Each particle's sum of what its own pairs put on it, in pair
      // order; at(k) gives contact k's {force, torque} from either layout.
      const auto sumFirsts = [&](auto at) {
        for (long long i = g0; i < g1; ++i) {
          ForceTorque sum;
          const std::size_t k1 = nearStart[static_cast<std::size_t>(i - g0) + 1];
          for (std::size_t k = nearStart[static_cast<std::size_t>(i - g0)]; k < k1; ++k) {
            const ForceTorque c = at(k);
            sum.force += c.force;
            sum.torque += c.torque;
          }
          firstSum[i] = sum;
        }
      };
      for (std::uint32_t k = 0; k < nApart; ++k) {
        const std::uint32_t p = apartP[k];
        onSecond[slot[p]] = ForceTorque{};
        // Stored without a look: a test of the history first waits on its
        // cache line, a store does not (the apart pairs lie scattered).
        hist[p] = PairHistory{};
        if (extra) histExtra[p] = PairHistoryExtra{};
        if constexpr (Skip) mayHold[p] = 0;
      }
#if GRIST_HERTZ_LANES
      if constexpr (kLanes) {
        if (lanes) {
          if constexpr (Skip)
            for (std::uint32_t k = 0; k < nNear; ++k) mayHold[nearP[k]] = 1;
          const std::size_t c = nearPair.size();
          double* const fl = firstLanes.data();
          const LaneSums sums{fl, fl + c, fl + 2 * c, fl + 3 * c, fl + 4 * c, fl + 5 * c};
          hertzMindlinLanes<R>(
              {pos, vel, omg, rad, mass, inertia, material, partner, slot, hist, histExtra, onSecond, contactsOf, pairs, nm, dt},
              nearP, nearI, nNear, sums);
          sumFirsts([&](std::size_t k) {
            return ForceTorque{{sums.fx[k], sums.fy[k], sums.fz[k]}, {sums.tx[k], sums.ty[k], sums.tz[k]}};
          });
          return;
        }
      }
#endif
      for (std::uint32_t k = 0; k < nNear; ++k) {
        const std::uint32_t p = nearP[k], i = nearI[k];
        if constexpr (Skip) {
          // The few pairs in range lie far apart in the pair arrays: fetch
          // what a later one reads while this one is evaluated.
          mayHold[p] = 1;
          if (k + kAhead < nNear) {
            const std::uint32_t pa = nearP[k + kAhead];
            __builtin_prefetch(&hist[pa]);
            __builtin_prefetch(&onSecond[slot[pa]], 1);
            if (extra) __builtin_prefetch(&histExtra[pa]);
          }
        }
        const std::uint32_t j = partner[p];
        const Vec3 xi = pos[i], vi = vel[i], wi = omg[i];
        const double ri = rad[i], mi = mass[i], Ii = inertia[i];
        const int mati = material[i];
        const Vec3 d = xi - pos[j];
        const double rj = rad[j];
        const double rs = ri + rj;
        const double dist2 = norm2(d);
        const double dist = std::sqrt(dist2);
        const double mj = mass[j], Ij = inertia[j];
        // 1/dist and the harmonic means R* and m* share one division (the
        // roots and divisions bound this loop's speed): with r = 1/(dist rs
        // msum), each reciprocal is r times the other factors. Coincident
        // centres take dist = 1 here and the normal +z.
        const double msum = mi + mj;
        const double rsm = rs * msum;
        const double dd = dist > 0 ? dist : 1.0;
        const double r = 1.0 / (dd * rsm);
        const double q = r * dd;  // 1/(rs msum)
        ContactGeometry cg;
        cg.normal = dist > 0 ? d * (r * rsm) : Vec3{0, 0, 1};
        cg.overlap = rs - dist;
        if (cg.overlap > 0) ++contactsOf[i];
        const double ci = ri - 0.5 * cg.overlap, cj = rj - 0.5 * cg.overlap;
        const Vec3 wj = omg[j];
        // Velocity of i's contact point relative to j's (arms -ci n and +cj n).
        const Vec3 vrel = vi - vel[j] - cross(wi * ci + wj * cj, cg.normal);
        const double vn = dot(vrel, cg.normal);
        cg.overlapRate = -vn;
        cg.tangentialVelocity = vrel - cg.normal * vn;
        cg.relativeOmega = wi - wj;
        cg.radius = ri * rj * (q * msum);
        cg.mass = mi * mj * (q * rs);
        cg.minRadius = std::min(ri, rj);
        if constexpr (std::is_same_v<R, EpsdRolling> || std::is_same_v<R, AnyModel>) {  // EPSD's dashpot
          const double Iri = Ii + mi * ri * ri, Irj = Ij + mj * rj * rj;
          cg.rollingInertia = Iri * Irj / (Iri + Irj);  // Ai et al. (2011) eq. (21)
        }
        cg.dt = dt;
        PairHistoryExtra* const hx = extra ? &histExtra[p] : nullptr;
        ContactHistory h = joinHistory(hist[p], hx);
        const ContactResult res = evaluateContact<N, T, R, A>(cg, pairs[mati * nm + material[j]], h);
        splitHistory(h, hist[p], hx);
        const Vec3 nxft = cross(cg.normal, res.tangentialForce);
        const Vec3 f = cg.normal * res.normalForce + res.tangentialForce;
        onFirst[k] = {f, nxft * (-ci) + res.rollingTorque};
        onSecond[slot[p]] = {-f, nxft * (-cj) - res.rollingTorque};
      }
      sumFirsts([&](std::size_t k) { return onFirst[k]; });
    };
    const bool skip = L.skipApart;
    // Each thread takes one contiguous run of groups holding its share of
    // the candidate pairs. Contiguous: what a thread writes here (each
    // particle's sum, the slots of its partners, mostly of nearby index) it
    // reads back in the gather below, split the same way in blocks.
    // Interleaved chunks sent half of those lines to the other core each
    // step, and where the two cores share no cache that cost the second
    // thread a third of its gain (docs/performance.md, "Two threads that
    // keep their own particles"). By candidates: a bed and the grains still
    // falling onto it differ several times in pairs per particle.
#pragma omp parallel if (worthThreads(static_cast<std::size_t>(n)))
    {
      const auto [gBegin, gEnd] = shareOfGroups(start, n, kGroup, groups);
      for (long long gi = gBegin; gi < gEnd; ++gi) {
        if (skip) group(gi, std::true_type{});
        else group(gi, std::false_type{});
      }
    }

    // The gather, in the reduction blocks: where this pass also ends the
    // step (Simulation::computeForces with finishStep: spheres without
    // bonds), the block's wall narrow phase comes first, and its wall
    // accounting and second half kick follow while the block is in cache,
    // its tallies and kinetic energy summed as accountWalls and secondHalf
    // sum them.
    const double halfStep = 0.5 * dt;
    const std::size_t nw = sim.walls_.size();
    const long long block = static_cast<long long>(kReductionBlock);
    const long long blocks = static_cast<long long>(reductionBlocks(static_cast<std::size_t>(n)));
#pragma omp parallel if (worthThreads(static_cast<std::size_t>(n)))
    {
      const auto [bBegin, bEnd] = shareOfGroups(start, n, block, blocks);  // the pair loop's split, in blocks
      for (long long b = bBegin; b < bEnd; ++b) {
        const long long i0 = b * block, i1 = std::min(n, i0 + block);
        if (finish) sim.wallNarrowPhase(static_cast<std::size_t>(i0), static_cast<std::size_t>(i1));
        for (long long i = i0; i < i1; ++i) {
          Vec3 f = g * mass[i] + firstSum[i].force;
          Vec3 t = firstSum[i].torque;
          const std::uint32_t r0 = L.reverseStart[i], r1 = L.reverseStart[i + 1];
          for (std::uint32_t k = r0; k < r1; ++k) {
            f += onSecond[k].force;
            t += onSecond[k].torque;
          }
          std::uint32_t touching = 0;
          const double ri = rad[i], mi = mass[i], Ii = inertia[i];
          const Vec3 vi = P.velocity[i], wi = P.omega[i];
          for (std::uint32_t k = W.start[i]; k < W.start[i + 1]; ++k) {
            if (!W.active[k]) continue;
            const SurfaceRef& s = sim.surfaces_[W.surface[k]];
            const WallState& ws = sim.walls_[s.wall];
            ContactGeometry cg;
            cg.normal = W.normal[k];
            cg.overlap = ri - W.distance[k];
            if (cg.overlap > 0) ++touching;
            const double ci = ri - 0.5 * cg.overlap;
            const Vec3 vrel = vi - wallVelocityAt(ws, W.point[k]) - cross(wi * ci, cg.normal);
            const double vn = dot(vrel, cg.normal);
            cg.overlapRate = -vn;
            cg.tangentialVelocity = vrel - cg.normal * vn;
            cg.relativeOmega = wi - ws.velocity.angular;
            cg.radius = ri;
            cg.minRadius = ri;
            cg.mass = mi;
            cg.rollingInertia = Ii + mi * ri * ri;
            cg.dt = dt;
            const ContactResult res =
                evaluateContact<N, T, R, A>(cg, pairs[material[i] * nm + s.material], W.history[k]);
            const Vec3 fw = cg.normal * res.normalForce + res.tangentialForce;
            W.force[k] = fw;
            f += fw;
            t += cross(cg.normal, res.tangentialForce) * (-ci) + res.rollingTorque;
          }
          sim.wallContactsOf_[i] = touching;
          P.force[i] = f;
          P.torque[i] = t;
        }
        if (finish) {
          if (nw > 0)
            sim.tallyWallContacts(static_cast<std::size_t>(i0), static_cast<std::size_t>(i1),
                                  sim.wallTally_.data() + b * nw);
          double kinetic = 0;
          for (long long i = i0; i < i1; ++i) {
            halfKick(P.velocity[i], P.omega[i], P.force[i], P.torque[i], halfStep, P.invMass[i], P.invInertia[i]);
            kinetic += kineticEnergy(P.velocity[i], P.omega[i], mass[i], inertia[i]);
          }
          sim.kineticOfBlock_[static_cast<std::size_t>(b)] = kinetic;
        }
      }
    }
  }

  /// The kernel for a fixed normal model N; tangential/rolling -1 = AnyModel.
  template <class N>
  static ForceKernel pick(int tangential, int rolling, bool adhesion) {
    return pickT<N>(tangential, rolling, adhesion);
  }

 private:
  template <class List, class F, std::size_t... I>
  static ForceKernel byIndex(int which, F&& f, std::index_sequence<I...>) {
    ForceKernel k = nullptr;
    ((which == static_cast<int>(I) ? (void)(k = f(static_cast<typename detail::Nth<List, I>::type*>(nullptr)))
                                   : void()),
     ...);
    if (which < 0) k = f(static_cast<AnyModel*>(nullptr));
    return k;
  }
  template <class N>
  static ForceKernel pickT(int tangential, int rolling, bool adhesion) {
    return byIndex<TangentialModels>(
        tangential,
        [&](auto* t) {
          using T = std::remove_pointer_t<decltype(t)>;
          return byIndex<RollingModels>(
              rolling,
              [&](auto* r) -> ForceKernel {
                using R = std::remove_pointer_t<decltype(r)>;
                if (adhesion) return &ForceLoops::run<N, T, R, AnyModel>;
                return &ForceLoops::run<N, T, R, NoAdhesion>;
              },
              std::make_index_sequence<RollingModels::size>{});
        },
        std::make_index_sequence<TangentialModels::size>{});
  }
};

}  // namespace grist

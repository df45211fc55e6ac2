// Microbenchmark of the Hertz-Mindlin contact law alone (no neighbour list,
// no memory traffic beyond a few kB of contacts): its throughput on
// independent contacts and its latency on a chain in which each contact
// waits for the previous one's force. Set against the per-contact cost of
// the settle benchmark's pair loop, it says whether that loop is bound by the
// law's arithmetic, by the law's dependency chain or by memory
// (docs/performance.md, "The contact law alone").
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "grist/contact/contact_kernel.hpp"

using namespace grist;

namespace {

template <class List, class M>
auto& slot(PairParams& p) {
  if constexpr (std::is_same_v<List, NormalModels>) return std::get<IndexIn<List, M>::value>(p.normal);
  else return std::get<IndexIn<List, M>::value>(p.tangential);
}

// The settle benchmark's beads: E = 5 MPa, nu = 0.3, d = 2 mm, 1500 kg/m3,
// e = 0.5 (beta of Tsuji's rule), friction 0.5.
PairParams settleBeads() {
  const double e = 5e6, nu = 0.3, g = e / (2 * (1 + nu));
  const double eStar = 1.0 / (2 * (1 - nu * nu) / e), gStar = 1.0 / (2 * (2 - nu) / g);
  const double lnE = std::log(0.5), beta = -lnE / std::sqrt(lnE * lnE + 9.8696044010893586);
  PairParams p;
  slot<NormalModels, HertzMindlinNormal>(p) = {eStar, beta, std::sqrt(2 * eStar), true};
  slot<TangentialModels, MindlinTangential>(p) = {{0.5, 0.5}, std::sqrt(8 * gStar), 8 * gStar};
  return p;
}

// Contacts as a settled bed has them: overlaps up to 1 % of the radius, slow
// relative motion, springs partly loaded; a tenth sliding.
struct Contacts {
  std::vector<ContactGeometry> geometry;
  std::vector<ContactHistory> history;
};
Contacts makeContacts(std::size_t n) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1), pos(0, 1);
  Contacts c;
  const double r = 1e-3, m = 1500 * 4.18879020478639 * r * r * r;
  for (std::size_t k = 0; k < n; ++k) {
    Vec3 nrm{u(rng), u(rng), u(rng)};
    nrm = nrm * (1 / norm(nrm));
    ContactGeometry g{};
    g.normal = nrm;
    g.overlap = 1e-5 * pos(rng);
    g.overlapRate = 1e-3 * u(rng);
    Vec3 vt{u(rng), u(rng), u(rng)};
    vt = (vt - nrm * dot(vt, nrm)) * 1e-3;
    g.tangentialVelocity = vt;
    g.radius = 0.5 * r;
    g.minRadius = r;
    g.mass = 0.5 * m;
    g.dt = 1.9e-5;
    ContactHistory h;
    h.shear = vt * (k % 10 == 0 ? 1e-1 : 1e-3);  // the tenth beyond the Coulomb cap
    c.geometry.push_back(g);
    c.history.push_back(h);
  }
  return c;
}

constexpr std::size_t kContacts = 4096;

// chained: each contact's overlap waits for the previous force (scaled to
// nothing), so no two evaluations overlap in the core: the law's latency per
// contact; otherwise its throughput.
template <bool chained>
void contacts(benchmark::State& state) {
  const PairParams p = settleBeads();
  Contacts c = makeContacts(kContacts);
  double carry = 0;
  for (auto _ : state) {
    for (std::size_t k = 0; k < kContacts; ++k) {
      ContactGeometry g = c.geometry[k];
      if constexpr (chained) g.overlap += carry * 1e-300;
      ContactHistory h = c.history[k];  // the same start every pass
      const ContactResult res = evaluateContact<HertzMindlinNormal, MindlinTangential, NoRolling, NoAdhesion>(g, p, h);
      if constexpr (chained) carry = res.normalForce + res.tangentialForce.x + h.shear.x;
      else carry += res.normalForce + res.tangentialForce.x;
    }
    benchmark::DoNotOptimize(carry);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kContacts));
}
void independentContacts(benchmark::State& state) { contacts<false>(state); }
void chainedContacts(benchmark::State& state) { contacts<true>(state); }
BENCHMARK(independentContacts);
BENCHMARK(chainedContacts);

}  // namespace

BENCHMARK_MAIN();

// Reproducibility: a run is a pure function of its scenario and seed. The
// force pass writes every pair into its own slot and gathers them in a fixed
// order, and sums use fixed blocks, so the thread count must not change a
// single bit; the same seed must repeat the run exactly, another seed not.
#include <gtest/gtest.h>
#include <omp.h>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "grist/scenario/scenario.hpp"
#include "grist/sim/simulation.hpp"

using namespace grist;

namespace {

// A simulation of the scenario text, set up, on `threads` threads forked
// even for a small system (threshold 0, grist/core/parallel.hpp), with the
// pair loop's passing over apart pairs as given (RunOptions::skipApart).
std::unique_ptr<Simulation> setUp(const std::string& yaml, const std::string& file, int threads, int skipApart) {
  RunOptions o{"", threads, false, false, 0};
  o.skipApart = skipApart;
  auto sim = std::make_unique<Simulation>(parseScenario(yaml, file), o);
  sim->setup();
  return sim;
}

constexpr int kCount = 300;
constexpr long long kSteps = 2000;

// 300 beads (1.8-2.2 mm) thrown down at 0.3 m/s into a box under gravity,
// with friction and EPSD rolling resistance: within 2000 steps (0.044 s) the
// bed hits the floor and compacts, so every particle collides, slides, rolls
// and the neighbour lists are rebuilt (particles are re-sorted) many times.
struct State {
  std::vector<Vec3> x, v, w;
  std::size_t contacts = 0, candidates = 0;
  long long rebuilds = 0;
  int threadsUsed = 0;
};

State runScenario(unsigned seed, int threads, int skipApart = -1) {
  const std::string yaml =
      "simulation: {name: det, seed: " + std::to_string(seed) +
      ", gravity: [0, 0, -9.81], timestep: {auto: 0.2}}\n"
      "materials:\n"
      "  glass: {density: 2500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}\n"
      "  steel: {density: 7800, youngs_modulus: 2.0e11, poisson_ratio: 0.3}\n"
      "interactions:\n"
      "  - {between: [glass, glass], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.1}\n"
      "  - {between: [glass, steel], restitution: 0.5, static_friction: 0.3, rolling_friction: 0.1}\n"
      "contact_model: {normal: hertz_mindlin, rolling: epsd}\n"
      "particles:\n"
      "  bead: {material: glass, shape: sphere, diameter: {distribution: uniform, min: 1.8e-3, max: 2.2e-3}}\n"
      "walls:\n"
      "  bin: {type: box, min: [0, 0, 0], max: [0.02, 0.02, 0.03], material: steel}\n"
      "insert:\n"
      "  - {particles: bead, count: 300, velocity: [0, 0, -0.3], region: {type: box, min: [0, 0, 0], max: [0.02, "
      "0.02, 0.018]}}\n"
      "stages:\n"
      "  - {name: fall, duration: 1.0}\n";
  // Threshold 0: the 2-thread run really splits every loop.
  auto run = setUp(yaml, "det.yaml", threads, skipApart);
  Simulation& sim = *run;
  State s;
  s.threadsUsed = omp_get_max_threads();
  while (sim.steps() < kSteps) sim.step();
  const ParticleStore& P = sim.particles();
  for (int id = 0; id < kCount; ++id) {
    const long long i = sim.indexOf(id);
    if (i < 0) continue;  // a lost particle shows up as a size mismatch below
    s.x.push_back(P.position[i]);
    s.v.push_back(P.velocity[i]);
    s.w.push_back(P.omega[i]);
  }
  s.contacts = sim.particleContacts() + sim.wallContacts();
  s.rebuilds = sim.rebuilds();
  return s;
}

bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// Number of particles whose position, velocity or angular velocity differ in
// any bit; prints the first few.
int differences(const State& a, const State& b) {
  if (a.x.size() != b.x.size()) return kCount;
  int diff = 0;
  for (std::size_t k = 0; k < a.x.size(); ++k) {
    bool eq = true;
    for (int c = 0; c < 3; ++c)
      eq = eq && same(a.x[k][c], b.x[k][c]) && same(a.v[k][c], b.v[k][c]) && same(a.w[k][c], b.w[k][c]);
    if (!eq && ++diff <= 3)
      std::printf("id %zu: x %.17g vs %.17g, v %.17g vs %.17g, w %.17g vs %.17g\n", k, a.x[k].x, b.x[k].x,
                  a.v[k].x, b.v[k].x, a.w[k].x, b.w[k].x);
  }
  return diff;
}

}  // namespace

TEST(Determinism, ThreadCountAndSeed) {
  const State one = runScenario(7, 1);
  const State two = runScenario(7, 2);
  const State again = runScenario(7, 1);
  const State other = runScenario(8, 1);
  std::printf("contacts at the end %zu, neighbour rebuilds %lld\n", one.contacts, one.rebuilds);

  // The runs did what makes determinism non-trivial.
  ASSERT_EQ(one.x.size(), static_cast<std::size_t>(kCount));
  EXPECT_EQ(one.threadsUsed, 1);
  EXPECT_EQ(two.threadsUsed, 2);
  EXPECT_GT(one.contacts, static_cast<std::size_t>(kCount));  // a compacted bed: > 1 contact per particle
  EXPECT_GT(one.rebuilds, 5);

  // Bit-identical per id: 1 vs 2 threads, and the same seed twice.
  EXPECT_EQ(differences(one, two), 0) << "1 vs 2 threads";
  EXPECT_EQ(differences(one, again), 0) << "same seed, second run";
  // Another seed places the particles elsewhere: nearly all of them differ.
  EXPECT_GT(differences(one, other), kCount * 9 / 10) << "seed 7 vs seed 8";
}

// The sums over particles (the kinetic energy; each wall's force, torque,
// power, work and processed mass) are taken in blocks of 1,024 particles
// inside the force pass: 2,100 beads thrown sideways and down into a tall
// box touch its walls over the whole height, so the wall tallies of all
// three blocks count, and they must add up to the same bits on 1 and 2
// threads.
namespace {
struct Totals {
  double kinetic = 0;
  Vec3 force, torque;
  double power = 0, work = 0, massProcessed = 0;
  std::size_t wallContacts = 0, particles = 0;
};

Totals runBlocks(int threads) {
  const std::string yaml =
      "simulation: {name: blocks, seed: 3, gravity: [0, 0, -9.81], timestep: {auto: 0.2}}\n"
      "materials:\n"
      "  glass: {density: 2500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}\n"
      "interactions:\n"
      "  - {between: [glass, glass], restitution: 0.5, static_friction: 0.5}\n"
      "particles:\n"
      "  bead: {material: glass, shape: sphere, diameter: {distribution: uniform, min: 1.8e-3, max: 2.2e-3}}\n"
      "walls:\n"
      "  bin: {type: box, min: [0, 0, 0], max: [0.02, 0.02, 0.14], material: glass}\n"
      "insert:\n"
      "  - {particles: bead, count: 2100, velocity: [0.3, 0.2, -0.3], region: {type: box, min: [0, 0, 0], "
      "max: [0.02, 0.02, 0.1]}}\n"
      "stages:\n"
      "  - {name: fall, duration: 1.0}\n";
  auto run = setUp(yaml, "blocks.yaml", threads, -1);
  Simulation& sim = *run;
  while (sim.steps() < 400) sim.step();
  const WallState& bin = sim.wallState(0);
  return {sim.kineticEnergy(), bin.force,      bin.torque,           bin.power,
          bin.work,           bin.massProcessed, sim.wallContacts(), sim.particles().size()};
}

bool sameVec(const Vec3& a, const Vec3& b) { return same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z); }
}  // namespace

TEST(Determinism, BlockSumsAcrossThreads) {
  const Totals one = runBlocks(1), two = runBlocks(2);
  ASSERT_EQ(one.particles, 2100u);
  // The beads thrown at the +x and +y walls (0.3 and 0.2 m/s for 8.8 ms,
  // 400 steps of 2.2e-5 s) press on them at every height: the walls are
  // pushed outwards, by contacts in every block.
  EXPECT_GT(one.wallContacts, 50u);
  EXPECT_GT(one.force.x, 0.0);
  EXPECT_GT(one.force.y, 0.0);
  EXPECT_GT(one.massProcessed, 0.0);
  EXPECT_TRUE(same(one.kinetic, two.kinetic)) << one.kinetic << " vs " << two.kinetic;
  EXPECT_TRUE(sameVec(one.force, two.force)) << one.force.z << " vs " << two.force.z;
  EXPECT_TRUE(sameVec(one.torque, two.torque));
  EXPECT_TRUE(same(one.power, two.power));
  EXPECT_TRUE(same(one.work, two.work));
  EXPECT_TRUE(same(one.massProcessed, two.massProcessed));
}

// The pair loop may pass over candidate pairs that are apart and hold no
// force and no history (NeighborList::skipApart, chosen at each rebuild from
// the share of contacts). Passing over them or not must give the same bits:
// forced both ways, on the bed of beads above (contacts made and broken,
// EPSD rolling springs) and on multi-sphere grains, whose candidates are
// mostly apart. A pair that parts and is not cleared, or one in range whose
// flag is not set, leaves a stale force and fails this.
namespace {
State runGrains(int skipApart) {
  const std::string yaml =
      "simulation: {name: grains, seed: 5, gravity: [0, 0, -9.81], timestep: {auto: 0.2}, skin: 0.4}\n"
      "materials:\n"
      "  rice: {density: 1500, youngs_modulus: 5.0e6, poisson_ratio: 0.25}\n"
      "interactions:\n"
      "  - {between: [rice, rice], restitution: 0.5, static_friction: 0.4, rolling_friction: 0.1}\n"
      "contact_model: {normal: hertz_mindlin, rolling: epsd}\n"
      "particles:\n"
      "  grain: {material: rice, shape: multisphere, axisymmetric: {length: 6.0e-3, aspect_ratio: 3, spheres: 7}}\n"
      "walls:\n"
      "  bin: {type: box, min: [0, 0, 0], max: [0.03, 0.03, 0.05], material: rice}\n"
      "insert:\n"
      "  - {particles: grain, count: 250, velocity: [0, 0, -0.5], region: {type: box, min: [0, 0, 0], max: [0.03, "
      "0.03, 0.025]}}\n"
      "stages:\n"
      "  - {name: fall, duration: 1.0}\n";
  auto run = setUp(yaml, "grains.yaml", 1, skipApart);
  Simulation& sim = *run;
  while (sim.steps() < 5000) sim.step();
  State s;
  const ParticleStore& P = sim.particles();
  for (std::size_t i = 0; i < P.size(); ++i) {
    s.x.push_back(P.position[i]);
    s.v.push_back(P.velocity[i]);
    s.w.push_back(P.omega[i]);
  }
  s.contacts = sim.particleContacts();
  s.rebuilds = sim.rebuilds();
  s.candidates = sim.pairCandidates();
  return s;
}
}  // namespace

TEST(Determinism, PassingOverApartPairs) {
  const State dense = runScenario(7, 1, 0), skipping = runScenario(7, 1, 1), chosen = runScenario(7, 2, -1);
  EXPECT_GT(dense.contacts, static_cast<std::size_t>(kCount));
  EXPECT_EQ(differences(dense, skipping), 0) << "beads: every pair evaluated vs apart ones passed over";
  EXPECT_EQ(differences(dense, chosen), 0) << "beads: chosen at each rebuild, two threads";

  const State g0 = runGrains(0), g1 = runGrains(1);
  std::printf("grains: %zu sphere contacts, %zu candidate pairs, %lld rebuilds\n", g0.contacts, g0.candidates,
              g0.rebuilds);
  ASSERT_EQ(g0.x.size(), g1.x.size());
  EXPECT_GT(g0.contacts, 150u);  // the grains landed on one another
  EXPECT_GT(g0.candidates, 4 * g0.contacts);  // candidates mostly apart
  EXPECT_GT(g0.rebuilds, 5);
  int diff = 0;
  for (std::size_t k = 0; k < g0.x.size(); ++k)
    for (int c = 0; c < 3; ++c)
      diff += !(same(g0.x[k][c], g1.x[k][c]) && same(g0.v[k][c], g1.v[k][c]) && same(g0.w[k][c], g1.w[k][c]));
  EXPECT_EQ(diff, 0) << "grains: every pair evaluated vs apart ones passed over";
}

// One candidate pair through several bounces within one neighbour list (a
// skin of a diameter, no rebuild): each time the bead parts from the one
// below, its history must be cleared, which needs its flag set while it
// touched. Walton-Braun's loading history (the largest overlap) is what
// would survive: Hertz and Mindlin end a contact at zero force and a spring
// cut to zero by Coulomb's limit, so under them a stale slot holds zeros.
// Forced both ways, the same bits.
namespace {
struct Bounce {
  Vec3 xTop, vTop, xBottom, vBottom;
  int onsets = 0;
  long long rebuilds = 0;
};

Bounce runBounce(int skipApart) {
  const std::string yaml =
      "simulation: {name: bounce, seed: 1, gravity: [0, 0, -9.81], timestep: {auto: 0.2}, skin: 1.0}\n"
      "materials:\n"
      "  glass: {density: 2500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}\n"
      "interactions:\n"
      "  - {between: [glass, glass], restitution: 0.8, static_friction: 0.3}\n"
      "contact_model: {normal: hysteretic_linear, stiffness: 100}\n"
      "particles:\n"
      "  bead: {material: glass, shape: sphere, diameter: 2.0e-3}\n"
      "walls:\n"
      "  bin: {type: box, min: [0, 0, 0], max: [0.02, 0.02, 0.02], material: glass}\n"
      "insert:\n"
      "  - {particles: bead, at: [[0.01, 0.01, 1.0e-3], [0.01, 0.01, 3.3e-3]]}\n"
      "stages:\n"
      "  - {name: bounce, duration: 1.0}\n";
  auto run = setUp(yaml, "bounce.yaml", 1, skipApart);
  Simulation& sim = *run;
  Bounce b;
  bool touching = false;
  while (sim.steps() < 12000) {
    sim.step();
    const bool now = sim.particleContacts() > 0;
    b.onsets += now && !touching;
    touching = now;
  }
  const ParticleStore& P = sim.particles();
  const long long top = sim.indexOf(1), bottom = sim.indexOf(0);
  b.xTop = P.position[top];
  b.vTop = P.velocity[top];
  b.xBottom = P.position[bottom];
  b.vBottom = P.velocity[bottom];
  b.rebuilds = sim.rebuilds();
  return b;
}
}  // namespace

TEST(Determinism, BouncesWithinOneList) {
  const Bounce dense = runBounce(0), skipping = runBounce(1);
  std::printf("bounce: %d contacts begun, %lld neighbour builds\n", dense.onsets, dense.rebuilds);
  EXPECT_GE(dense.onsets, 3);
  EXPECT_EQ(dense.rebuilds, skipping.rebuilds);
  EXPECT_LE(dense.rebuilds, 1);  // every bounce on the list of the first build
  EXPECT_TRUE(sameVec(dense.xTop, skipping.xTop)) << dense.xTop.z << " vs " << skipping.xTop.z;
  EXPECT_TRUE(sameVec(dense.vTop, skipping.vTop)) << dense.vTop.z << " vs " << skipping.vTop.z;
  EXPECT_TRUE(sameVec(dense.xBottom, skipping.xBottom)) << dense.xBottom.z << " vs " << skipping.xBottom.z;
  EXPECT_TRUE(sameVec(dense.vBottom, skipping.vBottom)) << dense.vBottom.z << " vs " << skipping.vBottom.z;
}

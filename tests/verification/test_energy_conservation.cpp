// An elastic, frictionless gas of Hertz spheres in a box conserves energy:
// with restitution 1 the Hertz contact has no dashpot (beta = 0), friction 0
// removes the tangential force, rolling resistance is off and there is no
// gravity, so the only energy is kinetic plus the elastic energy stored in
// the contacts. Velocity Verlet is symplectic: the total shows no drift, only
// a bounded O(dt^2) error (Hairer, Lubich & Wanner 2006, ch. IX).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>

#include "grist/scenario/scenario.hpp"
#include "grist/sim/simulation.hpp"

using namespace grist;

namespace {

constexpr double kR = 1e-3;                                  // m
constexpr double kYoungs = 5e6, kNu = 0.3;                   // glass (particles)
constexpr double kWallYoungs = 2e11, kWallNu = 0.3;          // steel (box)
constexpr double kBox = 0.028;                               // m: solid fraction 0.095
constexpr int kSide = 8, kCount = 500;                       // first 500 sites of an 8^3 lattice
constexpr long long kSteps = 100000, kSample = 1000;

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// Hertz elastic energy, the integral of F = 4/3 E* sqrt(R*) d^1.5:
// U = 8/15 E* sqrt(R*) d^2.5 (Johnson 1985, eq. 4.23). Pairs: R* = r/2,
// 1/E* = 2 (1 - nu^2)/E; walls: R* = r, 1/E* = (1 - nu^2)/E + (1 - nu_w^2)/E_w.
double hertzEnergy(double eStar, double rStar, double d) {
  return d > 0 ? 8.0 / 15.0 * eStar * std::sqrt(rStar) * std::pow(d, 2.5) : 0.0;
}

struct Energy {
  double kinetic = 0, elastic = 0;
  long long contacts = 0;
  double total() const { return kinetic + elastic; }
};

// Computed from the state alone (not from the engine's force loop).
Energy energyOf(const Simulation& sim) {
  const double ePair = kYoungs / (2 * (1 - kNu * kNu));
  const double eWall = 1.0 / ((1 - kNu * kNu) / kYoungs + (1 - kWallNu * kWallNu) / kWallYoungs);
  const ParticleStore& P = sim.particles();
  Energy e;
  for (std::size_t i = 0; i < P.size(); ++i) {
    e.kinetic += 0.5 * P.mass[i] * norm2(P.velocity[i]) + 0.5 * norm2(P.omega[i]) / P.invInertia[i];
    for (int a = 0; a < 3; ++a)
      for (double gap : {P.position[i][a], kBox - P.position[i][a]}) {
        e.elastic += hertzEnergy(eWall, kR, kR - gap);
        e.contacts += gap < kR;
      }
    for (std::size_t j = i + 1; j < P.size(); ++j) {
      const double d = 2 * kR - norm(P.position[i] - P.position[j]);
      e.elastic += hertzEnergy(ePair, 0.5 * kR, d);
      e.contacts += d > 0;
    }
  }
  return e;
}

}  // namespace

TEST(EnergyConservation, ElasticHertzGasInABox) {
  // Lattice sites 3.5 mm apart (1.5 mm gaps), per-particle random velocities,
  // components uniform in [-0.5, 0.5] m/s from a fixed seed. Mean free path
  // ~2 mm: about 150 collisions per particle over the 1.2 s run.
  std::mt19937_64 rng(20240517);
  auto uniform = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5; };
  const double h = kBox / kSide;
  std::string at, vel;
  std::vector<Vec3> v0;
  for (int k = 0; k < kCount; ++k) {
    const int ix = k % kSide, iy = (k / kSide) % kSide, iz = k / (kSide * kSide);
    const Vec3 v{uniform(), uniform(), uniform()};
    v0.push_back(v);
    at += std::string(k ? ", " : "") + "[" + num((ix + 0.5) * h) + ", " + num((iy + 0.5) * h) + ", " +
          num((iz + 0.5) * h) + "]";
    vel += std::string(k ? ", " : "") + "[" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + "]";
  }
  const std::string yaml =
      "simulation: {name: gas, seed: 3, gravity: [0, 0, 0], timestep: {auto: 0.1}}\n"
      "materials:\n"
      "  glass: {density: 2500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}\n"
      "  steel: {density: 7800, youngs_modulus: 2.0e11, poisson_ratio: 0.3}\n"
      "interactions:\n"
      "  - {between: [glass, glass], restitution: 1.0, static_friction: 0, rolling_friction: 0}\n"
      "  - {between: [glass, steel], restitution: 1.0, static_friction: 0, rolling_friction: 0}\n"
      "contact_model: {normal: hertz_mindlin, rolling: none}\n"
      "particles:\n"
      "  bead: {material: glass, shape: sphere, diameter: 2.0e-3}\n"
      "walls:\n"
      "  box: {type: box, min: [0, 0, 0], max: [" + num(kBox) + ", " + num(kBox) + ", " + num(kBox) +
      "], material: steel}\n"
      "insert:\n"
      "  - {particles: bead, at: [" + at + "], velocities: [" + vel + "]}\n"
      "stages:\n"
      "  - {name: gas, duration: 1.0}\n";
  Simulation sim(parseScenario(yaml, "gas.yaml"), RunOptions{"", 1, false, false});
  sim.setup();
  ASSERT_EQ(sim.particles().size(), static_cast<std::size_t>(kCount));

  const Energy start = energyOf(sim);
  ASSERT_EQ(start.contacts, 0);  // the lattice starts with every particle free
  double maxDev = 0, maxKineticDev = 0, maxElasticShare = 0;
  long long contactsSeen = 0;
  while (sim.steps() < kSteps) {
    sim.step();
    if (sim.steps() % kSample == 0) {
      const Energy e = energyOf(sim);
      maxDev = std::max(maxDev, std::abs(e.total() / start.total() - 1));
      maxKineticDev = std::max(maxKineticDev, std::abs(e.kinetic / start.total() - 1));
      maxElasticShare = std::max(maxElasticShare, e.elastic / start.total());
      contactsSeen += e.contacts;
    }
  }
  const Energy end = energyOf(sim);
  const double endDev = end.total() / start.total() - 1;

  // Collisions really happened: almost every particle's velocity was changed.
  const ParticleStore& P = sim.particles();
  int changed = 0;
  for (int id = 0; id < kCount; ++id) {
    const long long i = sim.indexOf(id);
    ASSERT_GE(i, 0);
    changed += norm(P.velocity[i] - v0[id]) > 0.1 * norm(v0[id]);
  }
  std::printf(
      "dt %.3g s (%.3g Rayleigh), %lld steps, t = %.3g s; E0 = %.6g J\n"
      "end deviation %.3g, max |dE/E0| %.3g (every %lld steps); kinetic alone max %.3g, elastic share max %.3g\n"
      "contacts summed over samples %lld, particles deflected %d / %d\n",
      sim.dt(), sim.dt() / sim.derived().rayleighTime, sim.steps(), sim.time(), start.total(), endDev, maxDev,
      kSample, maxKineticDev, maxElasticShare, contactsSeen, changed, kCount);
  // Tolerance 0.1% of the initial energy, at the end and at every sample.
  EXPECT_LT(std::abs(endDev), 1e-3);
  EXPECT_LT(maxDev, 1e-3);
  EXPECT_GT(changed, kCount * 9 / 10);
  EXPECT_GT(contactsSeen, 100);
}

// Breakage by replacement in the step loop (sim/breakage_process.cpp):
//
// 1. Tavares frequency (issue 12, verification 2): 2,000 identical spheres
//    each hit a steel plate once at speed v. The loading work of the normal
//    force on a sphere is its normal kinetic energy, m v^2 / 2, of which it
//    takes the share C_p / (C_p + C_steel), C = (1 - nu^2) / E; so its event
//    energy is e = share v^2 / 2 and the fraction broken must be
//    P0(e; d) (seed 000 eq. 3) within 3 binomial standard errors, at the
//    energies where P0 is 0.2, 0.5 and 0.8.
// 2. Damage (verification 2): one sphere bounces between two plates with
//    sub-critical impacts; after each, its fracture energy must be the
//    Tavares damage law applied to the previous one with that impact's
//    share v_n^2 / 2 (v_n measured in flight) within 1e-4 (measured: 1e-6
//    to 8e-6 at 200 steps per contact).
// 3. Conservation (verification 1): pairs of spheres (and of multi-sphere
//    grains) collide head-on in free space, with a common drift so that the
//    momentum is not zero: hundreds break. Mass present plus fines equals
//    the inserted mass to 1e-12 relative, and the momentum of the particles
//    plus the fines' to 1e-9 relative; the energy relaxation puts in stays
//    below 1 % of each breaking event's energy.
// 4. State: a restart from a checkpoint taken while fragments relax, and a
//    run on two threads, end bit-identical to one uninterrupted
//    single-thread run.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "grist/breakage/tavares.hpp"
#include "grist/core/constants.hpp"
#include "grist/scenario/scenario.hpp"
#include "grist/sim/breakage_process.hpp"
#include "grist/sim/simulation.hpp"

using namespace grist;

namespace {

// Corn, seed 000 Table 6 (e_inf, d0, phi, k_p), sigma of its Table 5.
constexpr double kD = 8e-3, kDensity = 1300, kYoung = 1.01e7, kNu = 0.45;
constexpr double kSteelG = 7.9e10, kSteelNu = 0.3;
const char* kTavares = "{e_inf: 26.87, d0: 12.56e-3, phi: 2.75, sigma: 0.6, k_p: 53.43e6, gamma: 5}";

TavaresParams cornTavares() {
  TavaresParams p;
  p.e_inf = 26.87, p.d0 = 12.56e-3, p.phi = 2.75, p.sigma = 0.6, p.k_p = 53.43e6, p.gamma = 5;
  p.e_max_factor = std::numeric_limits<double>::infinity();
  return p;
}

double plateShare() {
  const double cp = (1 - kNu * kNu) / kYoung;
  const double cs = (1 - kSteelNu * kSteelNu) / (2 * kSteelG * (1 + kSteelNu));
  return cp / (cp + cs);
}

std::string materials() {
  return fmt::format(R"(materials:
  corn: {{density: {}, youngs_modulus: {}, poisson_ratio: {}}}
  steel: {{density: 7800, shear_modulus: {}, poisson_ratio: {}}}
interactions:
  - {{between: [corn, corn], restitution: 0.5, static_friction: 0.35}}
  - {{between: [corn, steel], restitution: 0.9, static_friction: 0.35}}
contact_model: {{normal: hertz_mindlin}}
)",
                     kDensity, kYoung, kNu, kSteelG, kSteelNu);
}

/// The materials and the 8 mm corn sphere of the Tavares tests (Table 6 values).
std::string cornSpheres() {
  return materials() + fmt::format(R"(particles:
  corn:
    material: corn
    shape: sphere
    diameter: {}
    breakage:
      tavares: {}
      t10: {{max: 0.1}}
      fragments: {{minimum_size: 2e-3}}
)",
                                   kD, kTavares);
}

std::string positionsList(const std::vector<Vec3>& p) {
  std::string s = "[";
  for (std::size_t k = 0; k < p.size(); ++k)
    s += fmt::format("{}[{:.9g}, {:.9g}, {:.9g}]", k ? ", " : "", p[k].x, p[k].y, p[k].z);
  return s + "]";
}

double hertzContactTime(double v) {
  // Two-body Hertz collision time with the plate (Johnson 1985: 2.9432 delta_max / v).
  const double m = kDensity * kPi * kD * kD * kD / 6, r = 0.5 * kD;
  const double eStar = 1.0 / ((1 - kNu * kNu) / kYoung + (1 - kSteelNu * kSteelNu) / (2 * kSteelG * (1 + kSteelNu)));
  return 2.9432 * std::pow(15 * m * v * v / (16 * eStar * std::sqrt(r)), 0.4) / v;
}

/// Fraction of n spheres broken by one impact at speed v.
double brokenFraction(double v, int n) {
  std::vector<Vec3> at;
  const int side = static_cast<int>(std::ceil(std::sqrt(n)));
  const double gap = 0.2e-3;  // above the plate
  for (int k = 0; k < n; ++k) at.push_back({(k % side) * 2.5 * kD, (k / side) * 2.5 * kD, 0.5 * kD + gap});
  const double tc = hertzContactTime(v);
  const double dt = tc / 200;
  // Past the deepest compression (half the contact time) of every sphere.
  const double end = gap / v + 0.75 * tc;
  const std::string yaml = fmt::format(R"(simulation: {{name: tavares-frequency, seed: 17, gravity: [0, 0, 0], timestep: {:.9g},
             domain: {{min: [-0.05, -0.05, -0.01], max: [{:.6g}, {:.6g}, 0.03]}}}}
{}walls:
  plate: {{type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: steel}}
insert:
  - {{particles: corn, at: {}, velocity: [0, 0, {:.9g}]}}
stages:
  - {{name: impact, duration: {:.9g}}}
)",
                                       dt, side * 2.5 * kD + 0.05, side * 2.5 * kD + 0.05, cornSpheres(),
                                       positionsList(at), -v, end);
  Simulation sim(parseScenario(yaml, "tavares_frequency.yaml"), RunOptions{"", 1, false, false, -1});
  sim.run();
  const auto j = nlohmann::json::parse(sim.lastResults());
  return j["breakage"]["by_template"]["corn"]["fraction_broken"].get<double>();
}

}  // namespace

TEST(BreakageReplacement, TavaresFractionBrokenIsP0AtThreeEnergies) {
  const TavaresParams p = cornTavares();
  const int n = 2000;
  for (double target : {0.2, 0.5, 0.8}) {
    const double e = fractureEnergyQuantile(p, target, kD);  // J/kg the sphere must take
    const double v = std::sqrt(2 * e / plateShare());
    const double fraction = brokenFraction(v, n);
    const double se = std::sqrt(target * (1 - target) / n);
    std::printf("P0 %.1f: broken %.4f (standard error %.4f)\n", target, fraction, se);
    EXPECT_NEAR(fraction, target, 3 * se) << "P0 = " << target << ", e = " << e << " J/kg, v = " << v << " m/s";
  }
}

TEST(BreakageReplacement, DamageLawOverSubCriticalImpacts) {
  // One sphere between two plates 30 mm apart; its fracture energy is read
  // before it moves, and it is sent at the speed that puts 40 % of it in.
  const auto yamlFor = [&](double v) {
    return fmt::format(R"(simulation: {{name: damage, seed: 4, gravity: [0, 0, 0], timestep: {:.9g},
             domain: {{min: [-0.02, -0.02, -0.005], max: [0.02, 0.02, 0.035]}}}}
{}walls:
  floor: {{type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: steel}}
  roof: {{type: plane, point: [0, 0, 0.03], normal: [0, 0, -1], material: steel}}
insert:
  - {{particles: corn, at: [[0, 0, 0.015]], velocity: [0, 0, {:.9g}]}}
stages:
  - {{name: bounce, duration: 1}}
)",
                       hertzContactTime(std::max(v, 1.0)) / 200, cornSpheres(), -v);
  };
  double e0 = 0;
  {
    Simulation probe(parseScenario(yamlFor(0.0), "damage.yaml"), RunOptions{"", 1, false, false, -1});
    probe.setup();
    probe.step();
    ASSERT_EQ(probe.breakage()->units().size(), 1u);
    e0 = probe.breakage()->units().begin()->second.fractureEnergy;
  }
  const double share = plateShare();
  const double v0 = std::sqrt(2 * 0.4 * e0 / share);
  Simulation sim(parseScenario(yamlFor(v0), "damage.yaml"), RunOptions{"", 1, false, false, -1});
  sim.setup();
  sim.step();
  const auto& units = sim.breakage()->units();
  ASSERT_EQ(units.begin()->second.fractureEnergy, e0) << "the same particle draws the same fracture energy";
  double expected = e0;
  long long closed = 0;
  double vFlight = v0;
  for (long long s = 0; s < 2000000 && closed < 3; ++s) {
    // In flight (mid-gap, no contact): the speed the next impact starts at.
    const double z = sim.particles().position[0].z;
    if (std::abs(z - 0.015) < 2e-3) vFlight = std::abs(sim.particles().velocity[0].z);
    sim.step();
    ASSERT_EQ(units.size(), 1u) << "sub-critical impacts must not break it";
    const auto& u = units.begin()->second;
    if (u.closedEvents > closed) {
      closed = u.closedEvents;
      expected = applyStressing(expected, share * vFlight * vFlight / 2, 5.0).fractureEnergy;
      EXPECT_NEAR(u.fractureEnergy / expected, 1.0, 1e-4) << "after impact " << closed;
      EXPECT_LT(u.fractureEnergy, e0) << "damage lowers the fracture energy";
    }
  }
  EXPECT_EQ(closed, 3);
}

namespace {

/// Pairs colliding head-on along z at +-v over a common drift along x.
std::string collisionScenario(bool clumps, double v, double stage) {
  std::vector<Vec3> at, vel;
  const double d = clumps ? 6e-3 : kD, spacing = 3 * d;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      at.push_back({i * spacing, j * spacing, -0.55 * d - 0.1e-3});
      at.push_back({i * spacing, j * spacing, 0.55 * d + 0.1e-3});
    }
  std::string velocities = "[";
  for (std::size_t k = 0; k < at.size(); ++k)
    velocities += fmt::format("{}[1.0, 0.2, {:.9g}]", k ? ", " : "", k % 2 ? -v : 1.5 * v);
  velocities += "]";
  const std::string shape = clumps ? "shape: multisphere\n    axisymmetric: {length: 6e-3, aspect_ratio: 2, spheres: 3}"
                                   : fmt::format("shape: sphere\n    diameter: {}", kD);
  // A strong grain (e50 of a few hundred J/kg): it breaks at a few tens of
  // m/s and its fragments relax within the run.
  return fmt::format(R"(simulation: {{name: collisions, seed: 9, gravity: [0, 0, 0], timestep: 2.5e-7,
             domain: {{min: [-2, -2, -2], max: [2, 2, 2]}}}}
{}particles:
  corn:
    material: corn
    {}
    breakage:
      tavares: {{e_inf: 200, d0: 5e-3, phi: 2, sigma: 0.3, k_p: 53.43e6, gamma: 5}}
      t10: {{max: 0.1}}
      fragments: {{minimum_size: 2e-3}}
insert:
  - {{particles: corn, at: {}, velocities: {}}}
stages:
  - {{name: collide, duration: {}}}
)",
                     materials(), shape, positionsList(at), velocities, stage);
}

struct Totals {
  double mass = 0;
  Vec3 momentum;
};

Totals totals(const Simulation& sim) {
  Totals t;
  if (sim.rigidBodies()) {
    const BodyStore& B = sim.bodies();
    for (std::size_t b = 0; b < B.size(); ++b) t.mass += B.mass[b], t.momentum += B.velocity[b] * B.mass[b];
  } else {
    const ParticleStore& P = sim.particles();
    for (std::size_t i = 0; i < P.size(); ++i) t.mass += P.mass[i], t.momentum += P.velocity[i] * P.mass[i];
  }
  return t;
}

void checkConservation(bool clumps) {
  // The grains' equivalent size is smaller (higher e50): they meet faster.
  Simulation sim(parseScenario(collisionScenario(clumps, clumps ? 45 : 30, 0.004), "collisions.yaml"),
                 RunOptions{"", 1, false, false, -1});
  sim.setup();
  const Totals before = totals(sim);
  sim.run();
  const Totals after = totals(sim);
  const BreakageProcess& b = *sim.breakage();
  const auto j = nlohmann::json::parse(sim.lastResults())["breakage"];
  EXPECT_GE(b.events(), 100u) << "hundreds of breakages";
  EXPECT_LT(std::abs(after.mass + b.finesMass() - before.mass) / before.mass, 1e-12);
  EXPECT_LT(norm(after.momentum + b.finesMomentum() - before.momentum) / norm(before.momentum), 1e-9);
  EXPECT_LT(j["mass_balance"]["relative_error"].get<double>(), 1e-12);
  EXPECT_GE(j["relaxation"]["events_relaxed"].get<long long>(), 20) << "events whose fragments have all grown";
  EXPECT_LT(j["relaxation"]["max_fraction_of_event_energy"].get<double>(), 0.01);
  EXPECT_GT(b.finesMass(), 0.0);
}

}  // namespace

TEST(BreakageReplacement, MassAndMomentumConservedOverHundredsOfBreakages) { checkConservation(false); }

TEST(BreakageReplacement, MultiSphereGrainsBreakWithMassAndMomentumConserved) { checkConservation(true); }

TEST(BreakageReplacement, RestartAndTwoThreadsAreBitIdentical) {
  const std::string yaml = collisionScenario(false, 30, 0.004);
  const long long total = 2000, split = 800;  // the split lands while fragments relax
  Simulation full(parseScenario(yaml, "c.yaml"), RunOptions{"", 1, false, false, -1});
  full.setup();
  for (long long s = 0; s < total; ++s) full.step();
  Simulation first(parseScenario(yaml, "c.yaml"), RunOptions{"", 1, false, false, -1});
  first.setup();
  for (long long s = 0; s < split; ++s) first.step();
  ASSERT_GT(first.breakage()->events(), 0u);
  const auto mid = nlohmann::json::parse(first.breakage()->results().dump());
  ASSERT_GT(mid["fragments_relaxing"].get<long long>(), 0) << "the checkpoint must catch fragments relaxing";
  Simulation second(parseScenario(yaml, "c.yaml"), RunOptions{"", 1, false, false, -1});
  second.restoreCheckpointBytes(first.checkpointBytes(), "memory");
  for (long long s = split; s < total; ++s) second.step();
  EXPECT_EQ(second.checkpointBytes(), full.checkpointBytes()) << "restart";
  Simulation two(parseScenario(yaml, "c.yaml"), RunOptions{"", 2, false, false, 0});
  two.setup();
  for (long long s = 0; s < total; ++s) two.step();
  EXPECT_EQ(two.checkpointBytes(), full.checkpointBytes()) << "two threads";
}

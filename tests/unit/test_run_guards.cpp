// Guards around a run: time-step warnings (0.3 of the Rayleigh step; 1/20 of
// the Hertz collision time at the highest expected speed) and the blow-up
// stop that names the step, the particle and the likely cause.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <string>

#include "grist/scenario/scenario.hpp"
#include "grist/sim/simulation.hpp"

namespace {

std::string scenario(const std::string& timestep, const std::string& velocity = "[0, 0, -1]") {
  return R"(
simulation: {name: guard, seed: 1, gravity: [0, 0, -9.81], timestep: )" +
         timestep + R"(}
materials:
  glass: {density: 2500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}
interactions:
  - {between: [glass, glass], restitution: 0.5, static_friction: 0.5}
particles:
  bead: {material: glass, shape: sphere, diameter: 2.0e-3}
walls:
  floor: {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: glass}
insert:
  - {particles: bead, at: [[0, 0, 0.0011]], velocities: [)" +
         velocity + R"(]}
stages:
  - {name: s, duration: 0.05}
)";
}

bool contains(const std::vector<std::string>& v, const std::string& word) {
  for (const auto& s : v)
    if (s.find(word) != std::string::npos) return true;
  return false;
}

// Rayleigh step by hand: pi R sqrt(rho/G) / (0.1631 nu + 0.8766), G = E / (2 (1 + nu)).
double rayleigh() {
  const double G = 5.0e6 / 2.6;
  return 3.14159265358979 * 1e-3 * std::sqrt(2500 / G) / (0.1631 * 0.3 + 0.8766);
}

}  // namespace

TEST(RunGuards, AutomaticStepIsTheFractionOfRayleigh) {
  const auto d = grist::Simulation::derive(grist::parseScenario(scenario("{auto: 0.2}"), "a.yaml"));
  EXPECT_NEAR(d.rayleighTime, rayleigh(), 1e-12 * rayleigh());
  EXPECT_NEAR(d.timestep, 0.2 * rayleigh(), 1e-12 * rayleigh());
  EXPECT_TRUE(d.warnings.empty());
}

TEST(RunGuards, LargeUserStepWarnsAboutRayleigh) {
  const double dt = 0.5 * rayleigh();
  const auto d = grist::Simulation::derive(grist::parseScenario(scenario(std::to_string(dt)), "a.yaml"));
  EXPECT_TRUE(contains(d.warnings, "Rayleigh"));
}

TEST(RunGuards, SmallUserStepDoesNotWarn) {
  const double dt = 0.05 * rayleigh();
  const auto d = grist::Simulation::derive(grist::parseScenario(scenario(std::to_string(dt)), "a.yaml"));
  EXPECT_FALSE(contains(d.warnings, "Rayleigh"));
  EXPECT_FALSE(contains(d.warnings, "collision time"));
}

TEST(RunGuards, FastImpactWarnsAboutCollisionTime) {
  // At 30 m/s the Hertz contact is much shorter; the same step is too coarse.
  const double dt = 0.1 * rayleigh();
  const auto d =
      grist::Simulation::derive(grist::parseScenario(scenario(std::to_string(dt), "[0, 0, -30]"), "a.yaml"));
  EXPECT_FALSE(contains(d.warnings, "Rayleigh"));
  EXPECT_TRUE(contains(d.warnings, "collision time"));
  EXPECT_LT(d.collisionTime / 20, dt);
}

TEST(RunGuards, StepFarAboveRayleighIsRefusedWhenRead) {
  // 20x the Rayleigh step: the first contact would overshoot; `check` refuses it.
  try {
    grist::parseScenario(scenario(std::to_string(20 * rayleigh())), "a.yaml");
    FAIL() << "a step of 20 x Rayleigh was accepted";
  } catch (const grist::Error& e) {
    EXPECT_NE(std::string(e.what()).find("key 'simulation.timestep'"), std::string::npos) << e.what();
  }
}

TEST(RunGuards, BlowUpStopsWithStepParticleAndCause) {
  // A step of 0.9 x Rayleigh passes the check, but at 30 m/s the bead moves
  // 30 x 1.1e-4 = 3.3 mm per step, more than its 1 mm radius: the cause
  // named is the step against the speed, not the stiffness.
  grist::Simulation sim(grist::parseScenario(scenario(std::to_string(0.9 * rayleigh()), "[0, 0, -30]"), "a.yaml"),
                        {"", 1, false, false});
  try {
    sim.run();
    FAIL() << "the run should have blown up";
  } catch (const grist::RunError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("blow-up at step 1 "), std::string::npos) << m;
    EXPECT_NE(m.find("particle id 0"), std::string::npos) << m;
    EXPECT_NE(m.find("long for the motion"), std::string::npos) << m;
    EXPECT_EQ(m.find("contact stiffness"), std::string::npos) << m;
  }
}

TEST(RunGuards, MemoryEstimateGrowsWithTheCubeOfTheNeighbourReach) {
  // The candidate pairs a sphere holds are its neighbours within a centre
  // distance d (1 + skin): a skin of 0.3 d instead of 0.1 d reaches
  // (1.3 / 1.1)^3 = 1.65 times as many (the 5,000-grain hopper, skin 0.3,
  // holds 6.0 pairs a sphere against the settle bed's 3.6 at 0.1).
  auto estimate = [](const std::string& skin) {
    std::string yaml = scenario("{auto: 0.2}");
    yaml.replace(yaml.find("timestep:"), 0, "skin: " + skin + ", ");
    const auto d = grist::Simulation::derive(grist::parseScenario(yaml, "skin.yaml"));
    EXPECT_EQ(d.expectedSpheres, 1);
    return d.estimatedMemory;
  };
  const double pairs01 = estimate("0.1") - grist::kBytesPerSphere, pairs03 = estimate("0.3") - grist::kBytesPerSphere;
  EXPECT_NEAR(pairs01, grist::kPairsPerSphere * grist::kBytesPerPair, 1e-9);
  EXPECT_NEAR(pairs03 / pairs01, std::pow(1.3 / 1.1, 3), 1e-12);
}

TEST(RunGuards, RunTooLargeForMemoryIsRefusedUpFront) {
  // Enough spheres that the documented per-sphere and per-pair figures
  // exceed 80 % of this machine's memory (1.25 x that): refused before any
  // insertion. The count limit (5e7 spheres) caps what can be asked for.
  const double physical = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
  const double perSphere = grist::kBytesPerSphere + grist::pairsPerSphere(0.1) * grist::kBytesPerPair;
  const double count = std::ceil(1.25 * 0.8 * physical / perSphere);
  if (count > 5.0e7) GTEST_SKIP() << "this machine's memory fits the largest run the count limit allows";
  const std::string yaml = fmt::format(R"(
simulation: {{name: huge, seed: 1, gravity: [0, 0, -9.81], timestep: {{auto: 0.2}}}}
materials:
  glass: {{density: 2500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}}
interactions:
  - {{between: [glass, glass], restitution: 0.5, static_friction: 0.5}}
particles:
  bead: {{material: glass, shape: sphere, diameter: 1.0e-3}}
insert:
  - {{particles: bead, count: {:.0f}, region: {{type: box, min: [0, 0, 0], max: [2, 2, 2]}}}}
stages:
  - {{name: s, duration: 0.01}}
)", count);
  const auto scenario = grist::parseScenario(yaml, "huge.yaml");
  const auto d = grist::Simulation::derive(scenario);
  EXPECT_GT(d.estimatedMemory, 0.8 * physical);
  grist::Simulation sim(scenario, {"", 1, false, false});
  try {
    sim.setup();
    FAIL() << "a run estimated at " << d.estimatedMemory / 1073741824.0 << " GiB was not refused";
  } catch (const grist::Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("GiB"), std::string::npos) << m;
    EXPECT_NE(m.find("80 % of this machine"), std::string::npos) << m;
    EXPECT_EQ(sim.particles().size(), 0u);
  }
}

// Force-driven walls on a bed of spheres (issue 4, verification 5).
//
// A bed of 80 spheres is settled in a box; then a piston plane above it
// (normal down) is released:
//  - free piston, `driven: {axis: [0, 0, -1], mass: M, gravity: true}`: it
//    falls onto the bed and comes to rest where the bed carries its weight,
//    |F . axis| = M g within 1% with speed ~ 0 (Newton's second law along the
//    axis at rest). The whole column is then in static equilibrium, so the box
//    carries bed and piston: F_box,z = -(m_bed + M) g, within 1%.
//  - servo piston, `target_force: F_T, servo_gain: G, max_speed`: its speed
//    G (F_T - F_reaction) vanishes only at the target, which it must reach
//    within 1% (and stay on it: speed ~ 0).
// Rolling resistance is EPSD (Ai et al. 2011 model C), whose spring holds a
// static torque: with the constant-torque model the loaded bed creeps (~0.5
// mm/s after 1 s here), because that model only resists rotation and cannot
// hold a packing still.
// The settled bed is handed to the second run as explicit positions and
// diameters at rest (the same contacts), so the piston can start 0.5 mm above
// its top.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "grist/scenario/scenario.hpp"
#include "grist/sim/simulation.hpp"

using namespace grist;

namespace {

constexpr double kG = 9.81;
constexpr double kW = 0.03;  // box width, m

const char* kHead =
    "simulation: {{name: driven-piston, seed: 3, gravity: [0, 0, -9.81], timestep: {{auto: 0.2}},\n"
    "             domain: {{min: [-0.005, -0.005, -0.005], max: [0.035, 0.035, 0.105]}}}}\n"
    "materials:\n  glass: {{density: 2500, youngs_modulus: 1.0e7, poisson_ratio: 0.3}}\n"
    "  steel: {{density: 7800, youngs_modulus: 2.0e9, poisson_ratio: 0.3}}\n"
    "interactions:\n  - {{between: [glass, glass], restitution: 0.3, static_friction: 0.5, rolling_friction: 0.05}}\n"
    "  - {{between: [glass, steel], restitution: 0.3, static_friction: 0.5, rolling_friction: 0.05}}\n"
    "contact_model: {{normal: hertz_mindlin, tangential: mindlin, rolling: epsd}}\n"
    "particles:\n  bead: {{material: glass, shape: sphere, diameter: {{distribution: uniform, min: 4.5e-3, max: "
    "5.5e-3}}}}\n"
    "walls:\n  box: {{type: box, min: [0, 0, 0], max: [{w}, {w}, 0.1], material: steel}}\n";

struct Bed {
  std::vector<Vec3> x;
  std::vector<double> d;
  double mass = 0, top = 0;
};

Bed settledBed() {
  const std::string yaml =
      fmt::format(fmt::runtime(kHead), fmt::arg("w", kW)) +
      "insert:\n  - {particles: bead, count: 80, region: {type: box, min: [0.003, 0.003, 0.003], max: [0.027, "
      "0.027, 0.06]}}\nstages:\n  - {name: settle, duration: 0.6}\n";
  Simulation sim(parseScenario(yaml, "bed.yaml"), RunOptions{"", 1, false, false});
  sim.setup();
  const long long steps = static_cast<long long>(0.6 / sim.dt());
  for (long long k = 0; k < steps; ++k) sim.step();
  Bed b;
  const ParticleStore& P = sim.particles();
  for (std::size_t i = 0; i < P.size(); ++i) {
    b.x.push_back(P.position[i]);
    b.d.push_back(2 * P.radius[i]);
    b.mass += P.mass[i];
    b.top = std::max(b.top, P.position[i].z + P.radius[i]);
  }
  std::printf("bed: %zu spheres, %.4e kg, top %.4f m, kinetic energy %.2e J after 0.6 s\n", P.size(), b.mass, b.top,
              sim.kineticEnergy());
  return b;
}

const Bed& bed() {
  static const Bed b = settledBed();
  return b;
}

// The bed at rest plus a piston plane 0.5 mm above it.
std::string pistonScenario(const std::string& driven, double duration) {
  const Bed& b = bed();
  std::string at, d;
  for (std::size_t i = 0; i < b.x.size(); ++i) {
    at += fmt::format("{}[{:.17g}, {:.17g}, {:.17g}]", i ? ", " : "", b.x[i].x, b.x[i].y, b.x[i].z);
    d += fmt::format("{}{:.17g}", i ? ", " : "", b.d[i]);
  }
  return fmt::format(fmt::runtime(kHead), fmt::arg("w", kW)) +
         fmt::format("  piston: {{type: plane, point: [0, 0, {:.17g}], normal: [0, 0, -1], material: steel,\n"
                     "           driven: {}}}\n",
                     b.top + 5e-4, driven) +
         fmt::format("insert:\n  - {{particles: bead, at: [{}], diameters: [{}], velocities: [0, 0, 0]}}\n", at, d) +
         fmt::format("stages:\n  - {{name: press, duration: {}}}\n", duration);
}

}  // namespace

TEST(DrivenPiston, FallingPistonRestsWhereTheBedCarriesItsWeight) {
  const double M = 0.05, T = 1.0;
  Simulation sim(parseScenario(pistonScenario(fmt::format("{{axis: [0, 0, -1], mass: {}, gravity: true}}", M), T),
                               "piston.yaml"),
                 RunOptions{"", 1, false, false});
  sim.setup();
  const long long steps = static_cast<long long>(T / sim.dt());
  double maxTravel = 0;
  for (long long k = 0; k < steps; ++k) {
    sim.step();
    maxTravel = std::max(maxTravel, sim.wallState(1).travel);
  }
  const WallState& p = sim.wallState(1);
  const double reaction = std::abs(dot(p.force, sim.wallAxis(1)));
  const double boxZ = sim.wallState(0).force.z;
  const double mBed = bed().mass;
  std::printf("free piston: %lld steps, travel %.4e m (max %.4e), speed %.2e m/s, |F.axis| / (M g) - 1 = %+.3e, "
              "F_box,z / (-(m_bed + M) g) - 1 = %+.3e, bed kinetic energy %.2e J\n",
              steps, p.travel, maxTravel, p.speed, reaction / (M * kG) - 1, boxZ / (-(mBed + M) * kG) - 1,
              sim.kineticEnergy());
  ASSERT_GT(p.travel, 5e-4) << "the piston never reached the bed";
  EXPECT_LT(std::abs(p.speed), 1e-5);
  EXPECT_LT(std::abs(reaction / (M * kG) - 1), 0.01);
  EXPECT_LT(std::abs(boxZ / (-(mBed + M) * kG) - 1), 0.01);
}

TEST(DrivenPiston, ServoPistonReachesItsTargetForce) {
  // Approach at the 10 mm/s cap; near the target the error decays with the
  // time constant 1 / (G k_bed), a few ms, while the bed compacts.
  const double target = 0.5, gain = 0.05, T = 0.8;
  Simulation sim(
      parseScenario(pistonScenario(fmt::format("{{axis: [0, 0, -1], mass: 0.05, gravity: true, target_force: {}, "
                                               "servo_gain: {}, max_speed: 0.01}}",
                                               target, gain),
                                   T),
                    "servo.yaml"),
      RunOptions{"", 1, false, false});
  sim.setup();
  const long long steps = static_cast<long long>(T / sim.dt());
  for (long long k = 0; k < steps; ++k) sim.step();
  const WallState& p = sim.wallState(1);
  const double reaction = -dot(p.force, sim.wallAxis(1));
  const double boxZ = sim.wallState(0).force.z, mBed = bed().mass;
  std::printf("servo piston: %lld steps, travel %.4e m, speed %.2e m/s, reaction %.6f N, target %.3f N (%+.3e), "
              "F_box,z / (-(m_bed g + F_T)) - 1 = %+.3e\n",
              steps, p.travel, p.speed, reaction, target, reaction / target - 1, boxZ / (-(mBed * kG + target)) - 1);
  ASSERT_GT(p.travel, 5e-4) << "the piston never reached the bed";
  EXPECT_LT(std::abs(reaction / target - 1), 0.01);
  EXPECT_LT(std::abs(p.speed), 0.01 * gain * target);
  EXPECT_LT(std::abs(boxZ / (-(mBed * kG + target)) - 1), 0.01);
}

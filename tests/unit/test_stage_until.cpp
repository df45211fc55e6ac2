// A stage's kinetic-energy criterion (docs/scenario.md, "stages"): armed once
// the bed has moved, it ends the stage when the energy drops below the
// threshold, but not while a rate insertion is behind its schedule. Beads
// poured at a high rate into a region at the floor that holds only a few
// of them: the poured ones come to rest while the rest still wait for
// room. With room for all, the same stage ends on the energy; with too
// little, it must run to max_time, and the insertion must still owe beads.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <string>

#include "grist/scenario/scenario.hpp"
#include "grist/sim/simulation.hpp"

using namespace grist;

namespace {

std::string pour(int count) {
  return fmt::format(R"(simulation: {{name: stage-until, seed: 3, gravity: [0, 0, -9.81], timestep: {{auto: 0.2}},
             domain: {{min: [-0.02, -0.02, -0.002], max: [0.02, 0.02, 0.02]}}}}
materials:
  glass: {{density: 2500, youngs_modulus: 1.0e6, poisson_ratio: 0.3}}
interactions:
  - {{between: [glass, glass], restitution: 0.3, static_friction: 0.5, rolling_friction: 0.2}}
contact_model: {{normal: hertz_mindlin, rolling: constant_torque}}
particles:
  bead: {{material: glass, shape: sphere, diameter: 2.0e-3}}
walls:
  floor: {{type: plane, material: glass, point: [0, 0, 0], normal: [0, 0, 1]}}
insert:
  - {{particles: bead, rate: {{particles_per_second: 2000}}, count: {},
     velocity: [0, 0, -0.2], region: {{type: box, min: [-0.003, -0.003, 0.0], max: [0.003, 0.003, 0.0022]}}}}
stages:
  - {{name: fill, until: {{kinetic_energy_below: 1.0e-9, min_time: 0.01, max_time: 0.3}}}}
)",
                     count);
}

nlohmann::json fill(int count) {
  Simulation sim(parseScenario(pour(count), "stage_until.yaml"), RunOptions{"", 1, false, false, -1});
  sim.setup();
  sim.run();
  return nlohmann::json::parse(sim.lastResults());
}

}  // namespace

TEST(StageUntil, EnergyEndsAFillWithRoomForEveryBead) {
  const auto j = fill(4);
  EXPECT_EQ(j["particles"].get<long long>(), 4);
  EXPECT_EQ(j["stages"][0]["ended_by"].get<std::string>(), "kinetic_energy_below");
  EXPECT_LT(j["stages"][0]["end_time"].get<double>(), 0.3);
}

TEST(StageUntil, EnergyDoesNotEndAFillStillWaitingForRoom) {
  // The region's floor layer holds nine 2 mm beads at most (a 6 x 6 mm
  // square one bead high): sixty cannot all go in.
  const auto j = fill(60);
  EXPECT_LT(j["particles"].get<long long>(), 60);
  EXPECT_EQ(j["stages"][0]["ended_by"].get<std::string>(), "max_time");
}

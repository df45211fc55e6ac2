// A measurement with nothing to measure is null with a reason in
// results.json (docs/output.md), never 0 or a number from an empty fit:
//   - an empty run (the only bead leaves the domain at once): repose_angle
//     ("no particles"), restitution (no impact; from_heights null too),
//     discharge (nothing inside when the outlet opened), force_displacement
//     (a piston that never reaches a grain);
//   - a flat single layer of three beads: too few surface points for any
//     half-plane's fit, so no repose angle, with the count in the reason;
//   - a flat clump on a plate that stops at 2 deg, below atan(0.5) = 26.6 deg:
//     no sliding angle, the reason naming the final tilt (2.00 deg), and no
//     rolling angle.
#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "grist/scenario/scenario.hpp"
#include "grist/sim/simulation.hpp"

using namespace grist;

namespace {

const std::string kMaterials = R"(
materials:
  glass: {density: 2500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}
interactions:
  - {between: [glass, glass], restitution: 0.5, static_friction: 0.5}
)";

nlohmann::json measurements(const std::string& yaml) {
  Simulation sim(parseScenario(yaml, "null.yaml"), RunOptions{"", 1, false, false});
  sim.run();
  return nlohmann::json::parse(sim.lastResults()).at("measurements");
}

void expectNull(const nlohmann::json& m, const std::string& name, const std::string& words) {
  ASSERT_TRUE(m.contains(name)) << m.dump();
  const nlohmann::json& r = m.at(name);
  EXPECT_TRUE(r.at("value").is_null()) << name << ": " << r.dump();
  ASSERT_TRUE(r.contains("reason") && r.at("reason").is_string()) << name << ": " << r.dump();
  EXPECT_NE(r.at("reason").get<std::string>().find(words), std::string::npos) << name << ": " << r.dump();
}

}  // namespace

TEST(MeasureNullReasons, EmptyRun) {
  const nlohmann::json m = measurements(R"(
simulation: {name: empty, gravity: [0, 0, -9.81], timestep: {auto: 0.2},
             domain: {min: [-0.01, -0.01, -0.01], max: [0.01, 0.01, 0.01]}}
)" + kMaterials + R"(
particles:
  bead: {material: glass, shape: sphere, diameter: 2.0e-3}
walls:
  floor: {type: plane, point: [0, 0, -0.01], normal: [0, 0, 1], material: glass}
  piston: {type: plane, point: [0, 0, 0.009], normal: [0, 0, -1], material: glass,
           motion: {type: translate, velocity: [0, 0, 0.01]}}
insert:
  - {particles: bead, at: [[0.005, 0, 0]], velocities: [[5, 0, 0]]}
stages:
  - {name: go, duration: 0.01}
measure:
  - {type: repose_angle, name: heap}
  - {type: restitution, name: bounce}
  - {type: discharge, name: out, plane: {point: [0, 0, 0.005], normal: [0, 0, -1]}}
  - {type: force_displacement, name: press, wall: piston}
)");
  expectNull(m, "heap", "no particles");
  expectNull(m, "bounce", "no impact of a followed grain");
  EXPECT_TRUE(m["bounce"]["from_heights"].is_null()) << m["bounce"].dump();
  EXPECT_TRUE(m["bounce"]["from_heights_reason"].is_string()) << m["bounce"].dump();
  expectNull(m, "out", "no mass inside when the outlet opened");
  expectNull(m, "press", "never pressed on a grain");
}

TEST(MeasureNullReasons, FlatSingleLayerHasNoReposeAngle) {
  const nlohmann::json m = measurements(R"(
simulation: {name: layer, gravity: [0, 0, -9.81], timestep: {auto: 0.2},
             domain: {min: [-0.02, -0.02, -0.01], max: [0.02, 0.02, 0.02]}}
)" + kMaterials + R"(
particles:
  bead: {material: glass, shape: sphere, diameter: 2.0e-3}
walls:
  floor: {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: glass}
insert:
  - {particles: bead, at: [[0, 0, 0.001], [0.004, 0, 0.001], [0, 0.004, 0.001]]}
stages:
  - {name: rest, duration: 0.005}
measure:
  - {type: repose_angle, name: heap}
)");
  expectNull(m, "heap", "of 8 half-planes have");
}

TEST(MeasureNullReasons, PlateThatNeverTiltsFarEnough) {
  const nlohmann::json m = measurements(R"(
simulation: {name: shallow, gravity: [0, 0, -9.81], timestep: {auto: 0.25},
             domain: {min: [-0.05, -0.03, -0.05], max: [0.05, 0.03, 0.05]}}
)" + kMaterials + R"(
particles:
  glued: {material: glass, shape: multisphere,
          spheres: [[-0.002, -0.002, 0, 0.002], [0.002, -0.002, 0, 0.002], [-0.002, 0.002, 0, 0.002], [0.002, 0.002, 0, 0.002]]}
walls:
  plate: {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: glass,
          motion: {type: rotate, axis: [0, 1, 0], point: [0, 0, 0], angular_velocity: 0.5, start: 0.02,
                   stop: 0.08981317007977319}}
insert:
  - {particles: glued, orientation: [1, 0, 0, 0], at: [[0, 0, 0.002]]}
stages:
  - {name: tilt, duration: 0.15}
measure:
  - {type: sliding_angle, name: slide, wall: plate}
)");
  // 0.5 rad/s for 0.0698 s: 0.0349 rad = 2.00 deg.
  expectNull(m, "slide", "up to a tilt of 2.00 deg");
  EXPECT_NEAR(m["slide"]["final_tilt"].get<double>(), 2.0, 1e-6);
  EXPECT_TRUE(m["slide"]["rolling_angle"].is_null()) << m["slide"].dump();
}

// Recorders across a restart (docs/checkpoint.md): a run with periodic
// checkpoints is resumed from each of its checkpoints in turn, and every
// resumed run must end with results.json "measurements" identical (as JSON:
// numbers to the last bit) to the uninterrupted run's, and the same
// measurement files, byte for byte. Three rigs, each stopped mid-event:
//   - a drop: restitution and discharge (the outflow plane halfway down),
//     with a checkpoint placed inside the contact (an impact open, its v_in
//     recorded but not its v_out) and one during the rebound flight;
//   - a press: force_displacement, checkpoints mid-stroke;
//   - a tilt: sliding_angle of a clump and a free sphere, checkpoints before
//     and after the onset of sliding.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "grist/core/constants.hpp"
#include "grist/scenario/scenario.hpp"
#include "grist/sim/simulation.hpp"

namespace fs = std::filesystem;
using namespace grist;

namespace {

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::map<std::string, std::string> measurementFiles(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir / "measurements")) out[e.path().filename().string()] = readFile(e.path());
  return out;
}

/// Runs `yaml` straight, then resumes it from every checkpoint but the last
/// (the run's end); each must give the straight run's measurements. Returns
/// the times of the checkpoints resumed from.
std::vector<double> expectSameAfterEveryResume(const std::string& yaml, const std::string& name,
                                               nlohmann::json* results = nullptr) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("grist_measure_restart_" + name);
  fs::remove_all(dir);
  auto make = [&]() { return Simulation(parseScenario(yaml, name + ".yaml"), RunOptions{dir.string(), 1, false, true}); };
  nlohmann::json straight;
  std::map<std::string, std::string> files;
  {
    auto sim = make();
    sim.run();
    straight = nlohmann::json::parse(sim.lastResults()).at("measurements");
    files = measurementFiles(dir);
  }
  std::vector<fs::path> checkpoints;
  for (const auto& e : fs::directory_iterator(dir / "checkpoints")) checkpoints.push_back(e.path());
  std::sort(checkpoints.begin(), checkpoints.end());
  EXPECT_GE(checkpoints.size(), 3u) << name;
  std::vector<double> times;
  for (std::size_t k = 0; k + 1 < checkpoints.size(); ++k) {
    auto again = make();
    again.restoreCheckpoint(checkpoints[k].string());
    times.push_back(again.time());
    EXPECT_FALSE(again.finished()) << checkpoints[k];
    again.run();
    const nlohmann::json resumed = nlohmann::json::parse(again.lastResults()).at("measurements");
    EXPECT_EQ(resumed, straight) << name << " resumed at t = " << times.back() << " s\nstraight: " << straight.dump()
                                 << "\nresumed:  " << resumed.dump();
    EXPECT_EQ(measurementFiles(dir), files) << name << " resumed at t = " << times.back() << " s";
  }
  fs::remove_all(dir);
  if (results) *results = straight;
  return times;
}

}  // namespace

TEST(MeasureRestart, DropRestitutionAndDischarge) {
  // A 2 mm bead (E = 5 MPa) dropped 10 mm onto a floor, e = 0.6: the impact
  // at t_f = sqrt(2 h / g) lasts t_c = 2.9432 (15 m v^2 / (16 E* sqrt r))^0.4 / v.
  const double h = 0.01, g = 9.81, r = 1e-3, v = std::sqrt(2 * g * h), tFall = std::sqrt(2 * h / g);
  const double mass = 2500 * 4.0 / 3.0 * kPi * r * r * r, eStar = 5e6 / (2 * (1 - 0.09));
  const double tc = 2.9432 * std::pow(15 * mass * v * v / (16 * eStar * std::sqrt(r)), 0.4) / v;
  const double every = tFall + 0.5 * tc;  // the first checkpoint falls inside the contact
  const std::string yaml = fmt::format(R"(
simulation: {{name: drop, gravity: [0, 0, -9.81], timestep: {{auto: 0.2}},
             domain: {{min: [-0.01, -0.01, -0.01], max: [0.01, 0.01, 0.03]}}}}
materials:
  glass: {{density: 2500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}}
interactions:
  - {{between: [glass, glass], restitution: 0.6, static_friction: 0.5}}
particles:
  bead: {{material: glass, shape: sphere, diameter: 2.0e-3}}
walls:
  floor: {{type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: glass}}
insert:
  - {{particles: bead, at: [[0, 0, {z:.17g}]]}}
stages:
  - {{name: drop, duration: 0.12}}
output: {{interval: 0.01, series: [energy], checkpoint: {{interval: {every:.17g}, keep: 10}}}}
measure:
  - {{type: restitution, name: bounce}}
  - {{type: discharge, name: out, plane: {{point: [0, 0, 0.006], normal: [0, 0, -1]}}, interval: 0.002}}
)",
                                       fmt::arg("z", r + h), fmt::arg("every", every));
  nlohmann::json m;
  const std::vector<double> times = expectSameAfterEveryResume(yaml, "drop", &m);
  ASSERT_FALSE(times.empty());
  // An eventful run: the bounce was measured (e near 0.6) and the bead crossed the plane.
  EXPECT_NEAR(m["bounce"]["value"].get<double>(), 0.6, 0.05) << m.dump();
  EXPECT_TRUE(m["bounce"]["from_heights"].is_number()) << m.dump();
  EXPECT_TRUE(m["out"]["window"].is_array()) << m.dump();
  EXPECT_GT(times[0], tFall);  // inside the contact: v_in taken, v_out not yet
  EXPECT_LT(times[0], tFall + tc);
}

TEST(MeasureRestart, PressForceDisplacement) {
  nlohmann::json m;
  expectSameAfterEveryResume(R"(
simulation: {name: press, gravity: [0, 0, 0], timestep: {auto: 0.2},
             domain: {min: [-0.02, -0.02, -0.01], max: [0.02, 0.02, 0.03]}}
materials:
  ball: {density: 2500, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
  metal: {density: 7800, youngs_modulus: 2.0e9, poisson_ratio: 0.25}
interactions:
  - {between: [ball, metal], restitution: 0.5, static_friction: 0.5}
  - {between: [ball, ball], restitution: 0.5, static_friction: 0.5}
particles:
  s: {material: ball, shape: sphere, diameter: 0.01}
walls:
  plate: {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: metal}
  piston: {type: plane, point: [0, 0, 0.0102], normal: [0, 0, -1], material: metal,
           motion: [{type: translate, velocity: [0, 0, -0.001], stop: 0.8}, {type: translate, velocity: [0, 0, 0.001], start: 0.8}]}
insert:
  - {particles: s, at: [[0, 0, 0.005]]}
stages:
  - {name: press, duration: 1.0}
output: {interval: 0.05, series: [walls], checkpoint: {interval: 0.3, keep: 10}}
measure:
  - {type: force_displacement, name: press, wall: piston}
)",
                             "press", &m);
  EXPECT_TRUE(m["press"]["rupture"].is_object()) << m.dump();  // the force fell after the turn
}

TEST(MeasureRestart, TiltSlidingAngle) {
  nlohmann::json m;
  expectSameAfterEveryResume(R"(
simulation: {name: tilt, gravity: [0, 0, -9.81], timestep: {auto: 0.25},
             domain: {min: [-0.1, -0.03, -0.1], max: [0.1, 0.05, 0.05]}}
materials:
  maize: {density: 1250, youngs_modulus: 2.0e7, poisson_ratio: 0.3}
  steel: {density: 7800, youngs_modulus: 2.0e11, poisson_ratio: 0.3}
interactions:
  - {between: [maize, maize], restitution: 0.5, static_friction: 0.5}
  - {between: [maize, steel], restitution: 0.5, static_friction: 0.1}
particles:
  glued: {material: maize, shape: multisphere,
          spheres: [[-0.002, -0.002, 0, 0.002], [0.002, -0.002, 0, 0.002], [-0.002, 0.002, 0, 0.002], [0.002, 0.002, 0, 0.002]]}
  bead: {material: maize, shape: sphere, diameter: 4.0e-3}
walls:
  plate: {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: steel,
          motion: {type: rotate, axis: [0, 1, 0], point: [0, 0, 0], angular_velocity: 0.5, start: 0.05}}
insert:
  - {particles: glued, orientation: [1, 0, 0, 0], at: [[0, 0, 0.002]]}
  - {particles: bead, at: [[0, 0.02, 0.002]]}
stages:
  - {name: tilt, duration: 0.4}
output: {interval: 0.05, series: [energy], checkpoint: {interval: 0.15, keep: 10}}
measure:
  - {type: sliding_angle, name: clump, wall: plate, particles: [0]}
  - {type: sliding_angle, name: bead, wall: plate, particles: [1], interval: 0.02}
)",
                             "tilt", &m);
  // atan(0.1) = 5.7 deg is reached at t = 0.25 s, between the checkpoints at
  // 0.15 and 0.3 s; detected 1.8 deg later at this fast tilt and the default
  // threshold (the lag of test_sliding_angle.cpp: omega tau*, s* = 0.2 mm).
  EXPECT_NEAR(m["clump"]["value"].get<double>(), 5.71 + 1.8, 0.2) << m.dump();
  EXPECT_TRUE(m["bead"]["rolling_angle"].is_number()) << m.dump();
}

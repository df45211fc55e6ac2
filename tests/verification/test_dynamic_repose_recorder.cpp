// `measure: dynamic_repose_angle` followed through a run, end to end: the
// recorder's frames, its window, the drum axis read from a turning cylinder
// wall's pose, the mean and spread of the frames, and its time series. The
// bed is a free surface only: rows of spheres, a little apart (no contact),
// on a line through the drum axis tilted at theta, inside a drum that turns
// about its own axis at 20 rpm without touching them. Under gravity every
// sphere falls alike, and a uniform translation keeps the line's slope, so
// every frame must measure theta itself (to round-off: the sphere tops lie
// exactly on a line parallel to the centres'), the frames must be those of
// the window at its interval, and the spread zero. The fitted angle of one
// frame against geometry with a packed bed is test_drum_surface's.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "grist/core/constants.hpp"
#include "grist/scenario/scenario.hpp"
#include "grist/sim/simulation.hpp"

using namespace grist;

namespace {

constexpr double kR = 1e-3, kDrum = 0.04;  // sphere and drum radius, m
constexpr double kInterval = 0.002, kStart = 0.004, kEnd = 0.012, kRun = 0.014;

void recordTilt(double thetaDeg) {
  const double t = thetaDeg * kPi / 180, c = std::cos(t), s = std::sin(t);
  // Axis along y through the origin; rows along the line z = -x tan(theta),
  // 2.2 r apart along it, five rows 2.2 r apart along the axis (the slab of
  // three diameters holds the middle three).
  std::string at;
  for (double u = -0.8 * kDrum; u <= 0.8 * kDrum; u += 2.2 * kR)
    for (int row = -2; row <= 2; ++row)
      at += fmt::format("{}[{:.17g}, {:.17g}, {:.17g}]", at.empty() ? "" : ", ", u * c, row * 2.2 * kR, -u * s);
  const std::string yaml = fmt::format(R"(
simulation: {{name: drum-recorder, gravity: [0, 0, -9.81], timestep: 5.0e-6}}
materials:
  glass: {{density: 2500, youngs_modulus: 1.0e7, poisson_ratio: 0.3}}
interactions:
  - {{between: [glass, glass], restitution: 0.5, static_friction: 0.5}}
particles:
  bead: {{material: glass, shape: sphere, diameter: {d}}}
walls:
  drum: {{type: cylinder, radius: {drum}, length: 0.03, base: [0, -0.015, 0], axis: [0, 1, 0], material: glass,
         motion: {{type: rotate, axis: [0, 1, 0], point: [0, 0, 0], rpm: 20}}}}
insert:
  - {{particles: bead, at: [{at}]}}
stages:
  - {{name: turn, duration: {run}}}
output: {{interval: {run}, vtk: false, plots: false}}
measure:
  - {{type: dynamic_repose_angle, name: surface, drum: drum, interval: {interval}, window: [{start}, {end}]}}
)",
                                       fmt::arg("d", 2 * kR), fmt::arg("drum", kDrum), fmt::arg("at", at),
                                       fmt::arg("run", kRun), fmt::arg("interval", kInterval),
                                       fmt::arg("start", kStart), fmt::arg("end", kEnd));
  const auto dir =
      std::filesystem::temp_directory_path() / fmt::format("grist_drum_recorder_{}_{}", ::getpid(), thetaDeg);
  std::filesystem::remove_all(dir);
  Simulation sim(parseScenario(yaml, "drum_recorder.yaml"), RunOptions{dir.string(), 1, false, true});
  sim.run();
  const nlohmann::json r = nlohmann::json::parse(sim.lastResults()).at("measurements").at("surface");
  ASSERT_TRUE(r.at("value").is_number()) << r.dump();
  const long long frames = std::lround((kEnd - kStart) / kInterval) + 1;  // 0.004, 0.006, ..., 0.012
  std::printf("tilt %.1f deg: measured %.9f deg, std %.2e, %d frames\n", thetaDeg, r.at("value").get<double>(),
              r.at("std").get<double>(), r.at("frames").get<int>());
  EXPECT_NEAR(r.at("value").get<double>(), thetaDeg, 1e-6);
  EXPECT_LT(r.at("std").get<double>(), 1e-6);
  EXPECT_EQ(r.at("frames").get<long long>(), frames);
  EXPECT_NEAR(r.at("window")[0].get<double>(), kStart, 1e-12);
  EXPECT_NEAR(r.at("window")[1].get<double>(), kEnd, 1e-12);
  // The last fit is the state at the end of the run, after the window: the
  // same line, fallen further.
  EXPECT_NEAR(r.at("last_fit").at("angle").get<double>(), thetaDeg, 1e-6);
  // The series: one row per frame, at the window's times.
  std::ifstream csv(dir / "measurements" / "surface.csv");
  ASSERT_TRUE(csv.good());
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("time,angle", 0), 0u) << line;
  long long rows = 0;
  for (; std::getline(csv, line); ++rows) {
    const double time = std::stod(line.substr(0, line.find(',')));
    EXPECT_NEAR(time, kStart + static_cast<double>(rows) * kInterval, 1e-5) << line;
    const double angle = std::stod(line.substr(line.find(',') + 1));
    EXPECT_NEAR(angle, thetaDeg, 1e-6) << line;
  }
  EXPECT_EQ(rows, frames);
  std::filesystem::remove_all(dir);
}

}  // namespace

TEST(DynamicReposeRecorder, TiltOf25Degrees) { recordTilt(25); }
TEST(DynamicReposeRecorder, TiltOf35Degrees) { recordTilt(35); }

// `measure: discharge` against a hand count: spheres of two sizes released
// from rest (no walls, no contacts) fall through a horizontal outflow plane
// z = 0 (normal -z: below it is "out"). A centre released h above the plane
// crosses it at t = sqrt(2 h / g); the heights are chosen so each crossing
// falls in the middle of a sampling interval (1 ms), where no rounding can
// move it across a sample. The outlet opens at the start of the second stage
// (`from_stage`, t0 = 5 ms):
//   - a sphere that crossed before t0 is not in the initial mass;
//   - a sphere below the plane from the start never counts;
//   - a sphere high up has not crossed by the end: it is the mass left.
// The series measurements/<name>.csv must then be the step function
//   m(t_k) = sum of the masses with t_i < t_k   at t_k = t0 + dt, t0 + k ms,
// mass_left and initial_mass the hand sums, the discharge time the moment
// (linear between samples, docs/output.md) when 1 - remaining_fraction of the
// initial mass has gone, and the rate (f_hi - f_lo) M / (t(f_hi M) - t(f_lo M))
// over the given fractions of the discharged mass M. Tolerances: 1e-12
// relative (sums in another order), 1e-9 s on times (the samples fall on
// whole steps of the summed clock).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "grist/core/constants.hpp"
#include "grist/scenario/scenario.hpp"
#include "grist/sim/simulation.hpp"

using namespace grist;

namespace {

constexpr double kG = 9.81;
constexpr double kDt = 1e-5, kInterval = 1e-3, kOpen = 5e-3, kEnd = 50e-3;
constexpr double kDensity = 2500;

struct Sphere {
  double radius;
  double crossing;  ///< s; < 0: starts below the plane (at z = crossing)
};

// In release order: small r = 1 mm, big r = 1.5 mm.
const std::vector<Sphere> kSpheres = {
    {1.0e-3, 3.4e-3},    // gone before the outlet opens
    {1.5e-3, 12.37e-3},  {1.0e-3, 20.61e-3}, {1.5e-3, 31.5e-3}, {1.0e-3, 40.2e-3},
    {1.0e-3, 60.0e-3},   // still inside at the end
    {1.5e-3, -5e-3},     // below the plane all along: z = -5 mm
};

double massOf(const Sphere& s) { return kDensity * 4.0 / 3.0 * kPi * s.radius * s.radius * s.radius; }

std::string scenario() {
  // One insertion per sphere keeps the ids in the order of kSpheres.
  std::string inserts;
  for (std::size_t k = 0; k < kSpheres.size(); ++k) {
    const Sphere& s = kSpheres[k];
    const double z = s.crossing > 0 ? 0.5 * kG * s.crossing * s.crossing : s.crossing;
    inserts += fmt::format("  - {{particles: {}, at: [[{}, 0, {:.17g}]]}}\n", s.radius < 1.2e-3 ? "small" : "big",
                           0.01 * static_cast<double>(k), z);
  }
  return fmt::format(R"(
simulation: {{name: discharge, gravity: [0, 0, -9.81], timestep: {dt},
             domain: {{min: [-0.01, -0.01, -0.05], max: [0.08, 0.01, 0.03]}}}}
materials:
  glass: {{density: {rho}, youngs_modulus: 5.0e6, poisson_ratio: 0.3}}
interactions:
  - {{between: [glass, glass], restitution: 0.5, static_friction: 0.5}}
particles:
  small: {{material: glass, shape: sphere, diameter: 2.0e-3}}
  big: {{material: glass, shape: sphere, diameter: 3.0e-3}}
insert:
{inserts}stages:
  - {{name: hold, duration: {open}}}
  - {{name: open, duration: {rest:.17g}}}
measure:
  - {{type: discharge, name: outflow, plane: {{point: [0, 0, 0], normal: [0, 0, -1]}}, from_stage: open,
     interval: {interval}, fractions: [0.25, 0.75], remaining_fraction: 0.15}}
)",
                     fmt::arg("dt", kDt), fmt::arg("rho", kDensity), fmt::arg("inserts", inserts),
                     fmt::arg("open", kOpen), fmt::arg("rest", kEnd - kOpen), fmt::arg("interval", kInterval));
}

/// The first time the step function (linear between samples) reaches `level`.
double reach(const std::vector<double>& t, const std::vector<double>& m, double level) {
  for (std::size_t k = 1; k < m.size(); ++k)
    if (m[k] >= level) return t[k - 1] + (level - m[k - 1]) / (m[k] - m[k - 1]) * (t[k] - t[k - 1]);
  return -1;
}

}  // namespace

TEST(Discharge, SpheresFallingThroughThePlaneInAKnownOrder) {
  const std::string dir = ::testing::TempDir() + "grist_discharge";
  std::filesystem::remove_all(dir);
  Simulation sim(parseScenario(scenario(), "discharge.yaml"), RunOptions{dir, 1, false, true});
  sim.run();
  const nlohmann::json r = nlohmann::json::parse(sim.lastResults()).at("measurements").at("outflow");

  // Hand sums: inside when the outlet opens, and left at the end.
  double initial = 0, left = 0;
  for (const Sphere& s : kSpheres) {
    if (s.crossing > kOpen) initial += massOf(s);
    if (s.crossing > kEnd) left += massOf(s);
  }
  const double t0 = r.at("stage_start").get<double>();
  EXPECT_NEAR(t0, kOpen, 1e-9);
  EXPECT_NEAR(r.at("initial_mass").get<double>() / initial, 1.0, 1e-12);
  EXPECT_NEAR(r.at("mass_left").get<double>() / left, 1.0, 1e-12);
  EXPECT_NEAR(r.at("mass_discharged").get<double>() / (initial - left), 1.0, 1e-12);

  // The expected step function at the sample times t0 + dt, t0 + k ms.
  std::vector<double> times = {t0 + kDt}, mass;
  for (int k = 1; t0 + k * kInterval < kEnd + 0.5 * kDt; ++k) times.push_back(t0 + k * kInterval);
  for (double t : times) {
    double m = 0;
    for (const Sphere& s : kSpheres)
      if (s.crossing > kOpen && s.crossing < t) m += massOf(s);
    mass.push_back(m);
  }
  // The series as written.
  std::ifstream csv(std::filesystem::path(dir) / "measurements" / "outflow.csv");
  ASSERT_TRUE(csv.good());
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "time,mass_discharged");
  std::size_t row = 0;
  for (; std::getline(csv, line); ++row) {
    ASSERT_LT(row, times.size()) << line;
    const double t = std::stod(line.substr(0, line.find(','))), m = std::stod(line.substr(line.find(',') + 1));
    EXPECT_NEAR(t, times[row], 1e-9) << "row " << row;
    EXPECT_NEAR(m, mass[row], 1e-12 * initial) << "row " << row << " at t = " << t;
  }
  EXPECT_EQ(row, times.size());

  const double total = mass.back();
  const double tLo = reach(times, mass, 0.25 * total), tHi = reach(times, mass, 0.75 * total);
  const double rate = 0.5 * total / (tHi - tLo);
  const double tEnd = reach(times, mass, 0.85 * initial);
  std::printf("rate %.9g kg/s (hand %.9g) between %.6f and %.6f s; discharge time %.6f s (hand %.6f s)\n",
              r.at("value").get<double>(), rate, r.at("window")[0].get<double>(), r.at("window")[1].get<double>(),
              r.at("discharge_time").get<double>(), tEnd - t0);
  EXPECT_NEAR(r.at("value").get<double>() / rate, 1.0, 1e-9);
  EXPECT_NEAR(r.at("window")[0].get<double>(), tLo, 1e-9);
  EXPECT_NEAR(r.at("window")[1].get<double>(), tHi, 1e-9);
  EXPECT_NEAR(r.at("discharge_time").get<double>(), tEnd - t0, 1e-9);
  EXPECT_EQ(r.at("unit"), "kg/s");
  std::filesystem::remove_all(dir);
}

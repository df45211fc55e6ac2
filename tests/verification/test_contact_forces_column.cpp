// `measure: contact_forces` of a column of N equal spheres stacked on a
// floor, at rest: statics alone gives every contact force. The contact below
// the k-th sphere from the top carries the weight of the k spheres above it,
// k m g, the floor N m g; so the network's N forces are m g (1, 2, ..., N):
// mean (N + 1) m g / 2, population standard deviation m g sqrt((N^2 - 1) / 12),
// maximum N m g, the share above the mean floor(N / 2) / N, every contact
// normal along gravity (the first orientation bin). The spheres start
// touching at zero overlap and settle under gravity; with e = 0.3 the column's
// oscillation is gone long before the end (its contact time is 1e-4 s), so
// the forces are static to round-off (1e-15 of m g measured; the test
// allows 1e-9).
//
// The same measurement with `interval` writes its time series
// (measurements/<name>.csv, a snapshot type evaluated every interval): one
// row at the start, where the spheres only touch and nothing carries a force,
// and one every interval; the last row is the static column. The force lines
// go to measurements/<name>_forces.vtp, one line per contact.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <unistd.h>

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

constexpr int kSpheres = 4;
constexpr double kR = 2e-3, kDensity = 2500, kG = 9.81;
constexpr double kDuration = 0.2, kInterval = 0.02;

std::vector<std::vector<std::string>> readCsv(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

TEST(ContactForcesColumn, StaticForcesOfAStackedColumn) {
  std::string at;
  for (int k = 0; k < kSpheres; ++k) at += fmt::format("{}[0, 0, {:.17g}]", k ? ", " : "", kR * (1 + 2 * k));
  const std::string yaml = fmt::format(R"(
simulation: {{name: column, gravity: [0, 0, -9.81], timestep: 1.0e-6,
             domain: {{min: [-0.01, -0.01, -0.01], max: [0.01, 0.01, 0.03]}}}}
materials:
  glass: {{density: {rho}, youngs_modulus: 1.0e9, poisson_ratio: 0.3}}
interactions:
  - {{between: [glass, glass], restitution: 0.3, static_friction: 0.5}}
particles:
  bead: {{material: glass, shape: sphere, diameter: {d}}}
walls:
  floor: {{type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: glass}}
insert:
  - {{particles: bead, at: [{at}]}}
stages:
  - {{name: settle, duration: {end}}}
output: {{interval: {end}, vtk: false, plots: false}}
measure:
  - {{type: contact_forces, name: network, bins: 4, interval: {interval}}}
)",
                                       fmt::arg("rho", kDensity), fmt::arg("d", 2 * kR), fmt::arg("at", at),
                                       fmt::arg("end", kDuration), fmt::arg("interval", kInterval));
  const auto dir = std::filesystem::temp_directory_path() / fmt::format("grist_contact_column_{}", ::getpid());
  std::filesystem::remove_all(dir);
  Simulation sim(parseScenario(yaml, "column.yaml"), RunOptions{dir.string(), 1, false, true});
  sim.run();
  const nlohmann::json r = nlohmann::json::parse(sim.lastResults()).at("measurements").at("network");
  ASSERT_TRUE(r.at("value").is_number()) << r.dump();

  const double mg = kDensity * 4.0 / 3.0 * kPi * kR * kR * kR * kG;
  const double tol = 1e-9 * mg;
  std::printf("mean %.9g N (statics %.9g, %+.2e of m g), std %+.2e, max %+.2e of m g\n", r.at("value").get<double>(),
              (kSpheres + 1) * mg / 2, (r.at("value").get<double>() - (kSpheres + 1) * mg / 2) / mg,
              (r.at("std").get<double>() - mg * std::sqrt((kSpheres * kSpheres - 1) / 12.0)) / mg,
              (r.at("max").get<double>() - kSpheres * mg) / mg);
  EXPECT_EQ(r.at("count").get<int>(), kSpheres);
  EXPECT_NEAR(r.at("value").get<double>(), (kSpheres + 1) * mg / 2, tol);
  EXPECT_NEAR(r.at("std").get<double>(), mg * std::sqrt((kSpheres * kSpheres - 1) / 12.0), tol);
  EXPECT_NEAR(r.at("max").get<double>(), kSpheres * mg, tol);
  EXPECT_DOUBLE_EQ(r.at("strong_fraction").get<double>(), (kSpheres / 2) / double(kSpheres));
  const auto& all = r.at("orientation").at("all");
  ASSERT_GE(all.size(), 2u);
  EXPECT_EQ(all[0].get<int>(), kSpheres) << "every contact normal lies along gravity: " << r.dump();
  EXPECT_EQ(r.at("orientation").at("edges_deg")[0].get<double>(), 0.0);

  // The force lines: one per contact.
  std::ifstream vtp(dir / "measurements" / "network_forces.vtp");
  ASSERT_TRUE(vtp.good());
  const std::string text((std::istreambuf_iterator<char>(vtp)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find(fmt::format("NumberOfLines=\"{}\"", kSpheres)), std::string::npos) << text.substr(0, 400);

  // The time series: a row at t = 0 and one every interval to the end.
  const auto rows = readCsv(dir / "measurements" / "network.csv");
  ASSERT_GE(rows.size(), 2u);
  ASSERT_GE(rows[0].size(), 3u);
  EXPECT_EQ(rows[0][0], "time");
  EXPECT_EQ(rows[0][1], "value");
  EXPECT_EQ(rows.size(), 1 + static_cast<std::size_t>(std::lround(kDuration / kInterval)) + 1);
  EXPECT_NEAR(std::stod(rows[1][0]), 0.0, 1e-12);
  EXPECT_NEAR(std::stod(rows[2][0]), kInterval, 1e-6);
  EXPECT_NEAR(std::stod(rows.back()[0]), kDuration, 1e-6);
  EXPECT_NEAR(std::stod(rows.back()[1]), (kSpheres + 1) * mg / 2, tol);
  std::filesystem::remove_all(dir);
}

}  // namespace

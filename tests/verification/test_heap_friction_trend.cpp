// The angle of repose of a poured heap of monodisperse spheres rises with
// the rolling friction and with the sliding friction (issue 11, item 6):
// rolling friction 0, 0.05, 0.1, 0.2 at sliding friction 0.5, strictly
// rising in the mean over three seeds, and sliding friction 0.2, 0.5, 0.8 at
// rolling friction 0.1, strictly rising from 0.2 to 0.5 and level above it.
// Level, not rising: over eight seeds the heap at sliding friction 0.8
// stood 0.17 deg above the one at 0.5 with rolling friction 0.1 and
// 0.45 deg below it with 0.2 (standard errors of the difference 0.37 and
// 0.61 deg; one heap scatters by 0.6-1.5 deg between seeds;
// docs/verification.md), so which of the two is higher is the seeds'
// choice, and a strict test of it would pass or fail by chance. The
// published picture: heaps
// of frictional spheres without rolling resistance stand at about 20 deg;
// rolling resistance (Zhou et al. 2002, Powder Technol. 125, 45-54; Ai et
// al. 2011, Powder Technol. 206, 269-282) and sliding friction raise it,
// the sliding friction with diminishing effect above about 0.5 (Zhou et al.
// find the angle nearly constant above it).
//
// The heap: 1,200 beads of 2 mm poured at 2,000 per second from a 10 mm
// inlet 30 mm above a rough floor (bead-floor friction 1.0, rolling
// friction 0.5, so the base does not spread), then left to come to rest;
// the trend is read off the `repose_angle` measurement's angle_from_height,
// atan(2h/D) of the heap height h and base diameter D (seed 001 eq. 4).
// Its fitted flank angle (16 half-planes) is printed beside it but not
// used: a heap of 1,200 beads has only about 3 d of relief inside the fit
// band, and the fit scatters by 1-2 deg, more than the step from sliding
// friction 0.5 to 0.8 (measured, seed 1: fitted 23.2, 23.6, 23.0 deg at
// 0.2, 0.5, 0.8; atan(2h/D) 20.1, 21.4, 22.5 deg). The contact law is the
// cheap one of test_beverloo_discharge.cpp, a linear spring of 400 N/m with
// the static `constant_torque` rolling model, so a heap at rest stays at rest
// (test_heap_at_rest.cpp).
//
// Eighteen heaps (six frictions, three seeds), about 100 s on one core.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "grist/scenario/scenario.hpp"
#include "grist/sim/simulation.hpp"

using namespace grist;

namespace {

constexpr int kBeads = 1200;

std::string heapScenario(double sliding, double rolling, int seed) {
  return fmt::format(
      "simulation: {{name: heap, seed: {seed}, gravity: [0, 0, -9.81], timestep: {{auto: 0.1}},\n"
      "  domain: {{min: [-0.06, -0.06, -0.004], max: [0.06, 0.06, 0.06]}}}}\n"
      "materials:\n"
      "  glass: {{density: 2500, youngs_modulus: 1.0e5, poisson_ratio: 0.3}}\n"
      "  steel: {{density: 7800, youngs_modulus: 1.0e5, poisson_ratio: 0.3}}\n"
      "interactions:\n"
      "  - {{between: [glass, glass], restitution: 0.3, static_friction: {mu}, rolling_friction: {mur}}}\n"
      "  - {{between: [glass, steel], restitution: 0.3, static_friction: 1.0, rolling_friction: 0.5}}\n"
      "contact_model: {{normal: linear_spring_dashpot, stiffness: 400, rolling: constant_torque}}\n"
      "particles:\n  bead: {{material: glass, shape: sphere, diameter: 2.0e-3}}\n"
      "walls:\n  floor: {{type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: steel}}\n"
      "insert:\n"
      "  - {{particles: bead, rate: {{particles_per_second: 2000}}, count: {n}, velocity: [0, 0, -0.5],\n"
      "     region: {{type: cylinder, base: [0, 0, 0.03], radius: 0.005, length: 0.01}}}}\n"
      "stages:\n"
      "  - {{name: pour, duration: {pour}}}\n"
      "  - {{name: settle, until: {{kinetic_energy_below: {ke}, min_time: 0.2, max_time: 0.8}}}}\n"
      "measure:\n"
      "  - {{type: repose_angle, name: angle, axis: [0, 0, 0], base: 0, half_planes: 16}}\n",
      fmt::arg("seed", seed), fmt::arg("mu", sliding), fmt::arg("mur", rolling), fmt::arg("n", kBeads),
      fmt::arg("pour", kBeads / 2000.0 + 0.15), fmt::arg("ke", kBeads * 2e-11));
}

/// The heap angle atan(2h/D) (deg) of one poured heap.
double heapAngle(double sliding, double rolling, int seed) {
  Simulation sim(parseScenario(heapScenario(sliding, rolling, seed), "heap.yaml"), RunOptions{"", 1, false, false});
  sim.run();
  const nlohmann::json a = nlohmann::json::parse(sim.lastResults())["measurements"]["angle"];
  EXPECT_TRUE(a["angle_from_height"].is_number());
  EXPECT_EQ(sim.particles().size(), static_cast<std::size_t>(kBeads));  // all poured, none lost
  const double angle = a.value("angle_from_height", 0.0);
  std::printf("  sliding %.2f rolling %.2f seed %d: atan(2h/D) %.2f deg (fitted %.2f, std over half-planes %.2f)\n",
              sliding, rolling, seed, angle, a["value"].is_number() ? a["value"].get<double>() : -1.0,
              a.value("std", 0.0));
  return angle;
}

/// The mean angle over the seeds of each (sliding, rolling) pair.
std::map<std::pair<double, double>, double> meanAngles(const std::vector<std::pair<double, double>>& pairs,
                                                       const std::vector<int>& seeds) {
  std::map<std::pair<double, double>, double> mean;
  for (const auto& p : pairs) {
    double sum = 0;
    for (int s : seeds) sum += heapAngle(p.first, p.second, s);
    mean[p] = sum / static_cast<double>(seeds.size());
    std::printf("sliding %.2f rolling %.2f: mean %.2f deg over %zu seeds\n", p.first, p.second, mean[p], seeds.size());
  }
  return mean;
}

/// Each angle above the one before it, in the order given.
void expectRising(const std::map<std::pair<double, double>, double>& mean, const std::vector<std::pair<double, double>>& trend,
                  const char* what) {
  for (std::size_t k = 1; k < trend.size(); ++k)
    EXPECT_GT(mean.at(trend[k]), mean.at(trend[k - 1]))
        << what << ": sliding " << trend[k].first << " rolling " << trend[k].second << " against sliding "
        << trend[k - 1].first << " rolling " << trend[k - 1].second;
}

void checkTrends(const std::vector<double>& rolling, const std::vector<int>& seeds) {
  std::vector<std::pair<double, double>> byRolling, bySliding, all;
  for (double r : rolling) byRolling.emplace_back(0.5, r);
  for (double s : {0.2, 0.5, 0.8}) bySliding.emplace_back(s, 0.1);
  all = byRolling;
  for (const auto& p : bySliding)
    if (p.first != 0.5) all.push_back(p);
  const auto mean = meanAngles(all, seeds);
  expectRising(mean, byRolling, "rolling friction");
  expectRising(mean, {bySliding[0], bySliding[1]}, "sliding friction");
  // Above 0.5 the angle stays level: no fall beyond the seed-to-seed
  // scatter of a three-seed mean (about 0.5 deg; the header).
  EXPECT_GT(mean.at(bySliding[2]), mean.at(bySliding[1]) - 1.0)
      << "sliding friction 0.8 against 0.5: the heap should not fall by more than the scatter";
  // Spheres without rolling resistance stand low (about 20 deg in the
  // literature above); rolling friction 0.2 raises that by a few degrees
  // (measured, seed 1: 18.5 to 22.9 deg).
  EXPECT_LT(mean.at({0.5, 0.0}), 25.0);
  EXPECT_GT(mean.at({0.5, 0.2}) - mean.at({0.5, 0.0}), 2.0);
}

}  // namespace

TEST(HeapFrictionTrend, AllFrictionsOverThreeSeeds) { checkTrends({0.0, 0.05, 0.1, 0.2}, {1, 2, 3}); }

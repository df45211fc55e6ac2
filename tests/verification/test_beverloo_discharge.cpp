// Discharge of spheres through a circular orifice in the flat bottom of a
// cylindrical bin against Beverloo's law (issue 11, item 5; Beverloo,
// Leniger and van de Velde 1961, docs/verification.md):
//
//     W = C rho_b sqrt(g) (D0 - k d)^2.5,   C = 0.58, k = 1.5,
//
// with rho_b the bulk density measured in the bin before the outlet opens
// (a `bulk_density` measurement at the end of the settle stage, in a box
// inside the bed away from the walls, floor and free surface) and W the
// steady mass-flow rate of a `discharge` measurement (the mass past a plane
// one diameter below the orifice, between 20 % and 80 % of what has left by
// the end of the stage). Within 15 %, the issue's tolerance: Beverloo's C
// itself scatters by about that much between materials (0.55 to 0.65).
//
// The bin: a cylinder of diameter 2.5 D0 + 3 d (Beverloo's law holds once
// the bin is wider than about 2.5 D0) filled to at least its diameter
// (beyond that the flow rate does not depend on the head), a floor disc with
// a hole of D0, and a gate disc under the hole that slides away at the start
// of the discharge stage. Only the steady part is simulated: the stage ends
// once about a third of the fill has left, so the head stays above the bin
// diameter's worth of grains that Beverloo's law asks for.
//
// The contact law is chosen for cost, not for glass: a linear spring
// (k = 400 N/m for 2 mm beads) with friction 0.5 everywhere and no rolling
// resistance. A flow rate does not depend on the stiffness as long as the
// overlaps stay small; the test checks that the mean overlap under the
// bed's weight stays below 1 % of d (measured: about 0.1 %). The time step
// is a tenth of the spring's collision time pi sqrt(m*/k).
//
// Cost: D0 = 6 d (about 5,300 beads) and 7.5 d (9,300) took 89 s of CPU time
// together on one core; they are the `verification` test. D0 = 9 d (15,000
// beads, 103 s) is added in the `calibration` run of all three.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "grist/core/constants.hpp"
#include "grist/scenario/scenario.hpp"
#include "grist/sim/simulation.hpp"

using namespace grist;

namespace {

constexpr double kD = 2e-3;           // mean bead diameter, m (uniform 1.9-2.1 mm)
constexpr double kStiffness = 400;    // N/m, linear normal spring
constexpr double kG = 9.81;
constexpr double kBeverlooC = 0.58, kBeverlooK = 1.5;

struct Bin {
  double orifice;   // D0, m
  double diameter;  // bin inside diameter, m
  long long beads;
};

Bin binFor(double orificeInD) {
  Bin b;
  b.orifice = orificeInD * kD;
  b.diameter = (2.5 * orificeInD + 3) * kD;
  // Filled to its diameter at a packing fraction of 0.6.
  const double bed = kPi / 4 * b.diameter * b.diameter * b.diameter;
  b.beads = std::llround(0.6 * bed / (kPi / 6 * kD * kD * kD));
  return b;
}

std::string binScenario(const Bin& b, double dischargeTime) {
  const double R = b.diameter / 2;
  // The insertion column: random placement fits up to a solid fraction of
  // about 0.3 in a cylinder whose centres keep a radius from its side.
  const double column = static_cast<double>(b.beads) * kPi / 6 * kD * kD * kD / 0.22 / (kPi * R * R);
  const double a = (R - 2 * kD) / std::sqrt(2.0);  // the bulk-density box: a square inside the bed's core
  return fmt::format(
      "simulation: {{name: beverloo, seed: 1, gravity: [0, 0, -9.81], timestep: {{auto: 0.1}}, skin: 0.3,\n"
      "  domain: {{min: [{lo}, {lo}, {below}], max: [{hi}, {hi}, {top}]}}}}\n"
      "materials:\n"
      "  glass: {{density: 2500, youngs_modulus: 1.0e5, poisson_ratio: 0.3}}\n"
      "  steel: {{density: 7800, youngs_modulus: 1.0e5, poisson_ratio: 0.3}}\n"
      "interactions:\n"
      "  - {{between: [glass, glass], restitution: 0.5, static_friction: 0.5}}\n"
      "  - {{between: [glass, steel], restitution: 0.5, static_friction: 0.5}}\n"
      "contact_model: {{normal: linear_spring_dashpot, stiffness: {k}}}\n"
      "particles:\n"
      "  bead: {{material: glass, shape: sphere, diameter: {{distribution: uniform, min: 1.9e-3, max: 2.1e-3}}}}\n"
      "walls:\n"
      "  side: {{type: cylinder, material: steel, radius: {R}, length: {wall}}}\n"
      "  floor: {{type: disc, material: steel, centre: [0, 0, 0], normal: [0, 0, 1], radius: {R}, inner_radius: {r0}}}\n"
      "  gate: {{type: disc, material: steel, centre: [0, 0, 0], normal: [0, 0, 1], radius: {rg},\n"
      "         motion_stage: discharge, motion: {{type: translate, velocity: [-0.5, 0, 0], stop: {gateStop}}}}}\n"
      "insert:\n"
      "  - {{particles: bead, count: {n}, region: {{type: cylinder, base: [0, 0, 0], radius: {rin}, length: {column}}}}}\n"
      "stages:\n"
      "  - {{name: settle, until: {{kinetic_energy_below: {ke}, min_time: 0.2, max_time: 0.6}}}}\n"
      "  - {{name: discharge, duration: {tdis}}}\n"
      "measure:\n"
      "  - {{type: bulk_density, name: rho_b, at: settle,\n"
      "     region: {{type: box, min: [{ma}, {ma}, {zlo}], max: [{a}, {a}, {zhi}]}}}}\n"
      "  - {{type: bed_height, name: fill, at: settle}}\n"
      "  - {{type: discharge, name: flow, from_stage: discharge, plane: {{point: [0, 0, {zplane}], normal: [0, 0, -1]}}}}\n",
      fmt::arg("lo", -R - 2 * kD), fmt::arg("hi", R + 2 * kD), fmt::arg("below", -3 * kD),
      fmt::arg("top", column + 2 * kD), fmt::arg("k", kStiffness), fmt::arg("R", R), fmt::arg("wall", column + kD),
      fmt::arg("r0", b.orifice / 2), fmt::arg("rg", b.orifice / 2 + kD),
      // The gate (radius D0/2 + d) slides by D0 + 2 d at 0.5 m/s: clear of the hole.
      fmt::arg("gateStop", (b.orifice + 2 * kD) / 0.5), fmt::arg("n", b.beads), fmt::arg("rin", R - 0.1e-3),
      fmt::arg("column", column), fmt::arg("ke", static_cast<double>(b.beads) * 4e-10), fmt::arg("tdis", dischargeTime),
      fmt::arg("ma", -a), fmt::arg("a", a), fmt::arg("zlo", 2 * kD), fmt::arg("zhi", b.diameter - 4 * kD),
      fmt::arg("zplane", -kD));
}

/// Runs the bin and checks its flow rate against Beverloo's; returns W / W_Beverloo.
double dischargeAgainstBeverloo(double orificeInD, double dischargeTime) {
  const Bin b = binFor(orificeInD);
  Simulation sim(parseScenario(binScenario(b, dischargeTime), "beverloo_bin.yaml"), RunOptions{"", 1, false, false});
  sim.run();
  const nlohmann::json m = nlohmann::json::parse(sim.lastResults())["measurements"];

  // The set-up holds what Beverloo's law assumes: filled to at least the bin
  // diameter, and still more than half full when the stage ends.
  const double fill = m["fill"]["value"].get<double>();
  EXPECT_GE(fill, b.diameter) << "D0 = " << orificeInD << " d";
  const double initial = m["flow"]["initial_mass"].get<double>(), left = m["flow"]["mass_left"].get<double>();
  EXPECT_GT(left, 0.5 * initial);

  // Small overlaps: the linear spring's elastic overlap F_n / k at the end
  // (the bed still flowing, under its full weight near the floor).
  double sum = 0;
  long long count = 0;
  for (const ContactRecord& c : sim.contactRecords()) sum += std::abs(dot(c.force, c.normal)) / kStiffness, ++count;
  EXPECT_GT(count, 0);
  const double meanOverlap = count > 0 ? sum / static_cast<double>(count) : 0.0;
  EXPECT_LT(meanOverlap, 0.01 * kD);

  const double rho = m["rho_b"]["value"].get<double>();
  const double W = m["flow"]["value"].get<double>();
  const double beverloo = kBeverlooC * rho * std::sqrt(kG) * std::pow(b.orifice - kBeverlooK * kD, 2.5);
  std::printf(
      "D0 = %.1f d: bin %.1f d, %lld beads, fill %.1f d, rho_b %.1f kg/m3 (phi %.3f), W %.5g kg/s over [%.3f, %.3f] s, "
      "Beverloo %.5g kg/s, ratio %.3f; mean overlap %.2e d\n",
      orificeInD, b.diameter / kD, b.beads, fill / kD, rho, rho / 2500, W,
      m["flow"]["window"][0].get<double>(), m["flow"]["window"][1].get<double>(), beverloo, W / beverloo,
      meanOverlap / kD);
  EXPECT_NEAR(W / beverloo, 1.0, 0.15) << "D0 = " << orificeInD << " d";
  return W / beverloo;
}

}  // namespace

TEST(BeverlooDischarge, OrificesOf6dAnd7p5d) {
  const double r6 = dischargeAgainstBeverloo(6.0, 0.45);
  const double r75 = dischargeAgainstBeverloo(7.5, 0.45);
  // The (D0 - k d)^2.5 law with k = 1.5 carries the size dependence: the two
  // ratios agree to within the scatter of a flow rate (a few percent), where
  // a D0^2.5 law (k = 0) would put them 18 % apart.
  EXPECT_NEAR(r6 / r75, 1.0, 0.06);
}

TEST(BeverlooDischarge, OrificeOf9d) { dischargeAgainstBeverloo(9.0, 0.45); }

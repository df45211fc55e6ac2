// `measure: force_displacement` (the compression test of Kruszelnicka et al.,
// seed 000 Sec. 2.4, eqs. 5-6) of one elastic sphere pressed between a fixed
// floor plane and a piston plane driven down at v = 1 mm/s: the set-up of
// test_piston_hertz.cpp (no gravity, restitution 1, so no dashpot; the
// sphere starts touching both walls at -v/2, the quasi-static solution).
//
// Both contacts are alike (one wall material, R* = r), so each carries half
// the piston's travel d, and the piston feels the Hertz force (Johnson 1985,
// eq. 4.23)  F(d) = K (d/2)^(3/2),  K = 4/3 E* sqrt(r). The work of the
// press is  W(d) = integral_0^d F = 0.8 K (d/2)^(5/2).  The measurement's
// energy (from where F first exceeds 1e-3 of the peak, at travel d0, to the
// end of the stroke D = 0.6 mm as run, overlaps 6 % of r) must be W(D) - W(d0)
// and its peak F(D), each within 1e-5 (measured 5e-9 and 6e-14: the force
// follows Hertz quasi-statically and the work is summed by trapezoids every step), energy_per_mass the
// energy over the sphere's mass.
//
// Rupture: the same stroke, then the piston goes back up. The force falls
// below 0.7 of its peak within a few steps of the reversal: the rule (the
// running peak before the first drop below (1 - drop_fraction) x that peak)
// must put the rupture at the turn. The curve keeps a point every 1e-4 of
// the diameter of travel, so the peak point lies within that of D; the
// rupture force and energy must be F and W - W(d0) at the reported rupture
// displacement within 0.1 %, and that displacement within one resolution
// step of D - d0. Without the turn there is no rupture (null and a reason).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "grist/core/constants.hpp"
#include "grist/scenario/scenario.hpp"
#include "grist/sim/simulation.hpp"

using namespace grist;

namespace {

constexpr double kR = 5e-3;
constexpr double kEs = 1e7, kNuS = 0.3;   // sphere
constexpr double kEw = 2e9, kNuW = 0.25;  // both walls
constexpr double kDensity = 2500;
constexpr double kV = 1e-3;               // piston speed, m/s
constexpr double kD = 0.12 * kR;          // stroke: overlaps 6 % of r

double stiffnessK() {
  const double eStar = 1.0 / ((1 - kNuS * kNuS) / kEs + (1 - kNuW * kNuW) / kEw);
  return 4.0 / 3.0 * eStar * std::sqrt(kR);
}
double hertzForce(double d) { return stiffnessK() * std::pow(0.5 * d, 1.5); }
double hertzWork(double d) { return 0.8 * stiffnessK() * std::pow(0.5 * d, 2.5); }

/// The press; `retract`: after the stroke the piston goes back up for half
/// its time. Returns measurements.press, or all the measurements when
/// `extra` (more `measure:` entries) is given.
nlohmann::json press(bool retract, const std::string& extra = {}) {
  const double T = kD / kV;
  const std::string motion =
      retract ? fmt::format("[{{type: translate, velocity: [0, 0, {v}], stop: {T:.17g}}}, "
                            "{{type: translate, velocity: [0, 0, {u}], start: {T:.17g}}}]",
                            fmt::arg("v", -kV), fmt::arg("u", kV), fmt::arg("T", T))
              : fmt::format("{{type: translate, velocity: [0, 0, {v}]}}", fmt::arg("v", -kV));
  const std::string yaml = fmt::format(
      "simulation: {{name: press, gravity: [0, 0, 0], timestep: {{auto: 0.2}},\n"
      "             domain: {{min: [-0.02, -0.02, -0.01], max: [0.02, 0.02, 0.03]}}}}\n"
      "materials:\n  ball: {{density: {rho}, youngs_modulus: {Es}, poisson_ratio: {nus}}}\n"
      "  metal: {{density: 7800, youngs_modulus: {Ew}, poisson_ratio: {nuw}}}\n"
      "interactions:\n  - {{between: [ball, metal], restitution: 1, static_friction: 0.5}}\n"
      "  - {{between: [ball, ball], restitution: 1, static_friction: 0.5}}\n"
      "contact_model: {{normal: hertz_mindlin, tangential: mindlin, rolling: none}}\n"
      "particles:\n  s: {{material: ball, shape: sphere, diameter: {d:.17g}}}\n"
      "walls:\n  plate: {{type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: metal}}\n"
      "  piston: {{type: plane, point: [0, 0, {z:.17g}], normal: [0, 0, -1], material: metal, motion: {motion}}}\n"
      "  side: {{type: plane, point: [0.015, 0, 0], normal: [-1, 0, 0], material: metal}}\n"
      "insert:\n  - {{particles: s, at: [[0, 0, {r:.17g}]], velocities: [[0, 0, {vc:.17g}]]}}\n"
      "stages:\n  - {{name: press, duration: {end:.17g}}}\n"
      "measure:\n  - {{type: force_displacement, name: press, wall: piston}}\n{extra}",
      fmt::arg("rho", kDensity), fmt::arg("Es", kEs), fmt::arg("nus", kNuS), fmt::arg("Ew", kEw),
      fmt::arg("nuw", kNuW), fmt::arg("d", 2 * kR), fmt::arg("z", 2 * kR), fmt::arg("motion", motion),
      fmt::arg("r", kR), fmt::arg("vc", -0.5 * kV), fmt::arg("end", retract ? 1.5 * T : T), fmt::arg("extra", extra));
  Simulation sim(parseScenario(yaml, "press.yaml"), RunOptions{"", 1, false, false});
  sim.run();
  const nlohmann::json m = nlohmann::json::parse(sim.lastResults()).at("measurements");
  return extra.empty() ? m.at("press") : m;
}

}  // namespace

TEST(ForceDisplacement, HertzSphereEnergyAndPeakForce) {
  const nlohmann::json r = press(false);
  ASSERT_TRUE(r.at("value").is_number()) << r.dump();
  const double d0 = r.at("contact_travel").get<double>();
  const double energy = r.at("energy").get<double>(), peak = r.at("value").get<double>();
  // The stroke as run: the stage ends within half a step of T = D / v.
  const double stroke = kV * r.at("time").get<double>();
  ASSERT_NEAR(stroke, kD, 1e-3 * kD);
  const double wExpected = hertzWork(stroke) - hertzWork(d0), fExpected = hertzForce(stroke);
  std::printf("contact at travel %.6e m (F = %.3e N); energy %.6e J, W(D) - W(d0) %.6e J (%+.1e); "
              "peak %.6e N, F(D) %.6e N (%+.1e)\n",
              d0, hertzForce(d0), energy, wExpected, energy / wExpected - 1, peak, fExpected,
              peak / fExpected - 1);
  EXPECT_NEAR(energy / wExpected, 1.0, 1e-5);
  EXPECT_NEAR(peak / fExpected, 1.0, 1e-5);
  // Contact begins where F = 1e-3 of the peak: d0 = 1e-2 D for F ~ d^1.5,
  // interpolated between the curve's points (1 um apart) to 1e-8 m.
  EXPECT_NEAR(d0, 1e-2 * stroke, 1e-8);
  EXPECT_NEAR(r.at("peak_displacement").get<double>(), stroke - d0, 1e-12);
  const double mass = kDensity * 4.0 / 3.0 * kPi * kR * kR * kR;
  EXPECT_NEAR(r.at("mass").get<double>() / mass, 1.0, 1e-12);
  EXPECT_NEAR(r.at("energy_per_mass").get<double>(), energy / mass, 1e-12 * energy / mass);
  EXPECT_TRUE(r.at("rupture").is_null()) << r.dump();
  EXPECT_TRUE(r.at("rupture_reason").is_string()) << r.dump();
  EXPECT_EQ(r.at("unit"), "N");
}

TEST(ForceDisplacement, ForceDropAfterThePeakIsTheRupture) {
  const nlohmann::json r = press(true);
  ASSERT_TRUE(r.at("rupture").is_object()) << r.dump();
  const double d0 = r.at("contact_travel").get<double>();
  const double disp = r.at("rupture").at("displacement").get<double>();
  const double force = r.at("rupture").at("force").get<double>();
  const double energy = r.at("energy").get<double>();
  const double resolution = 1e-4 * 2 * kR;
  std::printf("rupture at displacement %.6e m (stroke D - d0 = %.6e m), force %.6e N (F there %+.1e), "
              "energy %.6e J (W there %+.1e)\n",
              disp, kD - d0, force, force / hertzForce(disp + d0) - 1, energy,
              energy / (hertzWork(disp + d0) - hertzWork(d0)) - 1);
  EXPECT_LE(disp, kD - d0 + 1e-12);
  EXPECT_GE(disp, kD - d0 - resolution);
  EXPECT_NEAR(force / hertzForce(disp + d0), 1.0, 1e-5);
  EXPECT_NEAR(energy / (hertzWork(disp + d0) - hertzWork(d0)), 1.0, 1e-5);
  // The peak of the whole curve is the rupture force's neighbour at the turn, within the resolution.
  EXPECT_NEAR(r.at("value").get<double>() / force, 1.0, 1.5 * resolution / kD * 1.01);
}

// load_cell: the force is read on another wall, along the piston's travel,
// as the lab's strain gauge under the fixed pad or plate reads it. The plate
// carries the sphere's whole load (no gravity, quasi-static): the same
// Hertz peak F(D) within 1e-5; a wall the sphere never touches (the side
// plane, 10 mm from the sphere's surface) reads nothing, so its measurement
// is null with a reason, though the piston it follows pressed.
TEST(ForceDisplacement, LoadCellReadsTheWallItNames) {
  const nlohmann::json m = press(false,
                                 "  - {type: force_displacement, name: cell, wall: piston, load_cell: plate}\n"
                                 "  - {type: force_displacement, name: untouched, wall: piston, load_cell: side}\n");
  const nlohmann::json& cell = m.at("cell");
  ASSERT_TRUE(cell.at("value").is_number()) << cell.dump();
  const double stroke = kV * cell.at("time").get<double>();
  std::printf("load cell on the plate: peak %.6e N, F(D) %.6e N (%+.1e); piston %.6e N\n",
              cell.at("value").get<double>(), hertzForce(stroke), cell.at("value").get<double>() / hertzForce(stroke) - 1,
              m.at("press").at("value").get<double>());
  EXPECT_NEAR(cell.at("value").get<double>() / hertzForce(stroke), 1.0, 1e-5);
  EXPECT_EQ(cell.at("load_cell"), "plate");
  EXPECT_TRUE(m.at("untouched").at("value").is_null()) << m.at("untouched").dump();
  EXPECT_TRUE(m.at("untouched").at("reason").is_string());
}

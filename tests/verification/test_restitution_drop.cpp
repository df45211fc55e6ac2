// `measure: restitution` of a drop test: one sphere released from rest at
// height h (its centre h above where it first touches a floor plane of its
// own material), with the Hertz and the linear normal law and e = 0.3, 0.6,
// 0.9 (default `exact` damping: the rebound ratio is e, test_restitution.cpp).
//
// The measurement's e = -v_out / v_in (seed 001 eq. 7) must equal the input
// within 1 %; its v_in must be free fall's -sqrt(2 g h) (the last step before
// contact, to g dt); its h1 must be h, and from_heights = sqrt(h2 / h1)
// (seed 001 eq. 10) must equal e within 1 % as well: the flight is drag-free.
//
// What keeps the measured e off the input: gravity acts during the contact,
// so v_out picks up about -g t_c; relative to e v_in that is g t_c / (e v_in),
// 0.25 % at e = 0.3 with the stiff sphere below (t_c = 7e-5 s at 1 m/s); and
// the dashpot's half-step error, below 0.1 % at 400 steps per contact
// (test_restitution.cpp measured -0.04 % at 2000 steps, first order in dt).
// Both fall as g t_c / (e v) grows, at a cost in steps of 400 (1 + 1.5 e) / (e
// of that error); a lower drop (h = 50, 20, 10 mm for e = 0.3, 0.6, 0.9)
// keeps the gravity error near 0.2 % and the steps down where e is large.
// The run ends before the second impact.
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

constexpr double kG = 9.81;
constexpr double kR = 2e-3;         // m
constexpr double kYoung = 1e9, kPoisson = 0.3, kDensity = 2500;
constexpr double kStiffness = 2e5;  // N/m, linear law

enum class Law { Hertz, Linear };

void drop(Law law, double e, double h) {
  const double m = kDensity * 4.0 / 3.0 * kPi * kR * kR * kR;
  const double v = std::sqrt(2 * kG * h);
  // Undamped contact time: Hertz (Johnson 1985, 2.9432 delta_max / v), linear pi sqrt(m/k).
  const double eStar = kYoung / (2 * (1 - kPoisson * kPoisson));
  const double tc = law == Law::Hertz
                        ? 2.9432 * std::pow(15 * m * v * v / (16 * eStar * std::sqrt(kR)), 0.4) / v
                        : kPi * std::sqrt(m / kStiffness);
  const double dt = tc / 400;
  const double tFall = std::sqrt(2 * h / kG);
  const double end = tFall * (1 + 1.5 * e);  // past the apex (1 + e), before the second impact (1 + 2e)
  const std::string model = law == Law::Hertz
                                ? "{normal: hertz_mindlin}"
                                : fmt::format("{{normal: linear_spring_dashpot, stiffness: {}}}", kStiffness);
  const std::string yaml = fmt::format(R"(
simulation: {{name: drop, gravity: [0, 0, -9.81], timestep: {dt:.17g},
             domain: {{min: [-0.01, -0.01, -0.01], max: [0.01, 0.01, 0.07]}}}}
materials:
  glass: {{density: {rho}, youngs_modulus: {E}, poisson_ratio: {nu}}}
interactions:
  - {{between: [glass, glass], restitution: {e}, static_friction: 0.5}}
contact_model: {model}
particles:
  bead: {{material: glass, shape: sphere, diameter: {d}}}
walls:
  floor: {{type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: glass}}
insert:
  - {{particles: bead, at: [[0, 0, {z:.17g}]]}}
stages:
  - {{name: drop, duration: {end:.17g}}}
measure:
  - {{type: restitution, name: drop}}
)",
                                       fmt::arg("dt", dt), fmt::arg("rho", kDensity), fmt::arg("E", kYoung),
                                       fmt::arg("nu", kPoisson), fmt::arg("e", e), fmt::arg("model", model),
                                       fmt::arg("d", 2 * kR), fmt::arg("z", kR + h), fmt::arg("end", end));
  Simulation sim(parseScenario(yaml, "drop.yaml"), RunOptions{"", 1, false, false});
  sim.run();
  const nlohmann::json r = nlohmann::json::parse(sim.lastResults()).at("measurements").at("drop");
  ASSERT_TRUE(r.at("value").is_number()) << r.dump();
  ASSERT_EQ(r.at("impacts").size(), 1u) << r.dump();
  const double measured = r.at("value").get<double>();
  const double vIn = r.at("impacts")[0].at("v_in").get<double>();
  const double fromHeights = r.at("from_heights").get<double>();
  const double h1 = r.at("h1").get<double>();
  std::printf("%s e = %.1f: measured %.5f (%+.3f %%), v_in %.6f m/s (free fall %.6f), h1 %.6f m, "
              "from_heights %.5f (%+.3f %%); g t_c / (e v) = %.2f %%\n",
              law == Law::Hertz ? "hertz " : "linear", e, measured, 100 * (measured / e - 1), vIn, -v, h1,
              fromHeights, 100 * (fromHeights / e - 1), 100 * kG * tc / (e * v));
  EXPECT_NEAR(measured / e, 1.0, 0.01);
  EXPECT_NEAR(vIn / -v, 1.0, 1e-4);
  EXPECT_NEAR(h1 / h, 1.0, 1e-4);
  EXPECT_NEAR(fromHeights / e, 1.0, 0.01);
  EXPECT_NEAR(r.at("h2").get<double>() / h1, fromHeights * fromHeights, 1e-12);
  EXPECT_EQ(r.at("unit"), "-");
}

}  // namespace

TEST(RestitutionDrop, HertzE03) { drop(Law::Hertz, 0.3, 0.05); }
TEST(RestitutionDrop, HertzE06) { drop(Law::Hertz, 0.6, 0.02); }
TEST(RestitutionDrop, HertzE09) { drop(Law::Hertz, 0.9, 0.01); }
TEST(RestitutionDrop, LinearE03) { drop(Law::Linear, 0.3, 0.05); }
TEST(RestitutionDrop, LinearE06) { drop(Law::Linear, 0.6, 0.02); }
TEST(RestitutionDrop, LinearE09) { drop(Law::Linear, 0.9, 0.01); }

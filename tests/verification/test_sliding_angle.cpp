// `measure: sliding_angle` (the inclined-plane test of Kruszelnicka et al.,
// seed 000 Sec. 2.2, eq. 1: mu_s = tan(alpha) at the onset of sliding).
//
// A flat 2 x 2 clump of 4 mm spheres (one rigid grain, which slides rather
// than rolls) lies on a plane that turns about the y axis through the
// clump's centre line of contact, so the plate under the grain hardly moves
// while it tilts (no jolt when the tilt rate changes, no centripetal pull).
// The plate turns fast (0.5 rad/s) to 2.3 deg below atan(mu_s), then slowly
// (omega = 0.05 rad/s) through the onset. Static and dynamic friction are
// equal, so once tan(alpha) passes mu_s the grain accelerates down the plate
// as s'' = g (sin alpha - mu cos alpha) ~ g omega tau / cos(alpha_0) (tau
// since the onset), s = g omega tau^3 / (6 cos alpha_0): the measurement sees
// its displacement threshold s* after tau* = (6 s* cos alpha_0 / (g omega))^(1/3),
// at alpha_0 + omega tau* (0.13 deg for s* = 10 um). The sliding angle must
// equal atan(mu_s) within 0.5 deg (the brief), and atan(mu_s) + omega tau*
// within 0.03 deg (this model of the lag; measured -0.005 to -0.009 deg).
//
// A loose sphere on the same plate (no rolling resistance) rolls from the
// first tilt. It starts on the axis, at rest: the plate turns under it at
// omega while it rolls down the plate, s'' = 5/7 g sin(alpha) ~ 5/7 g omega t
// (a solid sphere rolling without slip; sin alpha ~ alpha), and down the
// plate (+x) means spinning the same way as the plate (about +y). So its spin
// relative to the plate is |s'/r - omega| = |a t^2 - omega|, a = 5 g omega /
// (14 r): it first falls behind the plate, then overtakes it from
// t* = sqrt(omega / a) on, and the recorded rotation is
//   theta(t) = omega t - a t^3/3                          (t <= t*)
//            = 2 (omega t* - a t*^3/3) + a t^3/3 - omega t  (t > t*).
// The rolling angle is the tilt omega t where theta reaches the rotation
// threshold (0.5 rad): 3.5 deg, far below atan(mu_s); asserted within 1 % of
// that prediction (the turning frame's centripetal pull, omega^2 r, is 1e-3 of
// the slope's pull at the onset: the sphere is within r of the axis).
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
constexpr double kR = 2e-3;          // sphere radius, m
constexpr double kFast = 0.5;        // rad/s, up to kBelow under atan(mu)
constexpr double kSlow = 0.05;       // rad/s, through the onset
constexpr double kBelow = 0.04;      // rad (2.3 deg)
constexpr double kStart = 0.05;      // s of rest before the tilt (the grains settle)
constexpr double kThreshold = 1e-5;  // m, the clump's displacement threshold

double deg(double rad) { return rad * 180 / kPi; }

std::string scenario(double mu, double fastStop, double end) {
  return fmt::format(R"(
simulation: {{name: slide, gravity: [0, 0, -9.81], timestep: {{auto: 0.25}},
             domain: {{min: [-0.1, -0.03, -0.1], max: [0.1, 0.05, 0.05]}}}}
materials:
  maize: {{density: 1250, youngs_modulus: 2.0e7, poisson_ratio: 0.3}}
  steel: {{density: 7800, youngs_modulus: 2.0e11, poisson_ratio: 0.3}}
interactions:
  - {{between: [maize, maize], restitution: 0.5, static_friction: 0.5}}
  - {{between: [maize, steel], restitution: 0.5, static_friction: {mu}}}
contact_model: {{normal: hertz_mindlin, rolling: none}}
particles:
  glued: {{material: maize, shape: multisphere,
          spheres: [[-0.002, -0.002, 0, 0.002], [0.002, -0.002, 0, 0.002], [-0.002, 0.002, 0, 0.002], [0.002, 0.002, 0, 0.002]]}}
  bead: {{material: maize, shape: sphere, diameter: 4.0e-3}}
walls:
  plate: {{type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: steel,
          motion: [{{type: rotate, axis: [0, 1, 0], point: [0, 0, 0], angular_velocity: {fast}, start: {t0}, stop: {t1:.17g}}},
                   {{type: rotate, axis: [0, 1, 0], point: [0, 0, 0], angular_velocity: {slow}, start: {t1:.17g}}}]}}
insert:
  - {{particles: glued, orientation: [1, 0, 0, 0], at: [[0, 0, 0.002]]}}
  - {{particles: bead, at: [[0, 0.02, 0.002]]}}
stages:
  - {{name: tilt, duration: {end:.17g}}}
measure:
  - {{type: sliding_angle, name: clump, wall: plate, particles: [0], displacement_threshold: {s}}}
  - {{type: sliding_angle, name: bead, wall: plate, particles: [1]}}
)",
                     fmt::arg("mu", mu), fmt::arg("fast", kFast), fmt::arg("slow", kSlow), fmt::arg("t0", kStart),
                     fmt::arg("t1", fastStop), fmt::arg("end", end), fmt::arg("s", kThreshold));
}

/// The tilt at which the loose sphere's rotation relative to the plate,
/// theta(t) above, reaches `threshold` (bisection; theta grows with t).
double predictedRollingAngle(double threshold) {
  const double a = 5 * kG * kFast / (14 * kR), tStar = std::sqrt(kFast / a);
  auto theta = [&](double t) {
    if (t <= tStar) return kFast * t - a * t * t * t / 3;
    return 2 * (kFast * tStar - a * tStar * tStar * tStar / 3) + a * t * t * t / 3 - kFast * t;
  };
  double lo = 0, hi = 1;
  for (int k = 0; k < 200; ++k) {
    const double t = 0.5 * (lo + hi);
    (theta(t) < threshold ? lo : hi) = t;
  }
  return kFast * 0.5 * (lo + hi);
}

void tiltUntilSliding(double mu) {
  const double onset = std::atan(mu), alpha0 = onset - kBelow;
  const double fastStop = kStart + alpha0 / kFast;
  const double end = fastStop + (kBelow + 0.02) / kSlow;  // 1.1 deg past the onset
  Simulation sim(parseScenario(scenario(mu, fastStop, end), "sliding_angle.yaml"), RunOptions{"", 1, false, false});
  sim.run();
  const nlohmann::json m = nlohmann::json::parse(sim.lastResults()).at("measurements");
  const nlohmann::json& clump = m.at("clump");
  const nlohmann::json& bead = m.at("bead");
  ASSERT_TRUE(clump.at("value").is_number()) << clump.dump();
  const double measured = clump.at("value").get<double>();
  const double lag = kSlow * std::cbrt(6 * kThreshold * std::cos(onset) / (kG * kSlow));
  std::printf("mu_s %.1f: sliding angle %.3f deg, atan(mu_s) %.3f deg, + lag %.3f deg = %.3f deg (%+.3f deg); "
              "friction_coefficient %.4f\n",
              mu, measured, deg(onset), deg(lag), deg(onset + lag), measured - deg(onset + lag),
              clump.at("friction_coefficient").get<double>());
  EXPECT_NEAR(measured, deg(onset), 0.5);
  EXPECT_NEAR(measured, deg(onset + lag), 0.03);
  EXPECT_NEAR(clump.at("friction_coefficient").get<double>(), std::tan(measured * kPi / 180), 1e-12);
  EXPECT_EQ(clump.at("unit"), "deg");
  // The glued grain does not roll.
  EXPECT_TRUE(clump.at("rolling_angle").is_null()) << clump.dump();

  ASSERT_TRUE(bead.at("rolling_angle").is_number()) << bead.dump();
  const double rolling = bead.at("rolling_angle").get<double>();
  const double predicted = deg(predictedRollingAngle(0.5));
  std::printf("        free sphere: rolling angle %.3f deg, predicted %.3f deg (%+.1f %%)\n", rolling, predicted,
              100 * (rolling / predicted - 1));
  EXPECT_NEAR(rolling / predicted, 1.0, 0.01);
  EXPECT_LT(rolling, 0.5 * deg(onset));
}

}  // namespace

TEST(SlidingAngle, FlatClumpSlidesAtAtanMu02) { tiltUntilSliding(0.2); }
TEST(SlidingAngle, FlatClumpSlidesAtAtanMu04) { tiltUntilSliding(0.4); }
TEST(SlidingAngle, FlatClumpSlidesAtAtanMu06) { tiltUntilSliding(0.6); }

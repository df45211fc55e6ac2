// Sliding friction: a sphere resting on a plane, launched horizontally at v0
// with no spin, slides with Coulomb friction mu_d m g opposing the slip:
//   dv/dt = -mu_d g,  d(omega)/dt = mu_d m g r / I = 5/2 mu_d g / r  (I = 2/5 m r^2),
// until the contact point stops slipping, v = omega r, at t = 2/7 v0 / (mu_d g),
// where v = 5/7 v0; from then on it rolls without slip at 5/7 v0 (no rolling
// resistance). The classical rigid-body result (e.g. Routh, Elementary Rigid
// Dynamics, 1905); 5/7 also follows from the angular momentum about the
// contact point, m v r + I omega, which friction and the normal force conserve.
// mu_s = 0.5 > mu_d = 0.3: a deceleration of 0.3 g shows that the dynamic
// coefficient applies while sliding. Tolerance 1%.
//
// The sphere starts at rest vertically, at the Hertz static overlap for m g
// (F = 4/3 E* sqrt(R*) delta^3/2, Johnson 1985, with R* = r for a wall), so
// there is no landing bounce; delta_eq / r = 2e-4, so the lever arm is r to
// well below 1%.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <fmt/format.h>

#include "grist/scenario/scenario.hpp"
#include "grist/sim/simulation.hpp"

using namespace grist;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTol = 0.01;
constexpr double kR = 1e-3, kRho = 2500, kE = 5e7, kNu = 0.3, kG = 9.81;
constexpr double kMuS = 0.5, kMuD = 0.3, kV0 = 0.1;

}  // namespace

TEST(Friction, SlidingSphereDeceleratesAtMuDynamicGAndRollsAtFiveSeventhsV0) {
  const double m = kRho * 4.0 / 3.0 * kPi * kR * kR * kR;
  const double eStar = kE / (2 * (1 - kNu * kNu));  // particle and wall of the same material
  const double deltaEq = std::pow(m * kG / (4.0 / 3.0 * eStar * std::sqrt(kR)), 2.0 / 3.0);
  const double tSlide = 2.0 / 7.0 * kV0 / (kMuD * kG);  // end of slip
  // dt = 2 us: ~200 steps per tangential (Mindlin) oscillation, ~0.05 Rayleigh step.
  const std::string yaml = fmt::format(
      "simulation: {{name: friction, gravity: [0, 0, {g}], timestep: 2.0e-6,\n"
      "             domain: {{min: [-0.01, -0.01, -0.01], max: [0.01, 0.01, 0.01]}}}}\n"
      "materials:\n  m: {{density: {rho}, youngs_modulus: {E}, poisson_ratio: {nu}}}\n"
      "interactions:\n  - {{between: [m, m], restitution: 0.5, static_friction: {mus}, dynamic_friction: {mud},\n"
      "                   rolling_friction: 0}}\n"
      "contact_model: {{normal: hertz_mindlin, tangential: mindlin, rolling: none}}\n"
      "particles:\n  ball: {{material: m, shape: sphere, diameter: {d:.17g}}}\n"
      "walls:\n  floor: {{type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: m}}\n"
      "insert:\n  - {{particles: ball, at: [[0, 0, {z:.17g}]], velocities: [{v0}, 0, 0]}}\n"
      "stages:\n  - {{name: slide, duration: {T:.17g}}}\n",
      fmt::arg("g", -kG), fmt::arg("rho", kRho), fmt::arg("E", kE), fmt::arg("nu", kNu), fmt::arg("mus", kMuS),
      fmt::arg("mud", kMuD), fmt::arg("d", 2 * kR), fmt::arg("z", kR - deltaEq), fmt::arg("v0", kV0),
      fmt::arg("T", 2 * tSlide));
  Simulation sim(parseScenario(yaml, "friction.yaml"), RunOptions{"", 1, false, false});
  sim.setup();

  struct Sample {
    double t, v, w, slip;
  };
  auto read = [&]() {
    const ParticleStore& P = sim.particles();
    const long long i = sim.indexOf(0);
    // Contact-point velocity of a rolling sphere: v_x - omega_y r (spin about +y for motion along +x).
    return Sample{sim.time(), P.velocity[i].x, P.omega[i].y, P.velocity[i].x - P.omega[i].y * kR};
  };
  const double t1 = 0.2 * tSlide, t2 = 0.8 * tSlide;
  Sample prev = read(), s1{}, s2{};
  double tRoll = -1, vRoll = 0, maxVerticalForce = 0, maxLateSlip = 0;
  const long long steps = static_cast<long long>(2 * tSlide / sim.dt());
  for (long long k = 0; k < steps; ++k) {
    sim.step();
    const Sample cur = read();
    const long long i = sim.indexOf(0);
    maxVerticalForce = std::max(maxVerticalForce, std::abs(sim.particles().force[i].z));
    if (prev.t < t1 && cur.t >= t1) s1 = cur;
    if (prev.t < t2 && cur.t >= t2) s2 = cur;
    if (tRoll < 0 && prev.slip > 0 && cur.slip <= 0) {
      const double w = prev.slip / (prev.slip - cur.slip);  // interpolate the end of slip
      tRoll = prev.t + w * (cur.t - prev.t);
      vRoll = prev.v + w * (cur.v - prev.v);
    }
    if (tRoll > 0 && cur.t > 1.2 * tSlide) maxLateSlip = std::max(maxLateSlip, std::abs(cur.slip));
    prev = cur;
  }
  // Precondition: started in equilibrium, the sphere does not bounce (net vertical force ~ 0).
  ASSERT_LT(maxVerticalForce, 0.01 * m * kG);
  ASSERT_GT(s2.t, s1.t);

  const double decel = -(s2.v - s1.v) / (s2.t - s1.t);
  const double spinUp = (s2.w - s1.w) / (s2.t - s1.t);
  EXPECT_LT(std::abs(decel / (kMuD * kG) - 1), kTol) << "deceleration " << decel;
  EXPECT_LT(std::abs(spinUp / (2.5 * kMuD * kG / kR) - 1), kTol) << "angular acceleration " << spinUp;
  ASSERT_GT(tRoll, 0) << "the slip never ended";
  EXPECT_LT(std::abs(tRoll / tSlide - 1), kTol) << "end of slip " << tRoll << " s";
  EXPECT_LT(std::abs(vRoll / (5.0 / 7.0 * kV0) - 1), kTol) << "speed at end of slip " << vRoll;
  // Then it rolls without slip at 5/7 v0 (no rolling resistance, static friction holds).
  EXPECT_LT(std::abs(prev.v / (5.0 / 7.0 * kV0) - 1), kTol) << "final speed " << prev.v;
  EXPECT_LT(maxLateSlip, 0.01 * kV0);
  std::printf("delta_eq %.4e m (%.2e r); deceleration %.6f (mu_d g %.6f, %+.4f%%); spin-up %.4f (theory %.4f, "
              "%+.4f%%)\nend of slip t %.6e (theory %.6e, %+.4f%%) v %.6f (5/7 v0 %.6f, %+.4f%%); final v %.6f "
              "(%+.4f%%), max late slip %.3e m/s; max |F_z| %.3e of m g\n",
              deltaEq, deltaEq / kR, decel, kMuD * kG, 100 * (decel / (kMuD * kG) - 1), spinUp,
              2.5 * kMuD * kG / kR, 100 * (spinUp / (2.5 * kMuD * kG / kR) - 1), tRoll, tSlide,
              100 * (tRoll / tSlide - 1), vRoll, 5.0 / 7.0 * kV0, 100 * (vRoll / (5.0 / 7.0 * kV0) - 1), prev.v,
              100 * (prev.v / (5.0 / 7.0 * kV0) - 1), maxLateSlip, maxVerticalForce / (m * kG));
}

// A moving wall surface drags a sphere resting on it: a conveyor belt
// (surface velocity of a static wall) and a plane translating in its own plane
// are the same surface to the sphere, and both must give the rigid-body result.
//
// A sphere at rest on a belt moving at V (x direction): friction mu_d m g acts
// along +x on the sphere until the contact point moves with the belt,
//   dv/dt = mu_d g,  d(omega_y)/dt = -5/2 mu_d g / r,
//   slip  s = v - omega_y r - V,  ds/dt = 7/2 mu_d g,  s(0) = -V,
// so slip ends at t_s = V / (7/2 mu_d g) with v = 2/7 V, omega_y = -5/7 V / r,
// and then the sphere rolls on at 2/7 V (no rolling resistance). Equivalently,
// the angular momentum about the contact point, m v r + I omega_y, is zero
// throughout (Routh 1905). The belt does work F V t_s = 2/7 m V^2, twice the
// kinetic energy it gives (1/7 m V^2): half is dissipated by sliding. 1%.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include <fmt/format.h>

#include "grist/scenario/scenario.hpp"
#include "grist/sim/simulation.hpp"

using namespace grist;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kR = 5e-3, kRho = 2500, kE = 1e7, kNu = 0.3, kG = 9.81, kMuD = 0.4, kV = 0.1;

struct Outcome {
  double v, w, work, tSlipEnd, vBeforeStart, dt;
};

// `motion` is the floor's motion key; `start` when the belt starts.
Outcome drag(const std::string& motion, double start) {
  const double m = kRho * 4.0 / 3.0 * kPi * kR * kR * kR;
  const double eStar = kE / (2 * (1 - kNu * kNu));
  const double deltaEq = std::pow(m * kG / (4.0 / 3.0 * eStar * std::sqrt(kR)), 2.0 / 3.0);
  const double T = start + 0.05;
  const std::string yaml = fmt::format(
      "simulation: {{name: belt, gravity: [0, 0, -9.81], timestep: {{auto: 0.2}},\n"
      "             domain: {{min: [-0.05, -0.05, -0.02], max: [0.05, 0.05, 0.02]}}}}\n"
      "materials:\n  m: {{density: {rho}, youngs_modulus: {E}, poisson_ratio: {nu}}}\n"
      "interactions:\n  - {{between: [m, m], restitution: 0.5, static_friction: 0.5, dynamic_friction: {mu},\n"
      "                   rolling_friction: 0}}\n"
      "contact_model: {{normal: hertz_mindlin, tangential: mindlin, rolling: none}}\n"
      "particles:\n  ball: {{material: m, shape: sphere, diameter: {d:.17g}}}\n"
      "walls:\n  belt: {{type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: m, motion: {motion}}}\n"
      "insert:\n  - {{particles: ball, at: [[0, 0, {z:.17g}]]}}\n"
      "stages:\n  - {{name: drag, duration: {T}}}\n",
      fmt::arg("rho", kRho), fmt::arg("E", kE), fmt::arg("nu", kNu), fmt::arg("mu", kMuD), fmt::arg("d", 2 * kR),
      fmt::arg("motion", motion), fmt::arg("z", kR - deltaEq), fmt::arg("T", T));
  Simulation sim(parseScenario(yaml, "belt.yaml"), RunOptions{"", 1, false, false});
  sim.setup();
  Outcome o{0, 0, 0, -1, 0, sim.dt()};
  const long long steps = static_cast<long long>(T / sim.dt());
  double prevSlip = -kV;
  for (long long k = 0; k < steps; ++k) {
    sim.step();
    const long long i = sim.indexOf(0);
    const Vec3 v = sim.particles().velocity[i], w = sim.particles().omega[i];
    if (sim.time() < start) o.vBeforeStart = std::max(o.vBeforeStart, std::abs(v.x));
    const double slip = v.x - w.y * kR - kV;
    if (o.tSlipEnd < 0 && sim.time() > start && prevSlip < 0 && slip >= 0)  // interpolated within the step
      o.tSlipEnd = sim.time() - start - sim.dt() * slip / (slip - prevSlip);
    if (sim.time() > start) prevSlip = slip;
    o.v = v.x;
    o.w = w.y;
  }
  o.work = sim.wallState(0).work / (m * kV * kV);
  return o;
}

void expectRollingAtTwoSevenths(const Outcome& o, const char* what) {
  const double tS = kV / (3.5 * kMuD * kG);
  std::printf("%s: v %.6f (2/7 V = %.6f, %+.3e), omega_y r %.6f (-5/7 V = %.6f), slip ends %.4e s (%.4e), "
              "work %.5f m V^2 (2/7 = %.5f), speed before the belt starts %.1e\n",
              what, o.v, 2.0 / 7.0 * kV, o.v / (2.0 / 7.0 * kV) - 1, o.w * kR, -5.0 / 7.0 * kV, o.tSlipEnd, tS,
              o.work, 2.0 / 7.0, o.vBeforeStart);
  EXPECT_LT(std::abs(o.v / (2.0 / 7.0 * kV) - 1), 0.01) << what;
  EXPECT_LT(std::abs(o.w * kR / (-5.0 / 7.0 * kV) - 1), 0.01) << what;
  // The belt switches on at the first step end at or after its start: one step more.
  EXPECT_LT(std::abs(o.tSlipEnd - tS), 0.01 * tS + o.dt) << what;
  EXPECT_LT(std::abs(o.work / (2.0 / 7.0) - 1), 0.01) << what;
}

}  // namespace

TEST(WallDrag, ConveyorBeltRollsTheSphereAtTwoSeventhsOfItsSpeed) {
  expectRollingAtTwoSevenths(drag(fmt::format("{{type: conveyor, velocity: [{}, 0, 0]}}", kV), 0.0), "conveyor");
}

TEST(WallDrag, PlaneTranslatingInItsPlaneActsAsABelt) {
  expectRollingAtTwoSevenths(drag(fmt::format("{{type: translate, velocity: [{}, 0, 0]}}", kV), 0.0),
                             "translating plane");
}

// The belt switched on later: the sphere rests until then.
TEST(WallDrag, ConveyorStartsAtItsStartTime) {
  const double start = 0.02;
  const Outcome o = drag(fmt::format("{{type: conveyor, velocity: [{}, 0, 0], start: {}}}", kV, start), start);
  expectRollingAtTwoSevenths(o, "conveyor from t = 0.02 s");
  EXPECT_LT(o.vBeforeStart, 1e-6);
}

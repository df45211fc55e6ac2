// Rolling resistance between two UNEQUAL spheres, against the rigid-body
// closed form, for both `contact_model.rolling_radius` settings.
//
// Set-up: a small sphere A (r_A = 1 mm) rests on top of a large one B
// (r_B = 2 mm), which rests on a plane; gravity -z, everything on the z axis.
// A spins at w_0, B does not.
// - Spin about x, across the contact normal: relative rolling. The run has
//   no tangential forces (`tangential: none`), so the stack stays on its
//   axis and only the rolling slot acts, with the normal force F_n = m_A g:
// - Spin about z, along the normal: twisting, which the rolling slot does
//   not resist (docs/physics.md, "Rolling slot"): neither spin changes.
// For rolling,
//   T = mu_r F_n R_r  (seed 003 Table 1),
//   R_r = min(r_A, r_B)          (`minimum`, seed 004 eq. 2),
//       = r_A r_B / (r_A + r_B)  (`effective`, the default),
//   I_A w_A' = -T,  I_B w_B' = +T,  I = 2/5 m r^2,
// a constant deceleration until the relative spin stops. The plane's
// interaction has no rolling friction, so B turns freely on it.
// The torque is constant, which velocity Verlet integrates exactly; the
// normal force is the weight to the rounding of the rest overlap set at the
// start (Hertz, docs/physics.md): measured errors ~1e-13; tolerance 1e-9.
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
constexpr double kRA = 1e-3, kRB = 2e-3, kRho = 2500, kG = 9.81;
constexpr double kE = 5e6, kNu = 0.3, kEWall = 2e11, kNuWall = 0.3;
constexpr double kMuR = 0.1, kW0 = 50;

double massOf(double r) { return kRho * 4.0 / 3.0 * kPi * r * r * r; }

// Hertz rest overlap under load W: W = 4/3 E* sqrt(R*) d^3/2.
double restOverlap(double load, double eStar, double rStar) {
  return std::pow(3 * load / (4 * eStar * std::sqrt(rStar)), 2.0 / 3.0);
}

struct Rates {
  double a, b;  // measured |w_A'| and w_B', rad/s2
};

Rates spinDown(const std::string& rollingRadius, bool twist, const std::string& model = "constant_torque") {
  const double mA = massOf(kRA), mB = massOf(kRB);
  const double eSS = kE / (2 * (1 - kNu * kNu));
  const double eSW = 1.0 / ((1 - kNu * kNu) / kE + (1 - kNuWall * kNuWall) / kEWall);
  const double dW = restOverlap((mA + mB) * kG, eSW, kRB);
  const double dS = restOverlap(mA * kG, eSS, kRA * kRB / (kRA + kRB));
  const double zB = kRB - dW, zA = zB + kRB + kRA - dS;
  const std::string yaml = fmt::format(
      "simulation: {{name: twist, gravity: [0, 0, {g:.17g}], timestep: {{auto: 0.2}},\n"
      "             domain: {{min: [-0.01, -0.01, -0.01], max: [0.01, 0.01, 0.02]}}}}\n"
      "materials:\n"
      "  glass: {{density: {rho}, youngs_modulus: {e:.17g}, poisson_ratio: {nu}}}\n"
      "  steel: {{density: 7800, youngs_modulus: {ew:.17g}, poisson_ratio: {nuw}}}\n"
      "interactions:\n"
      "  - {{between: [glass, glass], restitution: 0.5, static_friction: 0.5, rolling_friction: {mur}}}\n"
      "  - {{between: [glass, steel], restitution: 0.5, static_friction: 0.5, rolling_friction: 0}}\n"
      "contact_model: {{normal: hertz_mindlin, rolling: {model}{rr}{tn}}}\n"
      "particles:\n"
      "  small: {{material: glass, shape: sphere, diameter: {dA:.17g}}}\n"
      "  large: {{material: glass, shape: sphere, diameter: {dB:.17g}}}\n"
      "walls:\n  floor: {{type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: steel}}\n"
      "insert:\n"
      "  - {{particles: small, at: [[0, 0, {zA:.17g}]], angular_velocities: [[{wx}, 0, {wz}]]}}\n"
      "  - {{particles: large, at: [[0, 0, {zB:.17g}]]}}\n"
      "stages:\n  - {{name: spin, duration: 1}}\n",
      fmt::arg("g", -kG), fmt::arg("rho", kRho), fmt::arg("e", kE), fmt::arg("nu", kNu), fmt::arg("ew", kEWall),
      fmt::arg("nuw", kNuWall), fmt::arg("mur", kMuR),
      fmt::arg("rr", rollingRadius.empty() ? "" : ", rolling_radius: " + rollingRadius), fmt::arg("dA", 2 * kRA),
      fmt::arg("dB", 2 * kRB), fmt::arg("zA", zA), fmt::arg("zB", zB), fmt::arg("wx", twist ? 0.0 : kW0),
      fmt::arg("wz", twist ? kW0 : 0.0), fmt::arg("tn", twist ? "" : ", tangential: none"), fmt::arg("model", model));
  Simulation sim(parseScenario(yaml, "twist.yaml"), RunOptions{"", 1, false, false});
  sim.setup();
  // Stop time of the relative spin for the smaller (minimum) lever arm; sample
  // at 10% and 40% of it, before either lever arm can have stopped it.
  const double iA = 0.4 * mA * kRA * kRA, iB = 0.4 * mB * kRB * kRB;
  const double tStop = kW0 / (kMuR * mA * kG * kRA * (1 / iA + 1 / iB));
  auto omegaZ = [&](int id) {
    const Vec3& w = sim.particles().omega[sim.indexOf(id)];
    return twist ? w.z : w.x;
  };
  while (sim.time() < 0.1 * tStop) sim.step();
  const double t1 = sim.time(), a1 = omegaZ(0), b1 = omegaZ(1);
  while (sim.time() < 0.4 * tStop) sim.step();
  const double t2 = sim.time(), a2 = omegaZ(0), b2 = omegaZ(1);
  // The stack stayed on its axis.
  EXPECT_EQ(sim.particles().position[sim.indexOf(0)].x, 0.0);
  EXPECT_EQ(sim.particles().position[sim.indexOf(0)].y, 0.0);
  return {(a1 - a2) / (t2 - t1), (b2 - b1) / (t2 - t1)};
}

void check(const std::string& setting, double leverArm) {
  const double mA = massOf(kRA), mB = massOf(kRB);
  const double torque = kMuR * mA * kG * leverArm;
  const double expA = torque / (0.4 * mA * kRA * kRA), expB = torque / (0.4 * mB * kRB * kRB);
  const Rates roll = spinDown(setting, false);
  std::printf("rolling_radius %-9s, rolling: w_A' %.6e (theory %.6e, %+.2e), w_B' %.6e (theory %.6e, %+.2e)\n",
              setting.empty() ? "(default)" : setting.c_str(), roll.a, expA, roll.a / expA - 1, roll.b, expB,
              roll.b / expB - 1);
  EXPECT_NEAR(roll.a / expA, 1.0, 1e-9) << setting;
  EXPECT_NEAR(roll.b / expB, 1.0, 1e-9) << setting;
  const Rates r = spinDown(setting, true);
  std::printf("rolling_radius %-9s, twisting: w_A' %.6e (theory %.6e, %+.2e), w_B' %.6e (theory %.6e, %+.2e)\n",
              setting.empty() ? "(default)" : setting.c_str(), r.a, expA, r.a / expA - 1, r.b, expB,
              r.b / expB - 1);
  // Rolling resistance acts on rolling only: the spin about the contact
  // normal (twisting) is not resisted by the rolling slot (as LIGGGHTS' CDT
  // by default), so neither spin changes; `torque` is what a rolling limit
  // resisting it would give.
  EXPECT_LT(std::abs(r.a), 1e-9 * expA) << setting;
  EXPECT_LT(std::abs(r.b), 1e-9 * expB) << setting;
}

}  // namespace

TEST(SphereSphereRolling, MinimumRadiusIsTheSmallerSphere) { check("minimum", std::min(kRA, kRB)); }
TEST(SphereSphereRolling, EffectiveRadiusIsRStar) { check("effective", kRA * kRB / (kRA + kRB)); }
TEST(SphereSphereRolling, DefaultIsEffective) { check("", kRA * kRB / (kRA + kRB)); }

// EPSD (Ai et al. 2011, model C): its spring, carried from step to step in the
// pair list (NeighborList::historyExtra), reaches the cap mu_r F_n R_r within
// the first microseconds of the spin (k_r w_0 t); at the cap there is no
// dashpot, so the spin-down is the constant-torque one above.
TEST(SphereSphereRolling, EpsdSpringAtItsLimitIsTheConstantTorque) {
  const double mA = massOf(kRA), mB = massOf(kRB);
  const double torque = kMuR * mA * kG * kRA * kRB / (kRA + kRB);
  const double expA = torque / (0.4 * mA * kRA * kRA), expB = torque / (0.4 * mB * kRB * kRB);
  const Rates roll = spinDown("", false, "epsd");
  std::printf("epsd: w_A' %.6e (theory %.6e, %+.2e), w_B' %.6e (theory %.6e, %+.2e)\n", roll.a, expA,
              roll.a / expA - 1, roll.b, expB, roll.b / expB - 1);
  EXPECT_NEAR(roll.a / expA, 1.0, 1e-9);
  EXPECT_NEAR(roll.b / expB, 1.0, 1e-9);
}

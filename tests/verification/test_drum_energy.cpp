// A sphere carried by a rotating drum, without slip (issue 4, verification 4).
//
// No gravity; the sphere (radius r) rides on the inside of a cylinder of
// radius R_d turning about its axis z, pressed to it by the centripetal
// reaction m Phi'^2 rho (rho = R_d - r, Phi' the angular velocity of the
// sphere's centre). It starts co-rotating with the drum at omega_0 (the
// drum's motion is a constant rotate plus a ramped one, omega(t) = omega_0 +
// (omega_1 - omega_0) min(t / t_ramp, 1)), with the Hertz overlap of that
// reaction and the spin that makes its contact point move with the wall.
// Static friction (mu = 1, five times what the ramp needs; the spring's
// undamped response to the ramp's start and end doubles that) keeps the contact
// from slipping; there is no rolling resistance, restitution 1 (no dashpot).
//
// Rolling without slip inside the drum (planar rigid-body dynamics, e.g.
// Routh 1905): with F the tangential contact force at the rim point (arm r),
//   m rho Phi'' = F,  I omega_s' = r F  ->  omega_s - k Phi' = c,  k = m r rho / I = 5 rho / (2 r),
//   no slip:  rho Phi' + r omega_s = R_d omega(t)
//   ->  Phi'(t) = (R_d omega(t) - c r) / (rho + k r) = (R_d omega(t) - c r) / (7/2 rho).
// So the centre is carried round ("co-rotates" in issue 4 made precise: a
// single sphere without rolling resistance cannot turn rigidly with the drum
// once the drum accelerates, because one contact force cannot give both its
// linear and its angular acceleration), but lags the drum (Phi' -> 9.8 rad/s for
// omega_1 = 20 rad/s): with no rolling resistance the sphere also rolls
// forward on the wall. Asserted within 1% (the overlap, ~6e-4 r, shifts the
// arms by less than 0.1%).
//
// Energy: the drum's normal force is perpendicular to the wall's velocity,
// and nothing dissipates while the contact sticks (no dashpot, no slip,
// no rolling friction), so the work the drum does (WallState::work) equals
// the kinetic energy gained, translational and rotational, plus the Hertz
// elastic energy 8/15 E* sqrt(r) delta^(5/2) (Johnson 1985), within 1%;
// the remainder W - gain is the energy dissipated. The wall power also equals
// -T . omega (T: torque the sphere exerts on the drum about its axis).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <fmt/format.h>

#include "grist/scenario/scenario.hpp"
#include "grist/sim/simulation.hpp"

using namespace grist;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kR = 5e-3, kRd = 0.05, kRho = 2500;
constexpr double kEs = 1e7, kNuS = 0.3, kEw = 2e9, kNuW = 0.25;
constexpr double kW0 = 5, kW1 = 20, kRamp = 1.0, kT = 1.5;  // rad/s, s

struct DrumRun {
  double work, gained, dissipated, maxSlip, maxLag, finalLag, maxFtOverFn, powerMismatch;
  std::size_t contactless;
};

DrumRun spinUp(double mu) {
  const double m = kRho * 4.0 / 3.0 * kPi * kR * kR * kR, I = 0.4 * m * kR * kR;
  const double eStar = 1.0 / ((1 - kNuS * kNuS) / kEs + (1 - kNuW * kNuW) / kEw);
  const double hertzK = 4.0 / 3.0 * eStar * std::sqrt(kR);
  const double rho0 = kRd - kR;
  // Initial overlap: Hertz force = centripetal force m omega_0^2 (rho0 + delta).
  double d0 = 0;
  for (int it = 0; it < 50; ++it) d0 = std::pow(m * kW0 * kW0 * (rho0 + d0) / hertzK, 2.0 / 3.0);
  const double rhoStart = rho0 + d0;
  const double spin0 = kW0 * (kR - d0) / (kR - 0.5 * d0);  // contact point (arm r - delta/2) moves with the wall
  const std::string yaml = fmt::format(
      "simulation: {{name: drum-energy, gravity: [0, 0, 0], timestep: {{auto: 0.2}},\n"
      "             domain: {{min: [-0.06, -0.06, -0.02], max: [0.06, 0.06, 0.02]}}}}\n"
      "materials:\n  ball: {{density: {rho}, youngs_modulus: {Es}, poisson_ratio: {nus}}}\n"
      "  metal: {{density: 7800, youngs_modulus: {Ew}, poisson_ratio: {nuw}}}\n"
      "interactions:\n  - {{between: [ball, metal], restitution: 1, static_friction: {mu}, rolling_friction: 0}}\n"
      "  - {{between: [ball, ball], restitution: 1, static_friction: {mu}, rolling_friction: 0}}\n"
      "contact_model: {{normal: hertz_mindlin, tangential: mindlin, rolling: none}}\n"
      "particles:\n  s: {{material: ball, shape: sphere, diameter: {d:.17g}}}\n"
      "walls:\n  drum: {{type: cylinder, radius: {Rd}, length: 0.02, base: [0, 0, -0.01], axis: [0, 0, 1],\n"
      "         side: inside, material: metal,\n"
      "         motion: [{{type: rotate, axis: [0, 0, 1], point: [0, 0, 0], angular_velocity: {w0}}},\n"
      "                  {{type: rotate, axis: [0, 0, 1], point: [0, 0, 0], angular_velocity: {dw}, ramp: {ramp}}}]}}\n"
      "insert:\n  - {{particles: s, at: [[{x:.17g}, 0, 0]], velocities: [[0, {vy:.17g}, 0]],\n"
      "              angular_velocities: [[0, 0, {ws:.17g}]]}}\n"
      "stages:\n  - {{name: spin, duration: {T}}}\n",
      fmt::arg("rho", kRho), fmt::arg("Es", kEs), fmt::arg("nus", kNuS), fmt::arg("Ew", kEw), fmt::arg("nuw", kNuW),
      fmt::arg("d", 2 * kR), fmt::arg("Rd", kRd), fmt::arg("w0", kW0), fmt::arg("dw", kW1 - kW0),
      fmt::arg("ramp", kRamp), fmt::arg("x", rhoStart), fmt::arg("vy", kW0 * rhoStart), fmt::arg("ws", spin0),
      fmt::arg("T", kT), fmt::arg("mu", mu));
  Simulation sim(parseScenario(yaml, "drum_energy.yaml"), RunOptions{"", 1, false, false});
  sim.setup();

  auto state = [&](Vec3& x, Vec3& v, Vec3& w) {
    const ParticleStore& P = sim.particles();
    const long long i = sim.indexOf(0);
    x = P.position[i];
    v = P.velocity[i];
    w = P.omega[i];
  };
  auto energy = [&] {
    Vec3 x, v, w;
    state(x, v, w);
    const double delta = kR + std::hypot(x.x, x.y) - kRd;
    const double elastic = delta > 0 ? 0.4 * hertzK * std::pow(delta, 2.5) : 0.0;  // 8/15 E* sqrt(r) delta^5/2
    return 0.5 * m * norm2(v) + 0.5 * I * norm2(w) + elastic;
  };
  const double e0 = energy();
  const double k = 2.5 * rho0 / kR, c = spin0 - k * kW0;

  const long long steps = static_cast<long long>(std::ceil(kT / sim.dt()));
  double dissipated = 0, lastLost = 0, slip = 0, maxSlip = 0, maxLag = 0;
  double maxPowerMismatch = 0, maxPower = 0, maxFtOverFn = 0;
  std::size_t contactless = 0;
  for (long long n = 0; n < steps; ++n) {
    sim.step();
    const double t = sim.time();
    const double omega = kW0 + (kW1 - kW0) * std::min(t / kRamp, 1.0);
    Vec3 x, v, w;
    state(x, v, w);
    const double rad = std::hypot(x.x, x.y);
    const Vec3 er{x.x / rad, x.y / rad, 0}, ephi{-er.y, er.x, 0};
    // Slip: sphere material at the rim point against the wall there.
    const double a = kR - 0.5 * (kR + rad - kRd);
    // The contact spring integrates the mid-step velocities (velocity Verlet:
    // forces are evaluated after the first half kick), v - dt/2 F/m.
    const ParticleStore& P = sim.particles();
    const long long i = sim.indexOf(0);
    const Vec3 vh = v - P.force[i] * (0.5 * sim.dt() / m), wh = w - P.torque[i] * (0.5 * sim.dt() / I);
    const Vec3 vSphere = vh + cross(wh, er * a), vWall = ephi * (omega * kRd);
    slip += dot(vSphere - vWall, ephi) * sim.dt();
    // Power lost at the contact: the force on the sphere against the slip of
    // its rim point (full-step velocities), trapezoidal in time like the work.
    const double lost = dot(sim.wallState(0).force, v + cross(w, er * a) - vWall);
    dissipated += 0.5 * (lost + lastLost) * sim.dt();
    lastLost = lost;
    maxSlip = std::max(maxSlip, std::abs(slip));
    const double phiDot = (x.x * v.y - x.y * v.x) / (rad * rad);
    const double expected = (kRd * omega - c * kR) / (rho0 + k * kR);
    maxLag = std::max(maxLag, std::abs(phiDot / expected - 1));
    const WallState& ws = sim.wallState(0);
    maxPower = std::max(maxPower, std::abs(ws.power));
    maxPowerMismatch = std::max(maxPowerMismatch, std::abs(ws.power + ws.torque.z * omega));
    const Vec3 f = ws.force;  // on the drum; radial part is the normal force
    const double fn = std::abs(dot(f, er)), ft = std::abs(dot(f, ephi));
    if (fn > 0) maxFtOverFn = std::max(maxFtOverFn, ft / fn);
    if (sim.wallContacts() != 1) ++contactless;
  }
  const double gained = energy() - e0;
  const double work = sim.wallState(0).work;
  Vec3 x, v, w;
  state(x, v, w);
  const double rad = std::hypot(x.x, x.y);
  const double phiDot = (x.x * v.y - x.y * v.x) / (rad * rad);
  std::printf("mu %.2f, %lld steps; work %.6e J, energy gained %.6e J (kinetic %.6e -> %.6e), dissipated %.6e J,\n"
              "(W - gain - dissipated) / W %+.3e; centre angular velocity %.5f rad/s (rolling without slip %.5f, "
              "drum %.1f),\nmax |Phi'/theory - 1| %.2e, max accumulated slip %.2e m (rim travel %.3f m), max F_t/F_n "
              "%.3f, |P + T.omega| <= %.1e P_max\n",
              mu, steps, work, gained, e0, e0 + gained, dissipated, (work - gained - dissipated) / work, phiDot,
              (kRd * kW1 - c * kR) / (rho0 + k * kR), kW1, maxLag, maxSlip,
              kRd * (kW0 * kT + 0.5 * (kW1 - kW0) * (2 * kT - kRamp)), maxFtOverFn, maxPowerMismatch / maxPower);
  const double finalLag = std::abs(phiDot / ((kRd * kW1 - c * kR) / (rho0 + k * kR)) - 1);
  return {work, gained, dissipated, maxSlip, maxLag, finalLag, maxFtOverFn, maxPowerMismatch / maxPower, contactless};
}

}  // namespace

TEST(DrumEnergy, SphereCarriedWithoutSlipGainsTheDrumsWork) {
  const DrumRun r = spinUp(1.0);
  ASSERT_EQ(r.contactless, 0u) << "the sphere left the wall";
  EXPECT_LT(r.maxFtOverFn, 1.0) << "needs more than static friction can give";
  // Sticking: the rim point and the wall move apart only by the elastic
  // tangential spring, F_t / k_t ~ 1e-6 m (k_t = 8 G* sqrt(r delta) ~ 2e3 N/m);
  // sliding would accumulate along the 1.1 m the rim travels.
  EXPECT_LT(r.maxSlip, 1e-5);
  EXPECT_LT(r.maxLag, 0.01);
  EXPECT_LT(std::abs(r.work / r.gained - 1), 0.01);
  EXPECT_LT(r.powerMismatch, 1e-9);
}

// mu = 0.1 is less than the 0.19 the ramp's start needs: the contact slides
// until the centripetal load has grown, then sticks. The work then also pays
// for the sliding, dissipated at the rate F . (v_wall - v_rim) (computed here
// from the particle's state at mid-step and the contact force):
// W = gain + dissipated within 1% of W, with the dissipation a sizeable part.
// The invariant omega_s - k Phi' = c holds whatever the tangential force, so
// once it sticks again the centre moves at the same Phi' as without slip.
TEST(DrumEnergy, WorkEqualsEnergyGainedPlusDissipatedWhenItSlides) {
  const DrumRun r = spinUp(0.1);
  ASSERT_EQ(r.contactless, 0u) << "the sphere left the wall";
  EXPECT_GT(r.maxSlip, 1e-3) << "it was meant to slide";
  EXPECT_GT(r.dissipated, 0.05 * r.work);
  EXPECT_LT(std::abs(r.work - r.gained - r.dissipated), 0.01 * r.work);
  EXPECT_LT(r.finalLag, 0.01);
  EXPECT_LT(r.powerMismatch, 1e-9);
}

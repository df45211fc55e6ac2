// evaluateContact against forces computed by hand from the published laws:
// Hertz normal force with damping (seed 002 eq. 1, 6), Mindlin tangential
// spring with the Coulomb cap at mu_s then mu_d, linear spring-dashpot,
// Walton-Braun hysteretic loading/unloading, constant-torque and EPSD rolling.
// PairParams are built by hand, so nothing here goes through the engine's own
// parameter derivation.
#include <gtest/gtest.h>

#include <cmath>

#include "grist/contact/contact_kernel.hpp"

using namespace grist;

namespace {

constexpr double kPiRef = 3.14159265358979323846;
constexpr double kRel = 1e-12;  // closed forms evaluated two ways: round-off only

// Two equal glass-like spheres: E = 1e7 Pa, nu = 0.25, R = 1 mm, rho = 2500.
constexpr double kE = 1e7, kNu = 0.25, kR = 1e-3, kRho = 2500;
const double kEStar = 1.0 / (2 * (1 - kNu * kNu) / kE);      // 1/E* = sum (1 - nu^2)/E
const double kG = kE / (2 * (1 + kNu));
const double kGStar = 1.0 / (2 * (2 - kNu) / kG);            // 1/G* = sum (2 - nu)/G
const double kRStar = kR / 2;
const double kMStar = 0.5 * kRho * 4.0 / 3.0 * kPiRef * kR * kR * kR;
constexpr double kBeta = 0.3;
constexpr double kMuS = 0.5, kMuD = 0.3;

PairParams hertzParams() {
  PairParams p;
  p.youngsStar = kEStar;
  p.shearStar = kGStar;
  p.beta = kBeta;
  p.restitution = 0.5;
  p.muStatic = kMuS;
  p.muDynamic = kMuD;
  p.clipAttraction = true;
  // Cached roots the kernel reads instead of recomputing them (contact_model.hpp).
  p.sqrtTwoYoungsStar = std::sqrt(2 * kEStar);
  p.sqrtMindlinRatio = std::sqrt(8 * kGStar / (2 * kEStar));
  return p;
}

ContactGeometry geometry(double overlap, double rate, const Vec3& vt = {}, const Vec3& w = {}) {
  ContactGeometry g{};
  g.normal = {0, 0, 1};
  g.overlap = overlap;
  g.overlapRate = rate;
  g.tangentialVelocity = vt;
  g.relativeOmega = w;
  g.radius = kRStar;
  g.rollingRadius = kRStar;
  g.mass = kMStar;
  g.rollingInertia = 1e-10;
  g.spinInertia = 1e-10;
  g.dt = 1e-4;
  g.invDt = 1 / g.dt;
  return g;
}

// seed 002 eq. (1), (6): F_n = 4/3 E* sqrt(R*) d^1.5 + 2 sqrt(5/6) beta sqrt(S_n m*) d',
// S_n = 2 E* sqrt(R* d).
double hertzNormal(double d, double rate) {
  const double sn = 2 * kEStar * std::sqrt(kRStar * d);
  return 4.0 / 3.0 * kEStar * std::sqrt(kRStar) * std::pow(d, 1.5) +
         2 * std::sqrt(5.0 / 6.0) * kBeta * std::sqrt(sn * kMStar) * rate;
}

void expectVecNear(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

ContactResult hm(const ContactGeometry& g, const PairParams& p, ContactHistory& h) {
  return evaluateContact<NormalModel::HertzMindlin, TangentialModel::Mindlin, RollingModel::None>(g, p, h);
}

}  // namespace

TEST(ContactKernel, HertzNormalElasticAndDamping) {
  const PairParams p = hertzParams();
  for (double d : {1e-7, 1e-6, 1e-5}) {
    for (double rate : {0.0, 0.05, -0.01}) {
      ContactHistory h;
      const ContactResult r = hm(geometry(d, rate), p, h);
      const double expected = std::max(0.0, hertzNormal(d, rate));
      EXPECT_NEAR(r.normalForce, expected, kRel * std::abs(hertzNormal(d, 0))) << d << " " << rate;
    }
  }
  // Fast separation: the damping term exceeds the elastic one; the clipped
  // law gives 0, the Tsuji convention (clipAttraction false) lets it pull.
  const double d = 1e-6, rate = -2.0;
  ASSERT_LT(hertzNormal(d, rate), 0);
  ContactHistory h;
  EXPECT_EQ(hm(geometry(d, rate), p, h).normalForce, 0.0);
  PairParams pull = hertzParams();
  pull.clipAttraction = false;
  EXPECT_NEAR(hm(geometry(d, rate), pull, h).normalForce, hertzNormal(d, rate), kRel * std::abs(hertzNormal(d, rate)));
}

TEST(ContactKernel, MindlinSpringStaticThenDynamicCap) {
  const PairParams p = hertzParams();
  const double d = 1e-5;
  const double fn = hertzNormal(d, 0);
  // seed 002 eq. (8), (2): S_t = 8 G* sqrt(R* d), gamma_t = 2 sqrt(5/6) beta sqrt(S_t m*).
  const double st = 8 * kGStar * std::sqrt(kRStar * d);
  const double gt = 2 * std::sqrt(5.0 / 6.0) * kBeta * std::sqrt(st * kMStar);
  const double v = 1e-3;  // m/s along x
  ContactGeometry g = geometry(d, 0, {v, 0, 0});
  const double inc = v * g.dt;
  // First step at which the sticking force S_t k v dt + gamma_t v would pass mu_s F_n.
  const int kSlip = static_cast<int>(std::floor((kMuS * fn - gt * v) / (st * inc))) + 1;
  ASSERT_GT(kSlip, 5);
  ContactHistory h;
  for (int k = 1; k < kSlip; ++k) {
    const ContactResult r = hm(g, p, h);
    // Sticking: the spring holds k increments v dt, F_t = -S_t xi - gamma_t v.
    EXPECT_NEAR(r.tangentialForce.x, -st * k * inc - gt * v, kRel * kMuS * fn) << "step " << k;
    EXPECT_EQ(r.tangentialForce.y, 0.0);
    EXPECT_NEAR(h.shear.x, k * inc, kRel * k * inc);
    EXPECT_EQ(h.sliding, 0.0);
  }
  // Slip: the force drops to the dynamic cap mu_d F_n; the spring holds that force.
  ContactResult r = hm(g, p, h);
  EXPECT_NEAR(r.tangentialForce.x, -kMuD * fn, kRel * fn);
  EXPECT_NEAR(h.shear.x, kMuD * fn / st, kRel * kMuD * fn / st);
  EXPECT_EQ(h.sliding, 1.0);
  // Still driven: stays on the dynamic cap (not mu_s) while sliding.
  r = hm(g, p, h);
  EXPECT_NEAR(r.tangentialForce.x, -kMuD * fn, kRel * fn);
  EXPECT_EQ(h.sliding, 1.0);
  // Reversal: the spring unloads below the cap and sticks again.
  g.tangentialVelocity = {-v, 0, 0};
  r = hm(g, p, h);
  EXPECT_NEAR(r.tangentialForce.x, -(st * (kMuD * fn / st - inc)) + gt * v, kRel * fn);
  EXPECT_LT(std::abs(r.tangentialForce.x), kMuD * fn);
  EXPECT_EQ(h.sliding, 0.0);
}

TEST(ContactKernel, StickingAllowsUpToStaticSlidingOnlyDynamic) {
  // A spring force between mu_d F_n and mu_s F_n at rest: kept while sticking,
  // cut to mu_d F_n when the history says the contact is sliding.
  const PairParams p = hertzParams();
  const double d = 1e-5, fn = hertzNormal(d, 0), st = 8 * kGStar * std::sqrt(kRStar * d);
  const double between = 0.5 * (kMuS + kMuD) * fn;
  ContactHistory stick;
  stick.shear = {0, between / st, 0};
  ContactResult r = hm(geometry(d, 0), p, stick);
  EXPECT_NEAR(r.tangentialForce.y, -between, kRel * fn);
  EXPECT_EQ(stick.sliding, 0.0);
  ContactHistory slide = stick;
  slide.sliding = 1;
  r = hm(geometry(d, 0), p, slide);
  EXPECT_NEAR(r.tangentialForce.y, -kMuD * fn, kRel * fn);
  EXPECT_NEAR(slide.shear.y, kMuD * fn / st, kRel * fn / st);
  EXPECT_EQ(slide.sliding, 1.0);
  // A history with a normal component is turned into the tangent plane, length kept.
  ContactHistory tilted;
  tilted.shear = {3e-8, 0, 4e-8};
  r = hm(geometry(d, 0), p, tilted);
  expectVecNear(tilted.shear, {5e-8, 0, 0}, 1e-20);
  EXPECT_NEAR(r.tangentialForce.x, -st * 5e-8, kRel * fn);
}

TEST(ContactKernel, LinearSpringDashpot) {
  PairParams p;
  p.zeta = 0.2;
  p.restitution = 0.6;
  p.normalStiffness = 2e3;  // N/m
  p.tangentialRatio = 2.0 / 7.0;
  p.muStatic = p.muDynamic = 10;  // no slip here
  const double d = 2e-5, rate = 0.03;
  const ContactGeometry g = geometry(d, rate, {0, 2e-3, 0});
  ContactHistory h;
  const ContactResult r =
      evaluateContact<NormalModel::LinearSpringDashpot, TangentialModel::Linear, RollingModel::None>(g, p, h);
  // seed 001 eq. (11): F = k d + 2 zeta sqrt(k m*) d'.
  const double k = 2e3, fn = k * d + 2 * 0.2 * std::sqrt(k * kMStar) * rate;
  EXPECT_NEAR(r.normalForce, fn, kRel * fn);
  // Linear tangential: k_t = (2/7) k, gamma_t = 2 zeta sqrt(k_t m*).
  const double kt = 2.0 / 7.0 * k, gt = 2 * 0.2 * std::sqrt(kt * kMStar);
  EXPECT_NEAR(r.tangentialForce.y, -kt * 2e-3 * g.dt - gt * 2e-3, kRel * fn);
  // Stiffness from a collision time instead: k = m* (pi^2 + ln^2 e) / t_c^2.
  p.normalStiffness = 0;
  p.collisionTime = 1e-4;
  ContactHistory h2;
  const ContactResult r2 =
      evaluateContact<NormalModel::LinearSpringDashpot, TangentialModel::None, RollingModel::None>(
          geometry(d, 0), p, h2);
  const double kc = kMStar * (kPiRef * kPiRef + std::log(0.6) * std::log(0.6)) / (1e-4 * 1e-4);
  EXPECT_NEAR(r2.normalForce, kc * d, kRel * kc * d);
}

TEST(ContactKernel, WaltonBraunLoadUnloadReload) {
  // Load along k1, unload along k2 = k1/e^2 from the largest overlap d_max;
  // the unloading line reaches zero force at d0 = d_max (1 - k1/k2).
  PairParams p;
  p.normalStiffness = 1e3;
  p.restitution = 0.5;
  p.hystereticRatio = 1 / (0.5 * 0.5);
  const double k1 = 1e3, k2 = 4e3;
  ContactHistory h;
  auto fn = [&](double d) {
    return evaluateContact<NormalModel::HystereticLinear, TangentialModel::None, RollingModel::None>(
               geometry(d, 0), p, h)
        .normalForce;
  };
  EXPECT_NEAR(fn(0.5e-5), k1 * 0.5e-5, kRel);   // loading
  EXPECT_NEAR(fn(1.0e-5), k1 * 1.0e-5, kRel);
  EXPECT_EQ(h.maxOverlap, 1.0e-5);
  const double d0 = 1.0e-5 * (1 - k1 / k2);  // 0.75e-5
  EXPECT_NEAR(fn(0.8e-5), k2 * (0.8e-5 - d0), kRel * k1 * 1e-5);  // unloading
  EXPECT_EQ(fn(0.7e-5), 0.0);                                     // below d0: separated, no pull
  EXPECT_NEAR(fn(0.9e-5), k2 * (0.9e-5 - d0), kRel * k1 * 1e-5);  // reloading along k2 (below k1 d)
  EXPECT_EQ(h.maxOverlap, 1.0e-5);
  EXPECT_NEAR(fn(1.2e-5), k1 * 1.2e-5, kRel * k1 * 1e-5);        // past d_max: back on k1
  EXPECT_EQ(h.maxOverlap, 1.2e-5);
  // Energy: loaded to d_max along k1 (k1 d_max^2/2), returned along k2
  // (k2 (d_max - d0)^2 / 2): ratio k1/k2 = e^2, the restitution squared.
  const double dm = 1.2e-5, d0b = dm * (1 - k1 / k2);
  EXPECT_NEAR(k2 * (dm - d0b) * (dm - d0b) / (k1 * dm * dm), 0.25, 1e-12);
}

TEST(ContactKernel, ConstantTorqueRolling) {
  PairParams p = hertzParams();
  p.muRolling = 0.05;
  const double d = 1e-5, fn = hertzNormal(d, 0);
  const double tMax = 0.05 * fn * kRStar;  // seed 003 Table 1: mu_r F_n R
  auto torque = [&](const Vec3& w, double spinInertia) {
    ContactGeometry g = geometry(d, 0, {}, w);
    g.spinInertia = spinInertia;
    ContactHistory h;
    return evaluateContact<NormalModel::HertzMindlin, TangentialModel::Mindlin, RollingModel::ConstantTorque>(g, p, h)
        .rollingTorque;
  };
  // Fast rotation: full magnitude, opposite to w_rel.
  const Vec3 w{3, -4, 0};  // |w| = 5 rad/s
  expectVecNear(torque(w, 1e-6), w * (-tMax / 5), kRel * tMax);
  // Slow rotation or light bodies: limited to stopping the rotation in one
  // step, spinInertia |w| / dt, never reversing it.
  const double iSpin = 1e-14, dt = 1e-4;
  ASSERT_LT(iSpin * 5 / dt, tMax);
  expectVecNear(torque(w, iSpin), w * (-(iSpin * 5 / dt) / 5), kRel * tMax);
  expectVecNear(torque({}, 1e-6), {}, 0.0);
}

TEST(ContactKernel, EpsdRollingSpringAndCap) {
  // Ai et al. (2011) model C: k_r = 2.25 k_n mu_r^2 R*^2; spring increment
  // -k_r w_r dt; capped at mu_r R F_n; damping -eta_r 2 sqrt(I_r k_r) w_r
  // below the cap only. Linear normal law (zeta = 0): k_n = k, F_n = k d.
  PairParams p;
  p.normalStiffness = 1e3;
  p.muRolling = 0.1;
  p.rollingDamping = 0.3;
  const double k = 1e3, d = 1e-4, fn = k * d;
  const double kr = 2.25 * k * 0.1 * 0.1 * kRStar * kRStar;
  const double cap = 0.1 * kRStar * fn;
  const double iR = 1e-10;
  const Vec3 w{0, 100, 7};  // rad/s; the z part is spin about the normal and is ignored
  const Vec3 wr{0, 100, 0};
  ContactGeometry g = geometry(d, 0, {}, w);
  g.rollingInertia = iR;
  g.dt = 1e-3;
  g.invDt = 1 / g.dt;
  const double step = kr * 100 * g.dt;
  const int kCap = static_cast<int>(std::ceil(cap / step));  // first step the spring exceeds the cap
  ASSERT_GT(kCap, 3);
  ContactHistory h;
  auto eval = [&] {
    return evaluateContact<NormalModel::LinearSpringDashpot, TangentialModel::None, RollingModel::Epsd>(g, p, h);
  };
  const double damp = 0.3 * 2 * std::sqrt(iR * kr);
  for (int n = 1; n < kCap; ++n) {
    const ContactResult r = eval();
    expectVecNear(h.roll, wr * (-kr * g.dt * n), kRel * cap);
    expectVecNear(r.rollingTorque, wr * (-kr * g.dt * n) - wr * damp, kRel * cap);
  }
  // At the cap: the spring holds mu_r R F_n against w_r, no damping.
  for (int n = 0; n < 3; ++n) {
    const ContactResult r = eval();
    expectVecNear(h.roll, {0, -cap, 0}, kRel * cap);
    expectVecNear(r.rollingTorque, {0, -cap, 0}, kRel * cap);
  }
  // Pure spin about the normal: no rolling torque from a fresh contact.
  ContactHistory fresh;
  g.relativeOmega = {0, 0, 50};
  const ContactResult r =
      evaluateContact<NormalModel::LinearSpringDashpot, TangentialModel::None, RollingModel::Epsd>(g, p, fresh);
  expectVecNear(r.rollingTorque, {}, 0.0);
}

TEST(ContactKernel, EpsdWithHertzUsesTangentNormalStiffness) {
  // With Hertz, k_n in k_r is the contact's tangent stiffness S_n = 2 E* sqrt(R* d).
  PairParams p = hertzParams();
  p.muRolling = 0.1;
  p.rollingDamping = 0;
  const double d = 1e-5;
  ContactGeometry g = geometry(d, 0, {}, {1, 0, 0});
  ContactHistory h;
  evaluateContact<NormalModel::HertzMindlin, TangentialModel::None, RollingModel::Epsd>(g, p, h);
  const double kr = 2.25 * 2 * kEStar * std::sqrt(kRStar * d) * 0.1 * 0.1 * kRStar * kRStar;
  ASSERT_LT(kr * g.dt, 0.1 * kRStar * hertzNormal(d, 0));  // below the cap
  EXPECT_NEAR(h.roll.x, -kr * 1 * g.dt, kRel * kr * g.dt);
}

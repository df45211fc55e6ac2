// Elastic Hertz impact (restitution 1: no damping, no friction, no gravity):
// contact duration, maximum overlap and peak force of a head-on collision of
// two equal spheres and of a sphere on a plane wall against Hertz theory.
//
// References (Johnson 1985, Contact Mechanics, sect. 11.4; Antypov & Elliott
// 2011, EPL 94 50004, eq. 5), with 1/E* = (1-nu1^2)/E1 + (1-nu2^2)/E2,
// 1/R* = 1/R1 + 1/R2, 1/m* = 1/m1 + 1/m2 (a plane wall: R* = r, m* = m):
//   F = 4/3 E* sqrt(R*) delta^3/2
//   delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5)
//   t_c = 2.9432 delta_max / v   (2.9432 = (4/5) B(2/5, 1/2), from energy conservation)
//   F_max = 4/3 E* sqrt(R*) delta_max^3/2
// Tolerance 1%: the time step is t_c / 1000, so velocity-Verlet errors are
// ~(pi/1000)^2; the overlap zero crossings are interpolated linearly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "binary_impact.hpp"

using namespace grist;
using namespace grist::verification;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTol = 0.01;

struct Hertz {
  double deltaMax, tc, fMax;
};

Hertz hertzReference(const ImpactSetup& s) {
  const double eStar = 1.0 / (2 * (1 - s.poisson * s.poisson) / s.youngs);  // equal materials
  const double m = s.density * 4.0 / 3.0 * kPi * s.radius * s.radius * s.radius;
  const double mStar = s.wall ? m : 0.5 * m;
  const double rStar = s.wall ? s.radius : 0.5 * s.radius;
  Hertz h;
  h.deltaMax = std::pow(15 * mStar * s.speed * s.speed / (16 * eStar * std::sqrt(rStar)), 0.4);
  h.tc = 2.9432 * h.deltaMax / s.speed;
  h.fMax = 4.0 / 3.0 * eStar * std::sqrt(rStar) * std::pow(h.deltaMax, 1.5);
  return h;
}

double rel(double measured, double reference) { return std::abs(measured - reference) / std::abs(reference); }

// E = 1e8 Pa, r = 1 mm, v = 0.5 m/s: delta_max / R* is a few per cent.
ImpactTrace elasticImpact(bool wall, Hertz& ref) {
  ImpactSetup s;
  s.wall = wall;
  s.speed = 0.5;
  ref = hertzReference(s);
  s.dt = ref.tc / 1000;  // resolves the contact in ~1000 steps
  return runImpact(s, 5000);
}

void checkHertz(const ImpactTrace& tr, const Hertz& ref, const char* what) {
  ASSERT_TRUE(tr.separated) << what;
  EXPECT_LT(rel(tr.contactTime, ref.tc), kTol) << what << ": t_c " << tr.contactTime << " vs " << ref.tc;
  EXPECT_LT(rel(tr.maxOverlap, ref.deltaMax), kTol) << what << ": delta_max " << tr.maxOverlap << " vs "
                                                    << ref.deltaMax;
  EXPECT_LT(rel(tr.maxForce, ref.fMax), kTol) << what << ": F_max " << tr.maxForce << " vs " << ref.fMax;
  // No damping: the force is K delta^3/2 > 0 throughout, and energy is kept (e = 1).
  EXPECT_GE(tr.minForce, 0.0) << what;
  EXPECT_LT(std::abs(tr.rebound - 1.0), kTol) << what << ": rebound " << tr.rebound;
  std::printf("%s: t_c %.6e (Hertz %.6e, %+.4f%%), delta_max %.6e (Hertz %.6e, %+.4f%%), F_max %.6e (Hertz "
              "%.6e, %+.4f%%), rebound %.6f, %lld contact steps\n",
              what, tr.contactTime, ref.tc, 100 * (tr.contactTime / ref.tc - 1), tr.maxOverlap, ref.deltaMax,
              100 * (tr.maxOverlap / ref.deltaMax - 1), tr.maxForce, ref.fMax, 100 * (tr.maxForce / ref.fMax - 1),
              tr.rebound, tr.contactSteps);
}

}  // namespace

TEST(NormalImpact, TwoEqualSpheresHeadOnMatchHertz) {
  Hertz ref;
  const ImpactTrace tr = elasticImpact(false, ref);
  checkHertz(tr, ref, "sphere-sphere");
}

TEST(NormalImpact, SphereOnPlaneWallMatchesHertz) {
  Hertz ref;
  const ImpactTrace tr = elasticImpact(true, ref);
  checkHertz(tr, ref, "sphere-wall");
  // The wall feels the reaction of the particle's contact force (gravity is
  // off, so that is all of it), pointing into the wall (-z), never pulling it.
  EXPECT_LE(tr.maxWallForceZ, 0.0);
  EXPECT_LT(tr.wallForceMismatch, 1e-9 * ref.fMax);
}

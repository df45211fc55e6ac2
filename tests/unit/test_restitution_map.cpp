// Tests of the clipped-contact restitution maps (src/grist/contact/restitution_map.*).
// The reference integrator here is deliberately independent of the library's
// Dormand-Prince solver: a small-step velocity Verlet that runs the clipped
// force to the moment x returns to 0 (no force-zero detection at all).
#include "grist/contact/restitution_map.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace {

using grist::restitution_detail::ContactLaw;

constexpr double kPiTest = 3.14159265358979323846;

enum class Law { Hertz, Linear };

// Scaled force (see the header comment): Hertz x^{3/2} + sqrt(5) beta x^{1/4} v,
// linear x + 2 zeta v. The linear law is continued smoothly to x < 0 so the
// Verlet step that crosses x = 0 keeps its 2nd order (the clipped force is 0
// there anyway); Hertz is zero out of contact.
double scaledForce(Law law, double d, double x, double v, bool clipped) {
  double f = 0.0;
  if (law == Law::Linear) {
    f = x + 2.0 * d * v;
  } else if (x > 0.0) {
    f = x * std::sqrt(x) + std::sqrt(5.0) * d * std::sqrt(std::sqrt(x)) * v;
  }
  return clipped ? std::max(0.0, f) : f;
}

// Velocity Verlet with an Euler-predicted velocity in the new force (2nd order
// for velocity-dependent forces). Starts at x = 0, v = 1 and runs until x
// crosses 0 again; the crossing velocity is linearly interpolated.
double verletRestitution(Law law, double d, bool clipped, double h) {
  double x = 0.0, v = 1.0;
  double a = -scaledForce(law, d, x, v, clipped);
  for (long n = 0; n < 200'000'000; ++n) {
    const double vHalf = v + 0.5 * h * a;
    const double xNew = x + h * vHalf;
    const double vPred = v + h * a;
    const double aNew = -scaledForce(law, d, xNew, vPred, clipped);
    const double vNew = vHalf + 0.5 * h * aNew;
    if (n > 0 && xNew <= 0.0) {
      const double s = x / (x - xNew);  // fraction of the step at which x = 0
      return -(v + s * (vNew - v));
    }
    x = xNew;
    v = vNew;
    a = aNew;
  }
  ADD_FAILURE() << "Verlet reference did not finish";
  return -1.0;
}

// No timing assertions in tests: the table's cost is measured in bench/.
TEST(RestitutionMap, TablesCoverTheSameNodes) {
  const auto hertz = grist::restitution_detail::buildTable(ContactLaw::Hertz);
  const auto linear = grist::restitution_detail::buildTable(ContactLaw::Linear);
  EXPECT_EQ(hertz.damping.size(), linear.damping.size());
  ASSERT_FALSE(hertz.damping.empty());
  EXPECT_EQ(hertz.damping.front(), 0.0);
}

TEST(RestitutionMap, TsujiBetaMatchesSeedEquation5) {
  const double l = std::log(0.5);
  const double byHand = -l / std::sqrt(l * l + kPiTest * kPiTest);  // 0.69315 / 3.21715
  EXPECT_NEAR(byHand, 0.2154, 1e-4);
  EXPECT_NEAR(grist::tsujiBeta(0.5), byHand, 1e-15);
  EXPECT_NEAR(grist::tsujiBeta(0.5), 0.2154, 1e-4);
  EXPECT_EQ(grist::tsujiBeta(1.0), 0.0);
  EXPECT_GT(grist::tsujiBeta(0.01), grist::tsujiBeta(0.1));
  EXPECT_THROW(grist::tsujiBeta(0.0), std::invalid_argument);
  EXPECT_THROW(grist::tsujiBeta(-0.5), std::invalid_argument);
  EXPECT_THROW(grist::tsujiBeta(1.01), std::invalid_argument);
  EXPECT_THROW(grist::tsujiBeta(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

TEST(RestitutionMap, LinearUnclippedClosedFormMatchesOdeSolve) {
  for (double zeta : {0.05, 0.2, 0.5, 0.8}) {
    const double closed = grist::linearRestitutionUnclipped(zeta);
    EXPECT_NEAR(closed, verletRestitution(Law::Linear, zeta, false, 2e-5), 1e-6) << zeta;
    EXPECT_NEAR(closed,
                grist::restitution_detail::solveRestitution(ContactLaw::Linear, zeta, false),
                1e-10)
        << zeta;
  }
  EXPECT_EQ(grist::linearRestitutionUnclipped(0.0), 1.0);
  // Over- and critically damped: x stays > 0, no rebound.
  EXPECT_EQ(grist::linearRestitutionUnclipped(1.0), 0.0);
  EXPECT_EQ(grist::linearRestitutionUnclipped(3.0), 0.0);
  EXPECT_LT(grist::linearRestitutionUnclipped(0.999), 1e-20);  // continuous at zeta = 1
  EXPECT_THROW(grist::linearRestitutionUnclipped(-0.1), std::invalid_argument);
}

TEST(RestitutionMap, ClippedLinearMatchesIndependentVerlet) {
  for (double zeta : {0.1, 0.5, 1.0, 2.0}) {
    EXPECT_NEAR(grist::linearRestitutionClipped(zeta),
                verletRestitution(Law::Linear, zeta, true, 1e-5), 1e-6)
        << zeta;
  }
  EXPECT_EQ(grist::linearRestitutionClipped(0.0), 1.0);
}

TEST(RestitutionMap, ClippedHertzMatchesIndependentVerlet) {
  for (double beta : {0.1, 0.3, 0.6, 1.5}) {
    EXPECT_NEAR(grist::hertzRestitutionClipped(beta),
                verletRestitution(Law::Hertz, beta, true, 1e-5), 1e-6)
        << beta;
  }
  EXPECT_EQ(grist::hertzRestitutionClipped(0.0), 1.0);
  EXPECT_THROW(grist::hertzRestitutionClipped(-1e-3), std::invalid_argument);
  EXPECT_THROW(grist::hertzRestitutionClipped(std::numeric_limits<double>::infinity()),
               std::invalid_argument);
}

// The scaled Hertz-Tsuji contact is the linear one in a distorted time (header
// comment), so both solvers must reproduce the same closed form.
TEST(RestitutionMap, OdeSolvesMatchClosedForm) {
  for (double d : {1e-4, 0.01, 0.1, 0.2154, 0.5, 0.9, 0.999, 1.0, 1.001, 1.2431, 2.0, 5.0, 20.0,
                   64.0}) {
    const double exact = grist::restitution_detail::clippedRestitutionExact(d);
    EXPECT_NEAR(grist::hertzRestitutionClipped(d), exact, 1e-10) << d;
    EXPECT_NEAR(grist::linearRestitutionClipped(d), exact, 1e-10) << d;
  }
  EXPECT_NEAR(grist::hertzRestitutionClipped(1.0), std::exp(-2.0), 1e-10);
  // Unclipped Hertz-Tsuji: seed 002 eq. (5) is exact there.
  for (double e : {0.1, 0.5, 0.9}) {
    EXPECT_NEAR(grist::restitution_detail::solveRestitution(ContactLaw::Hertz,
                                                            grist::tsujiBeta(e), false),
                e, 1e-9)
        << e;
  }
}

TEST(RestitutionMap, HertzRoundTrip) {
  for (double e : {0.05, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99, 1.0}) {
    const double beta = grist::hertzBetaForRestitution(e);
    EXPECT_GE(beta, 0.0);
    EXPECT_NEAR(grist::hertzRestitutionClipped(beta), e, 1e-9) << e;
  }
  EXPECT_EQ(grist::hertzBetaForRestitution(1.0), 0.0);
  EXPECT_NEAR(grist::hertzRestitutionClipped(grist::hertzBetaForRestitution(1e-4)), 1e-4, 1e-12);
  EXPECT_NEAR(grist::hertzRestitutionClipped(grist::hertzBetaForRestitution(0.01)), 0.01, 1e-11);
}

TEST(RestitutionMap, LinearRoundTrip) {
  for (double e : {1e-4, 0.01, 0.05, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99, 1.0}) {
    const double zeta = grist::linearZetaForRestitution(e);
    EXPECT_NEAR(grist::linearRestitutionClipped(zeta), e, 1e-9) << e;
  }
  EXPECT_EQ(grist::linearZetaForRestitution(1.0), 0.0);
}

TEST(RestitutionMap, TsujiBetaUnderDampsTheClippedContact) {
  // The trap: eq. (5) with e = 0.1 rebounds at ~0.25 once the force is clipped.
  const double e = grist::hertzRestitutionClipped(grist::tsujiBeta(0.1));
  EXPECT_GT(e, 0.2);
  EXPECT_LT(e, 0.3);
  EXPECT_NEAR(e, 0.2527, 1e-3);
  // The exact beta needs about twice the damping.
  EXPECT_GT(grist::hertzBetaForRestitution(0.1), 2.0 * grist::tsujiBeta(0.1));
  // Clipping always raises e (the pulling force it removes would slow the body).
  for (double target : {0.3, 0.5, 0.7, 0.9}) {
    EXPECT_GT(grist::hertzRestitutionClipped(grist::tsujiBeta(target)), target) << target;
  }
}

TEST(RestitutionMap, TablesAreStrictlyMonotone) {
  for (ContactLaw law : {ContactLaw::Hertz, ContactLaw::Linear}) {
    const auto& t = grist::restitution_detail::table(law);
    ASSERT_GE(t.damping.size(), 2u);
    ASSERT_EQ(t.damping.size(), t.restitution.size());
    EXPECT_EQ(t.damping.front(), 0.0);
    EXPECT_EQ(t.restitution.front(), 1.0);
    EXPECT_LT(t.restitution.back(), grist::kMinInvertibleRestitution);
    EXPECT_GT(t.restitution.back(), 0.0);
    for (std::size_t i = 1; i < t.damping.size(); ++i) {
      EXPECT_GT(t.damping[i], t.damping[i - 1]) << i;
      EXPECT_LT(t.restitution[i], t.restitution[i - 1]) << i;
    }
  }
}

TEST(RestitutionMap, InverseRejectsOutOfRange) {
  for (double e : {0.0, -0.1, 1.0000001, 5e-5, std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_THROW(grist::hertzBetaForRestitution(e), std::invalid_argument) << e;
    EXPECT_THROW(grist::linearZetaForRestitution(e), std::invalid_argument) << e;
  }
}

}  // namespace

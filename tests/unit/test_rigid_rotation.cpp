// The free rotation's sin and cos (integrate/rigid_rotation.hpp): the
// series used for small sub-step angles must agree with the library's sin
// and cos to the double rounding, on both sides of the threshold where it
// hands over, so that the series changes only speed.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "grist/integrate/rigid_rotation.hpp"

using namespace grist;

TEST(SmallAngleSinCos, MatchesTheLibraryToTheRounding) {
  int checked = 0;
  for (double x = -0.03; x <= 0.03; x += 1.37e-5) {
    double s = 0, c = 0;
    smallAngleSinCos(x, s, c);
    // 2 ulp of the result (sin x ~ x here, cos x ~ 1).
    EXPECT_NEAR(s, std::sin(x), 2 * std::numeric_limits<double>::epsilon() * std::abs(std::sin(x)) + 1e-300)
        << "x = " << x;
    EXPECT_NEAR(c, std::cos(x), 2 * std::numeric_limits<double>::epsilon()) << "x = " << x;
    ++checked;
  }
  EXPECT_GT(checked, 4000);
  double s = 1, c = 0;
  smallAngleSinCos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
}

// A sub-step about one principal axis turns the body-frame momentum by
// exactly minus the body's angle: |L| is kept and a full turn of 2 pi in
// many small sub-steps brings L back (the double-angle formulas must match
// the half angle given to the orientation).
TEST(SmallAngleSinCos, SubStepsKeepTheMomentumAndCloseAFullTurn) {
  const Vec3 invI{1.0, 2.0, 4.0};
  Quat q{1, 0, 0, 0};
  Vec3 lb{0.3, 0.4, 1.2};  // about z: phi = tau * 1.2 * 4
  const int steps = 100000;
  const double tau = 2 * M_PI / (steps * lb.z * invI.z);  // 1.3e-5 rad a sub-step
  const Vec3 start = lb;
  for (int k = 0; k < steps; ++k) rotateAboutPrincipal(2, tau, q, lb, invI);
  EXPECT_NEAR(norm(lb), norm(start), 1e-12);
  EXPECT_NEAR(lb.x, start.x, 1e-9);
  EXPECT_NEAR(lb.y, start.y, 1e-9);
  // The body turned by 2 pi: the quaternion is -1 (a half turn of the
  // quaternion's angle).
  EXPECT_NEAR(q.w, -1.0, 1e-9);

  // A quarter turn: the body by +pi/2 about z, q = (cos pi/4, 0, 0, sin pi/4);
  // the body-frame momentum by -pi/2, (Lx, Ly) -> (Ly, -Lx).
  q = Quat{1, 0, 0, 0};
  lb = start;
  for (int k = 0; k < steps / 4; ++k) rotateAboutPrincipal(2, tau, q, lb, invI);
  EXPECT_NEAR(q.w, std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(q.z, std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(lb.x, start.y, 1e-9);
  EXPECT_NEAR(lb.y, -start.x, 1e-9);
}

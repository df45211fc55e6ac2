// The static angle of repose (analysis/repose_angle.hpp) against geometry:
// synthetic cones of spheres at 20, 30 and 40 deg return their angle within
// 0.5 deg and a flat bed 0 within 0.5 deg (issue 11, item 1), with the axis
// found or given and gravity along another axis; the profile of a few
// hand-placed spheres matches the tops of their circles of intersection,
// sqrt(r^2 - d^2) above the centre, by Pythagoras; arctan(2h/D) of seed 001
// eq. 4 is reported from the height and base diameter.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "grist/analysis/repose_angle.hpp"
#include "grist/core/error.hpp"
#include "synthetic_packings.hpp"

using namespace grist;

namespace {

constexpr double kR = 1e-3, kD = 2 * kR;
// 60 diameters across: with 40 the roughness of the grains alone scatters
// the mean of 8 half-planes by up to 1 deg at 20 deg (docs/physics.md).
constexpr double kBase = 30 * kD;
const synthetic::Placement kUpright{{0.3, -0.2, 0.05}};
double rad(double deg) { return deg * kPi / 180; }

}  // namespace

TEST(ReposeAngle, ConesAt20_30_40DegWithTheAxisFound) {
  for (double theta : {20.0, 30.0, 40.0}) {
    const ParticleStore p = synthetic::cone(theta, kBase, kR, kUpright, 11);
    const ReposeAngle a = reposeAngle(p, kUpright.gravity(), {});
    ASSERT_TRUE(a.found) << a.reason;
    EXPECT_NEAR(a.mean, theta, 0.5) << "cone at " << theta;
    ASSERT_EQ(a.planes.size(), 8u);
    for (const HalfPlaneProfile& hp : a.planes) EXPECT_TRUE(hp.ok) << "azimuth " << hp.azimuth;
    // The base is the lowest sphere bottom: the floor the cone stands on.
    EXPECT_NEAR(a.base, 0.05, 1e-12);
    // The mass centre of a cone of rings lies on its axis to a fraction of a diameter.
    EXPECT_NEAR(a.axis.x, 0.3, 0.05 * kD);
    EXPECT_NEAR(a.axis.y, -0.2, 0.05 * kD);
    EXPECT_NEAR(a.axis.z, 0.05, 1e-12);
    // Height and base diameter: every sphere lies inside the cone, so
    // h <= H and D <= 2 R. The surface layer touches it: h is within a
    // radius of H, and the outermost ring lies within one slant step (d
    // cos theta) of the sphere that touches both cone and floor, whose outer
    // edge is r (1 + 1/cos theta)/tan theta - r inside the cone's base circle.
    const double th = rad(theta), H = kBase * std::tan(th);
    EXPECT_LE(a.height, H + 1e-12);
    EXPECT_GE(a.height, H - kR);
    EXPECT_LE(a.baseDiameter, 2 * kBase + 1e-12);
    const double toe = kR * (1 + 1 / std::cos(th)) / std::tan(th) - kR + kD * std::cos(th);
    EXPECT_GE(a.baseDiameter, 2 * (kBase - toe));
    EXPECT_NEAR(a.angleFromHeight, std::atan(2 * a.height / a.baseDiameter) * 180 / kPi, 1e-9);
    EXPECT_NEAR(a.angleFromHeight, theta, 2.5);  // the truncated toe and apex: within a few grains
  }
}

// The cone with the heap's mass moments: a solid cone of slope theta has
// z_c = H/4 and <r^2> = 3 R^2/10 (integrals over its discs), so
// atan(4 z_c / sqrt(10/3 <r^2>)) = theta. A cone filled with close-packed
// spheres of r = R/100 (about 50,000, every centre at least r inside the
// cone) returns 20, 30 and 40 deg within 0.5 deg; z_c within 2 r of H/4
// and the rms radius within 2 r of sqrt(3/10) R (the skin of partly empty
// space one grain deep along the surface and the floor).
TEST(ReposeAngle, AngleFromTheMassMomentsOfAFilledCone) {
  const double R = 0.02, r = R / 100;
  for (double theta : {20.0, 30.0, 40.0}) {
    const double th = rad(theta), H = R * std::tan(th);
    ParticleStore p;
    synthetic::closePackedLayers(p, r, R, H, kUpright, [&](double x, double y, double z) {
      // Centre at least r inside: below the cone surface shifted in by r / cos(theta).
      return z + r / std::cos(th) <= (R - std::hypot(x, y)) * std::tan(th);
    });
    ASSERT_GT(p.size(), 10000u);
    const ReposeAngle a = reposeAngle(p, kUpright.gravity(), {});
    std::printf("cone %.0f deg, %zu spheres: angle from moments %.3f deg, z_c %.4g (H/4 %.4g), rms r %.4g (%.4g)\n",
                theta, p.size(), a.angleFromMoments, a.centroidHeight, H / 4, a.radialRms, std::sqrt(0.3) * R);
    EXPECT_NEAR(a.angleFromMoments, theta, 0.5);
    EXPECT_NEAR(a.centroidHeight, H / 4, 2 * r);
    EXPECT_NEAR(a.radialRms, std::sqrt(0.3) * R, 2 * r);
  }
}

TEST(ReposeAngle, AxisAndBaseGivenAgreeWithFound) {
  for (double theta : {20.0, 40.0}) {
    const ParticleStore p = synthetic::cone(theta, kBase, kR, kUpright, 5);
    ReposeAngleOptions o;
    o.axis = Vec3{0.3, -0.2, 1.0};  // any point of the vertical axis
    o.base = 0.05;
    const ReposeAngle given = reposeAngle(p, kUpright.gravity(), o);
    ASSERT_TRUE(given.found) << given.reason;
    EXPECT_NEAR(given.mean, theta, 0.5);
    EXPECT_NEAR(given.axis.x, 0.3, 1e-12);
    EXPECT_NEAR(given.axis.z, 0.05, 1e-12);  // reported on the base level
    const ReposeAngle found = reposeAngle(p, kUpright.gravity(), {});
    EXPECT_NEAR(found.mean, given.mean, 0.3);
  }
}

TEST(ReposeAngle, GravityAlongAnotherAxis) {
  // The same cone tipped over: its axis along (1, 2, -2)/3-ish, gravity with it.
  const synthetic::Placement tipped{{-0.1, 0.4, 0.2}, {1, -2, 0.5}, 1.9};
  const Vec3 g = tipped.gravity();
  ASSERT_GT(std::abs(g.x) + std::abs(g.y), 5.0);  // really not along z
  for (double theta : {20.0, 30.0, 40.0}) {
    const ParticleStore p = synthetic::cone(theta, kBase, kR, tipped, 3);
    const ReposeAngle a = reposeAngle(p, g, {});
    ASSERT_TRUE(a.found) << a.reason;
    EXPECT_NEAR(a.mean, theta, 0.5) << "cone at " << theta;
    const Vec3 axisTrue = tipped({0, 0, 0});
    const Vec3 off = a.axis - axisTrue;
    EXPECT_LT(norm(off), 0.05 * kD);  // on the floor, on the axis
    EXPECT_NEAR(a.height, kBase * std::tan(rad(theta)), kR);
  }
}

TEST(ReposeAngle, FlatBedIsZero) {
  for (double turn : {0.0, 0.3, 0.7}) {
    const synthetic::Placement at{{0.3, -0.2, 0.05}, {0, 0, 1}, turn};
    const ParticleStore p = synthetic::flatBed(20 * kD, kR, 4, at);
    const ReposeAngle a = reposeAngle(p, at.gravity(), {});
    ASSERT_TRUE(a.found) << a.reason << " (lattice turned by " << turn << ")";
    EXPECT_NEAR(a.mean, 0.0, 0.5) << "lattice turned by " << turn;
  }
  const synthetic::Placement sideways{{0, 0, 0}, {1, 0, 0}, kPi / 2};  // gravity along +y
  const ParticleStore p = synthetic::flatBed(20 * kD, kR, 4, sideways);
  const ReposeAngle a = reposeAngle(p, sideways.gravity(), {});
  ASSERT_TRUE(a.found) << a.reason;
  EXPECT_NEAR(a.mean, 0.0, 0.5);
}

// Four half-planes (azimuths 0, 90, 180, 270 deg from +x towards +y for
// gravity along -z) through the origin, bins of 1 mm. Each sphere's circle
// of intersection with a plane at distance d from its centre has radius
// sqrt(r^2 - d^2); its top is that far above the centre.
TEST(ReposeAngle, ProfileIsTheTopOfEachCircleOfIntersection) {
  ParticleStore p;
  const double r = 1e-3;
  p.add(0, 0, 0, r, 2500, {2.5e-3, 0.6e-3, 1.0e-3}, {}, {});   // A: plane 0, d = 0.6 mm: top 1.8 mm
  p.add(1, 0, 0, r, 2500, {2.7e-3, -0.2e-3, 0.5e-3}, {}, {});  // B: same bin as A, lower top
  p.add(2, 0, 0, r, 2500, {-1.5e-3, 0, 2.0e-3}, {}, {});       // C: plane 180 through its centre
  p.add(3, 0, 0, r, 2500, {0.3e-3, 0.1e-3, 5.0e-3}, {}, {});  // D: near the axis: planes 0 and 90
  ReposeAngleOptions o;
  o.halfPlanes = 4;
  o.axis = Vec3{0, 0, 0};
  o.base = 0;
  o.binWidth = 1e-3;
  const ReposeAngle a = reposeAngle(p, {0, 0, -9.81}, o);
  ASSERT_EQ(a.planes.size(), 4u);
  auto cut = [&](double d) { return std::sqrt(r * r - d * d); };  // radius of the circle of intersection
  struct Expected { double r, z; };
  const std::vector<std::vector<Expected>> want = {
      {{0.3e-3, 5e-3 + cut(0.1e-3)}, {2.5e-3, 1e-3 + cut(0.6e-3)}},
      {{0.1e-3, 5e-3 + cut(0.3e-3)}},
      {{1.5e-3, 3e-3}},  // D is on the other side of the axis from plane 180
      {}};               // no centre on this side within a radius of the plane
  for (int k = 0; k < 4; ++k) {
    const HalfPlaneProfile& hp = a.planes[k];
    EXPECT_NEAR(hp.azimuth, 90.0 * k, 1e-12);
    ASSERT_EQ(hp.profile.size(), want[k].size()) << "plane " << k;
    for (std::size_t j = 0; j < want[k].size(); ++j) {
      EXPECT_NEAR(hp.profile[j].r, want[k][j].r, 1e-15) << "plane " << k << " point " << j;
      EXPECT_NEAR(hp.profile[j].z, want[k][j].z, 1e-15) << "plane " << k << " point " << j;
    }
  }
  EXPECT_NEAR(a.height, 6e-3, 1e-15);
  // Outermost section edge per plane, s + sqrt(r^2 - d^2), averaged over
  // the planes that have one: B reaches further than A in plane 0.
  const double D = 2 * ((2.7e-3 + cut(0.2e-3)) + (0.1e-3 + cut(0.3e-3)) + 2.5e-3) / 3;
  EXPECT_NEAR(a.baseDiameter, D, 1e-15);
  EXPECT_NEAR(a.angleFromHeight, std::atan(2 * 6e-3 / D) * 180 / kPi, 1e-12);
  // One or two points per plane: no angle, and a reason instead of a number.
  EXPECT_FALSE(a.found);
  EXPECT_FALSE(a.reason.empty());
}

TEST(ReposeAngle, MassCentreAxisUsesTheWeights) {
  ParticleStore p;
  p.add(0, 0, 0, 1e-3, 2500, {0, 0, 1e-3}, {}, {});
  p.add(1, 0, 0, 2e-3, 2500, {3e-3, 1e-3, 2e-3}, {}, {});  // 8 times the mass
  const ReposeAngle byMass = reposeAngle(p, {0, 0, -9.81}, {});
  EXPECT_NEAR(byMass.axis.x, 8 * 3e-3 / 9, 1e-15);
  EXPECT_NEAR(byMass.axis.y, 8 * 1e-3 / 9, 1e-15);
  EXPECT_NEAR(byMass.axis.z, 0, 1e-15);  // the lowest bottom
  const std::vector<double> w = {3, 1};
  const ReposeAngle byWeight = reposeAngle(p, {0, 0, -9.81}, {}, &w);
  EXPECT_NEAR(byWeight.axis.x, 3e-3 / 4, 1e-15);
  EXPECT_NEAR(byWeight.axis.y, 1e-3 / 4, 1e-15);
}

TEST(ReposeAngle, NoParticlesOrTooFewPointsGiveAReasonNotANumber) {
  const ReposeAngle none = reposeAngle(ParticleStore{}, {0, 0, -9.81}, {});
  EXPECT_FALSE(none.found);
  EXPECT_EQ(none.reason, "no particles");
  ParticleStore one;
  one.add(0, 0, 0, 1e-3, 2500, {0, 0, 1e-3}, {}, {});
  const ReposeAngle a = reposeAngle(one, {0, 0, -9.81}, {});
  EXPECT_FALSE(a.found);
  EXPECT_NE(a.reason.find("fit band"), std::string::npos) << a.reason;
  EXPECT_EQ(a.mean, 0.0);
}

TEST(ReposeAngle, BadOptionsAreErrors) {
  ParticleStore p;
  p.add(0, 0, 0, 1e-3, 2500, {0, 0, 1e-3}, {}, {});
  ReposeAngleOptions o;
  o.halfPlanes = 0;
  EXPECT_THROW(reposeAngle(p, {0, 0, -9.81}, o), Error);
  o = {};
  o.lowerFraction = 0.8;
  o.upperFraction = 0.2;
  EXPECT_THROW(reposeAngle(p, {0, 0, -9.81}, o), Error);
  o = {};
  o.binWidth = -1;
  EXPECT_THROW(reposeAngle(p, {0, 0, -9.81}, o), Error);
  EXPECT_THROW(reposeAngle(p, {0, 0, 0}, {}), Error);
  const std::vector<double> w = {1, 2};
  EXPECT_THROW(reposeAngle(p, {0, 0, -9.81}, {}, &w), Error);
}

TEST(SurfaceProfile, PopulationStdOfThePapersFiveHeaps) {
  // The rice-stacking paper's five simulated heaps: 31.29 +/- 0.41 deg.
  const MeanStd m = meanAndStd({30.71, 31.47, 31.05, 31.93, 31.27});
  EXPECT_NEAR(m.mean, 31.29, 0.005);
  EXPECT_NEAR(m.std, 0.41, 0.005);
}

TEST(SurfaceProfile, LineFitOfExactAndNoisyPoints) {
  // z = 0.5 - 0.7 r exactly: R^2 = 1; a point left out of the fit is ignored.
  std::vector<ProfilePoint> pts = {{1, 0.5 - 0.7, true}, {2, 0.5 - 1.4, true}, {4, 0.5 - 2.8, true}, {3, 9, false}};
  LineFit f = fitLine(pts);
  EXPECT_EQ(f.points, 3);
  EXPECT_NEAR(f.slope, -0.7, 1e-14);
  EXPECT_NEAR(f.intercept, 0.5, 1e-14);
  EXPECT_NEAR(f.r2, 1.0, 1e-14);
  // (0,0), (1,1), (2,0): slope 0, intercept 1/3, R^2 = 0 (SS_res = SS_tot = 2/3).
  f = fitLine({{0, 0, true}, {1, 1, true}, {2, 0, true}});
  EXPECT_NEAR(f.slope, 0, 1e-15);
  EXPECT_NEAR(f.intercept, 1.0 / 3, 1e-15);
  EXPECT_NEAR(f.r2, 0, 1e-15);
  // (0,0), (1,2), (2,1): slope 1/2, R^2 = 1 - 1.5/2 = 0.25.
  f = fitLine({{0, 0, true}, {1, 2, true}, {2, 1, true}});
  EXPECT_NEAR(f.slope, 0.5, 1e-15);
  EXPECT_NEAR(f.r2, 0.25, 1e-15);
}

TEST(SurfaceProfile, GravityFrameIsOrthonormalAndRightHanded) {
  for (const Vec3& g : {Vec3{0, 0, -9.81}, Vec3{0, -9.81, 0}, Vec3{3, -1, 2}, Vec3{0, 0, 5}}) {
    const GravityFrame F = gravityFrame(g);
    EXPECT_NEAR(dot(F.up, normalized(g)), -1, 1e-15);
    EXPECT_NEAR(norm(F.e1), 1, 1e-15);
    EXPECT_NEAR(dot(F.e1, F.up), 0, 1e-15);
    EXPECT_NEAR(norm(cross(F.e1, F.e2) - F.up), 0, 1e-15);
  }
  const GravityFrame z = gravityFrame({0, 0, -9.81});
  EXPECT_EQ(z.e1, (Vec3{1, 0, 0}));
  EXPECT_EQ(z.e2, (Vec3{0, 1, 0}));
}

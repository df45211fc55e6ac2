// The dynamic angle of repose of one frame (analysis/drum_surface.hpp)
// against geometry: a bed filling a drum's circle below a plane tilted at 25
// and 35 deg through the axis returns the tilt within 0.5 deg, for a
// horizontal axis along y and with gravity along another axis; the profile
// of hand-placed spheres is their tops, spheres outside the slab left out.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "grist/analysis/drum_surface.hpp"
#include "grist/core/error.hpp"
#include "synthetic_packings.hpp"

using namespace grist;

namespace {

constexpr double kR = 1e-3, kD = 2 * kR, kDrum = 20 * kD;  // drum radius: 40 diameters across

// Build frame: drum axis along y through the origin, z up. The bed fills
// the circle (every sphere inside the drum) below the plane z = -x tan(tilt)
// through the axis: a surface layer of spheres touching the plane from
// below, one diameter apart along it and along the axis (random phase per
// row), over close-packed layers at least a diameter deeper.
ParticleStore tiltedBed(double tiltDeg, const synthetic::Placement& at, unsigned seed) {
  ParticleStore p;
  const double t = tiltDeg * kPi / 180, c = std::cos(t), s = std::sin(t), length = 12 * kD;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> phase(0, kD);
  auto inDrum = [&](double x, double z) { return std::hypot(x, z) <= kDrum - kR; };
  for (double u = -kDrum + phase(rng); u < kDrum; u += kD) {  // along the surface line
    // Touching point (u c, -u s); the centre one radius below it along the
    // inward normal (-s, -c).
    const double cx = u * c - kR * s, cz = -u * s - kR * c;
    if (!inDrum(cx, cz)) continue;
    for (double y = -length / 2 + phase(rng); y < length / 2; y += kD)
      p.add(static_cast<std::int64_t>(p.size()), 0, 0, kR, 2500, at({cx, y, cz}), {}, {});
  }
  // Interior: close-packed layers in a frame whose floor is the drum bottom.
  const synthetic::Placement shifted{at({0, 0, -kDrum}) , at.axis, at.angle};
  synthetic::closePackedLayers(p, kR, kDrum, 2 * kDrum, shifted, [&](double x, double y, double zl) {
    const double z = zl - kDrum;
    return std::abs(y) < length / 2 && inDrum(x, z) && (-x * s / c - z) * c >= kR + kD;
  });
  return p;
}

}  // namespace

TEST(DrumSurface, TiltedBedReturnsItsTilt) {
  const synthetic::Placement upright{{0.1, 0.2, 0.3}};
  for (double tilt : {25.0, 35.0}) {
    const ParticleStore p = tiltedBed(tilt, upright, 7);
    DrumSurfaceOptions o;
    o.axisPoint = upright({0, 0, 0});
    o.axisDirection = {0, 1, 0};
    const SurfaceAngle a = drumSurfaceAngle(p, upright.gravity(), o);
    ASSERT_TRUE(a.found) << a.reason;
    EXPECT_NEAR(a.angle, tilt, 0.5) << "tilt " << tilt;
    EXPECT_GE(a.fit.points, 10);
    // The surface falls along +x: a negative slope, whatever the angle's sign convention.
    EXPECT_LT(dot(a.xDirection, Vec3{1, 0, 0}) * a.fit.slope, 0);
  }
}

TEST(DrumSurface, GravityAlongAnotherAxis) {
  const synthetic::Placement tipped{{-0.2, 0.1, 0.4}, {2, 1, -1}, 1.2};
  for (double tilt : {25.0, 35.0}) {
    const ParticleStore p = tiltedBed(tilt, tipped, 9);
    DrumSurfaceOptions o;
    o.axisPoint = tipped({0, 5 * kD, 0});  // any point of the axis
    o.axisDirection = tipped({0, 1, 0}) - tipped({0, 0, 0});
    const SurfaceAngle a = drumSurfaceAngle(p, tipped.gravity(), o);
    ASSERT_TRUE(a.found) << a.reason;
    EXPECT_NEAR(a.angle, tilt, 0.5) << "tilt " << tilt;
  }
}

TEST(DrumSurface, ProfileIsTheSphereTopsInTheSlab) {
  ParticleStore p;
  p.add(0, 0, 0, 1e-3, 2500, {0.5e-3, 0, 1e-3}, {}, {});    // bin 0: top 2 mm
  p.add(1, 0, 0, 2e-3, 2500, {0.7e-3, 1e-3, 0}, {}, {});    // bin 0, top 2 mm too: the first stays
  p.add(2, 0, 0, 1e-3, 2500, {2.2e-3, -1e-3, 4e-3}, {}, {});  // bin 1: top 5 mm
  p.add(3, 0, 0, 1e-3, 2500, {1.2e-3, 0, 3e-3}, {}, {});    // bin 0: top 4 mm, the highest there
  p.add(4, 0, 0, 1e-3, 2500, {3.5e-3, 40e-3, 9e-3}, {}, {});  // outside the slab
  DrumSurfaceOptions o;
  o.axisPoint = {0, 0, 0};
  o.axisDirection = {0, -3, 0};  // not unit, pointing along -y
  o.slab = 6e-3;
  o.binWidth = 2e-3;
  const SurfaceAngle a = drumSurfaceAngle(p, {0, 0, -9.81}, o);
  // Slab centre: the mean of all five along the axis (-y): -(0+1-1+0+40)/5 mm.
  EXPECT_NEAR(a.slabCentre, -8e-3, 1e-15);
  // With the axis along -y and z up, x = a x z = (0,-1,0) x (0,0,1) = (-1, 0, 0).
  EXPECT_NEAR(norm(a.xDirection - Vec3{-1, 0, 0}), 0, 1e-15);
  // Along the axis the five lie at 0, -1, 1, 0 and -40 mm: all 7 mm or more
  // from the slab centre, outside a slab of 6 mm.
  EXPECT_TRUE(a.profile.empty());
  EXPECT_FALSE(a.found);
  EXPECT_FALSE(a.reason.empty());
  o.slab = 0.1;  // now all five
  const SurfaceAngle b = drumSurfaceAngle(p, {0, 0, -9.81}, o);
  // x = -X, bins floor(x / 2 mm): x = -0.5, -0.7, -1.2 mm in bin -1 (tops 2,
  // 2, 4 mm); -2.2 and -3.5 mm in bin -2 (tops 5 and 10 mm).
  ASSERT_EQ(b.profile.size(), 2u);
  EXPECT_NEAR(b.profile[0].r, -3.5e-3, 1e-15);
  EXPECT_NEAR(b.profile[0].z, 10e-3, 1e-15);
  EXPECT_NEAR(b.profile[1].r, -1.2e-3, 1e-15);
  EXPECT_NEAR(b.profile[1].z, 4e-3, 1e-15);
  EXPECT_FALSE(b.found);  // two points: no fit
}

TEST(DrumSurface, BadOptionsAreErrors) {
  ParticleStore p;
  p.add(0, 0, 0, 1e-3, 2500, {0, 0, 0}, {}, {});
  DrumSurfaceOptions o;
  o.axisDirection = {0, 0, 1};  // along gravity
  EXPECT_THROW(drumSurfaceAngle(p, {0, 0, -9.81}, o), Error);
  o.axisDirection = {0, 0, 0};
  EXPECT_THROW(drumSurfaceAngle(p, {0, 0, -9.81}, o), Error);
  o.axisDirection = {0, 1, 0};
  o.slab = -1;
  EXPECT_THROW(drumSurfaceAngle(p, {0, 0, -9.81}, o), Error);
  o.slab = 0;
  o.lowerFraction = 0.9;
  EXPECT_THROW(drumSurfaceAngle(p, {0, 0, -9.81}, o), Error);
  const SurfaceAngle none = drumSurfaceAngle(ParticleStore{}, {0, 0, -9.81}, DrumSurfaceOptions{{}, {0, 1, 0}});
  EXPECT_FALSE(none.found);
  EXPECT_EQ(none.reason, "no particles");
}

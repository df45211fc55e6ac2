// Bulk measures against closed forms: sphere-box volumes (whole, half,
// quarter, eighth, spherical caps), disc-rectangle areas (half discs,
// segments, and off-centre rectangles against a fine-grid quadrature), the
// packing fraction of a simple cubic lattice (pi/6) and its bed height.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "grist/analysis/bulk_measures.hpp"

using namespace grist;

namespace {

constexpr double kPiRef = 3.14159265358979323846;
double ballVolume(double r) { return 4.0 / 3.0 * kPiRef * r * r * r; }
// Volume of the cap of a ball of radius r beyond a plane at signed distance h
// from its centre, -r <= h <= r: V = pi (r - h)^2 (2 r + h) / 3 (e.g. CRC
// Standard Mathematical Tables, spherical segment of one base).
double capVolume(double r, double h) { return kPiRef * (r - h) * (r - h) * (2 * r + h) / 3.0; }

// Off the origin and not of unit size, so scaling or offset slips show.
const Vec3 kC{0.01, -0.02, 0.005};
constexpr double kR = 1.3e-3;
constexpr double kFar = 1.0;  // a box face that does not cut the ball
// bulk_measures.hpp promises a relative error below 1e-9 of r^3.
const double kVolTol = 1e-9 * ballVolume(kR);

Vec3 unit(int axis, double s) {
  Vec3 v;
  v[axis] = s;
  return v;
}

// Box around kC from c + lo to c + hi (offsets per axis).
double inBox(const Vec3& lo, const Vec3& hi) { return sphereBoxVolume(kC, kR, kC + lo, kC + hi); }

}  // namespace

TEST(SphereBoxVolume, WholeHalfQuarterEighth) {
  const double v = ballVolume(kR);
  const Vec3 far{kFar, kFar, kFar};
  EXPECT_NEAR(inBox(-far, far), v, kVolTol);
  EXPECT_EQ(inBox(far * 0.5, far), 0.0);  // disjoint
  for (int a = 0; a < 3; ++a)
    for (double s : {1.0, -1.0}) {
      // Centred on a face: the box is the half space on one side of the centre.
      Vec3 lo = -far, hi = far;
      (s > 0 ? lo : hi)[a] = 0;
      EXPECT_NEAR(inBox(lo, hi), v / 2, kVolTol) << "face normal to axis " << a;
      // On an edge (faces normal to a and b = a+1 through the centre).
      const int b = (a + 1) % 3;
      (s > 0 ? lo : hi)[b] = 0;
      EXPECT_NEAR(inBox(lo, hi), v / 4, kVolTol) << "edge along axis " << 3 - a - b;
      // On a corner: all three.
      const int c = (a + 2) % 3;
      (s > 0 ? hi : lo)[c] = 0;  // the other sign on the third axis: another octant
      EXPECT_NEAR(inBox(lo, hi), v / 8, kVolTol) << "corner";
    }
}

TEST(SphereBoxVolume, CapsCutByOneOrTwoFaces) {
  const double v = ballVolume(kR);
  const Vec3 far{kFar, kFar, kFar};
  for (int a = 0; a < 3; ++a)
    for (double f : {-0.95, -0.6, -0.25, 0.0, 0.3, 0.7, 0.99}) {
      const double h = f * kR;
      // Face at c + h along +a: the inside part is the ball less the cap beyond it.
      Vec3 hi = far;
      hi[a] = h;
      EXPECT_NEAR(inBox(-far, hi), v - capVolume(kR, h), kVolTol) << "axis " << a << " h/r " << f;
      // Face at c - h along -a: the same cap by symmetry.
      Vec3 lo = -far;
      lo[a] = -h;
      EXPECT_NEAR(inBox(lo, far), v - capVolume(kR, h), kVolTol) << "axis " << a << " h/r " << f;
      // A slab from c - 0.4 r to c + h (when h > -0.4 r): the ball less two caps.
      if (f > -0.4) {
        Vec3 lo2 = -far;
        lo2[a] = -0.4 * kR;
        EXPECT_NEAR(inBox(lo2, hi), v - capVolume(kR, h) - capVolume(kR, 0.4 * kR), kVolTol)
            << "slab, axis " << a << " h/r " << f;
      }
    }
  // Tangent faces: nothing cut off, or nothing inside.
  EXPECT_NEAR(inBox(-far, unit(2, kR) + Vec3{kFar, kFar, 0}), v, kVolTol);
  EXPECT_NEAR(inBox(unit(0, kR) - Vec3{0, kFar, kFar}, far), 0.0, kVolTol);
}

TEST(DiscRectangleArea, HalfQuarterWholeAndSegments) {
  const double rho = 0.7, big = 10, full = kPiRef * rho * rho;
  const double tol = 1e-13;  // closed-form pieces: round-off only
  EXPECT_NEAR(discRectangleArea(rho, -big, big, -big, big), full, tol);
  EXPECT_NEAR(discRectangleArea(rho, 0, big, -big, big), full / 2, tol);
  EXPECT_NEAR(discRectangleArea(rho, -big, 0, -big, big), full / 2, tol);
  EXPECT_NEAR(discRectangleArea(rho, -big, big, 0, big), full / 2, tol);
  EXPECT_NEAR(discRectangleArea(rho, -big, big, -big, 0), full / 2, tol);
  EXPECT_NEAR(discRectangleArea(rho, 0, big, 0, big), full / 4, tol);
  EXPECT_NEAR(discRectangleArea(rho, -big, 0, 0, big), full / 4, tol);
  // A rectangle inside the disc (all corners within rho): its own area.
  EXPECT_NEAR(discRectangleArea(rho, -0.3, 0.2, -0.4, 0.35), 0.5 * 0.75, tol);
  // Circular segment beyond a chord at distance a: rho^2 acos(a/rho) - a sqrt(rho^2 - a^2).
  for (double a : {-0.6, -0.2, 0.1, 0.45, 0.69}) {
    const double seg = rho * rho * std::acos(a / rho) - a * std::sqrt(rho * rho - a * a);
    EXPECT_NEAR(discRectangleArea(rho, a, big, -big, big), seg, tol) << a;
    EXPECT_NEAR(discRectangleArea(rho, -big, big, a, big), seg, tol) << a;
    EXPECT_NEAR(discRectangleArea(rho, -big, -a, -big, big), seg, tol) << a;
  }
  EXPECT_EQ(discRectangleArea(rho, 0.8, big, -big, big), 0.0);
  EXPECT_EQ(discRectangleArea(0.0, -big, big, -big, big), 0.0);
}

TEST(DiscRectangleArea, OffCentreRectanglesAgainstFineGrid) {
  // Independent estimate: midpoint rule in x of the exactly clipped chord
  // length L(x) = max(0, min(y2, s) - max(y1, -s)), s = sqrt(rho^2 - x^2).
  // With n = 2e5 cells of width h the error is dominated by the cells where
  // the circle is vertical (L ~ sqrt(x - x0)): about sqrt(rho) h^1.5 each,
  // plus O(h^2) at the kinks, so well below 1e-7 rho^2 here.
  const double rho = 1.0;
  struct Rect { double x1, x2, y1, y2; };
  const std::vector<Rect> rects = {
      {0.3, 1.7, -0.55, 0.8},    // right part, cut by two horizontal edges
      {-1.2, 0.25, 0.4, 2.0},    // upper left
      {-0.5, 0.6, -0.9, 0.7},    // around the centre, all four edges cut the circle
      {0.5, 0.9, 0.5, 0.9},      // corner region near the rim
      {-2.0, -0.8, -0.3, 0.1},   // thin sliver at the left
  };
  for (const Rect& q : rects) {
    const int n = 200000;
    const double a = std::max(q.x1, -rho), b = std::min(q.x2, rho), h = (b - a) / n;
    double est = 0;
    for (int k = 0; k < n; ++k) {
      const double x = a + (k + 0.5) * h;
      const double s = std::sqrt(std::max(0.0, rho * rho - x * x));
      est += std::max(0.0, std::min(q.y2, s) - std::max(q.y1, -s)) * h;
    }
    EXPECT_NEAR(discRectangleArea(rho, q.x1, q.x2, q.y1, q.y2), est, 1e-7)
        << "[" << q.x1 << ", " << q.x2 << "] x [" << q.y1 << ", " << q.y2 << "]";
  }
}

namespace {
// Simple cubic lattice of spheres of diameter d touching their neighbours:
// centres at ((i + 1/2) d, (j + 1/2) d, (k + 1/2) d), k < layers, on z = 0.
ParticleStore cubicLattice(int nx, int layers, double d) {
  ParticleStore p;
  std::int64_t id = 0;
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < nx; ++j)
      for (int i = 0; i < nx; ++i)
        p.add(id++, 0, 0, 0.5 * d, 2500, {(i + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d}, {}, {});
  return p;
}
Region box(const Vec3& lo, const Vec3& hi) {
  Region g;
  g.kind = Region::Kind::Box;
  g.min = lo;
  g.max = hi;
  return g;
}
}  // namespace

TEST(PackingFraction, SimpleCubicLatticeIsPiOverSix) {
  // One sphere of volume pi d^3/6 per cubic cell of volume d^3. Any interior
  // box whose sides are whole numbers of cells holds exactly that fraction,
  // wherever it sits (the lattice is periodic), so the cut spheres are summed
  // exactly too.
  const double d = 2e-3, phi = kPiRef / 6;  // 0.5236
  const ParticleStore p = cubicLattice(8, 8, d);
  const double tol = 1e-9 * phi;  // per-sphere volume error < 1e-9 r^3
  // Faces on cell boundaries: spheres wholly in or out (touching at points).
  EXPECT_NEAR(packingFraction(p, box({2 * d, 2 * d, 2 * d}, {6 * d, 6 * d, 6 * d})), phi, tol);
  // Faces through sphere centres: halves, quarters and eighths at faces, edges, corners.
  EXPECT_NEAR(packingFraction(p, box({1.5 * d, 1.5 * d, 1.5 * d}, {5.5 * d, 4.5 * d, 6.5 * d})), phi, tol);
  // Arbitrary offsets, whole numbers of cells per side.
  const Vec3 o{0.137 * d, 0.71 * d, 0.42 * d};
  EXPECT_NEAR(packingFraction(p, box(Vec3{2 * d, 1 * d, 3 * d} + o, Vec3{5 * d, 6 * d, 5 * d} + o)), phi, tol);
  // Not a whole number of cells: a different value (the measure is not a constant).
  EXPECT_GT(std::abs(packingFraction(p, box({2 * d, 2 * d, 2 * d}, {4.3 * d, 4.3 * d, 4.3 * d})) - phi), 1e-3);
}

TEST(BedHeight, SimpleCubicLatticeLayers) {
  const double d = 2e-3;
  const int layers = 5;
  const ParticleStore p = cubicLattice(6, layers, d);
  const Vec3 g{0, 0, -9.81};

  // Slices one diameter thick line up with the layers: every slice but the
  // empty one above holds one full layer, so the half-density level is the
  // top of the top layer, L d, up to round-off.
  BedHeight b = bedHeight(p, g, d);
  EXPECT_NEAR(b.bottom, 0.0, 1e-15);
  EXPECT_NEAR(b.height, layers * d, 1e-9 * d);
  EXPECT_NEAR(b.solidVolume, layers * 36 * kPiRef * d * d * d / 6, 1e-12 * b.solidVolume);

  // Thin slices (d/20) resolve the layering: the solid area at height u above
  // a layer's centre is proportional to r^2 - u^2, whose median over a layer
  // is at |u| = r/2, i.e. 3/4 of the peak. Half of that is reached at
  // u = sqrt(5/8) r in the top layer, so the level is
  //   L d - (1 - sqrt(5/8)) d/2 = L d - 0.105 d,
  // within d/8 of L d (the volume-equivalent flat surface). Slicing moves
  // the crossing by less than one slice (d/20).
  const double slice = d / 20;
  b = bedHeight(p, g, slice);
  const double expected = layers * d - (1 - std::sqrt(5.0 / 8.0)) * d / 2;
  EXPECT_NEAR(b.height, expected, slice);
  EXPECT_NEAR(b.height, layers * d, d / 8);
  EXPECT_LT(b.height, layers * d);  // the crossing lies inside the top layer
}

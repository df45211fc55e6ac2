// Dense random packing of equal spheres in an ellipsoid (shape/random_packing.hpp),
// the sphere layout of `packing:` bonded grains. Checked independently of
// the builder's own containment test: every sphere's surface, sampled in
// 2,000 directions, lies inside the ellipsoid (x/a)^2 + (y/b)^2 + (z/c)^2 <= 1;
// no two spheres overlap; the packing is dense (a random packing of equal
// spheres in a container many spheres across fills well over half of it,
// bulk random close packing 0.64); the mass properties are the exact sum
// of the spheres; the same seed gives the same packing.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "grist/core/constants.hpp"
#include "grist/core/error.hpp"
#include "grist/geometry/stl_reader.hpp"
#include "grist/shape/random_packing.hpp"

using namespace grist;

namespace {

/// Largest (x/a)^2 + (y/b)^2 + (z/c)^2 over the sphere's surface, sampled
/// on a Fibonacci sphere of n directions, in the ellipsoid's frame.
double worstSurfacePoint(const SphereElement& s, double a, double b, double c, int n = 2000) {
  double worst = 0;
  const double golden = kPi * (3 - std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {
    const double z = 1 - (2 * k + 1.0) / n, rho = std::sqrt(1 - z * z), phi = golden * k;
    const Vec3 p = s.centre + Vec3{rho * std::cos(phi), rho * std::sin(phi), z} * s.radius;
    worst = std::max(worst, p.x * p.x / (a * a) + p.y * p.y / (b * b) + p.z * p.z / (c * c));
  }
  return worst;
}

/// A closed box of half-sides a, b, c, centred on the origin, outward normals.
TriangleMesh boxMesh(double a, double b, double c) {
  TriangleMesh m;
  for (int k = 0; k < 8; ++k) m.vertices.push_back({k & 1 ? a : -a, k & 2 ? b : -b, k & 4 ? c : -c});
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({static_cast<std::uint32_t>(q[0]), static_cast<std::uint32_t>(q[1]),
                           static_cast<std::uint32_t>(q[2])});
    m.triangles.push_back({static_cast<std::uint32_t>(q[0]), static_cast<std::uint32_t>(q[2]),
                           static_cast<std::uint32_t>(q[3])});
  }
  return m;
}

/// The octahedron |x|/a + |y|/b + |z|/c <= 1: its bounding box holds much
/// that is outside it, so the inside test matters.
TriangleMesh octahedron(double a, double b, double c) {
  TriangleMesh m;
  m.vertices = {{a, 0, 0}, {-a, 0, 0}, {0, b, 0}, {0, -b, 0}, {0, 0, c}, {0, 0, -c}};
  for (std::uint32_t x : {0u, 1u})
    for (std::uint32_t y : {2u, 3u})
      for (std::uint32_t z : {4u, 5u}) {
        // Outward winding: an odd number of negative signs flips it.
        const bool flip = ((x == 1) + (y == 3) + (z == 5)) % 2 == 1;
        m.triangles.push_back(flip ? std::array<std::uint32_t, 3>{x, z, y} : std::array<std::uint32_t, 3>{x, y, z});
      }
  return m;
}

}  // namespace

TEST(RandomPacking, SpheresLieInsideANonConvexBoundingBoxShape) {
  // Every sphere of the octahedron packing is at least r inside each of
  // its eight face planes n . x <= 1 / |(1/a, 1/b, 1/c)|.
  const double d = 1e-3, r = d / 2, a = 8e-3, b = 6e-3, c = 5e-3;
  const TriangleMesh o = octahedron(a, b, c);
  ASSERT_TRUE(isClosed(o));
  const RandomPackingResult p = randomMeshPacking(o, d, 4, 4000);
  ASSERT_GT(p.bodySpheres.size(), 30u);
  const double k = 1 / std::sqrt(1 / (a * a) + 1 / (b * b) + 1 / (c * c));  // face distance from the centre
  double slack = 1;
  for (const auto& e : p.bodySpheres) {
    const double reach = (std::abs(e.centre.x) / a + std::abs(e.centre.y) / b + std::abs(e.centre.z) / c) * k;
    slack = std::min(slack, k - reach - r);
  }
  EXPECT_GE(slack, -1e-9 * r) << "a sphere pokes out of the octahedron";
  std::printf("octahedron: %zu spheres, solid fraction %.3f\n", p.bodySpheres.size(), p.solidFraction);
}

TEST(RandomPacking, SpheresLieInsideAClosedSurfaceAndApart) {
  // A 10 x 6 x 4 mm box of 1 mm spheres: inside means every centre at least
  // r from each face, exactly.
  const double d = 1e-3, r = d / 2, a = 5e-3, b = 3e-3, c = 2e-3;
  const TriangleMesh box = boxMesh(a, b, c);
  ASSERT_TRUE(isClosed(box));
  const RandomPackingResult p = randomMeshPacking(box, d, 2, 4000);
  const auto& s = p.bodySpheres;
  ASSERT_GT(s.size(), 60u);
  double slack = 1;
  for (const auto& e : s) {
    const double gap = std::min({a - std::abs(e.centre.x), b - std::abs(e.centre.y), c - std::abs(e.centre.z)}) - r;
    slack = std::min(slack, gap);
  }
  EXPECT_GE(slack, -1e-9 * r) << "a sphere pokes out of the box";
  EXPECT_LT(slack, 1e-3 * r) << "the packing reaches the faces";
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j)
      ASSERT_GE(norm(s[i].centre - s[j].centre), d) << "spheres " << i << " and " << j << " overlap";
  EXPECT_GT(p.solidFraction, 0.45);
  EXPECT_LE(p.solidFraction, 0.64);
  std::printf("box: %zu spheres, solid fraction %.3f, %d sweeps\n", s.size(), p.solidFraction, p.iterations);
  TriangleMesh open = box;
  open.triangles.pop_back();
  EXPECT_THROW(randomMeshPacking(open, d, 2, 4000), Error);
  EXPECT_THROW(randomMeshPacking(box, 5e-3, 2, 4000), Error) << "a 5 mm sphere fits nowhere in a 4 mm slab";
}

TEST(RandomPacking, SpheresLieInsideTheEllipsoidAndApart) {
  // A maize kernel 12 x 8 x 5 mm of 1.1 mm spheres (docs/scenario.md).
  const double L = 12e-3, W = 8e-3, H = 5e-3, d = 1.1e-3;
  const RandomPackingResult p = randomEllipsoidPacking(L, W, H, d, 1, 4000);
  const auto& s = p.bodySpheres;
  ASSERT_GT(s.size(), 100u);
  double worst = 0, nearest = 1;
  for (const auto& e : s) {
    EXPECT_DOUBLE_EQ(e.radius, d / 2);
    const double w = worstSurfacePoint(e, L / 2, W / 2, H / 2);
    worst = std::max(worst, w);
    nearest = std::min(nearest, 1 - w);
  }
  EXPECT_LE(worst, 1 + 1e-9) << "a sphere pokes out of the ellipsoid";
  EXPECT_LT(nearest, 1e-3) << "the packing reaches the surface";
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j)
      ASSERT_GE(norm(s[i].centre - s[j].centre), d) << "spheres " << i << " and " << j << " overlap";
  std::printf("%zu spheres, solid fraction %.3f, %d sweeps\n", s.size(), p.solidFraction, p.iterations);
}

TEST(RandomPacking, DenseWhereManySpheresAcross) {
  // 12 x 10 x 8 diameters: the wall layer costs some percent of the bulk
  // random packing (0.60-0.64).
  const double d = 1e-3;
  const RandomPackingResult p = randomEllipsoidPacking(12 * d, 10 * d, 8 * d, d, 3, 4000);
  std::printf("%zu spheres, solid fraction %.3f, %d sweeps\n", p.shape.spheres.size(), p.solidFraction,
              p.iterations);
  EXPECT_GT(p.solidFraction, 0.50);
  EXPECT_LE(p.solidFraction, 0.64);
}

TEST(RandomPacking, ExactMassPropertiesAndSameSeedSamePacking) {
  const double d = 1e-3;
  const RandomPackingResult a = randomEllipsoidPacking(8 * d, 6 * d, 4 * d, d, 5, 4000);
  const RandomPackingResult b = randomEllipsoidPacking(8 * d, 6 * d, 4 * d, d, 5, 4000);
  const RandomPackingResult c = randomEllipsoidPacking(8 * d, 6 * d, 4 * d, d, 6, 4000);
  const double n = static_cast<double>(a.shape.spheres.size());
  EXPECT_EQ(a.shape.properties.method, "disjoint");
  EXPECT_NEAR(a.shape.properties.volume, n * kPi / 6 * d * d * d, 1e-12 * n * d * d * d);
  EXPECT_NEAR(a.solidFraction, n * (d * d * d) / (8 * 6 * 4 * d * d * d), 1e-12);
  ASSERT_EQ(a.shape.spheres.size(), b.shape.spheres.size());
  for (std::size_t i = 0; i < a.shape.spheres.size(); ++i) {
    EXPECT_EQ(a.shape.spheres[i].centre.x, b.shape.spheres[i].centre.x);
    EXPECT_EQ(a.shape.spheres[i].centre.z, b.shape.spheres[i].centre.z);
  }
  bool differs = c.shape.spheres.size() != a.shape.spheres.size();
  for (std::size_t i = 0; !differs && i < a.shape.spheres.size(); ++i)
    differs = a.shape.spheres[i].centre.x != c.shape.spheres[i].centre.x;
  EXPECT_TRUE(differs) << "another seed, another packing";
}

TEST(RandomPacking, RefusesSpheresThatDoNotFitOrAreTooMany) {
  EXPECT_THROW(randomEllipsoidPacking(12e-3, 8e-3, 5e-3, 5e-3, 1, 4000), Error);
  try {
    randomEllipsoidPacking(12e-3, 8e-3, 5e-3, 0.2e-3, 1, 4000);
    FAIL() << "about 20,000 spheres must be refused";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().key, "sphere_diameter");
  }
}

// Multi-sphere templates: the axisymmetric (seed 004) and triaxial (seed 000
// Table 1) builders, scaling, STL reading and packing, and the scenario keys.
// Fidelity numbers printed here are the ones quoted in docs/shapes.md.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>

#include "grist/core/constants.hpp"
#include "grist/core/error.hpp"
#include "grist/geometry/stl_reader.hpp"
#include "grist/io/yaml_reader.hpp"
#include "grist/shape/clump_shape.hpp"
#include "grist/shape/shape_spec.hpp"

using namespace grist;
namespace fs = std::filesystem;

namespace {

double relErr(double a, double b) { return std::abs(a - b) / std::abs(b); }

void report(const std::string& name, const ClumpShape& c) {
  std::cout << name << ": " << c.spheres.size() << " spheres, volume/target " << c.properties.volume / c.targetVolume
            << ", area/target " << c.area / c.targetArea << ", extents " << c.extent.x << " " << c.extent.y << " "
            << c.extent.z << " (target " << c.targetExtent.x << " " << c.targetExtent.y << " " << c.targetExtent.z
            << ") m\n";
}

// Largest value of f over points on each sphere's surface (Fibonacci lattice).
double maxOverSurfaces(const std::vector<SphereElement>& spheres, const std::function<double(const Vec3&)>& f) {
  double worst = -1e300;
  const int n = 4000;
  for (const auto& s : spheres)
    for (int i = 0; i < n; ++i) {
      const double z = 1 - (2 * i + 1.0) / n, rho = std::sqrt(1 - z * z), phi = i * 2.399963229728653;
      worst = std::max(worst, f(s.centre + Vec3{rho * std::cos(phi), rho * std::sin(phi), z} * s.radius));
    }
  return worst;
}

// --- meshes written by the tests ---

struct Tri {
  Vec3 a, b, c;
};

// Orient each facet outwards (the bodies here are convex about `inner`).
std::vector<Tri> outward(std::vector<Tri> t, const Vec3& inner) {
  for (auto& f : t)
    if (dot(cross(f.b - f.a, f.c - f.a), (f.a + f.b + f.c) / 3.0 - inner) < 0) std::swap(f.b, f.c);
  return t;
}

std::vector<Tri> boxFacets(const Vec3& size) {
  std::vector<Tri> t;
  const auto v = [&](int i, int j, int k) { return Vec3{i * size.x, j * size.y, k * size.z}; };
  for (int a = 0; a < 3; ++a)
    for (int side = 0; side < 2; ++side) {
      Vec3 q[4];
      for (int c = 0; c < 4; ++c) {
        int idx[3];
        idx[a] = side;
        idx[(a + 1) % 3] = (c == 1 || c == 2);
        idx[(a + 2) % 3] = (c >= 2);
        q[c] = v(idx[0], idx[1], idx[2]);
      }
      t.push_back({q[0], q[1], q[2]});
      t.push_back({q[0], q[2], q[3]});
    }
  return outward(t, size * 0.5);
}

// A closed surface of revolution about x from a profile (x_i, rho_i) with
// rho = 0 at both ends.
std::vector<Tri> revolution(const std::vector<std::pair<double, double>>& profile, int segments) {
  std::vector<Tri> t;
  const auto p = [&](std::size_t i, int j) {
    const double phi = 2 * kPi * (j % segments) / segments;  // the seam closes exactly
    return Vec3{profile[i].first, profile[i].second * std::cos(phi), profile[i].second * std::sin(phi)};
  };
  for (std::size_t i = 0; i + 1 < profile.size(); ++i)
    for (int j = 0; j < segments; ++j) {
      if (profile[i].second > 0) t.push_back({p(i, j), p(i, j + 1), p(i + 1, j + 1)});
      if (profile[i + 1].second > 0) t.push_back({p(i, j), p(i + 1, j + 1), p(i + 1, j)});
    }
  const Vec3 mid{0.5 * (profile.front().first + profile.back().first), 0, 0};
  return outward(t, mid);
}

std::vector<Tri> capsuleFacets(double radius, double cylinder, int rings, int segments) {
  std::vector<std::pair<double, double>> prof;
  for (int i = 0; i <= rings; ++i) {  // left cap
    const double th = kPi / 2 * (1 - static_cast<double>(i) / rings);
    prof.emplace_back(-0.5 * cylinder - radius * std::sin(th), i == 0 ? 0.0 : radius * std::cos(th));
  }
  for (int i = 0; i <= rings; ++i) {  // right cap
    const double th = kPi / 2 * static_cast<double>(i) / rings;
    prof.emplace_back(0.5 * cylinder + radius * std::sin(th), i == rings ? 0.0 : radius * std::cos(th));
  }
  return revolution(prof, segments);
}

void writeAscii(const std::string& path, const std::vector<Tri>& t) {
  std::ofstream o(path);
  o.precision(17);
  o << "solid test\n";
  for (const auto& f : t) {
    o << "  facet normal 0 0 0\n    outer loop\n";
    for (const Vec3& v : {f.a, f.b, f.c}) o << "      vertex " << v.x << " " << v.y << " " << v.z << "\n";
    o << "    endloop\n  endfacet\n";
  }
  o << "endsolid test\n";
}

void writeBinary(const std::string& path, const std::vector<Tri>& t, const std::string& header = "binary test",
                 std::size_t keep = SIZE_MAX) {
  std::ofstream o(path, std::ios::binary);
  char h[80] = {};
  std::memcpy(h, header.data(), std::min<std::size_t>(80, header.size()));
  o.write(h, 80);
  const auto n = static_cast<std::uint32_t>(t.size());
  o.write(reinterpret_cast<const char*>(&n), 4);
  for (std::size_t i = 0; i < std::min(keep, t.size()); ++i) {
    float buf[12] = {};
    const Vec3 v[3] = {t[i].a, t[i].b, t[i].c};
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) buf[3 + 3 * k + c] = static_cast<float>(v[k][c]);
    o.write(reinterpret_cast<const char*>(buf), 48);
    const std::uint16_t attr = 0;
    o.write(reinterpret_cast<const char*>(&attr), 2);
  }
}

fs::path tempDir() { return fs::temp_directory_path() / ("grist_shape_test_" + std::to_string(::getpid())); }

std::string tempPath(const std::string& name) {
  fs::create_directories(tempDir());
  return (tempDir() / name).string();
}

// Remove the files written by the tests when they are done.
struct TempCleanup : testing::Environment {
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(tempDir(), ec);
  }
};
[[maybe_unused]] testing::Environment* const kCleanup = testing::AddGlobalTestEnvironment(new TempCleanup);

Error expectError(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no grist::Error";
  return Error("none");
}

}  // namespace

// --- axisymmetric: the seed 004 rice grain ---

TEST(ClumpShapes, AxisymmetricRiceGrainOfSeed004) {
  const double L = 6.75e-3, s = 3.5, d = L / s, a = L / 2, b = d / 2;
  const ClumpShape c = axisymmetricClump(L, d, 11);
  ASSERT_EQ(c.spheres.size(), 11u);
  EXPECT_LT(relErr(c.extent.x, L), 1e-12);  // the chain spans exactly the length
  EXPECT_LT(relErr(c.extent.y, d), 1e-12);
  double rmax = 0;
  for (const auto& e : c.spheres) {
    rmax = std::max(rmax, e.radius);
    EXPECT_EQ(e.centre.y, 0.0);
    EXPECT_EQ(e.centre.z, 0.0);
  }
  EXPECT_DOUBLE_EQ(rmax, d / 2);
  EXPECT_EQ(c.spheres[5].centre.x, 0.0);  // the central sphere
  EXPECT_DOUBLE_EQ(c.spheres[5].radius, d / 2);
  // Inside the ellipsoid, and each the largest there: its radius equals the
  // distance from its centre to a densely sampled meridian ellipse.
  EXPECT_LE(maxOverSurfaces(c.spheres, [&](const Vec3& p) { return p.x * p.x / (a * a) + (p.y * p.y + p.z * p.z) / (b * b); }),
            1 + 1e-9);
  for (const auto& e : c.spheres) {
    double dmin = 1e300;
    for (int i = 0; i <= 200000; ++i) {
      const double t = kPi * i / 200000;
      dmin = std::min(dmin, std::hypot(a * std::cos(t) - e.centre.x, b * std::sin(t)));
    }
    EXPECT_NEAR(e.radius, dmin, 1e-7 * b) << "sphere at x = " << e.centre.x;
  }
  // Fidelity (docs/shapes.md): an inscribed chain is a little smaller than the ellipsoid.
  report("seed 004 rice, axisymmetric 11 spheres, s = 3.5", c);
  const double vr = c.properties.volume / c.targetVolume, ar = c.area / c.targetArea;
  EXPECT_GT(vr, 0.93);
  EXPECT_LT(vr, 0.96);
  EXPECT_GT(ar, 0.98);
  EXPECT_LT(ar, 1.0);
  EXPECT_NEAR(c.targetVolume, 4.0 / 3.0 * kPi * a * b * b, 1e-15);
  EXPECT_EQ(c.referenceSize, L);
  // Principal frame: symmetry axis x, two equal moments, centroid at the origin.
  EXPECT_NEAR(c.properties.principalMoments.y, c.properties.principalMoments.z, 1e-12 * c.properties.principalMoments.z);
  EXPECT_EQ(norm(c.properties.centroid), 0.0);
}

TEST(ClumpShapes, AxisymmetricSuperellipsoid) {
  const double L = 6e-3, d = 2e-3, a = L / 2, b = d / 2, e = 3;
  const ClumpShape c = axisymmetricClump(L, d, 9, e);
  EXPECT_LT(relErr(c.extent.x, L), 1e-9);
  EXPECT_LT(relErr(c.extent.y, d), 1e-12);
  EXPECT_LE(maxOverSurfaces(c.spheres,
                            [&](const Vec3& p) {
                              return std::pow(std::abs(p.x) / a, e) + std::pow(std::hypot(p.y, p.z) / b, e);
                            }),
            1 + 1e-9);
  // Volume of the superellipsoid by quadrature of its profile.
  double v = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double x = (i + 0.5) / n * a;
    v += kPi * b * b * std::pow(1 - std::pow(x / a, e), 2 / e) * (a / n);
  }
  EXPECT_LT(relErr(c.targetVolume, 2 * v), 1e-6);
  EXPECT_LT(c.properties.volume, c.targetVolume);
  EXPECT_THROW(axisymmetricClump(L, d, 10), Error);        // even count
  EXPECT_THROW(axisymmetricClump(L, d, 9, 1.5), Error);    // cusped tips
  EXPECT_THROW(axisymmetricClump(L, 1.2 * L, 9), Error);   // oblate
}

// --- triaxial: corn and rice of seed 000 Table 1 ---

TEST(ClumpShapes, TriaxialCornAndRiceOfSeed000) {
  struct Grain {
    const char* name;
    double L, W, H;
    int count;
    double minRatio, maxRatio;  // measured 0.892 (corn) and 0.850 (rice), +-0.02
  };
  for (const Grain& g : {Grain{"corn", 10.65e-3, 7.85e-3, 4.88e-3, 21, 0.87, 0.92},
                         Grain{"rice", 6.38e-3, 1.91e-3, 1.51e-3, 21, 0.83, 0.88}}) {
    SCOPED_TRACE(g.name);
    const ClumpShape c = triaxialClump(g.L, g.W, g.H, g.count);
    ASSERT_EQ(c.spheres.size(), static_cast<std::size_t>(g.count));
    report(std::string("seed 000 ") + g.name + ", triaxial", c);
    // The extremal spheres touch the six tips: extents are exact.
    EXPECT_LT(relErr(c.extent.x, g.L), 1e-9);
    EXPECT_LT(relErr(c.extent.y, g.W), 1e-9);
    EXPECT_LT(relErr(c.extent.z, g.H), 1e-9);
    const double A = g.L / 2, B = g.W / 2, C = g.H / 2;
    EXPECT_LE(maxOverSurfaces(c.spheres,
                              [&](const Vec3& p) { return p.x * p.x / (A * A) + p.y * p.y / (B * B) + p.z * p.z / (C * C); }),
              1 + 1e-9);
    const double vr = c.properties.volume / c.targetVolume;
    EXPECT_GT(vr, g.minRatio);
    EXPECT_LT(vr, g.maxRatio);
    EXPECT_LT(c.area / c.targetArea, 1.0);
    EXPECT_GT(c.area / c.targetArea, 0.9);
    // Symmetric: centroid at the origin, moments ascending along x, y, z.
    const Vec3 I = c.properties.principalMoments;
    EXPECT_LT(I.x, I.y);
    EXPECT_LT(I.y, I.z);
  }
  // Ellipsoid area (Legendre's form) against the sphere and the prolate closed form.
  EXPECT_NEAR(ellipsoidArea(2, 2, 2), 16 * kPi, 1e-12);
  const double a = 3, b = 1, ecc = std::sqrt(1 - b * b / (a * a));
  EXPECT_NEAR(ellipsoidArea(a, b, b), 2 * kPi * b * b * (1 + a / (b * ecc) * std::asin(ecc)), 1e-12);
  EXPECT_THROW(triaxialClump(5e-3, 6e-3, 4e-3, 9), Error);  // width > length
}

// --- scaling ---

TEST(ClumpShapes, ScalingLaws) {
  const ClumpShape c = axisymmetricClump(6.75e-3, 6.75e-3 / 3.5, 11);
  const double f = 1.0 / 0.93;
  const ClumpShape s = scaled(c, f);
  EXPECT_LT(relErr(s.properties.volume, c.properties.volume * f * f * f), 1e-14);
  for (int a = 0; a < 3; ++a)
    EXPECT_LT(relErr(s.properties.principalMoments[a], c.properties.principalMoments[a] * std::pow(f, 5)), 1e-14);
  EXPECT_LT(relErr(s.extent.x, c.extent.x * f), 1e-14);
  EXPECT_LT(relErr(s.area, c.area * f * f), 1e-14);
  EXPECT_LT(relErr(s.referenceSize, c.referenceSize * f), 1e-14);
  // The scaled spheres have exactly the scaled properties.
  const MassProperties p = unionMassProperties(s.spheres);
  EXPECT_LT(relErr(p.volume, s.properties.volume), 1e-12);
  EXPECT_LT(relErr(p.principalMoments.y, s.properties.principalMoments.y), 1e-12);
  EXPECT_THROW(scaled(c, -1), Error);
}

// --- STL ---

TEST(StlReader, AsciiAndBinaryBoxRoundTrip) {
  const auto box = boxFacets({20, 10, 8});  // millimetres, exact in float
  const std::string ascii = tempPath("box_ascii.stl"), binary = tempPath("box_binary.stl");
  const std::string solidBinary = tempPath("box_solid_header.stl");
  writeAscii(ascii, box);
  writeBinary(binary, box);
  writeBinary(solidBinary, box, "solid exported by a CAD program that writes binary");
  for (const auto& path : {ascii, binary, solidBinary}) {
    SCOPED_TRACE(path);
    const TriangleMesh m = readStl(path, 1e-3);
    EXPECT_EQ(m.vertices.size(), 8u);  // duplicates merged
    EXPECT_EQ(m.triangles.size(), 12u);
    EXPECT_TRUE(isClosed(m));
    EXPECT_NEAR(meshVolume(m), 20e-3 * 10e-3 * 8e-3, 1e-20);
    EXPECT_NEAR(meshArea(m), 2 * (20e-3 * 10e-3 + 20e-3 * 8e-3 + 10e-3 * 8e-3), 1e-18);
  }
  TriangleMesh open = readStl(ascii);
  open.triangles.pop_back();
  EXPECT_FALSE(isClosed(open));
}

TEST(StlReader, BadFilesAreErrors) {
  const auto box = boxFacets({2, 1, 1});
  const std::string empty = tempPath("empty.stl");
  std::ofstream(empty).close();
  Error e = expectError([&] { readStl(empty); });
  EXPECT_NE(std::string(e.what()).find("empty.stl"), std::string::npos);
  EXPECT_NE(std::string(e.what()).find("empty file"), std::string::npos);

  const std::string truncated = tempPath("truncated.stl");
  writeBinary(truncated, box, "binary", 5);
  e = expectError([&] { readStl(truncated); });
  EXPECT_EQ(e.where().key, "facet 5");
  EXPECT_NE(e.found().find("truncated"), std::string::npos);

  // NaN in an ASCII file: the line of the vertex. In a binary one: the facet.
  std::vector<Tri> bad = box;
  bad[3].b.y = std::nan("");
  const std::string nanAscii = tempPath("nan_ascii.stl"), nanBinary = tempPath("nan_binary.stl");
  writeAscii(nanAscii, bad);
  writeBinary(nanBinary, bad);
  e = expectError([&] { readStl(nanAscii); });
  EXPECT_EQ(e.where().key, "facet 3");
  EXPECT_EQ(e.where().line, 1 + 3 * 7 + 4);  // "solid", 3 facets of 7 lines, then the second vertex
  e = expectError([&] { readStl(nanBinary); });
  EXPECT_EQ(e.where().key, "facet 3");
  EXPECT_NE(e.expected().find("finite"), std::string::npos);

  // Degenerate facet: a repeated vertex.
  std::vector<Tri> flat = box;
  flat[7].c = flat[7].a;
  const std::string degAscii = tempPath("degenerate_ascii.stl"), degBinary = tempPath("degenerate_binary.stl");
  writeAscii(degAscii, flat);
  writeBinary(degBinary, flat);
  e = expectError([&] { readStl(degAscii); });
  EXPECT_EQ(e.where().key, "facet 7");
  EXPECT_EQ(e.where().line, 2 + 7 * 7);
  EXPECT_EQ(expectError([&] { readStl(degBinary); }).where().key, "facet 7");

  // A broken ASCII file (not binary either) reports its line.
  const std::string broken = tempPath("broken.stl");
  std::ofstream(broken) << "solid x\n  facet normal 0 0 1\n    outer lop\n";
  e = expectError([&] { readStl(broken); });
  EXPECT_EQ(e.where().line, 3);
  EXPECT_NE(e.found().find("lop"), std::string::npos);
  EXPECT_THROW(readStl(tempPath("does_not_exist.stl")), Error);
}

TEST(StlReader, HundredThousandTrianglesLoad) {
  std::vector<std::pair<double, double>> prof;
  const int rings = 160;
  for (int i = 0; i <= rings; ++i)
    prof.emplace_back(-std::cos(kPi * i / rings), i == 0 || i == rings ? 0.0 : std::sin(kPi * i / rings));
  const auto sphere = revolution(prof, 320);
  ASSERT_GT(sphere.size(), 100000u);
  const std::string path = tempPath("sphere_100k.stl");
  writeBinary(path, sphere);
  // No timing assertion (CI machines are shared): the load speed is in bench/.
  const TriangleMesh m = readStl(path);
  EXPECT_EQ(m.triangles.size(), sphere.size());
  EXPECT_TRUE(isClosed(m));
  EXPECT_LT(relErr(meshVolume(m), 4.0 / 3.0 * kPi), 1e-3);
}

TEST(StlPacking, BoxAndCapsule) {
  // A capsule is itself a union of spheres on its axis: the packing should
  // fill nearly all of it. A box has corners no sphere reaches.
  const double R = 1e-3, cyl = 3e-3;
  TriangleMesh capsule;
  {
    const std::string p = tempPath("capsule.stl");
    writeBinary(p, capsuleFacets(R, cyl, 24, 96));
    capsule = readStl(p);
  }
  const ClumpShape c = stlClump(capsule, 12, 0, 0.5);
  report("capsule 5 x 2 mm, stl 12 spheres", c);
  EXPECT_EQ(c.spheres.size(), 12u);
  EXPECT_GT(c.properties.volume / c.targetVolume, 0.95);
  EXPECT_LE(c.properties.volume, c.targetVolume * (1 + 1e-9));
  EXPECT_NEAR(c.extent.x, c.targetExtent.x, 0.05 * c.targetExtent.x);
  EXPECT_LE(c.extent.y, c.targetExtent.y * (1 + 1e-9));
  EXPECT_NEAR(c.extent.y, c.targetExtent.y, 0.02 * c.targetExtent.y);

  TriangleMesh box;
  {
    const std::string p = tempPath("box_pack.stl");
    writeAscii(p, boxFacets({8e-3, 4e-3, 3e-3}));
    box = readStl(p);
  }
  const ClumpShape b = stlClump(box, 30, 0, 0.5);
  report("box 8 x 4 x 3 mm, stl 30 spheres", b);
  const double vr = b.properties.volume / b.targetVolume;
  EXPECT_GT(vr, 0.70);
  EXPECT_LT(vr, 1.0);
  for (int a = 0; a < 3; ++a) EXPECT_LE(b.extent[a], b.targetExtent[a] * (1 + 1e-9));
  EXPECT_NEAR(b.targetExtent.x, 8e-3, 0.02 * 8e-3);  // principal x is (nearly) the box's long side
  // min_radius above every inscribed sphere is an error naming the key.
  EXPECT_EQ(expectError([&] { stlClump(box, 5, 2e-3, 0.5); }).where().key, "min_radius");
  TriangleMesh openBox = box;
  openBox.triangles.pop_back();
  EXPECT_THROW(stlClump(openBox, 5, 0, 0.5), Error);
}

// --- scenario keys ---

namespace {
ClumpTemplateSpec parseTemplate(const std::string& yaml, const std::string& file = "shapes.yaml") {
  const YamlReader root = YamlReader::fromString(yaml, file);
  const YamlReader t = root.child("particles").child(root.child("particles").keys().front());
  ClumpTemplateSpec s = parseMultisphere(t);
  t.finish({"material", "shape"});
  return s;
}
int lineOf(const std::string& text, const std::string& needle) {
  const auto p = text.find(needle);
  return p == std::string::npos ? -1 : 1 + static_cast<int>(std::count(text.begin(), text.begin() + p, '\n'));
}
}  // namespace

TEST(ShapeSpec, ParsesTheForms) {
  const ClumpTemplateSpec rice = parseTemplate(R"(particles:
  rice:
    material: grain
    shape: multisphere
    axisymmetric: {length: {distribution: uniform, min: 6.2e-3, max: 7.3e-3}, aspect_ratio: 3.5, spheres: 11}
    grain_mass: 2.0e-5
)");
  EXPECT_EQ(rice.shape.spheres.size(), 11u);
  EXPECT_NEAR(rice.shape.referenceSize, 6.75e-3, 1e-15);
  EXPECT_NEAR(rice.shape.extent.y, 6.75e-3 / 3.5, 1e-15);
  EXPECT_EQ(rice.size.kind(), SizeDistribution::Kind::Uniform);
  EXPECT_TRUE(rice.densityFromGrainMass);
  // Density = grain mass / number-mean volume (volume ~ D^3, D uniform).
  const double meanCube = (std::pow(7.3e-3, 4) - std::pow(6.2e-3, 4)) / (4 * 1.1e-3);
  EXPECT_NEAR(rice.derivedDensity(), 2.0e-5 / (rice.shape.properties.volume * meanCube / std::pow(6.75e-3, 3)),
              1e-9 * rice.derivedDensity());

  const ClumpTemplateSpec list = parseTemplate(
      "particles:\n  p: {material: g, shape: multisphere, spheres: [[0, 0, 0, 1.0e-3], [0, 0, 1.5e-3, 1.0e-3]]}\n");
  EXPECT_EQ(list.shape.spheres.size(), 2u);
  EXPECT_NEAR(list.shape.spheres[0].centre.x, -0.75e-3, 1e-15);  // principal frame: the pair lies along x
  EXPECT_NEAR(list.shape.referenceSize, 3.5e-3, 1e-15);
  EXPECT_EQ(list.size.kind(), SizeDistribution::Kind::Fixed);
  EXPECT_FALSE(list.densityFromGrainMass);

  const ClumpTemplateSpec corn = parseTemplate(
      "particles:\n  corn: {material: g, shape: multisphere, triaxial: {length: 10.65e-3, width: 7.85e-3, height: "
      "4.88e-3, spheres: 9}}\n");
  EXPECT_NEAR(corn.shape.extent.y, 7.85e-3, 1e-12);

  // STL relative to the scenario file's directory, in millimetres.
  const std::string stl = tempPath("grain_mm.stl");
  writeBinary(stl, capsuleFacets(1, 3, 12, 48));
  const std::string scenario = (fs::path(stl).parent_path() / "scenario.yaml").string();
  const ClumpTemplateSpec g = parseTemplate(
      "particles:\n  g: {material: m, shape: multisphere, stl: {file: grain_mm.stl, scale: 1.0e-3, spheres: 8, "
      "min_radius: 0.2e-3, fidelity: 0.3}}\n",
      scenario);
  EXPECT_EQ(g.shape.spheres.size(), 8u);
  EXPECT_NEAR(g.shape.targetExtent.x, 5e-3, 1e-6);
  for (const auto& e : g.shape.spheres) EXPECT_GE(e.radius, 0.2e-3);
}

TEST(ShapeSpec, ErrorsNameTheKey) {
  struct Case {
    std::string yaml, key, needle, expected;
  };
  const std::string head = "particles:\n  rice:\n    material: grain\n    shape: multisphere\n";
  const std::vector<Case> cases = {
      {head + "    axisymmetric: {length: 6.75e-3, aspect_ratio: 3.5, spheres: 11}\n    triaxial: {length: 6e-3, "
              "width: 2e-3, height: 1e-3, spheres: 5}\n",
       "particles.rice.triaxial", "triaxial:", "exactly one of"},
      {head + "    axisymmetric:\n      length: 6.75e-3\n      aspect_ratio: 3.5\n", "particles.rice.axisymmetric.spheres",
       "axisymmetric:", "the required key 'spheres'"},
      {head + "    spheres: [[0, 0, 0, 1.0e-3], [1.0e-3, 0, 0, -5.0e-4]]\n", "particles.rice.spheres[1][3]", "spheres:",
       "a positive radius"},
      {head + "    axisymmetric: {length: 6.75e-3, aspect_ratio: 3.5, spheres: 10}\n",
       "particles.rice.axisymmetric.spheres", "axisymmetric:", "an odd number"},
      {head + "    axisymmetric: {length: 6.75e-3, aspect_ratio: 3.5, diameter: 2e-3, spheres: 11}\n",
       "particles.rice.axisymmetric.diameter", "axisymmetric:", "either aspect_ratio or diameter"},
      {head + "    axisymmetric: {length: {distribution: uniform, min: 6.2e-3, max: 7.3e-3}, diameter: 2e-3, spheres: 11}\n",
       "particles.rice.axisymmetric.length", "axisymmetric:", "a fixed length"},
      {head + "    axisymmetric: {length: 6.75e-3, aspect_ratio: 3.5, spheres: 11, exponnent: 3}\n",
       "particles.rice.axisymmetric.exponnent", "axisymmetric:", "known keys"},
      {head + "    triaxial: {length: 6e-3, width: 7e-3, height: 1e-3, spheres: 5}\n", "particles.rice.triaxial.width",
       "triaxial:", "length >= width >= height"},
      {head + "    stl: {file: no_such_grain.stl, spheres: 10, min_radius: 0}\n", "particles.rice.stl.file", "stl:",
       "a readable, valid STL file"},
      {head + "    stl: {file: g.stl, spheres: 10, min_radius: 0, fidelity: 1.5}\n", "particles.rice.stl.fidelity",
       "stl:", "in [0, 1]"},
      {head + "    grain_mass: 2e-5\n", "particles.rice", "rice:", "one of the keys spheres"},
      {head + "    packing: {ellipsoid: [6e-3, 2e-3], sphere_diameter: 5e-4}\n", "particles.rice.packing.ellipsoid",
       "packing:", "three positive full axes"},
      {head + "    packing: {ellipsoid: [6e-3, 2e-3, 1e-3], sphere_diameter: 1.2e-3}\n",
       "particles.rice.packing.sphere_diameter", "packing:", "below the smallest axis"},
      {head + "    packing: {ellipsoid: [12e-3, 8e-3, 5e-3], sphere_diameter: 2e-4}\n",
       "particles.rice.packing.sphere_diameter", "packing:", "at most 4000 spheres"},
      {head + "    packing: {ellipsoid: [12e-3, 8e-3, 5e-3], stl: {file: g.stl}, sphere_diameter: 1e-3}\n",
       "particles.rice.packing", "packing:", "exactly one of"},
      {head + "    packing: {stl: {file: no_such_grain.stl}, sphere_diameter: 1e-3}\n",
       "particles.rice.packing.stl.file", "packing:", "a readable, valid STL file"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.yaml);
    const Error e = expectError([&] { parseTemplate(c.yaml); });
    EXPECT_EQ(e.where().file, "shapes.yaml");
    EXPECT_EQ(e.where().key, c.key);
    EXPECT_GE(e.where().line, lineOf(c.yaml, c.needle));
    EXPECT_NE(e.expected().find(c.expected), std::string::npos) << e.what();
  }
}

#include "grist/shape/shape_spec.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "grist/core/constants.hpp"
#include "grist/core/error.hpp"
#include "grist/shape/random_packing.hpp"

namespace grist {

namespace {

std::string num(double v) { return fmt::format("{}", v); }

/// Run a builder; its errors name a parameter, which is reported where that
/// key stands under `node`.
/// Sizes at the ends of the double range (1e308, 1e-300) build a grain whose
/// extent, volume or inertia (~ size^5) is infinite or rounds to 0; such a
/// grain is refused here, where its keys are, and not later as a size
/// without a file or as a body of infinite inverse inertia.
template <class F>
ClumpShape build(const YamlReader& node, F&& f) {
  ClumpShape c;
  try {
    c = f();
  } catch (const Error& e) {
    if (!e.where().file.empty()) throw;
    throw Error(node.locationOf(e.where().key), e.expected(), e.found());
  }
  const MassProperties& p = c.properties;
  const Vec3& I = p.principalMoments;
  const bool finite = std::isfinite(c.referenceSize) && c.referenceSize > 0 && std::isfinite(p.volume) &&
                      p.volume > 0 && isFinite(I) && I.x > 0 && I.y > 0 && I.z > 0;
  if (!finite)
    node.fail("a grain whose size, volume and moments of inertia are finite and non-zero in double precision "
              "(sizes far from 1e-60..1e60 m are out of range)",
              fmt::format("size {} m, volume {} m3, moments [{}, {}, {}] m^5 per unit density", num(c.referenceSize),
                          num(p.volume), num(I.x), num(I.y), num(I.z)));
  return c;
}

// The most spheres a template may have. Building a clump costs time that
// grows faster than its sphere count: the union's mass properties (an
// octree, up to 3e7 cells, each tested against the spheres that cut it), the
// triaxial greedy choice (count x candidates x samples, quadratic) and the
// STL cover. These caps keep the worst case at seconds; the collinear
// axisymmetric chain is exact and cheap, so it may have more.
constexpr long long kMaxAxisymmetricSpheres = 1001;
constexpr long long kMaxTriaxialSpheres = 101;
constexpr long long kMaxListSpheres = 200;
constexpr long long kMaxStlSpheres = 200;
// A random packing's spheres are disjoint: its mass properties are an exact
// sum (no octree), so it may have many more (a finely resolved bonded
// kernel).
constexpr int kMaxPackingSpheres = 4000;

int oddCount(const YamlReader& node, long long maxCount) {
  const YamlReader c = node.child("spheres");
  const long long n = c.asInteger();
  if (n < 3 || n % 2 == 0 || n > maxCount)
    c.fail(fmt::format("an odd number of spheres from 3 to {} (a central sphere and one at each tip)", maxCount),
           fmt::format("{}", n));
  return static_cast<int>(n);
}

ClumpShape parseList(const YamlReader& list) {
  if (!list.isSequence() || list.node().size() == 0)
    list.fail("a non-empty list of spheres [x, y, z, r] in metres", YamlReader::describe(list.node()));
  if (list.node().size() > static_cast<std::size_t>(kMaxListSpheres))
    list.fail(fmt::format("at most {} spheres in a multi-sphere template", kMaxListSpheres),
              fmt::format("{}", list.node().size()));
  std::vector<SphereElement> spheres;
  for (const YamlReader& it : list.items()) {
    if (!it.isSequence() || it.node().size() != 4)
      it.fail("a sphere [x, y, z, r] (4 numbers in metres)", YamlReader::describe(it.node()));
    const YamlReader r = it.item(3);
    const double radius = r.asNumber();
    if (!(radius > 0)) r.fail("a positive radius in metres", num(radius));
    spheres.push_back({{it.item(0).asNumber(), it.item(1).asNumber(), it.item(2).asNumber()}, radius});
  }
  return build(list, [&] { return normalizedClump(std::move(spheres)); });
}

void parseAxisymmetric(const YamlReader& a, ClumpTemplateSpec& spec) {
  a.requireMap("the axisymmetric grain {length, aspect_ratio or diameter, spheres, exponent}");
  a.finish({"length", "aspect_ratio", "diameter", "spheres", "exponent"});
  const SizeDistribution length = SizeDistribution::parse(a.child("length"));
  const bool byRatio = a.has("aspect_ratio"), byDiameter = a.has("diameter");
  if (byRatio && byDiameter)
    a.failKey("diameter", "either aspect_ratio or diameter", "both aspect_ratio and diameter");
  if (!byRatio && !byDiameter) a.fail("aspect_ratio (length / diameter) or diameter", "neither of them");
  const int count = oddCount(a, kMaxAxisymmetricSpheres);
  const double exponent = a.positive("exponent", 2.0);
  if (exponent < 2) a.child("exponent").fail("an exponent >= 2 (below 2 the tips are cusps)", num(exponent));
  const double L = length.meanDiameter();
  double d;
  if (byRatio) {
    const double s = a.positive("aspect_ratio");
    if (!(s > 1)) a.child("aspect_ratio").fail("an aspect ratio length / diameter > 1", num(s));
    d = L / s;
  } else {
    if (length.kind() != SizeDistribution::Kind::Fixed)
      a.child("length").fail("a fixed length when diameter is given (sizes scale the whole grain: give "
                             "aspect_ratio with a size distribution)",
                             length.describe());
    d = a.positive("diameter");
    if (!(d < L)) a.child("diameter").fail(fmt::format("a diameter below the length {} m", num(L)), num(d));
  }
  spec.shape = build(a, [&] { return axisymmetricClump(L, d, count, exponent); });
  spec.size = length;
}

void parseTriaxial(const YamlReader& t, ClumpTemplateSpec& spec) {
  t.requireMap("the triaxial grain {length, width, height, spheres}");
  t.finish({"length", "width", "height", "spheres"});
  const SizeDistribution length = SizeDistribution::parse(t.child("length"));
  const double L = length.meanDiameter(), W = t.positive("width"), H = t.positive("height");
  if (W > L)
    t.child("width").fail(fmt::format("a width <= length = {} m (length >= width >= height)", num(L)), num(W));
  if (H > W || !(H < L))
    t.child("height").fail(fmt::format("a height <= width = {} m and below the length", num(W)), num(H));
  const int count = oddCount(t, kMaxTriaxialSpheres);
  spec.shape = build(t, [&] { return triaxialClump(L, W, H, count); });
  spec.size = length;
}

/// The STL surface of a `file` (relative to the scenario) and `scale` key pair.
TriangleMesh readStlKeys(const YamlReader& s) {
  std::filesystem::path path = s.string("file");
  if (path.is_relative()) path = std::filesystem::path(s.file()).parent_path() / path;
  const double scale = s.positive("scale", 1.0);
  // Only a regular file: a device (/dev/zero) or a FIFO would be read without end.
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st))
    s.child("file").fail("a regular STL file", fmt::format("'{}', which is not a regular file", path.string()));
  try {
    return readStl(path.string(), scale);
  } catch (const Error& e) {
    throw Error(s.locationOf("file"), "a readable, valid STL file", e.what());
  }
}

void parseStl(const YamlReader& s, ClumpTemplateSpec& spec) {
  s.requireMap("the STL grain {file, scale, spheres, min_radius, fidelity}");
  s.finish({"file", "scale", "spheres", "min_radius", "fidelity"});
  const YamlReader countNode = s.child("spheres");
  const long long count = countNode.asInteger();
  if (count < 1 || count > kMaxStlSpheres)
    countNode.fail(fmt::format("a number of spheres from 1 to {}", kMaxStlSpheres), fmt::format("{}", count));
  const YamlReader minNode = s.child("min_radius");
  const double minRadius = minNode.asNumber();
  if (!(minRadius >= 0)) minNode.fail("a minimum sphere radius >= 0 in metres", num(minRadius));
  const double fidelity = s.number("fidelity", 0.5);
  if (!(fidelity >= 0 && fidelity <= 1)) s.child("fidelity").fail("a fidelity in [0, 1]", num(fidelity));
  const TriangleMesh mesh = readStlKeys(s);
  spec.shape = build(s, [&] { return stlClump(mesh, static_cast<int>(count), minRadius, fidelity); });
  spec.size = SizeDistribution::fixed(spec.shape.referenceSize);
}

void parsePacking(const YamlReader& p, ClumpTemplateSpec& spec) {
  p.requireMap("the random packing {ellipsoid: [length, width, height] or stl: {file, scale}, sphere_diameter, seed}");
  p.finish({"ellipsoid", "stl", "sphere_diameter", "seed"});
  const std::string body = p.exactlyOne({"ellipsoid", "stl"});
  const double d = p.positive("sphere_diameter");
  const long long seed = p.integer("seed", 1);
  if (seed < 0) p.child("seed").fail("a whole number >= 0", fmt::format("{}", seed));
  const auto s = static_cast<std::uint64_t>(seed);
  if (body == "ellipsoid") {
    const YamlReader axes = p.child("ellipsoid");
    const std::vector<double> a = axes.asNumbers();
    if (a.size() != 3 || !(a[0] > 0 && a[1] > 0 && a[2] > 0) || !std::isfinite(a[0] + a[1] + a[2]))
      axes.fail("three positive full axes [length, width, height] in metres", YamlReader::describe(axes.node()));
    spec.shape = build(p, [&] { return randomEllipsoidPacking(a[0], a[1], a[2], d, s, kMaxPackingSpheres).shape; });
  } else {
    const YamlReader st = p.child("stl");
    st.requireMap("the STL surface {file, scale}");
    st.finish({"file", "scale"});
    const TriangleMesh mesh = readStlKeys(st);
    // An open surface is an error of the stl block's file, the rest of the packing.
    if (!isClosed(mesh))
      st.child("file").fail("a closed surface (every edge shared by exactly two triangles)",
                            "open edges or non-manifold edges");
    spec.shape = build(p, [&] { return randomMeshPacking(mesh, d, s, kMaxPackingSpheres).shape; });
  }
  spec.size = SizeDistribution::fixed(spec.shape.referenceSize);
}

}  // namespace

double ClumpTemplateSpec::meanVolume() const {
  const double meanCube = size.meanVolume() * 6.0 / kPi;  // E[size^3]
  return shape.properties.volume * meanCube / std::pow(shape.referenceSize, 3);
}

double ClumpTemplateSpec::derivedDensity() const { return grainMass / meanVolume(); }

ClumpTemplateSpec parseMultisphere(const YamlReader& templ) {
  static const std::vector<std::string> kKinds = {"spheres", "axisymmetric", "triaxial", "stl", "packing"};
  std::vector<std::string> present;
  for (const auto& k : kKinds)
    if (templ.has(k)) present.push_back(k);
  if (present.empty())
    templ.fail("a multisphere shape: one of the keys spheres, axisymmetric, triaxial, stl, packing", "none of them");
  if (present.size() > 1)
    templ.failKey(present[1], "exactly one of spheres, axisymmetric, triaxial, stl, packing",
                  fmt::format("both '{}' and '{}'", present[0], present[1]));
  ClumpTemplateSpec spec;
  const std::string& kind = present[0];
  if (kind == "spheres") {
    spec.shape = parseList(templ.child("spheres"));
    spec.size = SizeDistribution::fixed(spec.shape.referenceSize);
  } else if (kind == "axisymmetric") {
    parseAxisymmetric(templ.child("axisymmetric"), spec);
  } else if (kind == "triaxial") {
    parseTriaxial(templ.child("triaxial"), spec);
  } else if (kind == "stl") {
    parseStl(templ.child("stl"), spec);
  } else {
    parsePacking(templ.child("packing"), spec);
  }
  if (templ.has("grain_mass")) {
    spec.densityFromGrainMass = true;
    spec.grainMass = templ.positive("grain_mass");
  }
  return spec;
}

}  // namespace grist

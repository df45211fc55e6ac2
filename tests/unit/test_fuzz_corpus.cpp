// The scenario front end under fuzzing (fuzz/fuzz_scenario.cpp, docs/fuzzing.md):
//  - every kept fuzzer input (tests/fuzz_corpus/) and every seed (fuzz/seeds/)
//    either parses and derives, or fails with a grist::Error in the error
//    format ("FILE:LINE: key 'KEY': expected ..., found ..."); no other
//    exception, no crash;
//  - one regression case per problem the fuzzer found, each asserting that the
//    error names the limit.
// The inputs are read as "fuzz.yaml" from the source tree's root, as the
// fuzzer ran them, so a relative STL path (fuzz/data/tetra_mm.stl) resolves.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "grist/core/error.hpp"
#include "grist/scenario/scenario.hpp"
#include "grist/sim/simulation.hpp"

using namespace grist;
namespace fs = std::filesystem;

namespace {

const std::string kFile = "fuzz.yaml";

// What the fuzz target does: the error message if the input is refused.
std::optional<std::string> check(const std::string& text) {
  fs::current_path(GRIST_SOURCE_DIR);
  try {
    const Scenario s = parseScenario(text, kFile);
    (void)Simulation::derive(s);
    return std::nullopt;
  } catch (const Error& e) {
    return std::string(e.what());
  }
}

// The input must be refused with an error in the format that contains every fragment.
void expectRefused(const std::string& text, const std::vector<std::string>& fragments) {
  std::optional<std::string> msg;
  try {
    msg = check(text);
  } catch (const std::exception& e) {
    FAIL() << "not a grist::Error: " << e.what();
  }
  ASSERT_TRUE(msg.has_value()) << "accepted:\n" << text;
  EXPECT_EQ(msg->rfind(kFile + ":", 0), 0u) << *msg;
  EXPECT_NE(msg->find(": key '"), std::string::npos) << *msg;
  for (const auto& f : fragments) EXPECT_NE(msg->find(f), std::string::npos) << "no '" << f << "' in: " << *msg;
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A small valid scenario; PARTICLES, WALLS and INSERT are replaced per case.
const std::string kBase = R"(simulation: {name: f, seed: 1, timestep: {auto: 0.2}}
materials:
  g: {density: 2500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}
interactions:
  - {between: [g, g], restitution: 0.5, static_friction: 0.5}
particles:
  PARTICLES
WALLS
insert:
  INSERT
stages: [{duration: 0.01}]
)";
const std::string kBead = "b: {material: g, shape: sphere, diameter: 1.0e-3}";
const std::string kInsert = "- {particles: b, count: 10, region: {type: box, min: [0, 0, 0], max: [0.1, 0.1, 0.1]}}";

std::string scenario(const std::string& particles = kBead, const std::string& walls = "",
                     const std::string& insert = kInsert) {
  std::string t = kBase;
  t.replace(t.find("PARTICLES"), 9, particles);
  t.replace(t.find("WALLS"), 5, walls);
  t.replace(t.find("INSERT"), 6, insert);
  return t;
}

std::string clump(const std::string& shape) {
  return std::string("b: {material: g, shape: multisphere, ") + shape + "}";
}

}  // namespace

TEST(FuzzCorpus, BaseScenarioIsValid) {
  const auto msg = check(scenario());
  EXPECT_FALSE(msg.has_value()) << *msg;
}

TEST(FuzzCorpus, EveryInputParsesOrFailsWithAGristError) {
  std::vector<fs::path> files;
  for (const char* dir : {"tests/fuzz_corpus", "fuzz/seeds"})
    for (const auto& e : fs::directory_iterator(fs::path(GRIST_SOURCE_DIR) / dir))
      if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GT(files.size(), 20u);
  std::size_t accepted = 0, refused = 0;
  for (const auto& f : files) {
    const std::string text = readFile(f);
    try {
      const auto msg = check(text);
      if (!msg) {
        ++accepted;
        continue;
      }
      ++refused;
      EXPECT_NE(msg->find(kFile), std::string::npos) << f << ": " << *msg;
      EXPECT_NE(msg->find("key"), std::string::npos) << f << ": " << *msg;
    } catch (const std::exception& e) {
      ADD_FAILURE() << f << ": an exception other than grist::Error: " << e.what();
    } catch (...) {
      ADD_FAILURE() << f << ": a non-standard exception";
    }
  }
  EXPECT_GT(accepted, 0u);
  EXPECT_GT(refused, 0u);
  std::cout << files.size() << " inputs: " << accepted << " accepted, " << refused << " refused\n";
}

// --- regressions: one per problem found by fuzzing (docs/fuzzing.md) ---

TEST(FuzzRegressions, MeshWallStlErrorNamesTheScenarioAndKey) {
  // Was: the STL reader's error, naming only the STL file.
  expectRefused(scenario(kBead, "walls:\n  m: {type: mesh, file: no_such.stl, material: g}"),
                {"key 'walls.m.file'", "a readable, valid STL file", "cannot be opened"});
}

TEST(FuzzRegressions, StlFromADeviceOrFolderIsRefused) {
  // /dev/zero would be read without end; a folder reads as empty.
  expectRefused(scenario(kBead, "walls:\n  m: {type: mesh, file: /dev/zero, material: g}"),
                {"key 'walls.m.file'", "a regular STL file", "not a regular file"});
  expectRefused(scenario(kBead, "walls:\n  m: {type: mesh, file: fuzz, material: g}"),
                {"key 'walls.m.file'", "not a regular file"});
  expectRefused(scenario(clump("stl: {file: /dev/zero, spheres: 4, min_radius: 0}")),
                {"key 'particles.b.stl.file'", "not a regular file"});
}

TEST(FuzzRegressions, AliasBombIsRefusedAtTheNodeLimit) {
  // Nine aliases per level, nine levels: 4e8 nodes from 300 bytes.
  std::string t = "x0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (int k = 1; k <= 9; ++k) {
    const std::string level = std::to_string(k);
    t += "x";
    t += level;
    t += ": &a";
    t += level;
    t += " [";
    for (int j = 0; j < 9; ++j) {
      t += j ? ", *a" : "*a";
      t += std::to_string(k - 1);
    }
    t += "]\n";
  }
  expectRefused(t + scenario(), {"YAML nodes with aliases expanded", "+ 100000"});
}

TEST(FuzzRegressions, AliasCycleIsRefusedAtTheDepthLimit) {
  // An alias inside its own anchor makes a cyclic tree.
  expectRefused("simulation: &s [*s]\n", {"key 'simulation", "at most 64 levels of nesting"});
  expectRefused(std::string("a: &m {b: *m}\n") + scenario(), {"at most 64 levels of nesting"});
}

TEST(FuzzRegressions, ClumpSphereCountsAreCapped) {
  expectRefused(scenario(clump("axisymmetric: {length: 6.0e-3, aspect_ratio: 3, spheres: 1003}")),
                {"key 'particles.b.axisymmetric.spheres'", "from 3 to 1001", "found 1003"});
  expectRefused(scenario(clump("axisymmetric: {length: 6.0e-3, aspect_ratio: 3, spheres: 100001}")),
                {"from 3 to 1001"});
  expectRefused(
      scenario(clump("triaxial: {length: 6.0e-3, width: 4.0e-3, height: 2.0e-3, spheres: 103}")),
      {"key 'particles.b.triaxial.spheres'", "from 3 to 101", "found 103"});
  expectRefused(scenario(clump("stl: {file: fuzz/data/tetra_mm.stl, scale: 1.0e-3, spheres: 201, min_radius: 0}")),
                {"key 'particles.b.stl.spheres'", "from 1 to 200", "found 201"});
  std::string list = "spheres: [";
  for (int k = 0; k < 201; ++k) {
    list += k ? ", [" : "[";
    list += std::to_string(k);
    list += "e-3, 0, 0, 1.0e-3]";
  }
  expectRefused(scenario(clump(list + "]")),
                {"key 'particles.b.spheres'", "at most 200 spheres in a multi-sphere template", "found 201"});
}

TEST(FuzzRegressions, MassInsertionOfTinyGrainsIsRefusedAtTheParticleLimit) {
  // Was: mass / mean mass, 1e20 particles (or infinitely many where the mean
  // mass rounds to 0), converted to an integer in derive: undefined behaviour.
  const std::string tiny = "b: {material: g, shape: sphere, diameter: 1.0e-9}";
  const std::string mass = "- {particles: b, mass: 1.0, region: {type: box, min: [0, 0, 0], max: [10, 10, 10]}}";
  expectRefused(scenario(tiny, "", mass), {"key 'insert[0].mass'", "at most 50000000 particles"});
  const std::string zero = "b: {material: g, shape: sphere, diameter: 1.0e-300}";
  expectRefused(scenario(zero, "", mass), {"key 'insert[0].mass'", "at most 50000000 particles"});
  // Counts and masses add up against the same limit.
  const std::string two =
      "- {particles: b, count: 30000000, region: {type: box, min: [0, 0, 0], max: [100, 100, 100]}}\n"
      "  - {particles: b, count: 30000000, region: {type: box, min: [0, 0, 0], max: [100, 100, 100]}}";
  expectRefused(scenario(kBead, "", two), {"key 'insert'", "at most 50000000 particles in all"});
}

TEST(FuzzRegressions, SizeMessagesWithInfiniteOrSubnormalValuesDoNotThrowOtherErrors) {
  // Was: the size formatter's std::stoi("inf") / std::stod("1e-310") threw
  // std::invalid_argument / std::out_of_range instead of the grist::Error.
  expectRefused(scenario("b: {material: g, shape: sphere, diameter: {distribution: normal, mean: 1e308, std: 1e308}}"),
                {"key 'particles.b.diameter.min'", "mean - 3 std = -inf m"});
  expectRefused(scenario("b: {material: g, shape: sphere, diameter: {distribution: table, sizes: [1e-310, 1e-310], "
                         "number_fractions: [0.5, 0.5]}}"),
                {"key 'particles.b.diameter.sizes'", "1e-310 twice"});
}

TEST(FuzzRegressions, GrainOfOutOfRangeSizeIsRefusedWhereItsKeysAre) {
  // Was: an infinite extent reached SizeDistribution::fixed and was reported
  // as "<input>: key 'diameter'", without the scenario file.
  expectRefused(scenario(clump("spheres: [[0, 0, 0, 1.0e-3], [1.0e-3, 0, 0, 1e308]]")),
                {"key 'particles.b.spheres'", "finite and non-zero in double precision", "size inf m"});
  expectRefused(scenario(clump("spheres: [[0, 0, 0, 1e-300], [1e-300, 0, 0, 1e-300], [0, 1e-300, 0, 1e-300]]")),
                {"key 'particles.b.spheres'", "finite and non-zero in double precision"});
  expectRefused(scenario(clump("axisymmetric: {length: 1.0e-100, aspect_ratio: 3, spheres: 11}")),
                {"key 'particles.b.axisymmetric'", "finite and non-zero in double precision"});
  expectRefused(scenario(clump("axisymmetric: {length: 1e308, aspect_ratio: 3, spheres: 11}")),
                {"key 'particles.b.axisymmetric"});
}

TEST(FuzzRegressions, SubnormalNumbersReadBack) {
  // A rig writes its motions as YAML ("stop: 7e-310" for a 0.07 m lift at
  // 1e308 m/s); std::stod refused the subnormal, an error in "<rig motion>".
  std::string t = readFile(fs::path(GRIST_SOURCE_DIR) / "examples/rig_lifted_cylinder.yaml");
  const std::size_t p = t.find("lift_speed: 0.03");
  ASSERT_NE(p, std::string::npos);
  t.replace(p, 16, "lift_speed: 1e308");
  const auto msg = check(t);
  EXPECT_FALSE(msg.has_value()) << *msg;
}

TEST(FuzzRegressions, HugeAndTinyDirectionsNormaliseWithoutOverflow) {
  // Was: |[1e308, 0, 0]| = inf, so the "unit" vector came out [0, 0, 0].
  const std::string walls =
      "walls:\n  p: {type: plane, point: [0, 0, 0], normal: [0, 0, 1e308], material: g,\n"
      "      motion: {type: rotate, axis: [0, -1e308, 0], point: [0, 0, 0], rpm: 10}}\n"
      "  q: {type: plane, point: [0, 0, 0], normal: [1e-200, 0, 0], material: g}";
  const std::string insert =
      "- {particles: b, count: 10, region: {type: cylinder, radius: 0.1, length: 0.1, axis: [1e308, 0, 0]}}";
  fs::current_path(GRIST_SOURCE_DIR);
  const Scenario s = parseScenario(scenario(kBead, walls, insert), kFile);
  ASSERT_EQ(s.walls.size(), 2u);
  const Vec3 n = std::get<PlaneSurface>(s.walls[0].surfaces.at(0)).normal;
  EXPECT_EQ(n.x, 0.0);
  EXPECT_EQ(n.z, 1.0);
  EXPECT_EQ(std::get<PlaneSurface>(s.walls[1].surfaces.at(0)).normal.x, 1.0);
  EXPECT_NEAR(norm(s.walls[0].motion.axis(0.0) - Vec3{0, -1, 0}), 0.0, 1e-15);
  ASSERT_TRUE(s.inserts.at(0).region.has_value());
  EXPECT_EQ(s.inserts[0].region->axis.x, 1.0);
  // A quaternion of huge components normalises too.
  const std::string clumps = clump("spheres: [[0, 0, 0, 1.0e-3], [1.0e-3, 0, 0, 1.0e-3]]");
  const std::string oriented =
      "- {particles: b, count: 10, orientation: [1e308, 0, 0, 0], region: {type: box, min: [0, 0, 0], max: [0.1, "
      "0.1, 0.1]}}";
  const Scenario c = parseScenario(scenario(clumps, "", oriented), kFile);
  ASSERT_TRUE(c.inserts.at(0).orientation.has_value());
  EXPECT_EQ(c.inserts[0].orientation->w, 1.0);
}

TEST(FuzzRegressions, RigDirectionsAndDurationsStayInTheScenario) {
  // Was: a rig wrote its motion as YAML with axis [0, 0, 0] (|[1e308, 0, 0]|
  // overflows) or stop: 0 (1e-300 m at 1e300 m/s), refused in "<rig motion>".
  std::string drum = readFile(fs::path(GRIST_SOURCE_DIR) / "examples/rig_rotating_drum.yaml");
  const std::size_t a = drum.find("axis: [0, 1, 0]\n");
  ASSERT_NE(a, std::string::npos);
  drum.replace(a, 15, "axis: [0, 1e308, 0]");
  const auto msg = check(drum);
  EXPECT_FALSE(msg.has_value()) << *msg;
  fs::current_path(GRIST_SOURCE_DIR);
  const Scenario s = parseScenario(drum, kFile);
  ASSERT_FALSE(s.walls.empty());
  EXPECT_NEAR(norm(s.walls[0].motion.axis(0.0) - Vec3{0, 1, 0}), 0.0, 1e-15);

  std::string lift = readFile(fs::path(GRIST_SOURCE_DIR) / "examples/rig_lifted_cylinder.yaml");
  const std::size_t p = lift.find("lift_speed: 0.03");
  ASSERT_NE(p, std::string::npos);
  lift.replace(p, 16, "lift_speed: 1e300");
  const std::size_t q = lift.find("lift_distance: 0.07");
  ASSERT_NE(q, std::string::npos);
  lift.replace(q, 19, "lift_distance: 1e-300");
  expectRefused(lift, {"lift_speed'", "a duration lift_distance / lift_speed that is positive and finite", "= 0 s"});
}

// Bad scenario input: each case mutates the valid demo scenario in one place
// and requires a grist::Error that names the file, the line of the offending
// key, its dotted path, and says what was expected and what was found. The
// line is looked up in the mutated text (not hard-coded), so the test checks
// the parser's line bookkeeping, not a copy of its output.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "grist/core/error.hpp"
#include "grist/scenario/scenario.hpp"
#include "scenario_text.hpp"

using namespace grist;

namespace {

const std::string kFile = "bad_demo.yaml";

// examples/settle_demo.yaml without its comment lines.
const std::string kBase = R"(simulation: {name: settle-demo, seed: 7, gravity: [0, 0, -9.81], timestep: {auto: 0.2}}
materials:
  glass: {density: 2500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}
  steel: {density: 7800, youngs_modulus: 2.0e11, poisson_ratio: 0.3}
interactions:
  - {between: [glass, glass], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.05}
  - {between: [glass, steel], restitution: 0.5, static_friction: 0.3, rolling_friction: 0.05}
contact_model: {normal: hertz_mindlin, rolling: constant_torque}
particles:
  bead: {material: glass, shape: sphere, diameter: {distribution: uniform, min: 1.8e-3, max: 2.2e-3}}
walls:
  bin: {type: box, min: [0, 0, 0], max: [0.04, 0.04, 0.08], material: steel}
insert:
  - {particles: bead, count: 4000, region: {type: box, min: [0, 0, 0.0], max: [0.04, 0.04, 0.08]}}
stages:
  - {name: settle, until: {kinetic_energy_below: 1.0e-7, max_time: 1.5}}
output: {directory: out/settle-demo, interval: 0.02, vtk: true, series: [energy, contacts, walls]}
measure:
  - {type: packing_fraction, region: {type: box, min: [0.008, 0.008, 0.004], max: [0.032, 0.032, 0.012]}}
  - {type: bed_height}
)";

// The base with the single occurrence of `from` replaced by `to`.
std::string mutate(const std::string& from, const std::string& to, const std::string& base = kBase) {
  return test::replaceOnce(base, from, to);
}
using test::lineOf;
using test::occurrences;

// parseScenario(text) must throw a grist::Error located at `line`, naming
// `key`, whose message contains every fragment.
void expectError(const std::string& text, int line, const std::string& key,
                 const std::vector<std::string>& fragments) {
  test::expectParseError(text, kFile, line, key, fragments);
}

}  // namespace

TEST(ScenarioErrors, ValidBaseParses) {
  const Scenario s = parseScenario(kBase, kFile);
  EXPECT_EQ(s.name, "settle-demo");
  ASSERT_EQ(s.materials.size(), 2u);
  EXPECT_EQ(s.materials[0].density, 2500);
  EXPECT_EQ(s.interactions.size(), 2u);
  EXPECT_EQ(s.walls.size(), 1u);
  ASSERT_EQ(s.inserts.size(), 1u);
  EXPECT_EQ(s.inserts[0].count, 4000);
  ASSERT_EQ(s.stages.size(), 1u);
  EXPECT_EQ(s.stages[0].maxTime, 1.5);
  EXPECT_EQ(s.measures.size(), 2u);
}

TEST(ScenarioErrors, UnknownKeyWithSuggestion) {
  // A typo in a required key: the typo itself is reported, with the fix.
  std::string t = mutate("glass: {density:", "glass: {densty:");
  expectError(t, lineOf(t, "densty"), "materials.glass.densty", {"unknown key 'densty'", "did you mean 'density'"});
  // A typo in an optional key is caught by the unknown-key check.
  t = mutate("rolling_friction: 0.05}\n  - {between: [glass, steel]",
             "rolling_frictoin: 0.05}\n  - {between: [glass, steel]");
  expectError(t, lineOf(t, "rolling_frictoin"), "interactions[0].rolling_frictoin",
              {"unknown key 'rolling_frictoin'", "did you mean 'rolling_friction'"});
  // At the top level (an optional section) and in a nested mapping.
  t = mutate("output: {", "outptu: {");
  expectError(t, lineOf(t, "outptu"), "outptu", {"unknown key 'outptu'", "did you mean 'output'"});
  t = mutate("timestep: {auto: 0.2}", "timestep: {auto: 0.2}, gravty: [0, 0, -1]");
  expectError(t, 1, "simulation.gravty", {"did you mean 'gravity'"});
}

TEST(ScenarioErrors, MissingRequiredKey) {
  const std::string t = mutate("glass: {density: 2500, ", "glass: {");
  expectError(t, lineOf(t, "glass: {"), "materials.glass.density", {"required", "missing"});
  const std::string u = mutate("  - {name: settle, until: {kinetic_energy_below: 1.0e-7, max_time: 1.5}}\n", "");
  expectError(u, lineOf(u, "stages:"), "stages", {"required", "empty"});
}

TEST(ScenarioErrors, WrongType) {
  std::string t = mutate("density: 2500", "density: \"heavy\"");
  expectError(t, lineOf(t, "heavy"), "materials.glass.density", {"a number", "'heavy'"});
  t = mutate("gravity: [0, 0, -9.81]", "gravity: [0, -9.81]");
  expectError(t, 1, "simulation.gravity", {"3 numbers", "a list of 2"});
  t = mutate("count: 4000", "count: [4000]");
  expectError(t, lineOf(t, "count:"), "insert[0].count", {"a number", "a list of 1"});
}

TEST(ScenarioErrors, NonPositiveSizes) {
  std::string t = mutate("diameter: {distribution: uniform, min: 1.8e-3, max: 2.2e-3}", "diameter: -1e-3");
  expectError(t, lineOf(t, "diameter:"), "particles.bead.diameter", {"positive", "-1e-3"});
  t = mutate("bin: {type: box, min: [0, 0, 0], max: [0.04, 0.04, 0.08], material: steel}",
             "bin: {type: cylinder,\n        radius: 0, length: 0.08, caps: bottom, material: steel}");
  expectError(t, lineOf(t, "radius: 0"), "walls.bin.radius", {"positive", "found 0"});
}

TEST(ScenarioErrors, RestitutionOutsideUnitInterval) {
  for (const std::string bad : {"0", "1.2"}) {
    const std::string t =
        mutate("[glass, steel], restitution: 0.5", "[glass, steel],\n      restitution: " + bad);
    expectError(t, lineOf(t, "restitution: " + bad + ","), "interactions[1].restitution", {"(0, 1]", "found " + bad});
  }
}

TEST(ScenarioErrors, PoissonRatioOutsideRange) {
  // 0.5 is accepted (seed 002 Table 1, wheat): tests/unit/test_parallel_bond.cpp.
  for (const std::string bad : {"0.51", "-1"}) {
    const std::string t = mutate("2.0e11, poisson_ratio: 0.3}", "2.0e11,\n          poisson_ratio: " + bad + "}");
    expectError(t, lineOf(t, "poisson_ratio: " + bad), "materials.steel.poisson_ratio",
                {"(-1, 0.5]", "found " + bad});
  }
}

TEST(ScenarioErrors, MissingInteractionWithWallMaterial) {
  const std::string t =
      mutate("  - {between: [glass, steel], restitution: 0.5, static_friction: 0.3, rolling_friction: 0.05}\n", "");
  // Reported at the wall's material key: that is where the pair comes from.
  expectError(t, lineOf(t, "material: steel}"), "walls.bin.material",
              {"particle material 'glass'", "wall material 'steel'", "none"});
  // Particle-particle: reported at the interactions list.
  const std::string u =
      mutate("  - {between: [glass, glass], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.05}\n", "");
  expectError(u, lineOf(u, "interactions:"), "interactions", {"'glass' and 'glass'"});
}

TEST(ScenarioErrors, BoxWallMinNotBelowMax) {
  const std::string t = mutate("max: [0.04, 0.04, 0.08], material: steel", "max: [0.04, 0, 0.08], material: steel");
  expectError(t, lineOf(t, "max: [0.04, 0, 0.08]"), "walls.bin.max", {"min", "component y"});
}

TEST(ScenarioErrors, BoxRegionMinNotBelowMax) {
  const std::string t =
      mutate("min: [0, 0, 0.0], max: [0.04, 0.04, 0.08]}", "min: [0, 0, 0.0],\n    max: [0.04, 0.04, 0]}");
  expectError(t, lineOf(t, "max: [0.04, 0.04, 0]}"), "insert[0].region.max", {"min < max"});
}

TEST(ScenarioErrors, UnknownMaterialName) {
  const std::string t = mutate("bead: {material: glass,", "bead: {material: glas,");
  expectError(t, lineOf(t, "glas,"), "particles.bead.material", {"'glas'", "did you mean 'glass'"});
  const std::string u = mutate("between: [glass, steel]", "between: [glass, stel]");
  expectError(u, lineOf(u, "stel]"), "interactions[1].between[1]", {"'stel'", "did you mean 'steel'"});
}

TEST(ScenarioErrors, UnknownContactModelKeyword) {
  std::string t = mutate("normal: hertz_mindlin", "normal: hertz_mindlen");
  expectError(t, lineOf(t, "hertz_mindlen"), "contact_model.normal",
              {"one of: hertz_mindlin, linear_spring_dashpot, hysteretic_linear", "did you mean 'hertz_mindlin'"});
  t = mutate("rolling: constant_torque", "rolling: constant_torqe");
  expectError(t, lineOf(t, "constant_torqe"), "contact_model.rolling", {"did you mean 'constant_torque'"});
}

TEST(ScenarioErrors, StageWithoutDurationOrMaxTime) {
  std::string t = mutate("{name: settle, until: {kinetic_energy_below: 1.0e-7, max_time: 1.5}}", "{name: settle}");
  expectError(t, lineOf(t, "{name: settle}"), "stages[0]", {"duration", "max_time"});
  t = mutate("until: {kinetic_energy_below: 1.0e-7, max_time: 1.5}", "until: {kinetic_energy_below: 1.0e-7}");
  expectError(t, lineOf(t, "until:"), "stages[0].until", {"max_time"});
}

TEST(ScenarioErrors, YamlSyntaxError) {
  // An extra closing brace: yaml-cpp reports it where it stands.
  std::string t = mutate("poisson_ratio: 0.3}\n  steel", "poisson_ratio: 0.3}}\n  steel");
  expectError(t, lineOf(t, "0.3}}"), "(syntax)", {"valid YAML"});
  // A tab in the indentation.
  t = mutate("\n  steel:", "\n\tsteel:");
  expectError(t, lineOf(t, "\tsteel"), "(syntax)", {"valid YAML"});
}

TEST(ScenarioErrors, DynamicFrictionAboveStatic) {
  const std::string t = mutate("static_friction: 0.3,", "static_friction: 0.3,\n      dynamic_friction: 0.4,");
  expectError(t, lineOf(t, "dynamic_friction"), "interactions[1].dynamic_friction",
              {"at most the static friction (0.3)", "found 0.4"});
}

TEST(ScenarioErrors, CountAboveLimit) {
  const std::string t = mutate("count: 4000", "count: 60000000");
  expectError(t, lineOf(t, "count:"), "insert[0].count", {"at most 50000000", "found 60000000"});
}

TEST(ScenarioErrors, BlockStyleLines) {
  // In block style a mapping starts on the line below its key; errors about
  // the mapping itself (a missing key) point at the key's line.
  const std::string block = mutate("  glass: {density: 2500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}\n",
                                   "  glass:\n    density: 2500\n    youngs_modulus: 5.0e6\n    poisson_ratio: 0.3\n");
  EXPECT_NO_THROW(parseScenario(block, kFile));
  std::string t = mutate("    density: 2500\n", "", block);
  expectError(t, lineOf(t, "glass:"), "materials.glass.density", {"required key 'density'", "missing"});
  t = mutate("poisson_ratio: 0.3\n  steel", "poisson_ratio: 0.7\n  steel", block);
  expectError(t, lineOf(t, "poisson_ratio: 0.7"), "materials.glass.poisson_ratio", {"found 0.7"});
  t = mutate("    youngs_modulus: 5.0e6\n", "    youngs_modulus: 5.0e6\n    shear_modulus: 2.0e6\n", block);
  expectError(t, lineOf(t, "glass:"), "materials.glass", {"exactly one of: youngs_modulus, shear_modulus"});
}

TEST(ScenarioErrors, DuplicateKey) {
  // yaml-cpp keeps both entries and lookups see the first: refuse the second.
  std::string t = mutate("poisson_ratio: 0.3}\n  steel", "poisson_ratio: 0.3}\n  glass: {density: 1}\n  steel");
  expectError(t, lineOf(t, "glass: {density: 1}"), "materials.glass", {"'glass' again (first on line 3)"});
  t = mutate("interval: 0.02,", "interval: 0.02, interval: 0.5,");
  expectError(t, lineOf(t, "interval: 0.5"), "output.interval", {"'interval' again"});
}

TEST(ScenarioErrors, RateInsertionCaps) {
  // A rate insertion may be capped by a count (documented form); it must parse.
  const std::string rate = mutate("count: 4000,", "rate: {particles_per_second: 1000}, count: 400, stop: 1.0,");
  const Scenario s = parseScenario(rate, kFile);
  ASSERT_EQ(s.inserts.size(), 1u);
  EXPECT_EQ(s.inserts[0].mode, InsertSpec::Mode::Rate);
  EXPECT_EQ(s.inserts[0].count, 400);
  std::string t = mutate("count: 400,", "count: -4,", rate);
  expectError(t, lineOf(t, "count: -4"), "insert[0].count", {"positive whole number", "found -4"});
  t = mutate("count: 400,", "mass: 1.0,", rate);
  expectError(t, lineOf(t, "mass: 1.0"), "insert[0].mass", {"'mass' together with 'rate'"});
  t = mutate("count: 4000,", "count: 4000, mass: 1.0,");
  expectError(t, lineOf(t, "mass: 1.0"), "insert[0]", {"exactly one of", "several: count, mass"});
}

TEST(ScenarioErrors, MaxAttemptsOutOfRange) {
  // Must be refused before it overflows the int it is stored in.
  const std::string t = mutate("count: 4000,", "count: 4000, max_attempts: 1.0e12,");
  expectError(t, lineOf(t, "max_attempts"), "insert[0].max_attempts", {"found 1000000000000"});
}

TEST(ScenarioErrors, InsertionThatCannotFit) {
  // 4000 beads of mean volume pi/6 E[d^3] (~4.2e-9 m3) in a 1 cm cube: solid
  // fraction ~17, far above the random-placement limit (~0.38, Widom 1966).
  const std::string t = mutate("count: 4000, region: {type: box, min: [0, 0, 0.0], max: [0.04, 0.04, 0.08]}",
                               "count: 4000, region: {type: box, min: [0, 0, 0.0], max: [0.01, 0.01, 0.01]}");
  expectError(t, lineOf(t, "count: 4000"), "insert[0].count", {"solid fraction", "random placement"});
}

TEST(ScenarioErrors, CheckpointSettingsAreChecked) {
  const std::string out = "output: {directory: out/settle-demo, interval: 0.02, vtk: true, series: [energy, contacts, walls]}";
  const auto with = [&](const std::string& ck) {
    return mutate(out, "output: {directory: out/settle-demo, interval: 0.02, checkpoint: " + ck + "}");
  };
  std::string t = with("{interval: 0, keep: 2}");
  expectError(t, lineOf(t, "checkpoint:"), "output.checkpoint.interval", {"found 0"});
  t = with("{interval: 0.1, keep: 0}");
  expectError(t, lineOf(t, "checkpoint:"), "output.checkpoint.keep", {"a whole number from 1 to 1000", "found 0"});
  t = with("{interval: 0.1, keep: 1001}");
  expectError(t, lineOf(t, "checkpoint:"), "output.checkpoint.keep", {"found 1001"});
  t = with("{keep: 2}");
  expectError(t, lineOf(t, "checkpoint:"), "output.checkpoint.interval", {"the required key 'interval'"});
  t = with("{interval: 0.1, kep: 2}");
  expectError(t, lineOf(t, "checkpoint:"), "output.checkpoint.kep", {"did you mean 'keep'?"});
  t = with("0.1");
  expectError(t, lineOf(t, "checkpoint:"), "output.checkpoint", {"checkpoint settings {interval, keep}"});
}

// The contact-model keys: slot keywords and each model's parameters come
// from the registry; a pair's override is checked against the models it ends
// up with.
TEST(ScenarioErrors, ContactModelKeys) {
  const std::string pair = "  - {between: [glass, steel], restitution: 0.5, static_friction: 0.3, rolling_friction: 0.05}";
  auto withPair = [&](const std::string& cm) {
    return mutate(pair, "  - {between: [glass, steel], restitution: 0.5, static_friction: 0.3, rolling_friction: 0.05,\n"
                        "     contact_model: {" + cm + "}}");
  };
  // An unknown model keyword, with the registered ones and a suggestion.
  std::string t = mutate("rolling: constant_torque}", "rolling: constant_torqe}");
  expectError(t, lineOf(t, "constant_torqe"), "contact_model.rolling", {"constant_torque", "epsd", "constant_torqe"});
  t = withPair("adhesion: jrk");
  expectError(t, lineOf(t, "jrk"), "interactions[1].contact_model.adhesion", {"jkr", "'jrk'"});
  // A required parameter of the chosen model is missing.
  t = withPair("adhesion: jkr");
  expectError(t, lineOf(t, "contact_model: {adhesion: jkr}"), "interactions[1].contact_model",
              {"surface_energy", "jkr", "none given"});
  // Out of its bounds, naming unit and model.
  t = withPair("adhesion: jkr, surface_energy: -0.1");
  expectError(t, lineOf(t, "-0.1"), "interactions[1].contact_model.surface_energy", {"> 0", "J/m2", "jkr", "-0.1"});
  t = withPair("adhesion: linear, adhesion_stiffness: 10, separation_distance: -1e-6");
  expectError(t, lineOf(t, "-1e-6"), "interactions[1].contact_model.separation_distance", {">= 0", "-1e-06"});
  // A parameter of a model that is not chosen is an unknown key.
  t = withPair("surface_energy: 0.05");
  expectError(t, lineOf(t, "surface_energy"), "interactions[1].contact_model.surface_energy",
              {"unknown key 'surface_energy'"});
  // JKR corrects the Hertz force: refused on a linear normal law.
  t = withPair("normal: linear_spring_dashpot, stiffness: 1000, adhesion: jkr, surface_energy: 0.05");
  expectError(t, lineOf(t, "normal: linear_spring_dashpot"), "interactions[1].contact_model",
              {"hertz_mindlin", "jkr", "linear_spring_dashpot"});
  // A pair that switches to a linear law needs its stiffness (the run has none).
  t = withPair("normal: hysteretic_linear");
  expectError(t, lineOf(t, "hysteretic_linear"), "interactions[1].contact_model",
              {"stiffness", "collision_time", "none given"});
  // Both members of a one-of group.
  t = withPair("normal: hysteretic_linear, stiffness: 1000, collision_time: 1e-4");
  expectError(t, lineOf(t, "hysteretic_linear"), "interactions[1].contact_model", {"exactly one of", "more than one"});
  // normal_stiffness beside the override's own stiffness.
  t = mutate(pair, "  - {between: [glass, steel], restitution: 0.5, static_friction: 0.3, normal_stiffness: 500,\n"
                   "     contact_model: {normal: linear_spring_dashpot, stiffness: 1000}}");
  expectError(t, lineOf(t, "normal_stiffness"), "interactions[1].normal_stiffness", {"once", "both"});
  // A choice parameter with a word it does not know.
  t = mutate("rolling: constant_torque}", "rolling: constant_torque, rolling_radius: smallest}");
  expectError(t, lineOf(t, "smallest"), "contact_model.rolling_radius", {"effective", "minimum", "smallest"});
}

TEST(ScenarioErrors, PairContactModelResolves) {
  // A valid override: the pair takes its own slots and values, the rest is the run's.
  const std::string t = mutate(
      "  - {between: [glass, steel], restitution: 0.5, static_friction: 0.3, rolling_friction: 0.05}",
      "  - {between: [glass, steel], restitution: 0.5, static_friction: 0.3, rolling_friction: 0.05,\n"
      "     contact_model: {tangential: linear, tangential_stiffness_ratio: 0.5, adhesion: constant, adhesion_force: 1e-4}}");
  const Scenario s = parseScenario(t, kFile);
  const ContactModelSpec& pm = s.interactionModel(0, 1);
  EXPECT_EQ(effectiveModel(pm, s.contactModel, ContactSlot::Normal), findModel(ContactSlot::Normal, "hertz_mindlin"));
  EXPECT_EQ(effectiveModel(pm, s.contactModel, ContactSlot::Tangential), findModel(ContactSlot::Tangential, "linear"));
  EXPECT_EQ(effectiveModel(pm, s.contactModel, ContactSlot::Rolling),
            findModel(ContactSlot::Rolling, "constant_torque"));
  EXPECT_EQ(effectiveModel(pm, s.contactModel, ContactSlot::Adhesion), findModel(ContactSlot::Adhesion, "constant"));
  ASSERT_NE(pm.find("tangential_stiffness_ratio"), nullptr);
  EXPECT_EQ(*pm.find("tangential_stiffness_ratio"), 0.5);
  EXPECT_TRUE(s.interactionModel(0, 0).empty());  // glass-glass inherits everything
}

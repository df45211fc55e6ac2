// Bad `breakage:` blocks (docs/scenario.md "Breakage"): each case changes a
// valid scenario in one place and requires a grist::Error naming the file,
// the line of the offending key, its dotted path, what was expected and what
// was found (issue 12, "Bad input"). Also: a valid block makes the
// fragments' template, which an insert cannot name.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "grist/scenario/scenario.hpp"
#include "scenario_text.hpp"

using namespace grist;

namespace {

const std::string kFile = "bad_breakage.yaml";

const std::string kBase = R"(simulation: {name: breakage, gravity: [0, 0, -9.81], timestep: {auto: 0.2}}
materials:
  corn: {density: 1300, youngs_modulus: 5.0e7, poisson_ratio: 0.4}
  steel: {density: 7800, youngs_modulus: 2.0e11, poisson_ratio: 0.3}
interactions:
  - {between: [corn, corn], restitution: 0.5, static_friction: 0.5}
  - {between: [corn, steel], restitution: 0.5, static_friction: 0.5}
particles:
  grain:
    material: corn
    shape: sphere
    diameter: 8.0e-3
    breakage:
      tavares: {e_inf: 26.87, d0: 12.56e-3, phi: 2.75, sigma: 0.6, k_p: 53.43e6, gamma: 5}
      t10: {max: 0.1, a: 0.5, b: 0.002}
      fragments: {minimum_size: 1.0e-3}
  rice:
    material: corn
    shape: sphere
    diameter: 2.0e-3
    breakage:
      ab_t10: {reference_size: 1.91e-3, minimum_specific_energy: 5410, selection_coefficient: 0.000184573}
      t10: {max: 0.04}
      fragments: {distribution: gaudin_schumann, minimum_size: 0.212e-3}
walls:
  plate: {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: steel}
insert:
  - {particles: grain, count: 4, region: {type: box, min: [0, 0, 0.01], max: [0.04, 0.04, 0.03]}}
stages:
  - {name: fall, duration: 0.01}
)";

void expectError(const std::string& from, const std::string& to, const std::string& key,
                 const std::vector<std::string>& fragments, const std::string& at = "") {
  const std::string text = test::replaceOnce(kBase, from, to);
  test::expectParseError(text, kFile, test::lineOf(text, at.empty() ? to : at), key, fragments,
                         " for '" + to + "'");
}

}  // namespace

TEST(BreakageErrors, ValidBaseParsesWithFragmentTemplates) {
  const Scenario s = parseScenario(kBase, kFile);
  ASSERT_EQ(s.templates.size(), 4u);
  const ParticleTemplate& grain = s.templates[0];
  ASSERT_TRUE(grain.breakage.has_value());
  EXPECT_EQ(grain.breakage->model, BreakageSpec::Model::Tavares);
  const ParticleTemplate& frag = s.templates[static_cast<std::size_t>(grain.fragmentTemplate)];
  EXPECT_EQ(frag.name, "grain.fragments");
  EXPECT_TRUE(frag.fragment);
  EXPECT_DOUBLE_EQ(frag.diameter.minDiameter(), 1.0e-3);
  EXPECT_DOUBLE_EQ(frag.diameter.maxDiameter(), 8.0e-3);
  // t10 = min(A (1 - exp(-b E)), max): at E = 100 J/kg, 0.5 (1 - e^-0.2) = 0.0906.
  EXPECT_NEAR(grain.breakage->t10(100), 0.5 * (1 - std::exp(-0.2)), 1e-15);
  EXPECT_DOUBLE_EQ(grain.breakage->t10(1e6), 0.1);
  EXPECT_DOUBLE_EQ(s.templates[1].breakage->t10(1e6), 0.04) << "without A and b, t10 is its maximum";
  EXPECT_EQ(s.templates[1].breakage->model, BreakageSpec::Model::AbT10);
}

TEST(BreakageErrors, AnInsertCannotNameAFragmentTemplate) {
  expectError("{particles: grain, count: 4,", "{particles: grain.fragments, count: 4,", "insert[0].particles",
              {"the name of a template", "'grain.fragments'"});
}

TEST(BreakageErrors, ZeroOrNegativeEnergiesAndSigmaAreRefused) {
  expectError("e_inf: 26.87,", "e_inf: 0,", "particles.grain.breakage.tavares.e_inf", {"positive"});
  expectError("sigma: 0.6,", "sigma: -0.6,", "particles.grain.breakage.tavares.sigma", {"positive"});
  expectError("gamma: 5}", "gamma: 0}", "particles.grain.breakage.tavares.gamma", {"positive"});
  expectError("minimum_specific_energy: 5410,", "minimum_specific_energy: -1,",
              "particles.rice.breakage.ab_t10.minimum_specific_energy", {">= 0"});
  expectError("selection_coefficient: 0.000184573}", "selection_coefficient: 0}",
              "particles.rice.breakage.ab_t10.selection_coefficient", {"positive"});
}

TEST(BreakageErrors, T10CapsOutsideZeroToOneAreRefused) {
  expectError("t10: {max: 0.04}", "t10: {max: 4}", "particles.rice.breakage.t10.max", {"(0, 1]", "4 %"});
  expectError("t10: {max: 0.04}", "t10: {max: 0}", "particles.rice.breakage.t10.max", {"(0, 1]"});
  expectError("a: 0.5,", "a: 1.5,", "particles.grain.breakage.t10.a", {"(0, 1]"});
}

TEST(BreakageErrors, MinimumFragmentAboveTheParticleIsRefused) {
  expectError("fragments: {minimum_size: 1.0e-3}", "fragments: {minimum_size: 9.0e-3}",
              "particles.grain.breakage.fragments.minimum_size", {"below the template's smallest particle"});
}

TEST(BreakageErrors, ModelsAndKeysAreChecked) {
  expectError("      tavares: {e_inf: 26.87, d0: 12.56e-3, phi: 2.75, sigma: 0.6, k_p: 53.43e6, gamma: 5}\n", "",
              "particles.grain.breakage", {"exactly one of", "tavares", "ab_t10"}, "    breakage:\n      t10: {max: 0.1");
  expectError("fragments: {distribution: gaudin_schumann,", "fragments: {distribution: voronoi,",
              "particles.rice.breakage.fragments.distribution", {"gaudin_schumann", "incomplete_beta", "voronoi"});
  expectError("gamma: 5}", "gamma: 5, gama: 4}", "particles.grain.breakage.tavares.gama", {"gama"});
}

// examples/corn_drop_weight.yaml: 12 groups of 120 corn spheres (four size
// classes, three impact energies) hit a steel target once. A grain hitting at
// speed v takes the specific energy e = s v^2 / 2, s its share of the
// contact compliance (docs/physics.md "Breakage"); the fraction of a group
// that breaks must be the Tavares probability of Kruszelnicka et al. eq. (3)
// (seed 000), P0(e; d) with e50(d) from their eq. (4), averaged over the
// group's uniform size range, within three binomial standard errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "grist/breakage/tavares.hpp"
#include "grist/scenario/scenario.hpp"
#include "grist/sim/simulation.hpp"

using namespace grist;

TEST(ExampleCornDropWeight, FractionBrokenPerGroupFollowsTavaresP0) {
  const Scenario s = loadScenario(GRIST_SOURCE_DIR "/examples/corn_drop_weight.yaml");
  Simulation sim(s, RunOptions{"", 1, false, false, -1});
  sim.run();
  const auto by = nlohmann::json::parse(sim.lastResults())["breakage"]["by_template"];
  const Material& corn = s.materials[static_cast<std::size_t>(s.materialIndex("corn"))];
  const Material& steel = s.materials[static_cast<std::size_t>(s.materialIndex("steel"))];
  const double cp = (1 - corn.poissonRatio * corn.poissonRatio) / corn.youngsModulus;
  const double cs = (1 - steel.poissonRatio * steel.poissonRatio) / steel.youngsModulus;
  const double share = cp / (cp + cs);
  int groups = 0;
  for (const auto& in : s.inserts) {
    const ParticleTemplate& t = s.templates[static_cast<std::size_t>(in.particleTemplate)];
    const double v = norm(in.velocity);
    const double e = share * v * v / 2;
    // Expected: P0 averaged over the uniform diameters of the group (midpoint rule).
    const double lo = t.diameter.minDiameter(), hi = t.diameter.maxDiameter();
    double expected = 0;
    const int n = 400;
    for (int k = 0; k < n; ++k) expected += breakageProbability(t.breakage->tavares, e, lo + (hi - lo) * (k + 0.5) / n);
    expected /= n;
    const auto& g = by.at(t.name);
    const double count = g["particles"].get<double>();
    ASSERT_EQ(count, static_cast<double>(in.count));
    const double se = std::sqrt(expected * (1 - expected) / count);
    std::printf("%-10s e %7.1f J/kg: broken %.3f, P0 %.3f (standard error %.3f)\n", t.name.c_str(), e,
                g["fraction_broken"].get<double>(), expected, se);
    EXPECT_NEAR(g["fraction_broken"].get<double>(), expected, 3 * se) << t.name << " at " << e << " J/kg";
    ++groups;
  }
  EXPECT_EQ(groups, 12);
}

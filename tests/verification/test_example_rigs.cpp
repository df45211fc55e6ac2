// Two rig examples document their results; this runs each example as it is
// and asserts them against statics:
// - examples/rig_measuring_cylinder.yaml: once the filled cylinder is at
//   rest, the force the grains put on it (cyl.cylinder in results.json) is
//   the weight of its contents, sum m_i g (the grains that ran over the rim
//   have left the domain).
// - examples/rig_piston_press.yaml: the 100 kg force-driven piston comes to
//   rest where the bed carries its weight, 981 N, along its axis.
// Tolerance 1 %: what the beds' residual motion at the end of the run leaves
// (measured: cylinder 1.3e-4; piston, averaged over 0.1 s after the run
// because it still rocks gently on the bed, 0.35 %).
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "grist/scenario/scenario.hpp"
#include "grist/sim/simulation.hpp"

using namespace grist;

namespace {
nlohmann::json runExample(const char* name, Simulation*& keep) {
  static std::unique_ptr<Simulation> owner;
  owner = std::make_unique<Simulation>(loadScenario(std::string(GRIST_SOURCE_DIR "/examples/") + name),
                                       RunOptions{"", 1, false, false});
  keep = owner.get();
  owner->setup();
  owner->run();
  return nlohmann::json::parse(owner->lastResults());
}
}  // namespace

TEST(ExampleRigs, MeasuringCylinderCarriesTheWeightOfItsContents) {
  Simulation* sim = nullptr;
  const nlohmann::json r = runExample("rig_measuring_cylinder.yaml", sim);
  double mass = 0;
  for (double m : sim->particles().mass) mass += m;
  const double weight = mass * 9.81;
  const double fz = r["walls"]["cyl.cylinder"]["force"][2];
  std::printf("measuring cylinder: %zu beads, weight %.6g N, wall force %.6g N\n", sim->particles().size(), weight, fz);
  ASSERT_GT(weight, 0);
  EXPECT_NEAR(-fz / weight, 1.0, 0.01);
}

// The piston still rocks gently on the bed at the end of the run, so its
// force at the last step depends on where in a swing the run stops (0.9 % and
// 3.2 % above and below the weight in two builds whose contact forces differ
// in rounding only). Averaged over the 0.1 s that follow the run, many
// swings, the bed carries the weight.
TEST(ExampleRigs, PistonComesToRestOnItsWeight) {
  Simulation* sim = nullptr;
  const nlohmann::json r = runExample("rig_piston_press.yaml", sim);
  const double fzEnd = r["walls"]["press.piston"]["force"][2];
  int piston = -1;
  for (std::size_t w = 0; w < sim->scenario().walls.size(); ++w)
    if (sim->scenario().walls[w].name == "press.piston") piston = static_cast<int>(w);
  ASSERT_GE(piston, 0);
  const double t0 = sim->time();
  double sum = 0;
  long steps = 0;
  while (sim->time() < t0 + 0.1) {
    sim->step();
    sum += sim->wallState(piston).force.z;
    ++steps;
  }
  const double fz = sum / static_cast<double>(steps);
  std::printf("piston press: force on the piston %.6g N at the end, %.6g N over the next 0.1 s (its weight 981 N)\n",
              fzEnd, fz);
  EXPECT_NEAR(fz / (100 * 9.81), 1.0, 0.01);
}

// examples/rig_wedge_hopper.yaml: the beads empty the hopper within the
// 1.2 s discharge stage (a Beverloo estimate for 3 mm beads through the
// 15 x 21 mm orifice gives well under a second): at the end the hopper body
// carries nothing (no bead rests on its walls or gate), and every bead lies
// below the orifice, 68 mm above the floor.
TEST(ExampleRigs, WedgeHopperEmpties) {
  Simulation* sim = nullptr;
  const nlohmann::json r = runExample("rig_wedge_hopper.yaml", sim);
  double mass = 0, weightInHopper = 0;
  for (double m : sim->particles().mass) mass += m;
  for (const auto& [name, w] : r["walls"].items())
    if (name.rfind("hopper.", 0) == 0 && name != "hopper.floor") weightInHopper += w["force"][2].get<double>();
  double top = -1e300;
  for (std::size_t i = 0; i < sim->particles().size(); ++i)
    top = std::max(top, sim->particles().position[i].z + sim->particles().radius[i]);
  std::printf("wedge hopper: %zu beads (%.6g kg), hopper walls fz %.3g N, highest bead top %.4g m\n",
              sim->particles().size(), mass, weightInHopper, top);
  // A bead or two may bounce off the floor's edge and out of the domain
  // (which of the 1,500 depends on rounding); the hopper must still be empty.
  ASSERT_GE(sim->particles().size(), 1485u);
  EXPECT_LT(std::abs(weightInHopper), 1e-3 * mass * 9.81);
  EXPECT_LT(top, 0.068);
}

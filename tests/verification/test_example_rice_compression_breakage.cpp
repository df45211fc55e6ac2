// examples/rice_compression_breakage.yaml: one rice grain under a 100 kg
// piston with the Ab-T10 model of the comminution-software paper (seed 001
// eq. 1, Table 4). The grain draws u; it must break at the first energy e
// with e >= e_min(L) = e_min,ref L_ref / L and P(e) = 1 - exp(-S e L / L_ref)
// >= u, i.e. at max(e_min(L), -ln(1 - u) L_ref / (S L)), within the energy
// one step adds (the piston creeps at 0.005 m/s). The press's rupture energy
// per grain mass (force_displacement, eq. 5-6 of Kruszelnicka et al.) must
// be that same energy within 1 %: the grain takes 99.97 % of the work on
// it (its compliance share against steel). Mass is conserved to round-off
// and the product passes the largest sieve whole. Confined under the piston,
// the fragments cannot all grow back: replacement still puts in less than
// 1 % of the event's energy (the budget holds them small), and says so.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "grist/breakage/ab_t10.hpp"
#include "grist/scenario/scenario.hpp"
#include "grist/sim/breakage_process.hpp"
#include "grist/sim/simulation.hpp"

using namespace grist;

TEST(ExampleRiceCompressionBreakage, BreaksAtTheAbT10EnergyOfItsDraw) {
  const Scenario s = loadScenario(GRIST_SOURCE_DIR "/examples/rice_compression_breakage.yaml");
  Simulation sim(s, RunOptions{"", 1, false, false, -1});
  sim.setup();
  sim.step();
  ASSERT_EQ(sim.breakage()->units().size(), 1u);
  const BreakageProcess::Unit u = sim.breakage()->units().begin()->second;
  const AbT10Params& p = s.templates[static_cast<std::size_t>(u.templ)].breakage->abT10;
  const double eMin = minimumSpecificEnergy(p, u.size);
  const double eDraw = -std::log1p(-u.threshold) * p.l_ref / (p.s * u.size);
  const double expected = std::max(eMin, eDraw);
  sim.run();
  const auto j = nlohmann::json::parse(sim.lastResults());
  const auto& events = sim.breakage()->eventLog();
  ASSERT_EQ(events.size(), 1u) << "the grain breaks once (its fragments hold)";
  const double e = events[0].energy;
  std::printf("u = %.4f, e_min(L) = %.1f J/kg, draw %.1f J/kg: broke at %.1f J/kg; press %.1f J/kg\n", u.threshold,
              eMin, eDraw, e, j["measurements"]["compression"]["energy_per_mass"].get<double>());
  EXPECT_GE(e, expected);
  EXPECT_LT(e, expected * 1.001);
  EXPECT_NEAR(j["measurements"]["compression"]["energy_per_mass"].get<double>() / e, 1.0, 0.01);
  EXPECT_LT(j["breakage"]["mass_balance"]["relative_error"].get<double>(), 1e-12);
  const auto passing = j["measurements"]["product"]["passing"].get<std::vector<double>>();
  EXPECT_DOUBLE_EQ(passing.back(), 1.0);
  EXPECT_GT(j["measurements"]["product"]["fines_mass"].get<double>(), 0.0);
  const auto& relax = j["breakage"]["relaxation"];
  EXPECT_LT(relax["max_fraction_of_event_energy"].get<double>(), 0.01);
  EXPECT_LT((relax["energy_added"].get<double>() + relax["work_against_other_contacts"].get<double>()) /
                relax["event_energy"].get<double>(),
            0.01);
  EXPECT_GT(relax["fragments_held_small"].get<long long>(), 0) << "the press holds some fragments below full size";
  EXPECT_LT(relax["held_radius_fraction_min"].get<double>(), 1.0);
}

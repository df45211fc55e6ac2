// The phase timer of `grist run --profile` (sim/phase_timer.hpp): off, it
// books nothing; on, every lap lands in its phase, laps between end() and
// the next begin() are not booked, and a profiled run's results.json lists
// every phase with fractions that add up to one. (No timing is asserted:
// only where the time is booked.)
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <thread>

#include "grist/scenario/scenario.hpp"
#include "grist/sim/phase_timer.hpp"
#include "grist/sim/simulation.hpp"

using namespace grist;

namespace {
void busy() { std::this_thread::sleep_for(std::chrono::milliseconds(2)); }
}  // namespace

TEST(PhaseTimer, BooksLapsOnlyWhenEnabledAndRunning) {
  PhaseTimer off;
  off.begin();
  busy();
  off.lap(Phase::ContactForces);
  EXPECT_EQ(off.total(), 0.0);

  PhaseTimer on;
  on.enable(true);
  on.begin();
  busy();
  on.lap(Phase::ContactForces);
  busy();
  on.end(Phase::Output);
  const double booked = on.total();
  busy();
  on.lap(Phase::Integration);  // after end(): not booked
  EXPECT_GT(on.seconds(Phase::ContactForces), 0.0);
  EXPECT_GT(on.seconds(Phase::Output), 0.0);
  EXPECT_EQ(on.seconds(Phase::Integration), 0.0);
  EXPECT_EQ(on.total(), booked);
  EXPECT_DOUBLE_EQ(on.total(), on.seconds(Phase::ContactForces) + on.seconds(Phase::Output));
}

TEST(PhaseTimer, ProfiledRunReportsEveryPhase) {
  const std::string yaml = R"(simulation: {name: profile, seed: 1, gravity: [0, 0, -9.81], timestep: {auto: 0.2}}
materials:
  glass: {density: 2500, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
interactions:
  - {between: [glass, glass], restitution: 0.5, static_friction: 0.5}
particles:
  bead: {material: glass, shape: sphere, diameter: 2.0e-3}
walls:
  box: {type: box, min: [-0.01, -0.01, 0], max: [0.01, 0.01, 0.02], material: glass}
insert:
  - {particles: bead, count: 200, region: {type: box, min: [-0.01, -0.01, 0], max: [0.01, 0.01, 0.02]}}
stages:
  - {name: fall, duration: 0.01}
)";
  for (bool profile : {false, true}) {
    RunOptions o{"", 1, false, false, -1};
    o.profile = profile;
    Simulation sim(parseScenario(yaml, "profile.yaml"), o);
    sim.setup();
    sim.run();
    const auto perf = nlohmann::json::parse(sim.lastResults())["performance"];
    if (!profile) {
      EXPECT_FALSE(perf.contains("phases"));
      continue;
    }
    ASSERT_TRUE(perf.contains("phases"));
    double sum = 0;
    for (const char* name : kPhaseNames) {
      ASSERT_TRUE(perf["phases"].contains(name)) << name;
      sum += perf["phases"][name]["fraction"].get<double>();
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
    EXPECT_GT(perf["phases"]["contact_forces"]["seconds"].get<double>(), 0.0);
    EXPECT_GT(perf["phases"]["integration"]["seconds"].get<double>(), 0.0);
    EXPECT_EQ(perf["phases"]["bonds"]["seconds"].get<double>(), 0.0) << "no bonds in this run";
  }
}

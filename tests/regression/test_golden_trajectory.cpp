// Golden-trajectory regression: the final state of a short, contact-rich
// run must match the stored one within a tight tolerance. A change of
// physics shows up here first; if it is intended, regenerate with
//   GRIST_UPDATE_GOLDEN=1 ./test_golden_trajectory
// and commit the new golden file with the change that explains it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "grist/scenario/scenario.hpp"
#include "grist/sim/simulation.hpp"

namespace {

const std::string kDir = std::string(GRIST_SOURCE_DIR) + "/tests/regression/";
// Positions are compared to 1 nm (5e-7 of a diameter), velocities to 1e-6 m/s:
// far above round-off differences from instruction selection over 3,000
// steps, far below any change of the contact law's behaviour.
constexpr double kPositionTol = 1e-9, kVelocityTol = 1e-6, kOmegaTol = 1e-3;

struct State {
  double v[9];
};

std::map<long long, State> runScenario() {
  grist::Simulation sim(grist::loadScenario(kDir + "bouncing_beads.yaml"), {"", 1, false, false});
  sim.run();
  std::map<long long, State> out;
  const auto& P = sim.particles();
  for (std::size_t i = 0; i < P.size(); ++i)
    out[P.id[i]] = {{P.position[i].x, P.position[i].y, P.position[i].z, P.velocity[i].x, P.velocity[i].y,
                     P.velocity[i].z, P.omega[i].x, P.omega[i].y, P.omega[i].z}};
  return out;
}

}  // namespace

TEST(GoldenTrajectory, BouncingBeadsMatchStoredFinalState) {
  const auto now = runScenario();
  const std::string golden = kDir + "golden/bouncing_beads.csv";
  if (const char* up = std::getenv("GRIST_UPDATE_GOLDEN"); up && std::string(up) == "1") {
    std::ofstream f(golden);
    f.precision(17);
    f << "id,x,y,z,vx,vy,vz,wx,wy,wz\n";
    for (const auto& [id, s] : now) {
      f << id;
      for (double x : s.v) f << ',' << x;
      f << '\n';
    }
    GTEST_SKIP() << "golden file rewritten: " << golden;
  }
  std::ifstream f(golden);
  ASSERT_TRUE(f) << "missing " << golden << " (run with GRIST_UPDATE_GOLDEN=1 to create it)";
  std::string line;
  std::getline(f, line);
  std::size_t rows = 0;
  while (std::getline(f, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::getline(ss, cell, ',');
    const long long id = std::stoll(cell);
    State g{};
    for (double& x : g.v) {
      std::getline(ss, cell, ',');
      x = std::stod(cell);
    }
    ASSERT_TRUE(now.count(id)) << "particle " << id << " missing";
    const State& s = now.at(id);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(s.v[k], g.v[k], kPositionTol) << "id " << id << " position " << k;
    for (int k = 3; k < 6; ++k) EXPECT_NEAR(s.v[k], g.v[k], kVelocityTol) << "id " << id << " velocity " << k;
    for (int k = 6; k < 9; ++k) EXPECT_NEAR(s.v[k], g.v[k], kOmegaTol) << "id " << id << " omega " << k;
    ++rows;
  }
  EXPECT_EQ(rows, now.size());
}

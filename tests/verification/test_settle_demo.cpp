// The main demo (examples/settle_demo.yaml): 4,000 frictional glass beads
// (diameters uniform in 1.8-2.2 mm) poured at rest into a box settle under
// gravity. The settled bed must pack like a random packing of near-monodisperse
// spheres, and its measured height must agree with that packing fraction.
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <omp.h>

#include "grist/scenario/scenario.hpp"
#include "grist/sim/simulation.hpp"

using namespace grist;

TEST(SettleDemo, PackingFractionAndBedHeight) {
  const int threads = omp_get_num_procs() >= 2 ? 2 : 1;
  Simulation sim(loadScenario(GRIST_SOURCE_DIR "/examples/settle_demo.yaml"),
                 RunOptions{"", threads, false, /*writeOutput*/ false});
  sim.run();
  const nlohmann::json r = nlohmann::json::parse(sim.lastResults());
  const nlohmann::json& m = r.at("measurements");
  const double phi = m.at("packing_fraction").at("value").get<double>();
  const double height = m.at("bed_height").at("value").get<double>();
  const double solid = m.at("bed_height").at("solid_volume").get<double>();
  const double floorArea = 0.04 * 0.04;  // the box: [0, 0.04] x [0, 0.04]
  const double phiBed = solid / (floorArea * height);
  std::printf("threads %d, %lld steps, t = %.4g s, ended by %s; packing fraction %.4f, bed height %.5g m, "
              "solid %.5g m3, bulk fraction %.4f, wall %.1f s\n",
              threads, r.at("steps").get<long long>(), r.at("time").get<double>(),
              r.at("stages").at(0).at("ended_by").get<std::string>().c_str(), phi, height, solid, phiBed,
              r.at("performance").at("wall_seconds").get<double>());
  EXPECT_EQ(r.at("particles").get<long long>(), 4000);
  EXPECT_EQ(r.at("particles_removed").get<long long>(), 0);

  // Random packings of equal spheres lie between random loose packing, 0.55
  // (Onoda & Liniger 1990, PRL 64, 2727) and random close packing, 0.64
  // (Scott & Kilgour 1969, J. Phys. D 2, 863); a +-10% size spread moves
  // these by less than 0.01. The region is a core away from the walls.
  EXPECT_GT(phi, 0.55);
  EXPECT_LT(phi, 0.64);

  // The bed as a whole: V_solid / (A h). A flat wall keeps sphere centres at
  // least r away, so the packing next to it is looser (an excess void of order
  // r/2 = 0.5 mm thick per unit wall area); the core region above excludes
  // that layer, the whole bed does not. Side walls, 0.5 mm x (perimeter
  // 0.16 m / area 0.0016 m2) ~ 5%, and floor, 0.5 mm / 18 mm ~ 3%, of the bed
  // volume: V_solid / (A h) is below the core value by up to ~0.05 (0.6 x 8%).
  // (h is taken where the slice density halves, which accounts for the rough top.)
  EXPECT_NEAR(phiBed, phi, 0.05);
}

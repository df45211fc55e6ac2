// An elastic sphere squeezed between a fixed plate and a piston driven down
// at constant speed v (issue 4, verification 3). No gravity, restitution 1
// (no dashpot), sphere and both walls of fixed materials.
//
// The two contacts are equal (same wall material, same R* = r), so each
// carries the overlap delta = d / 2 of the piston's travel d = v t, and each
// pushes with the Hertz force (Johnson 1985, eq. 4.23)
//   F = 4/3 E* sqrt(R*) delta^(3/2),  1/E* = (1 - nu_s^2)/E_s + (1 - nu_w^2)/E_w,
// which both walls feel, the piston upwards and the plate downwards. The
// sphere starts touching both walls and moving at -v/2, the velocity of the
// symmetric quasi-static solution (centre at r - v t / 2), so no oscillation is
// excited and inertia plays no part. Tolerance 2% over delta in [0.1, 1]
// delta_max (delta_max = 6% of r), for a plane, a disc and a mesh piston
// (a 2 x 2 x 2 triangle square touching the sphere at its centre vertex).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <fmt/format.h>

#include "grist/scenario/scenario.hpp"
#include "grist/sim/simulation.hpp"

using namespace grist;

namespace {

constexpr double kR = 5e-3;
constexpr double kEs = 1e7, kNuS = 0.3;   // sphere
constexpr double kEw = 2e9, kNuW = 0.25;  // both walls
constexpr double kV = 1e-3;               // piston speed, m/s
constexpr double kTol = 0.02;

// Flat square [-a, a]^2 at z = 0 in 2 x 2 cells, 8 triangles; the centre is a
// vertex shared by 6 of them.
std::string writePistonMesh(double a) {
  const auto dir = std::filesystem::temp_directory_path() / fmt::format("grist_piston_hertz_{}", ::getpid());
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "piston.stl").string();
  std::ofstream f(path);
  auto c = [a](int i) { return (i - 1) * a; };
  f << "solid piston\n";
  auto facet = [&](int i0, int j0, int i1, int j1, int i2, int j2) {
    f << "facet normal 0 0 -1\n outer loop\n";
    for (auto [i, j] : {std::pair{i0, j0}, std::pair{i1, j1}, std::pair{i2, j2}})
      f << fmt::format("  vertex {:.17g} {:.17g} 0\n", c(i), c(j));
    f << " endloop\nendfacet\n";
  };
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      facet(i, j, i + 1, j + 1, i + 1, j);
      facet(i, j, i, j + 1, i + 1, j + 1);
    }
  f << "endsolid piston\n";
  return path;
}

void squeeze(const std::string& piston, const char* label) {
  // delta_max = 6% of r: the piston travels 0.6 mm, more than half the skin
  // (0.1 d = 1 mm), so its wall candidates are rebuilt on the way.
  const double deltaMax = 0.06 * kR;
  const double T = 2 * deltaMax / kV;  // piston travel d = 2 delta
  const std::string yaml = fmt::format(
      "simulation: {{name: piston-hertz, gravity: [0, 0, 0], timestep: {{auto: 0.2}},\n"
      "             domain: {{min: [-0.02, -0.02, -0.01], max: [0.02, 0.02, 0.03]}}}}\n"
      "materials:\n  ball: {{density: 2500, youngs_modulus: {Es}, poisson_ratio: {nus}}}\n"
      "  metal: {{density: 7800, youngs_modulus: {Ew}, poisson_ratio: {nuw}}}\n"
      "interactions:\n  - {{between: [ball, metal], restitution: 1, static_friction: 0.5, rolling_friction: 0}}\n"
      "  - {{between: [ball, ball], restitution: 1, static_friction: 0.5, rolling_friction: 0}}\n"
      "contact_model: {{normal: hertz_mindlin, tangential: mindlin, rolling: none}}\n"
      "particles:\n  s: {{material: ball, shape: sphere, diameter: {d:.17g}}}\n"
      "walls:\n  plate: {{type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: metal}}\n"
      "  piston: {piston}\n"
      "insert:\n  - {{particles: s, at: [[0, 0, {r:.17g}]], velocities: [[0, 0, {vc:.17g}]]}}\n"
      "stages:\n  - {{name: squeeze, duration: {T:.17g}}}\n",
      fmt::arg("Es", kEs), fmt::arg("nus", kNuS), fmt::arg("Ew", kEw), fmt::arg("nuw", kNuW), fmt::arg("d", 2 * kR),
      fmt::arg("r", kR), fmt::arg("vc", -0.5 * kV), fmt::arg("T", T),
      fmt::arg("piston", fmt::format(fmt::runtime(piston), fmt::arg("z", 2 * kR), fmt::arg("v", -kV))));
  Simulation sim(parseScenario(yaml, "piston_hertz.yaml"), RunOptions{"", 1, false, false});
  sim.setup();

  const double eStar = 1.0 / ((1 - kNuS * kNuS) / kEs + (1 - kNuW * kNuW) / kEw);
  const long long steps = static_cast<long long>(std::ceil(T / sim.dt()));
  double maxErr = 0, maxAsym = 0, maxPoseErr = 0;
  // Least-squares fit of log F = log k + n log delta over the window.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int samples = 0;
  for (long long k = 0; k < steps; ++k) {
    sim.step();
    const double d = kV * sim.time();  // piston travel: the motion is exact in time
    maxPoseErr = std::max(maxPoseErr, std::abs(sim.wallState(1).pose.translation.z + d));
    const double delta = 0.5 * d;
    if (delta < 0.1 * deltaMax) continue;
    const double fPiston = sim.wallState(1).force.z;  // pushed up by the sphere
    const double fPlate = -sim.wallState(0).force.z;  // pushed down
    const double hertz = 4.0 / 3.0 * eStar * std::sqrt(kR) * std::pow(delta, 1.5);
    maxErr = std::max({maxErr, std::abs(fPiston / hertz - 1), std::abs(fPlate / hertz - 1)});
    maxAsym = std::max(maxAsym, std::abs(fPiston - fPlate) / hertz);
    sx += std::log(delta);
    sy += std::log(fPiston);
    sxx += std::log(delta) * std::log(delta);
    sxy += std::log(delta) * std::log(fPiston);
    ++samples;
  }
  const double slope = (samples * sxy - sx * sy) / (samples * sxx - sx * sx);
  const double prefactor = std::exp((sy - slope * sx) / samples) / (4.0 / 3.0 * eStar * std::sqrt(kR));
  std::printf("%s piston: %lld steps, %d samples, max |F/F_Hertz - 1| %.3e, |F_piston - F_plate| %.1e F, fitted "
              "exponent %.6f, prefactor / (4/3 E* sqrt r) %.6f (delta^n), piston pose error %.1e m\n",
              label, steps, samples, maxErr, maxAsym, slope, prefactor, maxPoseErr);
  ASSERT_GT(samples, 100);
  EXPECT_LT(maxErr, kTol);
  EXPECT_LT(std::abs(slope / 1.5 - 1), kTol);
  EXPECT_LT(maxPoseErr, 1e-12);
}

}  // namespace

TEST(PistonHertz, PlanePiston) {
  squeeze("{{type: plane, point: [0, 0, {z:.17g}], normal: [0, 0, -1], material: metal, "
          "motion: {{type: translate, velocity: [0, 0, {v:.17g}]}}}}",
          "plane");
}

TEST(PistonHertz, DiscPiston) {
  squeeze("{{type: disc, centre: [0, 0, {z:.17g}], normal: [0, 0, -1], radius: 0.01, material: metal, "
          "motion: {{type: translate, velocity: [0, 0, {v:.17g}]}}}}",
          "disc");
}

TEST(PistonHertz, MeshPistonOnAVertex) {
  const std::string file = writePistonMesh(0.01);
  squeeze(fmt::format("{{{{type: mesh, file: '{}', translate: [0, 0, {{z:.17g}}], material: metal, "
                      "motion: {{{{type: translate, velocity: [0, 0, {{v:.17g}}]}}}}}}}}",
                      file),
          "mesh");
  std::filesystem::remove_all(std::filesystem::path(file).parent_path());
}

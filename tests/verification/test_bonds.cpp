// Bonded-sphere grains (seed 002, issue 12 verification item 3): a bond
// breaks in pure tension at F = sigma_t A and in pure shear at F = tau A
// (within 1 %), a bonded cantilever bends as Euler-Bernoulli theory says
// (within 2 %), and a run with bonds that break restarts from a checkpoint
// bit-identically and does not depend on the thread count.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "grist/core/constants.hpp"
#include "grist/scenario/scenario.hpp"
#include "grist/sim/simulation.hpp"

using namespace grist;

namespace {

constexpr double kR = 0.5e-3;     // sphere radius, m
constexpr double kKn = 2.0e13;    // Pa/m
constexpr double kKs = 1.0e13;    // Pa/m
constexpr double kFrac = 0.8;     // bond radius / sphere radius
constexpr double kSigma = 2.4e6;  // maize, seed 002 Table 1
constexpr double kTau = 2.4e6;

// A straight grain of n touching spheres along x (gap 0 between neighbours).
std::string chainScenario(int n, double gravity, double sigma = kSigma, double tau = kTau) {
  std::string spheres;
  for (int k = 0; k < n; ++k) spheres += std::string(k ? ", " : "") + fmt::format("[{}, 0, 0, {}]", 2 * kR * k, kR);
  return fmt::format(
      "simulation: {{name: bond, gravity: [0, 0, {}], timestep: {{auto: 0.2}}, domain: {{min: [-0.05, -0.05, -0.05], "
      "max: [0.05, 0.05, 0.05]}}}}\n"
      "materials:\n  maize: {{density: 1300, youngs_modulus: 10.1e6, poisson_ratio: 0.48}}\n"
      "interactions:\n  - {{between: [maize, maize], restitution: 0.37, static_friction: 0.23}}\n"
      "particles:\n  kernel:\n    material: maize\n    shape: multisphere\n    spheres: [{}]\n"
      "    bonds: {{normal_stiffness: {}, shear_stiffness: {}, radius_fraction: {}, tensile_strength: {}, "
      "shear_strength: {}}}\n"
      "insert:\n  - {{particles: kernel, at: [[0, 0, 0]], orientations: [[1, 0, 0, 0]]}}\n"
      "stages:\n  - {{name: load, duration: 1.0}}\n",
      gravity, spheres, kKn, kKs, kFrac, sigma, tau);
}

Simulation make(const std::string& yaml, int threads = 1) {
  return Simulation(parseScenario(yaml, "bond.yaml"), RunOptions{"", threads, false, false, 0});
}

// Hold sphere i kinematically: no force moves it (the test sets its velocity).
void hold(ParticleStore& P, std::size_t i, const Vec3& v) {
  P.invMass[i] = 0;
  P.invInertia[i] = 0;
  P.velocity[i] = v;
  P.omega[i] = Vec3{};
}

double bondArea() { return kPi * (kFrac * kR) * (kFrac * kR); }

// Pull (or shear) two bonded spheres apart at a constant speed until the
// bond fails; returns the bond load of the last step it held.
BondLoad driveToFailure(const Vec3& speedOfSecond, long long& steps, double& dt) {
  Simulation sim = make(chainScenario(2, 0.0));
  sim.setup();
  dt = sim.dt();
  ParticleStore& P = sim.particles();
  for (std::size_t i = 0; i < P.size(); ++i) hold(P, i, P.id[i] == 0 ? Vec3{} : speedOfSecond);
  BondLoad last;
  steps = 0;
  while (sim.bonds().broken == 0 && steps < 1000000) {
    last = sim.bonds().bonds[0].load;
    sim.step();
    ++steps;
  }
  return last;
}

}  // namespace

TEST(Bonds, PureTensionBreaksAtTensileStrengthTimesArea) {
  long long steps = 0;
  double dt = 0;
  // 1 mm/s: the force grows by k_n A v dt per step, a small part of sigma A.
  const double v = 1e-3;
  const BondLoad last = driveToFailure(Vec3{v, 0, 0}, steps, dt);
  ASSERT_GT(steps, 200);  // resolved in many steps
  const double expected = kSigma * bondArea();
  std::printf("tension: %.6g N at failure, sigma_t A = %.6g N (%lld steps)\n", -last.normalForce, expected, steps);
  EXPECT_NEAR(-last.normalForce, expected, 0.01 * expected) << "steps " << steps;
  EXPECT_LT(norm(last.shearForce), 1e-9 * expected);
  // The stretch at failure is sigma_t / k_n: the stiffness is the one given.
  EXPECT_NEAR(static_cast<double>(steps) * v * dt, kSigma / kKn, 0.01 * kSigma / kKn);
}

TEST(Bonds, PureShearBreaksAtShearStrengthTimesArea) {
  long long steps = 0;
  double dt = 0;
  const double v = 1e-3;
  const BondLoad last = driveToFailure(Vec3{0, v, 0}, steps, dt);
  ASSERT_GT(steps, 200);
  const double expected = kTau * bondArea();
  std::printf("shear: %.6g N at failure, tau A = %.6g N (%lld steps)\n", norm(last.shearForce), expected, steps);
  EXPECT_NEAR(norm(last.shearForce), expected, 0.01 * expected) << "steps " << steps;
  // The shear force resists the motion of the second sphere (along -y).
  EXPECT_LT(last.shearForce.y, 0);
  // The slip at failure is tau / k_s.
  EXPECT_NEAR(static_cast<double>(steps) * v * dt, kTau / kKs, 0.01 * kTau / kKs);
}

TEST(Bonds, CantileverBendsAsEulerBernoulli) {
  // n spheres along x, sphere 0 clamped (fixed position and rotation), the
  // rest under gravity g along -z: point loads P_k = m g at x_k = k L_b.
  // Tip deflection of an Euler-Bernoulli cantilever under point loads:
  //   w(L) = sum_k P_k x_k^2 (3 L - x_k) / (6 E I),
  // with the bond beam's E I = k_n L_b I_b (moment M = k_n I_b dtheta and
  // curvature dtheta / L_b), plus the shear springs' part
  //   sum over bonds of V / (k_s A) (about 0.1 %; kept for exactness).
  constexpr int n = 11;
  constexpr double g = 2.0;
  Simulation sim = make(chainScenario(n, -g, 1e12, 1e12));
  sim.setup();
  ParticleStore& P = sim.particles();
  const double Lb = 2 * kR, Rb = kFrac * kR;
  const double Ib = 0.25 * kPi * Rb * Rb * Rb * Rb, Ab = kPi * Rb * Rb;
  const double EI = kKn * Lb * Ib;
  const double m = 1300 * sphereVolume(kR);
  const double L = (n - 1) * Lb;
  double expected = 0;
  for (int k = 1; k < n; ++k) {
    const double x = k * Lb;
    expected += m * g * x * x * (3 * L - x) / (6 * EI);
    expected += (n - k) * m * g / (kKs * Ab);  // shear force n - k loads beyond bond k
  }
  // Reach the static deflection with kinetic damping applied by the test
  // (velocities scaled down each step): the end state does not depend on it.
  for (long long s = 0; s < 60000; ++s) {
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.id[i] == 0) hold(P, i, Vec3{});
      else P.velocity[i] *= 0.999, P.omega[i] *= 0.999;
    }
    sim.step();
  }
  double tip = 0, x0 = 0, z0 = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.id[i] == 0) x0 = P.position[i].x, z0 = P.position[i].z;
  }
  double speed = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.id[i] == n - 1) tip = z0 - P.position[i].z;
    speed = std::max(speed, norm(P.velocity[i]));
  }
  (void)x0;
  ASSERT_EQ(sim.bonds().broken, 0);
  ASSERT_LT(expected, 1e-3 * L);  // small deflection: the linear theory applies
  std::printf("cantilever: tip deflection %.6g m, Euler-Bernoulli %.6g m (ratio %.5f)\n", tip, expected,
              tip / expected);
  EXPECT_NEAR(tip, expected, 0.02 * expected) << "tip " << tip << " m, speed left " << speed << " m/s";
}

namespace {

// A 2 x 2 x 3 block of touching spheres thrown at a steel floor, weak enough
// that the impact breaks some of its bonds and frees spheres.
std::string impactScenario() {
  std::string spheres;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 3; ++k)
        spheres += std::string(spheres.empty() ? "" : ", ") +
                   fmt::format("[{}, {}, {}, {}]", 2 * kR * i, 2 * kR * j, 2 * kR * k, kR);
  return fmt::format(
      "simulation: {{name: drop, gravity: [0, 0, -9.81], timestep: {{auto: 0.2}}}}\n"
      "materials:\n  maize: {{density: 1300, youngs_modulus: 10.1e6, poisson_ratio: 0.48}}\n"
      "  steel: {{density: 7800, youngs_modulus: 2.0e11, poisson_ratio: 0.3}}\n"
      "interactions:\n  - {{between: [maize, maize], restitution: 0.37, static_friction: 0.23}}\n"
      "  - {{between: [maize, steel], restitution: 0.4, static_friction: 0.48}}\n"
      "particles:\n  kernel:\n    material: maize\n    shape: multisphere\n    spheres: [{}]\n"
      "    bonds: {{normal_stiffness: 1.0e13, shear_stiffness: 5.0e12, tensile_strength: 0.3e6, "
      "shear_strength: 0.3e6}}\n"
      "walls:\n  box: {{type: box, min: [-0.01, -0.01, 0], max: [0.01, 0.01, 0.02], material: steel}}\n"
      "insert:\n  - {{particles: kernel, at: [[0, 0, 2.2e-3]], orientations: [[0.9, 0.1, 0.3, 0.2]], "
      "velocities: [[0.3, 0, -4]], angular_velocities: [[0, 200, 0]]}}\n"
      "stages:\n  - {{name: drop, duration: 1.0}}\n",
      spheres);
}

struct Snapshot {
  std::vector<std::int64_t> id;
  std::vector<Vec3> x, v, w;
  std::vector<Bond> bonds;
  long long broken = 0;
};

Snapshot snap(const Simulation& sim) {
  Snapshot s;
  const ParticleStore& P = sim.particles();
  s.id = P.id;
  s.x = P.position;
  s.v = P.velocity;
  s.w = P.omega;
  s.bonds = sim.bonds().bonds;
  s.broken = sim.bonds().broken;
  return s;
}

bool sameBits(const Vec3& a, const Vec3& b) { return std::memcmp(&a, &b, sizeof(Vec3)) == 0; }

void expectIdentical(const Snapshot& a, const Snapshot& b) {
  ASSERT_EQ(a.id, b.id);
  ASSERT_EQ(a.broken, b.broken);
  for (std::size_t i = 0; i < a.id.size(); ++i) {
    EXPECT_TRUE(sameBits(a.x[i], b.x[i]) && sameBits(a.v[i], b.v[i]) && sameBits(a.w[i], b.w[i]))
        << "sphere " << a.id[i];
  }
  ASSERT_EQ(a.bonds.size(), b.bonds.size());
  for (std::size_t k = 0; k < a.bonds.size(); ++k) {
    EXPECT_EQ(a.bonds[k].broken, b.bonds[k].broken) << "bond " << k;
    EXPECT_EQ(std::memcmp(&a.bonds[k].load.normalForce, &b.bonds[k].load.normalForce, sizeof(double)), 0);
    EXPECT_TRUE(sameBits(a.bonds[k].load.shearForce, b.bonds[k].load.shearForce)) << "bond " << k;
    EXPECT_TRUE(sameBits(a.bonds[k].load.bendingMoment, b.bonds[k].load.bendingMoment)) << "bond " << k;
  }
}

constexpr long long kImpactSteps = 4000;

}  // namespace

TEST(Bonds, ImpactBreaksSomeBondsAndRestartsBitIdentically) {
  Simulation a = make(impactScenario());
  a.setup();
  const std::size_t initial = a.bonds().bonds.size();
  // The first step at which a bond has broken: the checkpoint then holds a
  // pending rebuild (the freed pair joins the contact list next step).
  long long at = 0;
  std::string bytes;
  for (long long s = 0; s < kImpactSteps; ++s) {
    a.step();
    if (bytes.empty() && a.bonds().broken > 0) {
      bytes = a.checkpointBytes();
      at = s + 1;
    }
  }
  ASSERT_FALSE(bytes.empty()) << "no bond broke";
  EXPECT_GT(a.bonds().broken, 0);
  EXPECT_LT(a.bonds().broken, static_cast<long long>(initial));
  std::printf("impact: %lld of %zu bonds broken, first after %lld steps\n", a.bonds().broken, initial, at);
  Simulation b = make(impactScenario());
  b.restoreCheckpointBytes(bytes, "bonds.grist");
  for (long long s = at; s < kImpactSteps; ++s) b.step();
  expectIdentical(snap(a), snap(b));
}

TEST(Bonds, ImpactDoesNotDependOnTheThreadCount) {
  Simulation one = make(impactScenario(), 1);
  Simulation two = make(impactScenario(), 2);
  one.setup();
  two.setup();
  for (long long s = 0; s < kImpactSteps; ++s) {
    one.step();
    two.step();
  }
  EXPECT_GT(one.bonds().broken, 0);
  expectIdentical(snap(one), snap(two));
}

TEST(Bonds, FragmentsAreTheGroupsThatIntactBondsHold) {
  // Two bonded spheres: one fragment of twice a sphere's volume, diameter
  // 2^(1/3) d; once the bond has failed, two fragments of one sphere each.
  Simulation sim = make(chainScenario(2, 0.0));
  sim.setup();
  ParticleStore& P = sim.particles();
  const double m = 1300 * sphereVolume(kR);
  auto frags = sim.bonds().fragments(P, sim.scenario().templates);
  ASSERT_EQ(frags.size(), 1u);
  EXPECT_EQ(frags[0].spheres, 2u);
  EXPECT_NEAR(frags[0].mass, 2 * m, 1e-12 * m);
  EXPECT_NEAR(frags[0].size, std::cbrt(2.0) * 2 * kR, 1e-12 * kR);
  for (std::size_t i = 0; i < P.size(); ++i) hold(P, i, P.id[i] == 0 ? Vec3{} : Vec3{1e-2, 0, 0});
  for (int s = 0; s < 2000 && sim.bonds().broken == 0; ++s) sim.step();
  ASSERT_EQ(sim.bonds().broken, 1);
  frags = sim.bonds().fragments(P, sim.scenario().templates);
  ASSERT_EQ(frags.size(), 2u);
  for (const BondedPiece& f : frags) {
    EXPECT_EQ(f.spheres, 1u);
    EXPECT_NEAR(f.mass, m, 1e-12 * m);
    EXPECT_NEAR(f.size, 2 * kR, 1e-12 * kR);
  }
}

TEST(Bonds, BondedSpheresFeelTheBondNotTheContact) {
  // Two spheres overlapping by 10 % of a diameter (as in the axisymmetric and
  // triaxial layouts), bonded at rest: the pair is left out of the contact
  // list, so nothing pushes them apart and they stay exactly at rest.
  std::string yaml = chainScenario(2, 0.0);
  const std::string from = fmt::format("[{}, 0, 0, {}]", 2 * kR, kR);
  yaml.replace(yaml.find(from), from.size(), fmt::format("[{}, 0, 0, {}]", 1.8 * kR, kR));
  Simulation sim = make(yaml);
  sim.setup();
  ASSERT_EQ(sim.bonds().bonds.size(), 1u);
  const double L0 = sim.bonds().bonds[0].length0;
  EXPECT_NEAR(L0, 1.8 * kR, 1e-12 * kR);
  for (int s = 0; s < 1000; ++s) sim.step();
  const ParticleStore& P = sim.particles();
  EXPECT_NEAR(norm(P.position[0] - P.position[1]), L0, 1e-12 * kR);
  EXPECT_EQ(norm(P.velocity[0]) + norm(P.velocity[1]), 0.0);
  EXPECT_EQ(sim.particleContacts(), 0u);
}

TEST(Bonds, ResultsSeriesAndVtkReportTheBonds) {
  // The 2 x 2 x 3 block has 6 + 6 + 8 = 20 face bonds. Run the impact for
  // 5 ms with output: results.json, bonds.csv and the last VTK frame of
  // broken bonds must agree with the bond store.
  std::string yaml = impactScenario();
  yaml.replace(yaml.find("duration: 1.0"), 13, "duration: 0.005");
  yaml += "output: {interval: 0.001, vtk: true, series: [bonds]}\n";
  const std::string dir = ::testing::TempDir() + "grist_bonds_output";
  std::filesystem::remove_all(dir);
  Simulation sim(parseScenario(yaml, "bonds.yaml"), RunOptions{dir, 1, false, true});
  sim.run();
  const nlohmann::json b = nlohmann::json::parse(sim.lastResults()).at("bonds");
  EXPECT_EQ(b.at("initial").get<long long>(), 20);
  const long long broken = sim.bonds().broken;
  ASSERT_GT(broken, 0);
  EXPECT_EQ(b.at("broken").get<long long>(), broken);
  EXPECT_EQ(b.at("intact").get<long long>(), 20 - broken);
  const auto frags = sim.bonds().fragments(sim.particles(), sim.scenario().templates);
  EXPECT_EQ(b.at("fragments").at("count").get<std::size_t>(), frags.size());
  double mass = 0;
  for (const auto& p : b.at("fragments").at("pieces")) mass += p.at("mass").get<double>();
  EXPECT_NEAR(mass, 12 * 1300 * sphereVolume(kR), 1e-12);  // every sphere in exactly one fragment
  // The series' last row and the frame's broken-bond lines.
  std::ifstream csv(dir + "/bonds.csv");
  std::string line, last;
  std::getline(csv, line);
  EXPECT_EQ(line, "time,bonds_initial,bonds_intact,bonds_broken,fragments");
  while (std::getline(csv, line)) last = line;
  EXPECT_NE(last.find(fmt::format(",20,{},{},{}", 20 - broken, broken, frags.size())), std::string::npos) << last;
  std::ifstream pvd(dir + "/bonds.pvd");
  std::string pvdText((std::istreambuf_iterator<char>(pvd)), std::istreambuf_iterator<char>());
  const std::size_t at = pvdText.rfind("vtk/bonds_");
  ASSERT_NE(at, std::string::npos);
  std::ifstream vtp(dir + "/" + pvdText.substr(at, 20));
  std::string vtpText((std::istreambuf_iterator<char>(vtp)), std::istreambuf_iterator<char>());
  EXPECT_NE(vtpText.find(fmt::format("NumberOfLines=\"{}\"", broken)), std::string::npos);
}

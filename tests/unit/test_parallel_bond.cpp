// The parallel bond's pure functions (contact/parallel_bond.hpp) against
// values worked out by hand, Poisson's ratio 0.5 (seed 002 Table 1: wheat),
// and the bad `bonds:` input `grist check` refuses.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "grist/contact/parallel_bond.hpp"
#include "grist/core/constants.hpp"
#include "grist/integrate/timestep.hpp"
#include "grist/material/material.hpp"
#include "grist/shape/bond_layout.hpp"
#include "scenario_text.hpp"

using namespace grist;

namespace {
constexpr double kTight = 1e-12;
BondParams params() { return {2.0e13, 1.0e13, 2.4e6, 2.2e6}; }
}  // namespace

TEST(ParallelBond, SectionOfRadius) {
  const BondSection s = bondSection(1e-3);
  EXPECT_NEAR(s.area, 3.141592653589793e-6, 1e-6 * kTight);
  EXPECT_NEAR(s.inertia, 7.853981633974483e-13, 1e-13 * kTight);
  EXPECT_NEAR(s.polar, 1.5707963267948966e-12, 1e-12 * kTight);
}

TEST(ParallelBond, IncrementsByHand) {
  const BondSection s = bondSection(1e-3);
  const BondParams p = params();
  BondLoad load;
  BondMotion m;
  m.normal = {1, 0, 0};
  m.length = 0.999e-3;  // 1 um shorter than at bonding: compression
  m.shearVelocity = {0, 1e-3, 0};
  m.relativeOmega = {2, 0, 3};  // twist 2 rad/s about n, bending 3 rad/s about z
  m.dt = 1e-6;
  advanceBond(load, m, s, p, 1e-3);
  // F_n = k_n A (L0 - L) = 2e13 * pi e-6 * 1e-6 = 62.83185 N
  EXPECT_NEAR(load.normalForce, 62.83185307179586, 1e-9);
  // F_s = -k_s A v dt = -1e13 * pi e-6 * 1e-9 = -0.0314159 N along y
  EXPECT_NEAR(load.shearForce.y, -0.031415926535897934, 1e-15);
  EXPECT_EQ(load.shearForce.x, 0);
  // M_t = -k_s J w_n dt = -1e13 * 1.5708e-12 * 2 * 1e-6 = -3.14159e-5 N m
  EXPECT_NEAR(load.twistMoment, -3.1415926535897935e-5, 1e-17);
  // M_b = -k_n I w_b dt = -2e13 * 7.854e-13 * 3 * 1e-6 = -4.71239e-5 N m along z
  EXPECT_NEAR(load.bendingMoment.z, -4.71238898038469e-5, 1e-17);
  // A second step adds the same increments; the normal force stays total.
  advanceBond(load, m, s, p, 1e-3);
  EXPECT_NEAR(load.normalForce, 62.83185307179586, 1e-9);
  EXPECT_NEAR(load.shearForce.y, -2 * 0.031415926535897934, 1e-15);
  EXPECT_NEAR(load.twistMoment, -2 * 3.1415926535897935e-5, 1e-17);
}

TEST(ParallelBond, ShearAndBendingTurnWithTheBond) {
  // A shear force along y on a bond along x; the bond turns by 30 degrees
  // about z with no relative motion: the force turns with it, magnitude kept.
  const BondSection s = bondSection(1e-3);
  BondLoad load;
  load.shearForce = {0, 1, 0};
  load.bendingMoment = {0, 0, 2};  // already normal to the bond's new axis: unchanged
  const double a = kPi / 6;
  BondMotion m;
  m.normal = {std::cos(a), std::sin(a), 0};
  m.length = 1e-3;
  m.dt = 1e-6;
  advanceBond(load, m, s, params(), 1e-3);
  EXPECT_NEAR(load.shearForce.x, -0.5, kTight);
  EXPECT_NEAR(load.shearForce.y, std::sqrt(3.0) / 2, kTight);
  EXPECT_NEAR(load.bendingMoment.z, 2, kTight);
  EXPECT_NEAR(norm(load.bendingMoment), 2, kTight);
}

TEST(ParallelBond, StressesOfSeed002) {
  const BondSection s = bondSection(0.5e-3);
  BondLoad load;
  load.normalForce = -1.0;              // 1 N of tension
  load.bendingMoment = {0, 3e-4, 4e-4};  // |M_b| = 5e-4 N m
  load.shearForce = {0, 0.6, 0.8};       // |F_s| = 1 N
  load.twistMoment = -2e-4;
  const BondStress st = bondStress(load, s);
  // By hand: A = pi 0.25e-6 = 7.853982e-7 m2, I = pi 6.25e-14 / 4 = 4.908739e-14 m4,
  // J = 2 I. sigma = 1 / A + 5e-4 * 5e-4 / I = 1.273240e6 + 5.092958e6 = 6.366198e6 Pa;
  // tau = 1 / A + 2e-4 * 5e-4 / J = 1.273240e6 + 1.018592e6 = 2.291831e6 Pa.
  EXPECT_NEAR(st.tensile, 6.366198e6, 1.0);
  EXPECT_NEAR(st.shear, 2.291831e6, 1.0);
  const double A = kPi * 0.25e-6, I = kPi * 0.0625e-12 / 4;
  // Compression lowers the tensile stress.
  load.normalForce = 1.0;
  EXPECT_NEAR(bondStress(load, s).tensile, -1.0 / A + 5e-4 * 0.5e-3 / I, 1e-6);
}

TEST(ParallelBond, FailsOnlyAboveEitherStrength) {
  const BondParams p = params();
  EXPECT_FALSE(bondFails({2.4e6, 2.2e6}, p));  // at the strengths: holds
  EXPECT_TRUE(bondFails({2.4e6 * (1 + 1e-12), 0}, p));
  EXPECT_TRUE(bondFails({0, 2.2e6 * (1 + 1e-12)}, p));
  EXPECT_FALSE(bondFails({-1e9, 0}, p));  // compression alone never breaks it
}

TEST(ParallelBond, ForcesBalanceAndConserveAngularMomentum) {
  BondLoad load;
  load.normalForce = 2.0;
  load.shearForce = {0, 0.3, -0.4};
  load.twistMoment = 1e-4;
  load.bendingMoment = {0, 2e-4, 1e-4};
  const Vec3 xa{0.1, 0.2, 0.3}, n{1, 0, 0};
  const double ra = 1e-3, rb = 0.6e-3, gap = 0.1e-3;
  const Vec3 xb = xa + n * (ra + rb + gap);
  const double armA = ra + 0.5 * gap, armB = rb + 0.5 * gap;
  const BondForces f = bondForces(load, n, armA, armB);
  EXPECT_NEAR(norm(f.forceA + f.forceB), 0, kTight);
  // Torques about the origin: the pair's angular momentum is unchanged.
  const Vec3 total = cross(xa, f.forceA) + f.torqueA + cross(xb, f.forceB) + f.torqueB;
  EXPECT_NEAR(norm(total), 0, 1e-15);
  // The normal force pushes b along +n in compression.
  EXPECT_NEAR(f.forceB.x, 2.0, kTight);
  // The shear force at the bond's centre turns b by -arm_b n x F_s.
  EXPECT_NEAR(f.torqueB.y, -armB * 0.4 + 2e-4, 1e-15);
}

TEST(BondLayout, PairsWithinTheGapAndPieces) {
  // Three spheres in a row, touching, and a fourth 0.2 mm off the third.
  const std::vector<Vec3> c = {{0, 0, 0}, {2e-3, 0, 0}, {4e-3, 0, 0}, {6.2e-3, 0, 0}};
  const std::vector<double> r = {1e-3, 1e-3, 1e-3, 1e-3};
  auto pairs = bondPairs(c, r, 0.5, 0.0);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0].a, 0u);
  EXPECT_EQ(pairs[0].b, 1u);
  EXPECT_NEAR(pairs[0].length, 2e-3, kTight);
  EXPECT_NEAR(pairs[0].radius, 0.5e-3, kTight);
  EXPECT_EQ(bondedPieces(4, pairs), 2u);
  pairs = bondPairs(c, r, 0.5, 0.25e-3);
  EXPECT_EQ(pairs.size(), 3u);
  EXPECT_EQ(bondedPieces(4, pairs), 1u);
}

TEST(PoissonRatio, HalfIsAcceptedAndRegular) {
  // Wheat, seed 002 Table 1: nu = 0.5, E = 21.2 MPa.
  const std::string yaml =
      "simulation: {name: w, gravity: [0, 0, -9.81], timestep: {auto: 0.2}}\n"
      "materials:\n  wheat: {density: 1320, youngs_modulus: 21.2e6, poisson_ratio: 0.5}\n"
      "interactions:\n  - {between: [wheat, wheat], restitution: 0.32, static_friction: 0.26}\n"
      "particles:\n  g: {material: wheat, shape: sphere, diameter: 3.0e-3}\n"
      "insert:\n  - {particles: g, at: [[0, 0, 0]]}\n"
      "stages:\n  - {name: s, duration: 0.001}\n";
  const Scenario s = parseScenario(yaml, "wheat.yaml");
  const Material& m = s.materials[0];
  EXPECT_NEAR(m.shearModulus, 21.2e6 / 3, 1e-6);  // G = E / (2 (1 + nu))
  // E* = 1 / (2 (1 - nu^2) / E) = E / 1.5; G* = 1 / (2 (2 - nu) / G) = G / 3.
  EXPECT_NEAR(equivalentYoungs(m, m), 21.2e6 / 1.5, 1e-6);
  EXPECT_NEAR(equivalentShear(m, m), 21.2e6 / 9, 1e-6);
  const double tr = rayleighTimestep(1.5e-3, 1320, m.shearModulus, 0.5);
  EXPECT_NEAR(tr, kPi * 1.5e-3 * std::sqrt(1320 / (21.2e6 / 3)) / (0.1631 * 0.5 + 0.8766), 1e-15);
}

namespace {
const std::string kFile = "bonds.yaml";
const std::string kBonded = R"(simulation: {name: b, gravity: [0, 0, -9.81], timestep: {auto: 0.2}}
materials:
  maize: {density: 1300, youngs_modulus: 10.1e6, poisson_ratio: 0.48}
interactions:
  - {between: [maize, maize], restitution: 0.37, static_friction: 0.23}
particles:
  kernel:
    material: maize
    shape: multisphere
    spheres: [[0, 0, 0, 1.0e-3], [2.0e-3, 0, 0, 1.0e-3], [4.0e-3, 0, 0, 1.0e-3]]
    bonds: {normal_stiffness: 1.0e13, shear_stiffness: 5.0e12, radius_fraction: 0.8, gap: 0, tensile_strength: 2.4e6, shear_strength: 2.4e6}
insert:
  - {particles: kernel, at: [[0, 0, 0.01]]}
stages:
  - {name: s, duration: 0.001}
)";
void expectBondError(const std::string& from, const std::string& to, const std::string& lineNeedle,
                     const std::string& key, const std::vector<std::string>& fragments) {
  const std::string t = test::replaceOnce(kBonded, from, to);
  test::expectParseError(t, kFile, test::lineOf(t, lineNeedle), key, fragments);
}
}  // namespace

TEST(BondInput, ValidParses) {
  const Scenario s = parseScenario(kBonded, kFile);
  ASSERT_TRUE(s.templates[0].isBonded());
  EXPECT_EQ(s.templates[0].bonds->params.tensileStrength, 2.4e6);
  EXPECT_EQ(s.templates[0].bonds->radiusFraction, 0.8);
}

TEST(BondInput, BadValuesNamed) {
  expectBondError("normal_stiffness: 1.0e13", "normal_stiffness: 0", "bonds:", "particles.kernel.bonds.normal_stiffness",
                  {"found 0"});
  expectBondError("shear_stiffness: 5.0e12", "shear_stiffness: -5", "bonds:", "particles.kernel.bonds.shear_stiffness",
                  {"found -5"});
  expectBondError("tensile_strength: 2.4e6", "tensile_strength: 0", "bonds:",
                  "particles.kernel.bonds.tensile_strength", {"found 0"});
  expectBondError("shear_strength: 2.4e6", "shear_strength: -1", "bonds:", "particles.kernel.bonds.shear_strength",
                  {"found -1"});
  for (const std::string bad : {"0", "1.2"})
    expectBondError("radius_fraction: 0.8", "radius_fraction: " + bad, "bonds:",
                    "particles.kernel.bonds.radius_fraction", {"(0, 1]", "found " + bad});
  expectBondError("gap: 0,", "gap: -1.0e-4,", "bonds:", "particles.kernel.bonds.gap", {"found -0.0001"});
}

TEST(BondInput, AGapThatLeavesPiecesIsRefused) {
  // The third sphere 0.5 mm off the second: gap 0 bonds only the first two.
  expectBondError("[4.0e-3, 0, 0, 1.0e-3]", "[4.5e-3, 0, 0, 1.0e-3]", "bonds:", "particles.kernel.bonds.gap",
                  {"template 'kernel'", "2 separate pieces"});
  // Nothing bonded at all.
  expectBondError("[[0, 0, 0, 1.0e-3], [2.0e-3, 0, 0, 1.0e-3], [4.0e-3, 0, 0, 1.0e-3]]",
                  "[[0, 0, 0, 1.0e-3], [3.0e-3, 0, 0, 1.0e-3], [6.0e-3, 0, 0, 1.0e-3]]", "bonds:",
                  "particles.kernel.bonds.gap", {"bonds no pair"});
}

TEST(BondInput, BondsOnASphereAndBesideRigidGrainsRefused) {
  expectBondError("    shape: multisphere\n    spheres: [[0, 0, 0, 1.0e-3], [2.0e-3, 0, 0, 1.0e-3], [4.0e-3, 0, 0, 1.0e-3]]\n",
                  "    shape: sphere\n    diameter: 2.0e-3\n", "bonds:", "particles.kernel.bonds",
                  {"sphere template"});
  expectBondError("insert:\n", "  rice: {material: maize, shape: multisphere, spheres: [[0, 0, 0, 1.0e-3], [1.0e-3, 0, 0, 1.0e-3]]}\ninsert:\n",
                  "bonds:", "particles.kernel.bonds", {"rigid multi-sphere template 'rice'", "separate scenarios"});
}

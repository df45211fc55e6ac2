// Designs, response surfaces, Sobol indices, objectives and parameter paths
// of grist calibrate against hand-derived and published values.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "grist/calibrate/designs.hpp"
#include "grist/calibrate/objective.hpp"
#include "grist/calibrate/parameter_path.hpp"
#include "grist/calibrate/response_surface.hpp"

using namespace grist::calibrate;

TEST(Designs, GridCountsAndLevels) {
  const auto g = gridDesign({3, 2});
  ASSERT_EQ(g.size(), 6u);
  EXPECT_EQ(g[0], (UnitPoint{0, 0}));
  EXPECT_EQ(g[1], (UnitPoint{0, 1}));  // the last parameter fastest
  EXPECT_EQ(g[2], (UnitPoint{0.5, 0}));
  EXPECT_EQ(g[5], (UnitPoint{1, 1}));
}

TEST(Designs, LatinHypercubeHasOnePointPerStratum) {
  const int n = 17, d = 4;
  const auto p = latinHypercubeDesign(n, d, 42);
  ASSERT_EQ(p.size(), static_cast<std::size_t>(n));
  for (int i = 0; i < d; ++i) {
    std::set<int> strata;
    for (const auto& u : p) {
      EXPECT_GE(u[i], 0.0);
      EXPECT_LT(u[i], 1.0);
      strata.insert(static_cast<int>(std::floor(u[i] * n)));
    }
    EXPECT_EQ(strata.size(), static_cast<std::size_t>(n)) << "dimension " << i;
  }
  EXPECT_EQ(p, latinHypercubeDesign(n, d, 42));
  EXPECT_NE(p, latinHypercubeDesign(n, d, 43));
}

TEST(Designs, SobolFirstPointsArePublishedOnes) {
  // The unscrambled Sobol sequence with Joe-Kuo direction numbers (as
  // scipy.stats.qmc.Sobol(d=3, scramble=False) lists it).
  const std::vector<UnitPoint> expected{{0, 0, 0},           {0.5, 0.5, 0.5},     {0.75, 0.25, 0.25},
                                        {0.25, 0.75, 0.75},  {0.375, 0.375, 0.625}, {0.875, 0.875, 0.125},
                                        {0.625, 0.125, 0.875}, {0.125, 0.625, 0.375}};
  EXPECT_EQ(sobolDesign(8, 3), expected);
  // Balance: 2^m points put 2^(m-1) in each half of every coordinate (8 dims).
  const auto p = sobolDesign(64, 8);
  for (int i = 0; i < 8; ++i) {
    int low = 0;
    for (const auto& u : p) low += u[i] < 0.5;
    EXPECT_EQ(low, 32) << "dimension " << i;
  }
}

TEST(Designs, BoxBehnkenStructure) {
  const auto p = boxBehnkenDesign(3, 3);
  ASSERT_EQ(p.size(), 15u);  // 12 edge midpoints + 3 centres
  for (std::size_t k = 0; k < 12; ++k) {
    int centre = 0;
    for (double c : p[k]) {
      EXPECT_TRUE(c == 0 || c == 0.5 || c == 1);
      centre += c == 0.5;
    }
    EXPECT_EQ(centre, 1);  // exactly one factor at its centre
  }
  EXPECT_EQ(p[14], (UnitPoint{0.5, 0.5, 0.5}));
  EXPECT_EQ(boxBehnkenDesign(4, 0).size(), 24u);
  EXPECT_EQ(boxBehnkenDesign(5, 0).size(), 40u);
}

TEST(Designs, CentralCompositeFaceAndRotatable) {
  const auto f = centralCompositeDesign(2, 1.0, 1);
  ASSERT_EQ(f.size(), 9u);  // 4 + 4 + 1: the 3x3 grid for k = 2
  EXPECT_EQ(f[0], (UnitPoint{0, 0}));
  EXPECT_EQ(f[4], (UnitPoint{0, 0.5}));
  const double a = rotatableAlpha(3);
  EXPECT_NEAR(a, std::pow(8.0, 0.25), 1e-15);
  const auto r = centralCompositeDesign(3, a, 2);
  ASSERT_EQ(r.size(), 8u + 6u + 2u);
  EXPECT_NEAR(r[0][0], 0.5 - 0.5 / a, 1e-15);  // factorial points at +-1/alpha in the box
  EXPECT_EQ(r[8][0], 0.0);                     // axial points on the faces
  EXPECT_EQ(r[9][0], 1.0);
}

namespace {
// y = 2 + 3a - b + 0.5ab + 4a^2 - 2b^2 on a 4x4 grid in [-1, 1]^2.
double exactQuadratic(double a, double b) { return 2 + 3 * a - b + 0.5 * a * b + 4 * a * a - 2 * b * b; }
}  // namespace

TEST(ResponseSurface, RecoversAnExactQuadratic) {
  std::vector<std::vector<double>> x;
  std::vector<double> y;
  for (double a : {-1.0, -1.0 / 3, 1.0 / 3, 1.0})
    for (double b : {-1.0, -1.0 / 3, 1.0 / 3, 1.0}) x.push_back({a, b}), y.push_back(exactQuadratic(a, b));
  const ResponseSurface s = fitQuadratic(x, y);
  const std::vector<double> expected{2, 3, -1, 0.5, 4, -2};
  ASSERT_EQ(s.coefficients.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) EXPECT_NEAR(s.coefficients[k], expected[k], 1e-10) << k;
  EXPECT_NEAR(s.rSquared, 1.0, 1e-12);
  EXPECT_NEAR(s.predict({0.2, -0.7}), exactQuadratic(0.2, -0.7), 1e-10);
}

TEST(ResponseSurface, FTestOfAKnownRegression) {
  // One parameter at x = -1, 0, 1, each twice: y = 1,2 | 2,3 | 5,4.
  // Hand: mean 17/6; cell means 1.5, 2.5, 4.5 fit exactly (3 terms, 3 levels),
  // SSE = 6 x 0.25 = 1.5, SST = sum y^2 - 6 mean^2 = 59 - 289/6 = 65/6,
  // SSR = 65/6 - 1.5 = 28/3; F = (28/3 / 2) / (1.5 / 3) = 28/3; R^2 = 56/65.
  const std::vector<std::vector<double>> x{{-1}, {-1}, {0}, {0}, {1}, {1}};
  const std::vector<double> y{1, 2, 2, 3, 5, 4};
  const ResponseSurface s = fitQuadratic(x, y);
  EXPECT_NEAR(s.sse, 1.5, 1e-12);
  EXPECT_NEAR(s.fStatistic, 28.0 / 3, 1e-12);
  EXPECT_NEAR(s.rSquared, 56.0 / 65, 1e-12);
  EXPECT_NEAR(s.adjustedRSquared, 1 - (9.0 / 65) * 5 / 3, 1e-12);
  // P(F(2, 3) > f) = (1 + 2f/3)^(-3/2) (closed form for d1 = 2).
  EXPECT_NEAR(s.pValue, std::pow(1 + 2 * (28.0 / 3) / 3, -1.5), 1e-12);
  // Standard error of the slope: s^2 (X^T X)^-1 with s^2 = 0.5: x'x = 4 -> 0.5/4.
  EXPECT_NEAR(s.standardErrors[1], std::sqrt(0.5 / 4), 1e-12);
}

TEST(ResponseSurface, TooFewPointsOrLevelsAreRefused) {
  EXPECT_THROW(fitQuadratic({{0, 0}, {1, 1}}, {1, 2}), std::invalid_argument);
  EXPECT_THROW(fitQuadratic(std::vector<std::vector<double>>{{-1}, {1}, {-1}, {1}}, {1, 2, 1, 2}), std::invalid_argument);
}

TEST(SobolIndices, AnalyticForAQuadratic) {
  // f = 3a - b + 0.5ab + 4a^2 - 2b^2: V_a = 9/3 + 16 x 4/45, V_b = 1/3 + 4 x 4/45,
  // V_ab = 0.25/9 (x_i uniform on [-1, 1]).
  ResponseSurface s;
  s.k = 2;
  s.coefficients = {2, 3, -1, 0.5, 4, -2};
  const SobolIndices si = sobolIndices(s);
  const double va = 3 + 64.0 / 45, vb = 1.0 / 3 + 16.0 / 45, vab = 0.25 / 9, v = va + vb + vab;
  EXPECT_NEAR(si.variance, v, 1e-14);
  EXPECT_NEAR(si.firstOrder[0], va / v, 1e-14);
  EXPECT_NEAR(si.firstOrder[1], vb / v, 1e-14);
  EXPECT_NEAR(si.total[0], (va + vab) / v, 1e-14);
  // Monte Carlo check of the total variance of f over the box (midpoint rule).
  double sum = 0, sum2 = 0;
  const int n = 400;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double f = s.predict({-1 + (i + 0.5) * 2.0 / n, -1 + (j + 0.5) * 2.0 / n});
      sum += f, sum2 += f * f;
    }
  const double m = sum / (n * n);
  EXPECT_NEAR(sum2 / (n * n) - m * m, v, 1e-3);
}

TEST(Objective, WeightedSquaresAndMultiplicative) {
  const std::vector<LabValue> lab{{1.0, 0.5, 2.0}, {10.0, 1.0, 1.0}};
  EXPECT_DOUBLE_EQ(weightedSquares({2.0, 7.0}, lab), 2 * 4.0 + 9.0);
  EXPECT_TRUE(std::isnan(weightedSquares({NAN, 7.0}, lab)));
  // Deviations d1 = |y - 1|/0.5, d2 = |y - 10|: points (d1, d2) = (0, 3), (2, 1), (4, 2).
  const auto k = multiplicativeCriterion({{1.0, 7.0}, {2.0, 11.0}, {3.0, 12.0}}, lab);
  // seed 002 eq. (24): prod ((d - d_min)/(d_max - d_min))^w
  EXPECT_DOUBLE_EQ(k[0], 0.0);
  EXPECT_DOUBLE_EQ(k[1], std::pow(0.5, 2) * 0.0);
  EXPECT_DOUBLE_EQ(k[2], 1.0 * 0.5);
}

TEST(ParameterPath, EachFormSetsItsValue) {
  YAML::Node t = YAML::Load(R"(
simulation: {timestep: {auto: 0.2}}
materials: {rice: {shear_modulus: 1.0e7}}
interactions:
  - {between: [rice, steel], static_friction: 0.3}
  - {between: [rice, rice], static_friction: 0.5}
insert: [{count: 10}, {count: 20}]
)");
  setByPath(t, "simulation.timestep.auto", 0.1);
  setByPath(t, "materials.rice.shear_modulus", 2e7);
  setByPath(t, "interactions[steel, rice].static_friction", 0.25);
  setByPath(t, "insert[1].count", 30);
  setByPath(t, "interactions[rice,rice].rolling_friction", 0.05);  // a new last key
  EXPECT_EQ(valueAtPath(t, "simulation.timestep.auto"), 0.1);
  EXPECT_EQ(valueAtPath(t, "materials.rice.shear_modulus"), 2e7);
  EXPECT_EQ(t["interactions"][0]["static_friction"].as<double>(), 0.25);
  EXPECT_EQ(t["interactions"][1]["static_friction"].as<double>(), 0.5);
  EXPECT_EQ(t["insert"][1]["count"].as<double>(), 30);
  EXPECT_EQ(t["insert"][0]["count"].as<double>(), 10);
  EXPECT_EQ(t["interactions"][1]["rolling_friction"].as<double>(), 0.05);
  EXPECT_EQ(t["interactions"].size(), 2u);
}

TEST(ParameterPath, BadPathsAreRefused) {
  const YAML::Node t = YAML::Load("simulation: {timestep: {auto: 0.2}, name: x}\ninsert: [{count: 1}]\n"
                                  "interactions: [{between: [a, b], restitution: 0.5}]\n");
  for (const char* p : {"simulation.timestep", "simulation.name", "materials.rice.density", "insert[3].count",
                        "insert[x].count", "interactions[a,c].restitution", "interactions[a,b]", "simulation..seed",
                        "simulation.timestep.auto.more"})
    EXPECT_THROW(valueAtPath(t, p), PathError) << p;
}

TEST(ParameterPath, RelativeFilesBecomeAbsolute) {
  YAML::Node t = YAML::Load("walls: {chute: {type: mesh, file: meshes/chute.stl}, w: {file: /abs/x.stl}}\n");
  resolveFilePaths(t, "/data/base");
  EXPECT_EQ(t["walls"]["chute"]["file"].as<std::string>(), "/data/base/meshes/chute.stl");
  EXPECT_EQ(t["walls"]["w"]["file"].as<std::string>(), "/abs/x.stl");
}

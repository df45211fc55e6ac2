// Triangle-mesh walls against the analytic plane they tile.
//
// (a) A sphere on a floor made of 2 N^2 triangles (an ASCII STL written here)
// must behave exactly as on the analytic plane z = 0: the mesh contact
// (Ericson 2005 closest point, one contact per touching point, history handed
// over from triangle to triangle) adds nothing but round-off. Gravity is
// tilted (an incline of slope g_t / g_n along the path) so that the rolling
// sphere carries a loaded tangential spring (F_t = 2/7 m g_t) across every
// edge and vertex: a lost or doubled history, or a second contact at an
// edge, would change the force by O(F_t) or O(m g) and the path by far more
// than the 1e-9 m allowed over 1 s (issue 4, verification 1). The force on
// the wall is compared sample by sample (no jump at an edge: within 1e-6 m g).
// The plane run is itself checked against rigid-body rolling (slip ends at
// t_s = v0 / (7/2 mu_d g_n - g_t), then a = 5/7 g_t; Routh 1905), within 1%.
//
// (b) A sphere resting on the mesh exactly above a vertex shared by 6
// triangles, or above an edge shared by 2, has one contact: the wall force is
// m g within 1e-6 relative at the Hertz single-contact overlap
// delta = (m g / (4/3 E* sqrt(r)))^(2/3) (Johnson 1985), and after dropping
// from first touch and settling (damped) it rests at that overlap
// (issue 4, verification 2). Counting the contact k times would give k m g
// at that overlap and a settled overlap k^(-2/3) delta.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <unistd.h>

#include <fmt/format.h>

#include "grist/scenario/scenario.hpp"
#include "grist/sim/simulation.hpp"

using namespace grist;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kR = 5e-3, kRho = 2500, kE = 1e7, kNu = 0.3;
constexpr double kGn = 9.81;  // normal gravity
constexpr int kN = 16;        // cells per side of the tiled square
constexpr double kL = 0.32;   // side of the square, m: cells of 20 mm
constexpr double kH = kL / kN;

double sphereMass() { return kRho * 4.0 / 3.0 * kPi * kR * kR * kR; }
double eStar() { return kE / (2 * (1 - kNu * kNu)); }  // sphere and wall of the same material
double deltaEq(double load) { return std::pow(load / (4.0 / 3.0 * eStar() * std::sqrt(kR)), 2.0 / 3.0); }

// Vertex (i, j) of the tiled square, as written to the STL.
double coord(int i) { return i * kL / kN; }

// Square [0, L]^2 at z = 0, N x N cells, each split along its diagonal
// (i, j)-(i+1, j+1): every interior vertex is shared by 6 triangles.
std::string writeTiledSquare() {
  const auto dir = std::filesystem::temp_directory_path() / fmt::format("grist_mesh_walls_{}", ::getpid());
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "floor.stl").string();
  std::ofstream f(path);
  f << "solid floor\n";
  auto facet = [&](int i0, int j0, int i1, int j1, int i2, int j2) {
    f << "facet normal 0 0 1\n outer loop\n";
    f << fmt::format("  vertex {:.17g} {:.17g} 0\n", coord(i0), coord(j0));
    f << fmt::format("  vertex {:.17g} {:.17g} 0\n", coord(i1), coord(j1));
    f << fmt::format("  vertex {:.17g} {:.17g} 0\n", coord(i2), coord(j2));
    f << " endloop\nendfacet\n";
  };
  for (int j = 0; j < kN; ++j)
    for (int i = 0; i < kN; ++i) {
      facet(i, j, i + 1, j, i + 1, j + 1);
      facet(i, j, i + 1, j + 1, i, j + 1);
    }
  f << "endsolid floor\n";
  return path;
}

struct Start {
  Vec3 x, v, w;
};

std::string scenario(const std::string& floor, const Vec3& g, const Start& s, double restitution, double duration) {
  return fmt::format(
      "simulation: {{name: mesh-floor, gravity: [{gx:.17g}, {gy:.17g}, {gz:.17g}], timestep: {{auto: 0.2}},\n"
      "             domain: {{min: [-0.02, -0.02, -0.02], max: [0.34, 0.34, 0.04]}}}}\n"
      "materials:\n  m: {{density: {rho}, youngs_modulus: {E}, poisson_ratio: {nu}}}\n"
      "interactions:\n  - {{between: [m, m], restitution: {e}, static_friction: 0.5, dynamic_friction: 0.4,\n"
      "                   rolling_friction: 0}}\n"
      "contact_model: {{normal: hertz_mindlin, tangential: mindlin, rolling: none}}\n"
      "particles:\n  ball: {{material: m, shape: sphere, diameter: {d:.17g}}}\n"
      "walls:\n  floor: {floor}\n"
      "insert:\n  - {{particles: ball, at: [[{x:.17g}, {y:.17g}, {z:.17g}]], velocities: [[{vx:.17g}, {vy:.17g}, 0]],\n"
      "              angular_velocities: [[{wx:.17g}, {wy:.17g}, 0]]}}\n"
      "stages:\n  - {{name: roll, duration: {T}}}\n",
      fmt::arg("gx", g.x), fmt::arg("gy", g.y), fmt::arg("gz", g.z), fmt::arg("rho", kRho), fmt::arg("E", kE),
      fmt::arg("nu", kNu), fmt::arg("e", restitution), fmt::arg("d", 2 * kR), fmt::arg("floor", floor),
      fmt::arg("x", s.x.x), fmt::arg("y", s.x.y), fmt::arg("z", s.x.z), fmt::arg("vx", s.v.x), fmt::arg("vy", s.v.y),
      fmt::arg("wx", s.w.x), fmt::arg("wy", s.w.y), fmt::arg("T", duration));
}

const std::string kPlane = "{type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: m}";
std::string meshWall(const std::string& file) { return fmt::format("{{type: mesh, file: '{}', material: m}}", file); }

struct Sample {
  Vec3 x, force;
  std::size_t contacts;
};

std::vector<Sample> runPath(const std::string& yaml, long long steps, double& dtOut) {
  Simulation sim(parseScenario(yaml, "mesh_floor.yaml"), RunOptions{"", 1, false, false});
  sim.setup();
  dtOut = sim.dt();
  std::vector<Sample> out;
  out.reserve(static_cast<std::size_t>(steps) + 1);
  auto record = [&] {
    out.push_back({sim.particles().position[sim.indexOf(0)], sim.wallState(0).force, sim.wallContacts()});
  };
  record();
  for (long long k = 0; k < steps; ++k) {
    sim.step();
    record();
  }
  return out;
}

// Triangle under the point (x, y) of the tiled square: 2 (j N + i) + upper.
int triangleUnder(double x, double y) {
  const int i = static_cast<int>(std::floor(x / kH)), j = static_cast<int>(std::floor(y / kH));
  const bool upper = (y - j * kH) > (x - i * kH);
  return 2 * (j * kN + i) + (upper ? 1 : 0);
}

// Distance in the plane from grid vertex v to the segment a-b.
double vertexToSegment(double vx, double vy, const Vec3& a, const Vec3& b) {
  const double ex = b.x - a.x, ey = b.y - a.y, len2 = ex * ex + ey * ey;
  const double t = len2 > 0 ? std::clamp(((vx - a.x) * ex + (vy - a.y) * ey) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(a.x + t * ex - vx, a.y + t * ey - vy);
}

void comparePaths(const Vec3& dir, const Start& s0, bool rolling, std::size_t minVertices, const char* label) {
  const double m = sphereMass(), gt = 0.3;
  const Vec3 g = dir * gt + Vec3{0, 0, -kGn};
  Start s = s0;
  s.x.z = kR - deltaEq(m * kGn);  // at rest vertically: no landing bounce
  const std::string floor = writeTiledSquare();
  const double T = 1.0;
  double dt = 0;
  {
    Simulation probe(parseScenario(scenario(kPlane, g, s, 0.5, T), "probe.yaml"), RunOptions{"", 1, false, false});
    probe.setup();
    dt = probe.dt();
  }
  const long long steps = static_cast<long long>(std::ceil(T / dt));
  double dtPlane = 0, dtMesh = 0;
  const std::vector<Sample> plane = runPath(scenario(kPlane, g, s, 0.5, T), steps, dtPlane);
  const std::vector<Sample> mesh = runPath(scenario(meshWall(floor), g, s, 0.5, T), steps, dtMesh);
  std::filesystem::remove_all(std::filesystem::path(floor).parent_path());
  ASSERT_EQ(dtPlane, dtMesh);
  ASSERT_EQ(plane.size(), mesh.size());

  double maxDx = 0, maxDf = 0;
  std::size_t badContacts = 0;
  std::set<int> triangles;
  std::set<std::pair<int, int>> vertices;  // grid vertices the centre passed within 1e-9 m of
  for (std::size_t k = 0; k < plane.size(); ++k) {
    maxDx = std::max(maxDx, norm(mesh[k].x - plane[k].x));
    maxDf = std::max(maxDf, norm(mesh[k].force - plane[k].force));
    if (mesh[k].contacts != 1) ++badContacts;
    triangles.insert(triangleUnder(mesh[k].x.x, mesh[k].x.y));
    if (k > 0) {
      const int i = static_cast<int>(std::lround(mesh[k].x.x / kH));
      const int j = static_cast<int>(std::lround(mesh[k].x.y / kH));
      for (int di = -1; di <= 1; ++di)
        for (int dj = -1; dj <= 1; ++dj)
          if (vertexToSegment(coord(i + di), coord(j + dj), mesh[k - 1].x, mesh[k].x) < 1e-9)
            vertices.insert({i + di, j + dj});
    }
  }
  // Rigid-body reference for the plane run (Routh 1905): sliding from v0
  // without spin, friction mu_d g_n opposes the slip, which closes at
  // d(slip)/dt = g_t - 7/2 mu_d g_n; then rolling at a = 5/7 g_t. Rolling
  // from the start: a = 5/7 g_t throughout.
  const double v0 = norm(s.v), muD = 0.4;
  const double ts = rolling ? 0.0 : v0 / (3.5 * muD * kGn - gt);
  const double a1 = gt - muD * kGn;
  const double xs = v0 * ts + 0.5 * a1 * ts * ts, vs = v0 + a1 * ts;
  const double expected = xs + vs * (T - ts) + 0.5 * (5.0 / 7.0 * gt) * (T - ts) * (T - ts);
  const double travelled = dot(plane.back().x - plane.front().x, dir);

  std::printf("%s: %lld steps (dt %.3e s), %zu triangles and %zu vertices crossed, travel %.6f m (theory %.6f, "
              "%+.4f%%)\nmax |x_mesh - x_plane| %.3e m, max |F_mesh - F_plane| %.3e m g, steps without exactly "
              "one contact %zu\n",
              label, steps, dt, triangles.size(), vertices.size(), travelled, expected,
              100 * (travelled / expected - 1), maxDx, maxDf / (m * kGn), badContacts);
  // Preconditions: the path really crosses many edges (and vertices where intended).
  ASSERT_GE(triangles.size(), 12u);
  EXPECT_LT(std::abs(travelled / expected - 1), 0.01);
  EXPECT_LT(maxDx, 1e-9);
  EXPECT_LT(maxDf, 1e-6 * m * kGn);
  EXPECT_EQ(badContacts, 0u);
  EXPECT_GE(vertices.size(), minVertices);
}

}  // namespace

// Along (-1, 1) through grid vertices: vertex, face, the diagonal edge at its
// midpoint, face, vertex, ... Launched sliding without spin (sliding into rolling).
TEST(MeshFloor, SlidingIntoRollingThroughVerticesFollowsThePlane) {
  const Vec3 dir = normalized(Vec3{-1, 1, 0});
  const double v0 = 0.05;
  comparePaths(dir, Start{{coord(13), coord(3), 0}, dir * v0, {}}, false, 6, "through vertices");
}

// A generic direction crossing the x, y and diagonal edges at generic points,
// rolling from the start (omega = z x v / r, contact point at rest).
TEST(MeshFloor, RollingAcrossEdgesFollowsThePlane) {
  const Vec3 dir = normalized(Vec3{1, 0.3, 0});
  const double v0 = 0.05;
  const Vec3 v = dir * v0;
  comparePaths(dir, Start{{0.031, 0.047, 0}, v, cross(Vec3{0, 0, 1}, v) * (1 / kR)}, true, 0, "across edges");
}

// (b) Resting above a 6-triangle vertex, above edges, and a hair's breadth off them.
TEST(MeshFloor, RestingOnAVertexOrEdgeFeelsOneContact) {
  const double m = sphereMass(), mg = m * kGn, dEq = deltaEq(mg);
  const std::string floor = writeTiledSquare();
  struct Spot {
    const char* what;
    double x, y;
  };
  const Spot spots[] = {
      {"vertex shared by 6 triangles", coord(7), coord(9)},
      {"axis-aligned edge (2 triangles)", 0.5 * (coord(7) + coord(8)), coord(9)},
      {"diagonal edge (2 triangles)", 0.5 * (coord(7) + coord(8)), 0.5 * (coord(9) + coord(10))},
      {"1e-10 m off the vertex", coord(7) + 1e-10, coord(9) - 0.7e-10},
      {"1e-10 m off the axis-aligned edge", 0.5 * (coord(7) + coord(8)), coord(9) + 1e-10},
  };
  for (const Spot& sp : spots) {
    for (const bool settle : {false, true}) {
      // At the single-contact equilibrium overlap, or dropped from first touch (z = r).
      const double z0 = settle ? kR : kR - dEq;
      Simulation sim(parseScenario(scenario(meshWall(floor), {0, 0, -kGn}, Start{{sp.x, sp.y, z0}, {}, {}}, 0.5, 1),
                                   "rest.yaml"),
                     RunOptions{"", 1, false, false});
      sim.setup();
      if (!settle) {
        // At setup the forces are those of the initial position: exactly m g
        // for one contact, k m g for k contacts.
        EXPECT_EQ(sim.wallContacts(), 1u) << sp.what;
        EXPECT_LT(std::abs(-sim.wallState(0).force.z / mg - 1), 1e-6) << sp.what;
      }
      // Hertz contact period ~ 5 ms; restitution 0.5 damps 1e-6 in ~ 40 periods.
      const long long steps = static_cast<long long>(0.3 / sim.dt());
      for (long long k = 0; k < steps; ++k) sim.step();
      const Vec3 f = sim.wallState(0).force;
      const Vec3 x = sim.particles().position[sim.indexOf(0)];
      const double delta = kR - x.z;
      std::printf("%-34s %s: contacts %zu, F_z/(m g) - 1 = %+.3e, |F_xy| %.1e m g, delta/delta_eq - 1 = %+.3e, "
                  "lateral drift %.1e m\n",
                  sp.what, settle ? "settled " : "at rest ", sim.wallContacts(), -f.z / mg - 1,
                  std::hypot(f.x, f.y) / mg, delta / dEq - 1, std::hypot(x.x - sp.x, x.y - sp.y));
      EXPECT_EQ(sim.wallContacts(), 1u) << sp.what;
      EXPECT_LT(std::abs(-f.z / mg - 1), 1e-6) << sp.what << (settle ? " settled" : " at rest");
      EXPECT_LT(std::hypot(f.x, f.y), 1e-6 * mg) << sp.what;
      EXPECT_LT(std::abs(delta / dEq - 1), 1e-5) << sp.what;
    }
  }
  std::filesystem::remove_all(std::filesystem::path(floor).parent_path());
}

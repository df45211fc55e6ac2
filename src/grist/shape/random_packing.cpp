// Dense random packing of equal spheres in an ellipsoid (method in
// random_packing.hpp).
#include "grist/shape/random_packing.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "grist/core/constants.hpp"
#include "grist/core/error.hpp"
#include "grist/core/random.hpp"
#include "grist/geometry/triangle_tree.hpp"
#include "grist/shape/mesh_voxels.hpp"

namespace grist {

namespace {

constexpr double kRandomClosePacking = 0.64;  // equal spheres, bulk
constexpr double kInflate = 1e-6;             // separate at r (1 + 1e-6): disjoint at r
constexpr int kSweeps = 1500;                 // separation sweeps one trial may take

/// A body to pack: whether a sphere of radius r centred at c lies inside
/// it (distance from c to the surface >= r), how to move a centre so that
/// it does, and the box that holds it.
struct PackingBody {
  virtual ~PackingBody() = default;
  virtual bool holds(const Vec3& c) const = 0;
  virtual Vec3 project(Vec3 c) const = 0;
  Vec3 lo, hi;
};

struct Ellipsoid final : PackingBody {
  Vec3 semi;  ///< semi-axes
  double r;   ///< sphere radius
  Ellipsoid(const Vec3& s, double radius) : semi(s), r(radius) {
    lo = -semi;
    hi = semi;
  }
  double q(const Vec3& p) const {
    return p.x * p.x / (semi.x * semi.x) + p.y * p.y / (semi.y * semi.y) + p.z * p.z / (semi.z * semi.z);
  }
  /// The surface point closest to p: x_i = e_i^2 p_i / (t + e_i^2) with t
  /// the root of sum (e_i p_i / (t + e_i^2))^2 = 1 on (-e_min^2, |e p|]
  /// (Lagrange condition; Eberly, "Distance from a point to an ellipse, an
  /// ellipsoid, or a hyperellipsoid", 2013), found by Newton's method. The sum
  /// falls monotonically there as long as p has a component along the
  /// smallest axis; one of 1e-12 of it is added where it has none, which
  /// moves the answer by far less than rounding.
  Vec3 closest(Vec3 p) const {
    const double e[3] = {semi.x, semi.y, semi.z};
    double y[3] = {p.x, p.y, p.z};
    const int m = semi.x <= semi.y && semi.x <= semi.z ? 0 : (semi.y <= semi.z ? 1 : 2);
    if (std::abs(y[m]) < 1e-12 * e[m]) y[m] = y[m] < 0 ? -1e-12 * e[m] : 1e-12 * e[m];
    // F(t) = sum (e_i y_i / (t + e_i^2))^2 - 1 is convex and falling on
    // (-e_m^2, inf). Its smallest-axis term alone reaches 1 at
    // t0 = e_m |y_m| - e_m^2, so F(t0) >= 0: Newton's method from t0 climbs
    // to the root monotonically (convexity keeps every iterate left of it).
    double t = e[m] * std::abs(y[m]) - e[m] * e[m];
    for (int k = 0; k < 300; ++k) {
      double F = -1, dF = 0;
      for (int i = 0; i < 3; ++i) {
        const double u = e[i] * y[i] / (t + e[i] * e[i]);
        F += u * u;
        dF -= 2 * u * u / (t + e[i] * e[i]);
      }
      if (!(F > 0 && dF < 0)) break;
      const double next = t - F / dF;
      if (!(next > t)) break;  // converged: rounding stops the climb
      t = next;
    }
    return {e[0] * e[0] * y[0] / (t + e[0] * e[0]), e[1] * e[1] * y[1] / (t + e[1] * e[1]),
            e[2] * e[2] * y[2] / (t + e[2] * e[2])};
  }
  /// Whether the sphere at c lies inside (within a relative 1e-9 of r).
  bool holds(const Vec3& c) const override {
    // Sufficient and cheap: c inside the body scaled by 1 - r/e_min (its
    // support function is then at least r inside the body's everywhere).
    const double lambda = 1 - r / std::min({semi.x, semi.y, semi.z});
    if (q(c) <= lambda * lambda) return true;
    return q(c) < 1 && norm(c - closest(c)) >= r * (1 - 1e-9);
  }
  /// A centre moved to where its sphere lies inside: r behind the closest
  /// surface point along the inward normal (exact where the surface's radii
  /// of curvature there exceed r; repeated otherwise).
  Vec3 project(Vec3 c) const override {
    for (int k = 0; k < 8 && !holds(c); ++k) {
      const Vec3 x = closest(c);
      Vec3 n{x.x / (semi.x * semi.x), x.y / (semi.y * semi.y), x.z / (semi.z * semi.z)};
      n = n / norm(n);
      c = x - n * (r * (1 + 1e-9));
    }
    return c;
  }
};

/// A closed triangle surface: inside by the voxel grid (cells of r/2, so a
/// centre at least r from the surface has its voxel's centre on its own
/// side: the half-diagonal 0.43 r is shorter than r), distance and nearest
/// point by the triangle tree.
struct MeshBody final : PackingBody {
  const TriangleTree tree;
  const MeshVoxels voxels;
  double r;
  MeshBody(const TriangleMesh& mesh, double radius) : tree(mesh), voxels(voxelise(mesh, 0.5 * radius)), r(radius) {
    meshBounds(mesh, lo, hi);
  }
  bool holds(const Vec3& c) const override {
    return voxels.insideAt(c) && tree.distance(c) >= r * (1 - 1e-9);
  }
  /// r behind the nearest surface point: along the line from it through c
  /// when c is inside, through and past it when c is outside.
  Vec3 project(Vec3 c) const override {
    for (int k = 0; k < 8 && !holds(c); ++k) {
      const NearestPoint q = tree.nearest(c);
      if (!(q.distance > 0)) break;  // on the surface: the next sweep moves it
      const Vec3 away = (c - q.point) / q.distance;
      c = q.point + (voxels.insideAt(c) ? away : -away) * (r * (1 + 1e-9));
    }
    return c;
  }
};

/// Tries to place n disjoint spheres of radius r; returns the sweeps taken,
/// or -1 when overlaps remain after the budget.
int tryPack(const PackingBody& e, double r, int n, std::uint64_t seed, std::vector<Vec3>& x) {
  RandomStream rng(seed);
  x.assign(static_cast<std::size_t>(n), Vec3{});
  for (auto& p : x) {
    do p = Vec3{rng.uniform(e.lo.x, e.hi.x), rng.uniform(e.lo.y, e.hi.y), rng.uniform(e.lo.z, e.hi.z)};
    while (!e.holds(p));
  }
  const double R = r * (1 + kInflate), contact = 2 * R;
  // A cell grid of side 2R over the inner box: pairs closer than 2R sit in
  // neighbouring cells.
  std::array<int, 3> cells{};
  const double lo[3] = {e.lo.x, e.lo.y, e.lo.z};
  double width[3];
  for (int a = 0; a < 3; ++a) {
    const double span = e.hi[a] - e.lo[a];
    cells[a] = std::max(1, static_cast<int>(std::floor(span / contact)));
    width[a] = span / cells[a];
  }
  const std::size_t nCells = static_cast<std::size_t>(cells[0]) * cells[1] * cells[2];
  std::vector<int> cellOf(x.size()), start(nCells + 1), order(x.size());
  std::vector<Vec3> push(x.size());
  auto coord = [&](double v, int a) { return std::clamp(static_cast<int>((v - lo[a]) / width[a]), 0, cells[a] - 1); };
  bool contained = true;  // the draws hold by construction
  for (int sweep = 1; sweep <= kSweeps; ++sweep) {
    std::fill(start.begin(), start.end(), 0);
    for (std::size_t i = 0; i < x.size(); ++i) {
      cellOf[i] = (coord(x[i].x, 0) * cells[1] + coord(x[i].y, 1)) * cells[2] + coord(x[i].z, 2);
      ++start[static_cast<std::size_t>(cellOf[i]) + 1];
    }
    for (std::size_t c = 0; c < nCells; ++c) start[c + 1] += start[c];
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < x.size(); ++i) order[static_cast<std::size_t>(fill[cellOf[i]]++)] = static_cast<int>(i);
    std::fill(push.begin(), push.end(), Vec3{});
    double worst = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const int ci = cellOf[i];
      const int cz = ci % cells[2], cy = (ci / cells[2]) % cells[1], cx = ci / (cells[2] * cells[1]);
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            const int nx = cx + dx, ny = cy + dy, nz = cz + dz;
            if (nx < 0 || ny < 0 || nz < 0 || nx >= cells[0] || ny >= cells[1] || nz >= cells[2]) continue;
            const std::size_t c = (static_cast<std::size_t>(nx) * cells[1] + ny) * cells[2] + nz;
            for (int k = start[c]; k < start[c + 1]; ++k) {
              const auto j = static_cast<std::size_t>(order[static_cast<std::size_t>(k)]);
              if (j <= i) continue;
              const Vec3 d = x[i] - x[j];
              const double dist = norm(d);
              if (dist >= contact) continue;
              const double overlap = contact - dist;
              worst = std::max(worst, overlap);
              // Coincident centres: split along a fixed axis.
              const Vec3 n = dist > 1e-12 * r ? d / dist : Vec3{1, 0, 0};
              push[i] += n * (0.5 * overlap);
              push[j] -= n * (0.5 * overlap);
            }
          }
    }
    if (worst < kInflate * r && contained) return sweep;
    contained = true;
    for (std::size_t i = 0; i < x.size(); ++i) {
      x[i] = e.project(x[i] + push[i]);
      contained = contained && e.holds(x[i]);
    }
  }
  return -1;
}

}  // namespace

namespace {

/// The largest count that separates (bisection to 1 %; one always does),
/// as a clump; `what` names the body in errors and the description.
RandomPackingResult packBody(const PackingBody& body, double bodyVolume, double sphereDiameter, std::uint64_t seed,
                             int maxSpheres, const std::string& what) {
  const double r = 0.5 * sphereDiameter;
  const double sphereVolume = 4.0 / 3.0 * kPi * r * r * r;
  const int ceiling = static_cast<int>(std::floor(kRandomClosePacking * bodyVolume / sphereVolume));
  if (ceiling > maxSpheres)
    throw Error(SourceLocation{"", 0, "sphere_diameter"},
                fmt::format("a sphere size that packs the {} with at most {} spheres", what, maxSpheres),
                fmt::format("{} m: about {} spheres", sphereDiameter, ceiling));
  std::vector<Vec3> x, best;
  int good = 1, bad = std::max(2, ceiling + 1), sweeps = tryPack(body, r, 1, seed, best);
  if (ceiling >= 2 && (sweeps = tryPack(body, r, ceiling, seed, x)) > 0) {
    good = ceiling;
    best = x;
  } else {
    sweeps = 1;
    while (bad - good > std::max(1, good / 100)) {
      const int mid = good + (bad - good) / 2;
      const int s = tryPack(body, r, mid, seed, x);
      if (s > 0) {
        good = mid;
        best = x;
        sweeps = s;
      } else {
        bad = mid;
      }
    }
  }
  RandomPackingResult out;
  out.bodySpheres.reserve(best.size());
  for (const Vec3& c : best) out.bodySpheres.push_back({c, r});
  out.shape = normalizedClump(out.bodySpheres);
  out.solidFraction = good * sphereVolume / bodyVolume;
  out.shape.description = fmt::format("random packing of {} spheres of {} m in {}, solid fraction {:.3f}", good,
                                      sphereDiameter, what, out.solidFraction);
  out.shape.targetVolume = bodyVolume;
  out.iterations = sweeps;
  return out;
}

}  // namespace

RandomPackingResult randomEllipsoidPacking(double length, double width, double height, double sphereDiameter,
                                           std::uint64_t seed, int maxSpheres) {
  const double r = 0.5 * sphereDiameter;
  const Vec3 semi{0.5 * length, 0.5 * width, 0.5 * height};
  const double smallest = std::min({semi.x, semi.y, semi.z});
  if (!(r < smallest))
    throw Error(SourceLocation{"", 0, "sphere_diameter"},
                fmt::format("a sphere diameter below the smallest axis of the ellipsoid ({} m)", 2 * smallest),
                fmt::format("{}", sphereDiameter));
  return packBody(Ellipsoid(semi, r), 4.0 / 3.0 * kPi * semi.x * semi.y * semi.z, sphereDiameter, seed, maxSpheres,
                  fmt::format("a {} x {} x {} m ellipsoid", length, width, height));
}

RandomPackingResult randomMeshPacking(const TriangleMesh& mesh, double sphereDiameter, std::uint64_t seed,
                                      int maxSpheres) {
  if (!isClosed(mesh))
    throw Error(SourceLocation{"", 0, "file"}, "a closed surface (every edge shared by exactly two triangles)",
                "open edges or non-manifold edges");
  const double volume = std::abs(meshVolume(mesh));
  // The sphere count bounds the voxel grid too (cells of r/2): refuse a
  // packing too fine before building it.
  const double r = 0.5 * sphereDiameter;
  if (kRandomClosePacking * volume / (4.0 / 3.0 * kPi * r * r * r) > maxSpheres)
    throw Error(SourceLocation{"", 0, "sphere_diameter"},
                fmt::format("a sphere size that packs the surface with at most {} spheres", maxSpheres),
                fmt::format("{} m: about {:.0f} spheres", sphereDiameter,
                            kRandomClosePacking * volume / (4.0 / 3.0 * kPi * r * r * r)));
  const MeshBody body(mesh, r);
  // A sphere must fit somewhere: some voxel centre at least r inside.
  bool fits = false;
  for (int k = 0; k < body.voxels.dim[2] && !fits; ++k)
    for (int j = 0; j < body.voxels.dim[1] && !fits; ++j)
      for (int i = 0; i < body.voxels.dim[0] && !fits; ++i) fits = body.holds(body.voxels.centre(i, j, k));
  if (!fits)
    throw Error(SourceLocation{"", 0, "sphere_diameter"}, "a sphere that fits inside the surface",
                fmt::format("{} m, which fits nowhere", sphereDiameter));
  return packBody(body, volume, sphereDiameter, seed, maxSpheres,
                  fmt::format("a closed surface of {} triangles", mesh.triangles.size()));
}

}  // namespace grist

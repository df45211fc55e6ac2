// Sphere packing of a closed triangle surface (stlClump; method in
// clump_shape.hpp): voxel grid, ray-parity inside test, exact distances by a
// bounding volume hierarchy, ridge candidates, lazy greedy coverage.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <queue>
#include <unordered_map>

#include "grist/core/error.hpp"
#include "grist/shape/clump_shape.hpp"

namespace grist {

namespace {

constexpr std::size_t kMaxCandidates = 3000;
constexpr double kCoveragePoints = 60000;

[[noreturn]] void fail(const std::string& key, const std::string& expected, const std::string& found) {
  throw Error(SourceLocation{"", 0, key}, expected, found);
}

/// Closest point of triangle abc to p (Ericson, Real-Time Collision
/// Detection, 5.1.5), returned as the squared distance.
double pointTriangleDistance2(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return norm2(ap);
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return norm2(bp);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return norm2(ap - ab * (d1 / (d1 - d3)));
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return norm2(cp);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return norm2(ap - ac * (d2 / (d2 - d6)));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return norm2(bp - (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))));
  const double denom = 1 / (va + vb + vc);
  return norm2(ap - ab * (vb * denom) - ac * (vc * denom));
}

/// Bounding volume hierarchy over the triangles for nearest-distance queries.
class TriangleTree {
 public:
  explicit TriangleTree(const TriangleMesh& m) : mesh_(m) {
    order_.resize(m.triangles.size());
    std::iota(order_.begin(), order_.end(), 0u);
    centre_.resize(m.triangles.size());
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
      centre_[t] = (vertex(t, 0) + vertex(t, 1) + vertex(t, 2)) / 3.0;
    nodes_.reserve(2 * m.triangles.size() / kLeaf + 2);
    nodes_.emplace_back();
    build(0, 0, static_cast<std::uint32_t>(order_.size()));
  }

  double distance(const Vec3& p) const {
    double best = 1e300;
    std::uint32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& n = nodes_[stack[--top]];
      if (boxDistance2(n, p) >= best) continue;
      if (n.count > 0) {
        for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
          const std::uint32_t t = order_[i];
          best = std::min(best, pointTriangleDistance2(p, vertex(t, 0), vertex(t, 1), vertex(t, 2)));
        }
        continue;
      }
      // Nearer child last, so it is searched first.
      const std::uint32_t l = n.first, r = n.first + 1;
      const bool leftNear = boxDistance2(nodes_[l], p) < boxDistance2(nodes_[r], p);
      stack[top++] = leftNear ? r : l;
      stack[top++] = leftNear ? l : r;
    }
    return std::sqrt(best);
  }

 private:
  static constexpr std::uint32_t kLeaf = 4;
  struct Node {
    Vec3 lo, hi;
    std::uint32_t first = 0, count = 0;  // leaf: triangles order_[first, first+count); inner: children first, first+1
  };
  Vec3 vertex(std::size_t t, int k) const { return mesh_.vertices[mesh_.triangles[t][k]]; }
  static double boxDistance2(const Node& n, const Vec3& p) {
    double d = 0;
    for (int a = 0; a < 3; ++a) {
      const double g = std::max({n.lo[a] - p[a], p[a] - n.hi[a], 0.0});
      d += g * g;
    }
    return d;
  }
  /// Fill node `id` with triangles order_[first, end), splitting at the
  /// median centroid along the widest axis of the centroids.
  void build(std::uint32_t id, std::uint32_t first, std::uint32_t end) {
    Vec3 lo = vertex(order_[first], 0), hi = lo, clo = centre_[order_[first]], chi = clo;
    for (std::uint32_t i = first; i < end; ++i) {
      for (int k = 0; k < 3; ++k) {
        lo = cwiseMin(lo, vertex(order_[i], k));
        hi = cwiseMax(hi, vertex(order_[i], k));
      }
      clo = cwiseMin(clo, centre_[order_[i]]);
      chi = cwiseMax(chi, centre_[order_[i]]);
    }
    nodes_[id].lo = lo;
    nodes_[id].hi = hi;
    if (end - first <= kLeaf) {
      nodes_[id].first = first;
      nodes_[id].count = end - first;
      return;
    }
    const Vec3 span = chi - clo;
    const int axis = span.x >= span.y && span.x >= span.z ? 0 : (span.y >= span.z ? 1 : 2);
    const std::uint32_t mid = first + (end - first) / 2;
    std::nth_element(order_.begin() + first, order_.begin() + mid, order_.begin() + end,
                     [&](std::uint32_t a, std::uint32_t b) { return centre_[a][axis] < centre_[b][axis]; });
    const auto left = static_cast<std::uint32_t>(nodes_.size());
    nodes_.emplace_back();
    nodes_.emplace_back();
    nodes_[id].first = left;
    nodes_[id].count = 0;
    build(left, first, mid);
    build(left + 1, mid, end);
  }

  const TriangleMesh& mesh_;
  std::vector<std::uint32_t> order_;
  std::vector<Vec3> centre_;
  std::vector<Node> nodes_;
};

}  // namespace

ClumpShape stlClump(const TriangleMesh& mesh, int count, double minRadius, double fidelity) {
  if (count < 1) fail("spheres", "a number of spheres >= 1", fmt::format("{}", count));
  if (!(minRadius >= 0) || !std::isfinite(minRadius))
    fail("min_radius", "a minimum radius >= 0 in metres", fmt::format("{}", minRadius));
  if (!(fidelity >= 0 && fidelity <= 1)) fail("fidelity", "a number in [0, 1]", fmt::format("{}", fidelity));
  if (!isClosed(mesh))
    fail("file", "a closed surface (every edge shared by exactly two triangles)", "open edges or non-manifold edges");
  const double meshVol = std::abs(meshVolume(mesh));
  Vec3 lo, hi;
  meshBounds(mesh, lo, hi);
  const Vec3 ext = hi - lo;
  const double longest = std::max({ext.x, ext.y, ext.z});
  if (!(meshVol > 0) || !(longest > 0)) fail("file", "a surface enclosing a volume", "zero volume");

  // Voxel grid: n cells along the longest side, one spare cell around.
  const int n = 24 + static_cast<int>(std::lround(104 * fidelity));
  const double h = longest / n;
  int dim[3];
  Vec3 origin;
  for (int a = 0; a < 3; ++a) {
    dim[a] = static_cast<int>(std::ceil(ext[a] / h)) + 2;
    origin[a] = 0.5 * (lo[a] + hi[a]) - 0.5 * dim[a] * h;
  }
  const auto centre = [&](int i, int j, int k) {
    return origin + Vec3{(i + 0.5) * h, (j + 0.5) * h, (k + 0.5) * h};
  };
  const auto index = [&](int i, int j, int k) { return (static_cast<std::size_t>(k) * dim[1] + j) * dim[0] + i; };
  const std::size_t total = static_cast<std::size_t>(dim[0]) * dim[1] * dim[2];

  // Inside test by ray parity along x through each (y, z) voxel row; the
  // rows are offset by a tiny irrational fraction of h so that no ray passes
  // exactly through an edge or vertex of a mesh aligned with the grid.
  const double oy = 1.3247179572e-7 * h, oz = 0.7548776662e-7 * h;
  std::vector<std::vector<double>> crossings(static_cast<std::size_t>(dim[1]) * dim[2]);
  for (const auto& t : mesh.triangles) {
    const Vec3 &A = mesh.vertices[t[0]], &B = mesh.vertices[t[1]], &C = mesh.vertices[t[2]];
    const double ylo = std::min({A.y, B.y, C.y}), yhi = std::max({A.y, B.y, C.y});
    const double zlo = std::min({A.z, B.z, C.z}), zhi = std::max({A.z, B.z, C.z});
    const int j0 = std::max(0, static_cast<int>(std::floor((ylo - origin.y - oy) / h - 0.5)));
    const int j1 = std::min(dim[1] - 1, static_cast<int>(std::ceil((yhi - origin.y - oy) / h - 0.5)));
    const int k0 = std::max(0, static_cast<int>(std::floor((zlo - origin.z - oz) / h - 0.5)));
    const int k1 = std::min(dim[2] - 1, static_cast<int>(std::ceil((zhi - origin.z - oz) / h - 0.5)));
    for (int k = k0; k <= k1; ++k)
      for (int j = j0; j <= j1; ++j) {
        const double y = origin.y + (j + 0.5) * h + oy, z = origin.z + (k + 0.5) * h + oz;
        // Barycentric coordinates of (y, z) in the projected triangle.
        const double d = (B.y - A.y) * (C.z - A.z) - (C.y - A.y) * (B.z - A.z);
        if (d == 0) continue;  // edge-on to the ray
        const double u = ((y - A.y) * (C.z - A.z) - (C.y - A.y) * (z - A.z)) / d;
        const double v = ((B.y - A.y) * (z - A.z) - (y - A.y) * (B.z - A.z)) / d;
        if (u < 0 || v < 0 || u + v > 1) continue;
        crossings[static_cast<std::size_t>(k) * dim[1] + j].push_back(A.x + u * (B.x - A.x) + v * (C.x - A.x));
      }
  }
  std::vector<char> inside(total, 0);
  for (int k = 0; k < dim[2]; ++k)
    for (int j = 0; j < dim[1]; ++j) {
      auto& xs = crossings[static_cast<std::size_t>(k) * dim[1] + j];
      std::sort(xs.begin(), xs.end());
      std::size_t c = 0;
      for (int i = 0; i < dim[0]; ++i) {
        const double x = origin.x + (i + 0.5) * h;
        while (c < xs.size() && xs[c] < x) ++c;
        inside[index(i, j, k)] = c % 2 == 1;
      }
    }

  // Exact distance to the surface at every inside voxel centre.
  const TriangleTree tree(mesh);
  std::vector<double> dist(total, 0.0);
  std::vector<std::size_t> insideList;
  for (int k = 0; k < dim[2]; ++k)
    for (int j = 0; j < dim[1]; ++j)
      for (int i = 0; i < dim[0]; ++i)
        if (inside[index(i, j, k)]) {
          dist[index(i, j, k)] = tree.distance(centre(i, j, k));
          insideList.push_back(index(i, j, k));
        }
  if (insideList.empty())
    fail("fidelity", "a finer grid (no voxel centre falls inside the surface)", fmt::format("{}", fidelity));

  // Candidates: ridge voxels of the distance (a discrete medial axis),
  // thinned to a coarser lattice when there are very many (flat bodies have
  // medial sheets).
  static const int kDirs[13][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {1, -1, 0}, {1, 0, 1}, {1, 0, -1},
                                   {0, 1, 1}, {0, 1, -1}, {1, 1, 1}, {1, 1, -1}, {1, -1, 1}, {1, -1, -1}};
  const auto at = [&](int i, int j, int k) {
    if (i < 0 || j < 0 || k < 0 || i >= dim[0] || j >= dim[1] || k >= dim[2]) return 0.0;
    return dist[index(i, j, k)];
  };
  struct Candidate {
    int i, j, k;
    double r;
  };
  std::vector<Candidate> ridge;
  double largest = 0;
  for (int k = 0; k < dim[2]; ++k)
    for (int j = 0; j < dim[1]; ++j)
      for (int i = 0; i < dim[0]; ++i) {
        const double d = dist[index(i, j, k)];
        if (!(d > 0)) continue;
        largest = std::max(largest, d);
        if (d < minRadius) continue;
        // Not lower than either neighbour along e, and higher than one of
        // them (a plateau along e, as along a cylinder's axis, is no ridge).
        for (const auto& e : kDirs) {
          const double up = at(i + e[0], j + e[1], k + e[2]), down = at(i - e[0], j - e[1], k - e[2]);
          if (d >= up && d >= down && (d > up || d > down)) {
            ridge.push_back({i, j, k, d});
            break;
          }
        }
      }
  if (ridge.empty())
    fail("min_radius", fmt::format("a min_radius at most the largest inscribed radius, {} m", largest),
         fmt::format("{} m", minRadius));
  // Thinning keeps the largest sphere of each block of b^3 voxels, b the
  // smallest block size that leaves at most kMaxCandidates.
  std::vector<Candidate> cand = ridge;
  for (int b = 2; cand.size() > kMaxCandidates; ++b) {
    std::unordered_map<std::uint64_t, std::size_t> best;
    for (std::size_t c = 0; c < ridge.size(); ++c) {
      const std::uint64_t key = (static_cast<std::uint64_t>(ridge[c].k / b) << 42) |
                                (static_cast<std::uint64_t>(ridge[c].j / b) << 21) | static_cast<std::uint64_t>(ridge[c].i / b);
      const auto [it, added] = best.try_emplace(key, c);
      if (!added && ridge[c].r > ridge[it->second].r) it->second = c;
    }
    std::vector<std::size_t> keep;
    for (const auto& [key, c] : best) keep.push_back(c);
    std::sort(keep.begin(), keep.end());  // deterministic order
    cand.clear();
    for (std::size_t c : keep) cand.push_back(ridge[c]);
  }

  // Coverage is counted on inside voxels of a sub-lattice of stride s (about
  // kCoveragePoints of them), each standing for s^3 voxels.
  const int s = std::max(1, static_cast<int>(std::ceil(std::cbrt(static_cast<double>(insideList.size()) / kCoveragePoints))));
  std::vector<char> covered(total, 0);
  const auto gain = [&](const Candidate& c, bool markCovered) {
    const int w = static_cast<int>(std::ceil(c.r / h));
    const Vec3 p = centre(c.i, c.j, c.k);
    const auto first = [&](int v) { return (std::max(0, v - w) + s - 1) / s * s; };
    long g = 0;
    for (int k = first(c.k); k <= std::min(dim[2] - 1, c.k + w); k += s)
      for (int j = first(c.j); j <= std::min(dim[1] - 1, c.j + w); j += s)
        for (int i = first(c.i); i <= std::min(dim[0] - 1, c.i + w); i += s) {
          const std::size_t id = index(i, j, k);
          if (!inside[id] || covered[id] || norm2(centre(i, j, k) - p) > c.r * c.r) continue;
          ++g;
          if (markCovered) covered[id] = 1;
        }
    return g;
  };
  // Lazy greedy: a candidate's gain can only shrink as others are placed.
  std::priority_queue<std::pair<long, std::size_t>> queue;  // (gain bound, candidate)
  for (std::size_t c = 0; c < cand.size(); ++c) queue.emplace(gain(cand[c], false), c);
  std::vector<SphereElement> spheres;
  while (static_cast<int>(spheres.size()) < count && !queue.empty()) {
    const auto [bound, c] = queue.top();
    queue.pop();
    const long g = gain(cand[c], false);
    if (g <= 0) continue;
    if (!queue.empty() && g < queue.top().first) {
      queue.emplace(g, c);
      continue;
    }
    gain(cand[c], true);
    spheres.push_back({centre(cand[c].i, cand[c].j, cand[c].k), cand[c].r});
  }

  Vec3 centroid;
  Quat axes;
  ClumpShape shape = normalizedClump(std::move(spheres), centroid, axes);
  Vec3 tlo{1e300, 1e300, 1e300}, thi{-1e300, -1e300, -1e300};
  for (const Vec3& v : mesh.vertices) {
    const Vec3 q = axes.rotateInverse(v - centroid);
    tlo = cwiseMin(tlo, q);
    thi = cwiseMax(thi, q);
  }
  shape.targetExtent = thi - tlo;
  shape.targetVolume = meshVol;
  shape.targetArea = meshArea(mesh);
  shape.referenceSize = std::max({shape.extent.x, shape.extent.y, shape.extent.z});
  shape.description =
      fmt::format("stl: {} spheres packed in a closed surface of {} triangles ({} voxels along its longest side, "
                  "min radius {} m)",
                  shape.spheres.size(), mesh.triangles.size(), n, minRadius);
  return shape;
}

}  // namespace grist

// Sphere packing of a closed triangle surface (stlClump; method in
// clump_shape.hpp): voxel grid with a ray-parity inside test (mesh_voxels),
// exact distances by a bounding volume hierarchy (triangle_tree), ridge
// candidates, lazy greedy coverage.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <queue>
#include <unordered_map>

#include "grist/core/error.hpp"
#include "grist/geometry/triangle_tree.hpp"
#include "grist/shape/clump_shape.hpp"
#include "grist/shape/mesh_voxels.hpp"

namespace grist {

namespace {

constexpr std::size_t kMaxCandidates = 3000;
constexpr double kCoveragePoints = 60000;

[[noreturn]] void fail(const std::string& key, const std::string& expected, const std::string& found) {
  throw Error(SourceLocation{"", 0, key}, expected, found);
}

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
  const MeshVoxels grid = voxelise(mesh, h);
  const int* dim = grid.dim.data();
  const auto centre = [&](int i, int j, int k) { return grid.centre(i, j, k); };
  const auto index = [&](int i, int j, int k) { return grid.index(i, j, k); };
  const std::size_t total = grid.size();
  const std::vector<char>& inside = grid.inside;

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

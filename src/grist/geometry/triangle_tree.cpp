#include "grist/geometry/triangle_tree.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "grist/geometry/mesh_contact.hpp"

namespace grist {

TriangleTree::TriangleTree(const TriangleMesh& m) : mesh_(m) {
  order_.resize(m.triangles.size());
  std::iota(order_.begin(), order_.end(), 0u);
  centre_.resize(m.triangles.size());
  for (std::size_t t = 0; t < m.triangles.size(); ++t) centre_[t] = (vertex(t, 0) + vertex(t, 1) + vertex(t, 2)) / 3.0;
  nodes_.reserve(2 * m.triangles.size() / kLeaf + 2);
  nodes_.emplace_back();
  if (!order_.empty()) build(0, 0, static_cast<std::uint32_t>(order_.size()));
}

NearestPoint TriangleTree::nearest(const Vec3& p) const {
  double best = 1e300;
  Vec3 point = p;
  std::uint32_t stack[128];
  int top = 0;
  if (!order_.empty()) stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (boxDistance2(n, p) >= best) continue;
    if (n.count > 0) {
      for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
        const std::uint32_t t = order_[i];
        const Vec3 q = closestPointOnTriangle(vertex(t, 0), vertex(t, 1), vertex(t, 2), p).point;
        const double d2 = norm2(p - q);
        if (d2 < best) best = d2, point = q;
      }
      continue;
    }
    // Nearer child last, so it is searched first.
    const std::uint32_t l = n.first, r = n.first + 1;
    const bool leftNear = boxDistance2(nodes_[l], p) < boxDistance2(nodes_[r], p);
    stack[top++] = leftNear ? r : l;
    stack[top++] = leftNear ? l : r;
  }
  return {point, std::sqrt(best)};
}

double TriangleTree::boxDistance2(const Node& n, const Vec3& p) {
  double d = 0;
  for (int a = 0; a < 3; ++a) {
    const double g = std::max({n.lo[a] - p[a], p[a] - n.hi[a], 0.0});
    d += g * g;
  }
  return d;
}

/// Fill node `id` with triangles order_[first, end), splitting at the
/// median centroid along the widest axis of the centroids.
void TriangleTree::build(std::uint32_t id, std::uint32_t first, std::uint32_t end) {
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

}  // namespace grist

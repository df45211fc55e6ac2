// Nearest point of a triangle surface to a query point, by a bounding volume
// hierarchy over the triangles (median splits along the widest axis of the
// centroids, four triangles a leaf). Used where grain shapes are built from
// STL surfaces (shape/stl_packing.cpp, shape/random_packing.cpp); the walls'
// own mesh queries use the uniform grid of mesh_contact.hpp.
#pragma once
#include <cstdint>
#include <vector>

#include "grist/geometry/stl_reader.hpp"

namespace grist {

struct NearestPoint {
  Vec3 point;           ///< on the surface
  double distance = 0;  ///< |p - point|
};

class TriangleTree {
 public:
  /// Keeps a reference: `mesh` must outlive the tree.
  explicit TriangleTree(const TriangleMesh& mesh);
  /// The surface point nearest to p (closestPointOnTriangle of the nearest
  /// triangle; Ericson 2005, sec. 5.1.5).
  NearestPoint nearest(const Vec3& p) const;
  double distance(const Vec3& p) const { return nearest(p).distance; }

 private:
  static constexpr std::uint32_t kLeaf = 4;
  struct Node {
    Vec3 lo, hi;
    std::uint32_t first = 0, count = 0;  // leaf: triangles order_[first, first+count); inner: children first, first+1
  };
  Vec3 vertex(std::size_t t, int k) const { return mesh_.vertices[mesh_.triangles[t][k]]; }
  static double boxDistance2(const Node& n, const Vec3& p);
  void build(std::uint32_t id, std::uint32_t first, std::uint32_t end);

  const TriangleMesh& mesh_;
  std::vector<std::uint32_t> order_;
  std::vector<Vec3> centre_;
  std::vector<Node> nodes_;
};

}  // namespace grist

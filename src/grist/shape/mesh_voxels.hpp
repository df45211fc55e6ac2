// A closed triangle surface on a voxel grid: which voxel centres lie inside,
// by ray parity along x through each (y, z) row of centres. The grid covers
// the surface's bounds with one spare cell around. Used to build grains from
// STL surfaces (shape/stl_packing.cpp, shape/random_packing.cpp).
#pragma once
#include <array>
#include <cstddef>
#include <vector>

#include "grist/geometry/stl_reader.hpp"

namespace grist {

struct MeshVoxels {
  Vec3 origin;             ///< corner of voxel (0, 0, 0)
  double h = 0;            ///< cell size
  std::array<int, 3> dim{};
  std::vector<char> inside;  ///< per voxel: its centre is inside the surface

  Vec3 centre(int i, int j, int k) const { return origin + Vec3{(i + 0.5) * h, (j + 0.5) * h, (k + 0.5) * h}; }
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * dim[1] + j) * dim[0] + i;
  }
  std::size_t size() const { return inside.size(); }
  /// Whether the centre of the voxel holding p is inside (false off the grid).
  bool insideAt(const Vec3& p) const;
};

/// Voxelises a closed surface with cells of size h: dim[a] = ceil(extent / h) + 2,
/// centred on the surface's bounds.
MeshVoxels voxelise(const TriangleMesh& mesh, double h);

}  // namespace grist

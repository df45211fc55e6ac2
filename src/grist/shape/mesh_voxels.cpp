#include "grist/shape/mesh_voxels.hpp"

#include <algorithm>
#include <cmath>

namespace grist {

bool MeshVoxels::insideAt(const Vec3& p) const {
  int c[3];
  for (int a = 0; a < 3; ++a) {
    const double u = std::floor((p[a] - origin[a]) / h);
    if (!(u >= 0 && u < dim[a])) return false;
    c[a] = static_cast<int>(u);
  }
  return inside[index(c[0], c[1], c[2])] != 0;
}

MeshVoxels voxelise(const TriangleMesh& mesh, double h) {
  MeshVoxels v;
  Vec3 lo, hi;
  meshBounds(mesh, lo, hi);
  const Vec3 ext = hi - lo;
  v.h = h;
  for (int a = 0; a < 3; ++a) {
    v.dim[a] = static_cast<int>(std::ceil(ext[a] / h)) + 2;
    v.origin[a] = 0.5 * (lo[a] + hi[a]) - 0.5 * v.dim[a] * h;
  }
  const auto& dim = v.dim;
  const Vec3& origin = v.origin;
  // Ray parity along x through each (y, z) row; the rows are offset by a
  // tiny irrational fraction of h so that no ray passes exactly through an
  // edge or vertex of a mesh aligned with the grid.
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
        const double w = ((B.y - A.y) * (z - A.z) - (y - A.y) * (B.z - A.z)) / d;
        if (u < 0 || w < 0 || u + w > 1) continue;
        crossings[static_cast<std::size_t>(k) * dim[1] + j].push_back(A.x + u * (B.x - A.x) + w * (C.x - A.x));
      }
  }
  v.inside.assign(static_cast<std::size_t>(dim[0]) * dim[1] * dim[2], 0);
  for (int k = 0; k < dim[2]; ++k)
    for (int j = 0; j < dim[1]; ++j) {
      auto& xs = crossings[static_cast<std::size_t>(k) * dim[1] + j];
      std::sort(xs.begin(), xs.end());
      std::size_t c = 0;
      for (int i = 0; i < dim[0]; ++i) {
        const double x = origin.x + (i + 0.5) * h;
        while (c < xs.size() && xs[c] < x) ++c;
        v.inside[v.index(i, j, k)] = c % 2 == 1;
      }
    }
  return v;
}

}  // namespace grist

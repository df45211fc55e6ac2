// Uniform cell grid over the domain. Particles are sorted by cell (counting
// sort, stable, so the order is deterministic), which both makes the
// neighbour search a walk over adjacent cells and keeps neighbours close in
// memory. Cells are at least one interaction range wide, so a particle's
// candidates all lie in its own and the 26 adjacent cells.
#pragma once
#include <cstdint>
#include <vector>

#include "grist/core/vec3.hpp"

namespace grist {

class CellGrid {
 public:
  CellGrid() = default;
  CellGrid(const Vec3& lo, const Vec3& hi, double minCellSize, std::size_t maxCells = 1u << 24);

  int nx() const { return n_[0]; }
  int ny() const { return n_[1]; }
  int nz() const { return n_[2]; }
  std::size_t cellCount() const { return static_cast<std::size_t>(n_[0]) * n_[1] * n_[2]; }
  double cellSize(int axis) const { return size_[axis]; }
  /// Cell of a point; points outside the grid are put in the nearest border cell.
  std::uint32_t cellOf(const Vec3& p) const {
    const int cx = clampi(static_cast<int>((p.x - lo_.x) * inv_[0]), n_[0]);
    const int cy = clampi(static_cast<int>((p.y - lo_.y) * inv_[1]), n_[1]);
    const int cz = clampi(static_cast<int>((p.z - lo_.z) * inv_[2]), n_[2]);
    return static_cast<std::uint32_t>((cz * n_[1] + cy) * n_[0] + cx);
  }
  void coords(std::uint32_t c, int& x, int& y, int& z) const {
    x = static_cast<int>(c % n_[0]);
    y = static_cast<int>((c / n_[0]) % n_[1]);
    z = static_cast<int>(c / (static_cast<std::uint32_t>(n_[0]) * n_[1]));
  }
  std::uint32_t index(int x, int y, int z) const {
    return static_cast<std::uint32_t>((z * n_[1] + y) * n_[0] + x);
  }

  /// Stable counting sort of `cells` (one per item): fills `order` (new -> old)
  /// and `cellStart` (cellCount()+1 offsets into the sorted order).
  void sortByCell(const std::vector<std::uint32_t>& cells, std::vector<std::uint32_t>& order,
                  std::vector<std::uint32_t>& cellStart) const;

 private:
  static int clampi(int v, int n) { return v < 0 ? 0 : (v >= n ? n - 1 : v); }
  // sortByCell's fill pointers (one per cell), kept between rebuilds rather
  // than allocated and page-faulted in again each time; not part of the grid.
  mutable std::vector<std::uint32_t> fill_;
  Vec3 lo_;
  int n_[3] = {1, 1, 1};
  double size_[3] = {1, 1, 1};
  double inv_[3] = {1, 1, 1};
};

}  // namespace grist

#include "grist/neighbor/cell_grid.hpp"

#include <algorithm>
#include <cmath>

namespace grist {

CellGrid::CellGrid(const Vec3& lo, const Vec3& hi, double minCellSize, std::size_t maxCells) : lo_(lo) {
  double cs = minCellSize;
  // Grow the cells if the domain would need more than maxCells (memory bound).
  for (;;) {
    std::size_t total = 1;
    for (int a = 0; a < 3; ++a) {
      const double len = std::max(hi[a] - lo[a], cs);
      n_[a] = std::max(1, static_cast<int>(std::floor(len / cs)));
      total *= static_cast<std::size_t>(n_[a]);
    }
    if (total <= maxCells) break;
    cs *= 1.25;
  }
  for (int a = 0; a < 3; ++a) {
    const double len = std::max(hi[a] - lo[a], cs);
    size_[a] = len / n_[a];  // >= cs by construction
    inv_[a] = 1.0 / size_[a];
  }
}

void CellGrid::sortByCell(const std::vector<std::uint32_t>& cells, std::vector<std::uint32_t>& order,
                          std::vector<std::uint32_t>& cellStart) const {
  const std::size_t nc = cellCount();
  cellStart.assign(nc + 1, 0);
  for (std::uint32_t c : cells) ++cellStart[c + 1];
  for (std::size_t c = 0; c < nc; ++c) cellStart[c + 1] += cellStart[c];
  order.resize(cells.size());
  fill_.assign(cellStart.begin(), cellStart.end() - 1);
  for (std::uint32_t k = 0; k < cells.size(); ++k) order[fill_[cells[k]]++] = k;
}

}  // namespace grist

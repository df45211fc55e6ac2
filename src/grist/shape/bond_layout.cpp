#include "grist/shape/bond_layout.hpp"

#include <algorithm>
#include <numeric>

namespace grist {

std::vector<BondPair> bondPairs(const std::vector<Vec3>& centres, const std::vector<double>& radii,
                                double radiusFraction, double gap) {
  std::vector<BondPair> out;
  const auto n = static_cast<std::uint32_t>(centres.size());
  for (std::uint32_t a = 0; a < n; ++a)
    for (std::uint32_t b = a + 1; b < n; ++b) {
      const double d = norm(centres[a] - centres[b]);
      // Touching spheres bond at gap 0 although moving the layout to its
      // principal frame leaves their distance a few ulps off.
      if (d - radii[a] - radii[b] <= gap + 1e-9 * (radii[a] + radii[b]))
        out.push_back({a, b, d, radiusFraction * std::min(radii[a], radii[b])});
    }
  return out;
}

std::size_t bondedPieces(std::size_t n, const std::vector<BondPair>& pairs) {
  std::vector<std::size_t> root(n);
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](std::size_t x) {
    while (root[x] != x) x = root[x] = root[root[x]];
    return x;
  };
  std::size_t pieces = n;
  for (const auto& p : pairs) {
    const std::size_t ra = find(p.a), rb = find(p.b);
    if (ra != rb) root[ra] = rb, --pieces;
  }
  return pieces;
}

}  // namespace grist

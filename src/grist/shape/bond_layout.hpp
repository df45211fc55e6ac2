// Bonded-sphere grains (seed 002's agglomerate model): which spheres of a
// multi-sphere layout are joined by parallel bonds, and the bond constants
// a template carries (docs/scenario.md, `bonds:`).
#pragma once
#include <cstdint>
#include <vector>

#include "grist/contact/parallel_bond.hpp"
#include "grist/core/vec3.hpp"

namespace grist {

struct BondSpec {
  BondParams params;            ///< stiffnesses per unit area (Pa/m) and strengths (Pa)
  double radiusFraction = 0.8;  ///< bond radius / the smaller sphere's radius, (0, 1]
  double gap = 0;               ///< largest surface gap that is bonded, m (negative gaps: overlaps)
};

/// One bond of a grain: two sphere indices of the layout (a < b), the centre
/// distance at bonding and the bond's radius.
struct BondPair {
  std::uint32_t a = 0, b = 0;
  double length = 0, radius = 0;
};

/// Every pair of spheres whose surface gap |c_a - c_b| - r_a - r_b is at most
/// `gap` (plus 1e-9 of r_a + r_b, for round-off), in (a, b) order.
std::vector<BondPair> bondPairs(const std::vector<Vec3>& centres, const std::vector<double>& radii,
                                double radiusFraction, double gap);

/// Number of connected pieces of n spheres joined by `pairs` (1: one grain).
std::size_t bondedPieces(std::size_t n, const std::vector<BondPair>& pairs);

}  // namespace grist

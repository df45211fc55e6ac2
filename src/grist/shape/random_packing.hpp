// A dense random packing of equal spheres inside an ellipsoid or a closed
// triangle surface: the sphere
// layout of a bonded grain (seed 002 builds its maize, wheat and barley
// kernels as agglomerates of equal spheres joined by bonds) when the user
// gives the grain's size and the sphere size rather than a sphere list.
//
// Method (deterministic for a seed):
//  1. A sphere of radius r centred at c lies inside the ellipsoid when the
//     distance from c to the surface is at least r (the closest surface
//     point by the Lagrange condition, solved by bisection; a cheap
//     sufficient test first: c inside the ellipsoid scaled by 1 - r/e_min).
//     (The ellipsoid with semi-axes a - r, b - r, c - r is not enough: off
//     the axes its spheres poke out, by 8 % of r for a maize kernel.)
//  2. N centres are drawn uniformly there, and overlaps are removed by
//     iterated pairwise separation (each overlapping pair pushed apart by
//     half its overlap each, all pairs at once, then every centre that
//     left moved to r behind its closest surface point), the overlap-minimisation
//     step of event-free packing algorithms. The separation works at
//     r (1 + 1e-6), so the spheres end strictly disjoint at r: their union's
//     mass properties are then the exact sum of spheres.
//  3. N starts at the count that would fill 64 % of the body (random close
//     packing of equal spheres) and is lowered by bisection to the largest
//     count whose overlaps vanish within the iteration budget; the packing
//     fraction achieved is reported (near a wall it is lower than in bulk,
//     so small grains of few spheres across reach 45-55 %).
// The result is moved to the principal frame like every clump
// (normalizedClump).
#pragma once
#include <cstdint>
#include <vector>

#include "grist/shape/clump_shape.hpp"

namespace grist {

struct RandomPackingResult {
  ClumpShape shape;                       ///< in the principal frame, like every clump
  std::vector<SphereElement> bodySpheres;  ///< the same spheres in the ellipsoid's own frame
  double solidFraction = 0;  ///< sphere volume / ellipsoid volume
  int iterations = 0;        ///< separation sweeps of the accepted packing
};

/// Equal spheres of `sphereDiameter` packed at random in the ellipsoid of
/// full axes length x width x height (any order). Errors (grist::Error with
/// the key set) when the sphere does not fit the smallest axis or the
/// packing would exceed `maxSpheres`.
RandomPackingResult randomEllipsoidPacking(double length, double width, double height, double sphereDiameter,
                                           std::uint64_t seed, int maxSpheres);

/// The same inside a closed triangle surface (an STL grain): inside by ray
/// parity on a voxel grid of r/2 cells, distance and nearest point by a
/// bounding volume hierarchy; a centre that leaves is moved r behind its
/// nearest surface point. Errors (key set) for an open surface, a sphere that
/// fits nowhere, or too many spheres.
RandomPackingResult randomMeshPacking(const TriangleMesh& mesh, double sphereDiameter, std::uint64_t seed,
                                      int maxSpheres);

}  // namespace grist

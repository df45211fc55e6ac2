// Multi-sphere particle templates ("clumps"): overlapping spheres rigidly
// joined, held in the body's principal frame with their mass properties per
// unit density, plus a fidelity report when they approximate a target body.
//
// Builders (all spheres are inscribed in the target body):
//
// axisymmetricClump (seed 004, after Markauskas et al. 2010): `count` (odd)
//   spheres centred on the symmetry axis x of the superellipsoid of
//   revolution |x/a|^e + |rho/b|^e = 1, a = length/2, b = diameter/2,
//   e >= 2, length > diameter. Each sphere is the largest one inscribed at
//   its centre, r(x) = distance from (x, 0) to the meridian curve (closed
//   form for e = 2: r^2 = b^2 (1 - x^2 / (a^2 - b^2)) for x <= a - b^2/a,
//   else a - x; otherwise a sampled-and-refined minimisation). The two
//   outer spheres are the largest inscribed spheres that touch the tips:
//   centred at x_tip = a - R, R the largest radius with r(a - R) = R (for
//   e = 2 the tip's radius of curvature b^2/a), so the chain spans exactly
//   the length. The others are equally spaced between the central sphere
//   (always present, radius b = diameter/2) and the outer ones. For e < 2
//   the tip is a cusp that no inscribed sphere touches, hence e >= 2.
//
// triaxialClump: the ellipsoid with semi-axes A = L/2 >= B = W/2 >= C = H/2.
//   Its medial surface is the region x^2/alpha^2 + y^2/beta^2 <= 1 of the
//   plane z = 0, alpha = (A^2 - C^2)/A, beta = (B^2 - C^2)/B, and the largest
//   inscribed sphere centred there has radius
//     r(x, y) = C sqrt(1 - x^2/(A^2 - C^2) - y^2/(B^2 - C^2))
//   (the Lagrange condition for the nearest surface point), so the ellipsoid
//   is exactly the union of these spheres. The clump keeps `count` (odd) of
//   them: the central sphere (radius C: the height), the pair at (+-alpha, 0)
//   touching the tips of the length, and for count >= 5 the pair at
//   (0, +-beta) touching the tips of the width, so the three extents are
//   exact; the rest are added greedily, in mirror-symmetric orbits (pairs on
//   the axes, quadruples off them) from a polar grid on the medial region,
//   each step taking the orbit that covers the most still-uncovered volume
//   of the ellipsoid per sphere (measured on a 28^3 point grid of one
//   octant). The clump is symmetric about the three coordinate planes.
//
// stlClump: fills a closed triangle surface (a scanned grain, seed 003): the
//   mesh is voxelised (fidelity 0..1 sets 24..128 voxels along its longest
//   side), inside voxels found by ray parity along x, and the exact distance
//   from each inside voxel centre to the surface computed with a bounding
//   volume hierarchy. Candidate centres are the voxels on a ridge of that
//   distance (a local maximum along one of the 13 lattice directions: a
//   discrete medial axis) with distance >= min_radius; each candidate's
//   sphere has that distance as radius, so it touches the surface and stays
//   inside. Spheres are chosen greedily, each the one covering the most
//   still-uncovered inside voxels (lazy evaluation: coverage gains only
//   shrink), until `count` spheres or nothing is left to cover.
//
// Every builder moves the spheres to the principal frame: centroid at the
// origin, principal axes along x, y, z. normalizedClump orders the axes by
// ascending principal moment; the axisymmetric clump has its symmetry axis
// along x and the triaxial one its length, width and height along x, y, z
// (which for L >= W >= H is also ascending). properties.principalMoments are
// the diagonal of the inertia in that frame, principalAxes the identity.
#pragma once
#include <string>
#include <vector>

#include "grist/geometry/stl_reader.hpp"
#include "grist/shape/mass_properties.hpp"

namespace grist {

struct ClumpShape {
  std::vector<SphereElement> spheres;  ///< in the principal frame
  MassProperties properties;           ///< per unit density, in the principal frame (diagonal inertia)
  std::string description;
  double referenceSize = 0;  ///< the size it was built for: length for axisymmetric/triaxial, the
                             ///< largest extent for sphere lists and STL packings
  // Fidelity to the target body (ellipsoid, superellipsoid, STL surface);
  // targets are 0 for plain sphere lists.
  double targetVolume = 0, targetArea = 0;
  Vec3 targetExtent;  ///< target's extents along the clump's x, y, z
  Vec3 extent;        ///< the clump's extents along x, y, z
  double area = 0;    ///< surface area of the union of spheres
};

/// Compute the properties of a sphere list and move it to the principal frame
/// (axes by ascending moment); referenceSize = the largest extent.
ClumpShape normalizedClump(std::vector<SphereElement> spheres);
/// The same, also returning the transform: x_principal = axes^-1 (x_input - centroid).
ClumpShape normalizedClump(std::vector<SphereElement> spheres, Vec3& centroid, Quat& axes);

ClumpShape axisymmetricClump(double length, double diameter, int count, double exponent = 2.0);
ClumpShape triaxialClump(double length, double width, double height, int count);
ClumpShape stlClump(const TriangleMesh& mesh, int count, double minRadius, double fidelity);

/// Geometry x factor: volume x f^3, inertia x f^5, areas x f^2.
ClumpShape scaled(const ClumpShape& shape, double factor);

/// Extents of a sphere list along x, y, z.
Vec3 sphereExtent(const std::vector<SphereElement>& spheres);
/// Radius of the largest sphere centred at (x, 0, 0), 0 <= x <= a, inscribed
/// in |x/a|^e + |rho/b|^e = 1 (a >= b, e >= 2).
double superellipsoidInscribedRadius(double a, double b, double e, double x);
/// Volume and area of the superellipsoid of revolution |x/a|^e + |rho/b|^e = 1.
double superellipsoidVolume(double a, double b, double e);
double superellipsoidArea(double a, double b, double e);
/// Surface area of the ellipsoid with semi-axes a >= b >= c (Legendre's form
/// with incomplete elliptic integrals).
double ellipsoidArea(double a, double b, double c);

}  // namespace grist

// Mass properties of a rigid union of spheres (a multi-sphere grain): volume,
// centroid, inertia tensor and principal frame, per unit density. Overlaps
// are counted once, so a clump's mass is density x union volume.
//
// Method (unionMassProperties picks the first that applies):
//  1. Preparation: a sphere inside another one (|c_i - c_j| + r_i <= r_j)
//     does not change the union and is dropped; so are duplicates.
//  2. Disjoint spheres (no pair with |c_i - c_j| < r_i + r_j; touching is
//     disjoint): the exact sum of the spheres, 4/3 pi r^3 each, with the
//     parallel-axis theorem for the inertia. volumeError = 0.
//  3. Collinear centres (every centre within 1e-12 of the size from one line,
//     which covers two overlapping spheres and every axisymmetric grain): the
//     union is a solid of revolution whose squared radius at axial position t
//     is rho^2(t) = max_i (r_i^2 - (t - t_i)^2). Adding t^2 turns each term
//     into a straight line in t, so the maximiser changes only where the
//     upper envelope of those lines has a corner: the envelope (convex hull
//     trick, O(n log n)) cuts the axis into pieces on each of which one sphere
//     is outermost, and volume, first and second moments are polynomials
//     integrated exactly on each piece. For two spheres this is the lens
//     formula. volumeError = 0 (rounding only).
//  4. Otherwise an adaptive octree over the bounding cube. A cell inside one
//     sphere is counted whole with the exact moments of a box; a cell outside
//     every sphere counts zero; a cell cut by sphere surfaces gets rigorous
//     bounds lo <= |cell ∩ union| <= hi:
//       - per cut sphere (centre c, radius r), with m the cell centre,
//         D = |m - c| and n = (m - c)/D, the ball lies in the half-space
//         n.(x - c) <= r, and inside the cell it contains n.(x - c) <= r - eps:
//         for x = m + u the sphere departs from its tangent plane by
//         |x - c| - n.(x - c) = |u_t|^2 / (|x - c| + n.(x - c))
//                             <= max|u_t|^2 / (2 (D - w)) = eps,
//         w = (h/2)(|n_x| + |n_y| + |n_z|) the cell's half-width along n and
//         max|u_t|^2 over the cube = 3h^2/4 - (h/2)^2 (n1 - n2 - n3)^2 at a
//         corner (n1 >= n2 >= n3 the sorted |n_k|); used when D > w. Both
//         half-space volumes of the cube are exact closed forms (Scardovelli
//         & Zaleski 2000, J. Comput. Phys. 164:228, the cube cut by a plane,
//         written here without dividing by small normal components);
//       - lo = max over the cut spheres of their lower bounds, hi = min(cell,
//         sum of their upper bounds).
//     The cell is estimated as (lo + hi)/2 with error (hi - lo)/2; its first
//     and second moments are those of the box scaled by the estimated
//     fraction (an O(h) offset of the centroid per cut cell, so an O(h^2)
//     relative error in the moments, the order of the volume's).
//     Refinement: first the cell with the largest error is split (a
//     priority queue) until the total is within 16x the target; then the
//     threshold tau that meets the target is predicted from those cells (a
//     cell cut by one surface has error ~h^4 and 4x more cut children per
//     level, one cut by several error ~h^3 and 2x more: the error of a
//     cell's descendants falls 4x per level either way) and each cell is
//     split depth first until its pieces have error <= tau, without storing
//     them (re-run with a smaller tau if the total misses the target). It
//     stops when the sum of cell errors is <= relativeTolerance x volume, or
//     at 22 levels or 3e7 examined cells (then the larger bound is
//     reported). volumeError is that sum, a rigorous bound on |volume -
//     exact| up to floating-point rounding (1e-12 x volume is added). The
//     bound falls as h^2: about 1e5 cells per sphere surface at 1e-4, 0.1 s
//     for 11 overlapping spheres on one core.
//
// Inertia is per unit density about the centroid: I_ij = int (|x|^2 delta_ij
// - x_i x_j) dV, m^5. The principal frame comes from Eigen's symmetric
// eigen-solver: moments ascending, axes the columns of a right-handed
// rotation; within a degenerate pair (relative gap below 1e-9) the axes are
// chosen closest to the input axes, so an already principal body keeps them.
#pragma once
#include <string>
#include <vector>

#include "grist/core/quat.hpp"
#include "grist/core/vec3.hpp"

namespace grist {

struct SphereElement {
  Vec3 centre;    ///< m
  double radius;  ///< m
};

struct MassProperties {
  double volume = 0;       ///< of the union of spheres (overlaps counted once), m3
  double volumeError = 0;  ///< rigorous bound on |volume - exact|, m3
  Vec3 centroid;           ///< m
  double inertia[3][3] = {};  ///< per unit density about the centroid, m^5
  Vec3 principalMoments;   ///< ascending, per unit density, m^5
  Quat principalAxes;      ///< rotation taking the principal frame to the input frame (columns = axes)
  std::string method;      ///< "sphere", "disjoint", "collinear" or "octree"
  long long cells = 0;     ///< octree cells examined (0 for the exact paths)
};

/// Mass properties of the union; throws grist::Error for an empty list or a
/// non-positive or non-finite radius or centre (key "spheres[i]").
MassProperties unionMassProperties(const std::vector<SphereElement>& spheres, double relativeTolerance = 1e-4);

/// The general octree path (method 4 above) whatever the spheres, bypassing
/// the exact short-cuts: for tests and timings.
MassProperties octreeMassProperties(const std::vector<SphereElement>& spheres, double relativeTolerance = 1e-4);

/// Area of the boundary of the union, m2: exact for collinear centres (each
/// envelope piece is a spherical zone, 2 pi r dt); otherwise, per sphere, the
/// area outside the caps cut by its neighbours, integrated over cos(theta)
/// with 4096 midpoints and the covered arcs of each circle merged exactly
/// (relative error about 1e-5).
double unionSurfaceArea(const std::vector<SphereElement>& spheres);

/// Fill principalMoments and principalAxes from `inertia` (see above).
void setPrincipalFrame(MassProperties& p);

namespace detail {
/// Volume fraction of the cube [lo, lo + h]^3 on the side n.x <= d of a plane
/// (n a unit vector): exact, robust for any normal.
double cubeHalfspaceFraction(const Vec3& n, double d, const Vec3& lo, double h);
/// The spheres that matter for the union: valid, without contained ones.
std::vector<SphereElement> prepareSpheres(const std::vector<SphereElement>& spheres);
/// Assemble results from moments about a reference point: volume, first
/// moments and second moments S_ij = int x_i x_j dV (ordered xx yy zz xy xz yz).
MassProperties fromMoments(double volume, const Vec3& first, const double second[6], const Vec3& reference);
MassProperties octreeUnion(const std::vector<SphereElement>& prepared, double relativeTolerance);
}  // namespace detail

}  // namespace grist

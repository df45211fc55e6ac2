// Sphere contact with triangle-mesh walls. A MeshIndex holds a mesh, its
// topology and a uniform grid of its triangles, and answers "which points of
// the mesh does this sphere touch", one contact per touching point: a sphere
// on an edge or a vertex shared by several triangles gets one contact, not
// one per triangle (the double-count bug of per-triangle contact). The method
// and its references are in docs/mesh_walls.md.
//
// Conventions follow SurfaceHit (surface.hpp): `distance` from the centre to
// the closest point, `normal` unit from the mesh towards the centre (the push
// direction), so the overlap of a sphere of radius r is r - distance. Meshes
// are two-sided thin shells: the normal is the direction from the closest
// point to the centre, and the winding only decides it for a centre exactly on
// the surface.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <span>
#include <vector>

#include "grist/core/vec3.hpp"
#include "grist/geometry/stl_reader.hpp"

namespace grist {

/// One deduplicated contact of a sphere with a mesh.
struct MeshHit {
  /// Where on its triangle the closest point lies.
  enum class Feature : std::uint8_t { Face, Edge, Vertex };
  std::uint32_t triangle = 0;  ///< triangle that owns the contact
  Vec3 point;                  ///< closest point on the mesh
  Vec3 normal;                 ///< unit, from the mesh towards the centre
  double distance = 0;         ///< |centre - point| (>= 0)
  Feature feature = Feature::Face;
  /// Edge k joins the triangle's vertices k and (k+1)%3; vertex k is its k-th
  /// vertex; 0 for a face.
  std::uint8_t index = 0;
};

/// Closest point of p on triangle (a, b, c) and the feature it lies on
/// (Ericson, "Real-Time Collision Detection", 2005, sec. 5.1.5). The triangle
/// must not be degenerate.
struct TrianglePoint {
  Vec3 point;
  MeshHit::Feature feature = MeshHit::Feature::Face;
  std::uint8_t index = 0;
};
TrianglePoint closestPointOnTriangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p);

/// Default angle below which two face contacts are one (0.25 degrees, about
/// LIGGGHTS' default `curvature` for treating neighbouring triangles as one
/// surface): it absorbs the folds of a nominally flat or gently curved mesh
/// (float STL rounding, fine tessellation) where the two contact patches overlap.
inline constexpr double kMeshCoplanarAngle = 0.25 * std::numbers::pi / 180;

/// Precomputed mesh topology and a uniform grid of triangles for fast queries.
/// Immutable after construction; the queries are const and thread-safe (their
/// scratch space is thread_local), and allocate nothing once `out` and the
/// scratch have grown to their working size.
class MeshIndex {
 public:
  /// `cellSize` ~ a few particle diameters; it is enlarged when the grid would
  /// exceed the cell cap (8 cells per triangle, at least 4096, at most 2^22).
  /// O(n) apart from one sort of the vertices (exact-coordinate welding for
  /// the topology). Degenerate (zero-area) triangles are kept in mesh() but
  /// never touched. Face contacts on triangles whose normals differ by less
  /// than `coplanarAngle` (radians) count as one surface (docs/mesh_walls.md).
  /// Throws grist::Error on an index out of range, a non-finite vertex, a cell
  /// size that is not positive or a coplanar angle outside [0, pi/2).
  MeshIndex(TriangleMesh mesh, double cellSize, double coplanarAngle = kMeshCoplanarAngle);

  const TriangleMesh& mesh() const { return mesh_; }
  std::size_t triangleCount() const { return mesh_.triangles.size(); }
  /// Cell size in use (>= the requested one).
  double cellSize() const { return h_; }
  std::size_t cellCount() const { return cellStart_.empty() ? 0 : cellStart_.size() - 1; }
  /// Length below which two points count as the same point:
  /// 1e-12 * max(bounding-box diagonal, largest |coordinate|).
  double tolerance() const { return tol_; }
  double coplanarAngle() const { return coplanarAngle_; }
  /// Unit normal of the triangle by its winding (right-hand rule); zero for a
  /// degenerate triangle.
  const Vec3& faceNormal(std::uint32_t tri) const { return tris_[tri].n; }

  /// Deduplicated contacts of a sphere (centre c) with the mesh: every
  /// contact with distance <= reach (reach = r, or r + skin for candidates),
  /// sorted by triangle index. `out` is cleared first.
  void query(const Vec3& c, double reach, std::vector<MeshHit>& out) const;

  /// Triangles within `reach` of c (true point-triangle distance), sorted by
  /// index, for candidate lists refreshed like a neighbour list.
  void candidates(const Vec3& c, double reach, std::vector<std::uint32_t>& out) const;

  /// The deduplicated contacts among a given candidate set (any order,
  /// duplicates allowed). Equals query() when the set holds every triangle
  /// within reach of c, as a candidate list built with reach + skin does while
  /// the sphere has moved less than skin.
  void closestOnTriangles(const std::uint32_t* tris, std::size_t n, const Vec3& c, double reach,
                          std::vector<MeshHit>& out) const;

  /// Triangles sharing an edge or a vertex with `tri`, sorted, without `tri`.
  std::vector<std::uint32_t> neighbours(std::uint32_t tri) const;
  /// True when triangles a != b share at least one vertex (an edge or a vertex).
  bool adjacent(std::uint32_t a, std::uint32_t b) const;

 private:
  struct Tri {
    Vec3 a, b, c, n;  // vertices and unit normal (zero when degenerate)
  };
  bool hitOn(std::uint32_t t, const Vec3& p, MeshHit& hit) const;
  bool contains(std::uint32_t t, const Vec3& q) const;
  void gather(const Vec3& c, double reach, std::vector<std::uint32_t>& ids) const;

  TriangleMesh mesh_;
  std::vector<Tri> tris_;
  std::vector<std::array<std::uint32_t, 3>> canon_;  // welded vertex ids per triangle
  std::vector<std::uint32_t> vtStart_, vtList_;      // welded vertex -> triangles (CSR)
  Vec3 origin_;
  double h_ = 1, invH_ = 1, tol_ = 0;
  double coplanarAngle_ = 0, coplanarCos_ = 1;
  int n_[3] = {0, 0, 0};
  std::vector<std::uint32_t> cellStart_, cellList_;  // cell -> triangles (CSR)
};

/// What a sphere's contact with a mesh carried from the previous step.
struct MeshContactMemo {
  std::uint32_t triangle = 0;  ///< owning triangle of the previous contact
  Vec3 point;                  ///< its closest point
  std::uint32_t payload = 0;   ///< opaque index of its history (tangential spring ...)
};
inline constexpr std::uint32_t kNoMeshHistory = std::numeric_limits<std::uint32_t>::max();

/// Contact-history hand-over for one sphere and one mesh. For each new hit,
/// `payloadOut[i]` is the payload of the previous contact it continues, or
/// kNoMeshHistory for a new contact. A hit continues the previous contact on
/// its own triangle; failing that, the unclaimed previous contact on a
/// neighbouring triangle (sharing an edge or a vertex) whose point is nearest
/// (and within maxShift), so a sphere rolling across an edge keeps its spring.
/// Each previous contact goes to at most one hit; ties break on the lower hit,
/// then previous-contact index, so the result is deterministic.
void handOverMeshHistory(const MeshIndex& index, std::span<const MeshContactMemo> previous,
                         std::span<const MeshHit> hits, std::vector<std::uint32_t>& payloadOut,
                         double maxShift = std::numeric_limits<double>::infinity());

}  // namespace grist

// Walls: named groups of analytic surfaces read from the `walls:` section of
// a scenario, plus a triangulation of them for VTK output. A wall keeps its
// surfaces flat (no per-wall virtual dispatch) so contact detection can loop
// over them directly.
#pragma once
#include <string>
#include <vector>

#include "grist/core/vec3.hpp"
#include "grist/geometry/surface.hpp"
#include "grist/scenario/yaml_reader.hpp"

namespace grist {

struct Wall {
  std::string name;
  std::string type;          ///< plane, box, cylinder, cone or disc
  std::string materialName;  ///< as written in the scenario
  int material = -1;         ///< index into the material table, resolved later
  std::vector<Surface> surfaces;
  /// Axis-aligned bounds of the finite parts; a plane contributes its point
  /// (planes are infinite, so callers must not cull them by these bounds).
  Vec3 boundsMin, boundsMax;

  // Room for wall motion in a later issue: walls are static for now.
  Vec3 velocityAt(const Vec3&) const { return {}; }
};

/// Read one wall; `node` is the mapping under walls.<name>. Throws
/// grist::Error naming the offending key for any bad or unknown input.
Wall parseWall(const YamlReader& node, const std::string& name);

struct Triangle {
  Vec3 a, b, c;
};

/// Triangulate a wall for output. Curved edges use `segments` pieces (at least
/// 3). Planes become a polygon clipped to the domain box (a box wall is
/// clipped to its own bounds, giving its six faces).
std::vector<Triangle> tessellate(const Wall& w, const Vec3& domainMin, const Vec3& domainMax, int segments = 48);

}  // namespace grist

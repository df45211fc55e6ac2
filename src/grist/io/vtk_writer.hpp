// VTK XML PolyData (.vtp) writer for particles and wall meshes. Inline
// base64 binary is used rather than ASCII because it is exact (no decimal
// round-off in positions) and ~3x smaller, while keeping each frame a single
// self-contained file that ParaView opens without any companion data.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "grist/core/vec3.hpp"

namespace grist {

/// One named data array attached to points or cells. Exactly one of f64 /
/// i64 holds the values, interleaved by component (x0 y0 z0 x1 ...), so its
/// size must be components * (number of points or cells).
struct VtkArray {
  std::string name;
  int components = 1;
  std::vector<double> f64;
  std::vector<std::int64_t> i64;
};

/// Points as one vertex cell each (so ParaView renders them without a
/// filter) with per-point arrays. Throws grist::Error on a malformed array.
std::string vtkPoints(const std::vector<Vec3>& points, const std::vector<VtkArray>& pointData);

/// Triangle mesh as Polys with per-triangle arrays. Vertex indices are
/// 0-based into `vertices`; out-of-range indices throw grist::Error (ParaView
/// would otherwise crash or draw garbage).
std::string vtkTriangles(const std::vector<Vec3>& vertices,
                         const std::vector<std::array<std::int64_t, 3>>& triangles,
                         const std::vector<VtkArray>& cellData);

/// Line segments (contact force chains) as Lines with per-segment arrays.
std::string vtkLines(const std::vector<std::array<Vec3, 2>>& segments, const std::vector<VtkArray>& cellData);

/// Standard base64 (RFC 4648 section 4) with '=' padding, no line breaks.
std::string base64Encode(std::string_view bytes);

}  // namespace grist

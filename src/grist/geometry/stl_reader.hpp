// Triangle surfaces from STL files (scanned grains for multi-sphere packing,
// machine parts for wall meshes).
//
// readStl reads binary and ASCII STL. A file is ASCII when it starts with
// "solid" and parses completely as ASCII facets; otherwise it must be binary:
// an 80-byte header, a little-endian uint32 triangle count n and exactly
// 84 + 50 n bytes (some CAD programs write binary files whose header also
// starts with "solid", hence the parse test). Coordinates are multiplied by
// `scale` (SI units: an STL in millimetres needs scale: 1.0e-3) and vertices
// that are bit-identical after scaling are merged (a hash map, so 100k
// triangles load in tens of milliseconds). Facet normals in the file are
// ignored: orientation comes from the vertex order.
//
// Rejected, each with a grist::Error naming the file, the line (ASCII) and
// the facet index: a missing or empty file, a truncated binary file or one
// whose size does not match its count, a malformed ASCII facet, non-finite
// coordinates, and degenerate facets (area below 1e-12 of the squared
// longest edge: repeated or collinear vertices).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "grist/core/vec3.hpp"

namespace grist {

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;  ///< indices into vertices, counter-clockwise seen from outside
};

TriangleMesh readStl(const std::string& path, double scale = 1.0);

/// Signed enclosed volume, m3: positive when the facets face outwards.
double meshVolume(const TriangleMesh& mesh);
/// Total facet area, m2.
double meshArea(const TriangleMesh& mesh);
/// Every edge shared by exactly two triangles (a watertight surface).
bool isClosed(const TriangleMesh& mesh);
/// Axis-aligned bounds of the vertices.
void meshBounds(const TriangleMesh& mesh, Vec3& lo, Vec3& hi);

}  // namespace grist

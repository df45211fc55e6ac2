#include "grist/io/vtk_writer.hpp"

#include <bit>
#include <cstring>
#include <set>

#include <fmt/format.h>

#include "grist/core/error.hpp"

namespace grist {

namespace {

constexpr char kB64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

void appendBase64(std::string& out, std::string_view in) {
  out.reserve(out.size() + (in.size() + 2) / 3 * 4);
  const auto byte = [&](std::size_t i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(in[i])); };
  std::size_t i = 0;
  for (; i + 3 <= in.size(); i += 3) {
    const std::uint32_t v = byte(i) << 16 | byte(i + 1) << 8 | byte(i + 2);
    out += kB64[v >> 18 & 63];
    out += kB64[v >> 12 & 63];
    out += kB64[v >> 6 & 63];
    out += kB64[v & 63];
  }
  const std::size_t rest = in.size() - i;
  if (rest > 0) {
    const std::uint32_t v = byte(i) << 16 | (rest == 2 ? byte(i + 1) << 8 : 0u);
    out += kB64[v >> 18 & 63];
    out += kB64[v >> 12 & 63];
    out += rest == 2 ? kB64[v >> 6 & 63] : '=';
    out += '=';
  }
}

// The file declares byte_order="LittleEndian", so bytes are emitted in that
// order whatever the host is; on little-endian hosts this is a plain memcpy.
template <class T>
void appendLE(std::string& buf, const T* data, std::size_t n) {
  static_assert(sizeof(T) == 8);
  if constexpr (std::endian::native == std::endian::little) {
    buf.append(reinterpret_cast<const char*>(data), n * sizeof(T));
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      const auto u = std::bit_cast<std::uint64_t>(data[i]);
      for (int b = 0; b < 8; ++b) buf += static_cast<char>(u >> (8 * b) & 0xff);
    }
  }
}

std::string xmlEscape(std::string_view s) {
  std::string r;
  for (const char c : s) {
    switch (c) {
      case '&': r += "&amp;"; break;
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '"': r += "&quot;"; break;
      case '\'': r += "&apos;"; break;
      default: r += c;
    }
  }
  return r;
}

// One <DataArray format="binary">: base64 of [UInt64 byte count][data],
// encoded as one stream (the uncompressed layout that header_type="UInt64"
// announces to the reader).
template <class T>
void dataArray(std::string& out, const char* type, std::string_view name, int components, const T* data,
               std::size_t n, const char* indent) {
  out += fmt::format("{}<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"binary\">\n{}  ",
                     indent, type, xmlEscape(name), components, indent);
  std::string raw;
  raw.reserve(8 + n * sizeof(T));
  const std::uint64_t bytes = n * sizeof(T);
  appendLE(raw, &bytes, 1);
  appendLE(raw, data, n);
  appendBase64(out, raw);
  out += fmt::format("\n{}</DataArray>\n", indent);
}

// Validates every user array before any output, so a bad call fails loudly
// instead of producing a file ParaView silently misreads.
void checkArrays(const std::vector<VtkArray>& arrays, std::size_t count, const char* what) {
  std::set<std::string> seen;
  for (const VtkArray& a : arrays) {
    if (a.name.empty()) throw Error(fmt::format("VTK {} array: empty name", what));
    if (!seen.insert(a.name).second) throw Error(fmt::format("VTK {} array '{}': duplicate name", what, a.name));
    if (a.components < 1) throw Error(fmt::format("VTK {} array '{}': components must be >= 1", what, a.name));
    if (!a.f64.empty() && !a.i64.empty())
      throw Error(fmt::format("VTK {} array '{}': both f64 and i64 are set", what, a.name));
    const std::size_t have = a.i64.empty() ? a.f64.size() : a.i64.size();
    const std::size_t want = count * static_cast<std::size_t>(a.components);
    if (have != want)
      throw Error(fmt::format("VTK {} array '{}': has {} values, expected {} ({} x {} components)", what, a.name,
                              have, want, count, a.components));
  }
}

void attributeBlock(std::string& out, const char* tag, const std::vector<VtkArray>& arrays) {
  if (arrays.empty()) {
    out += fmt::format("      <{}/>\n", tag);
    return;
  }
  out += fmt::format("      <{}>\n", tag);
  for (const VtkArray& a : arrays) {
    if (!a.i64.empty())
      dataArray(out, "Int64", a.name, a.components, a.i64.data(), a.i64.size(), "        ");
    else  // also the zero-length case, where both are empty
      dataArray(out, "Float64", a.name, a.components, a.f64.data(), a.f64.size(), "        ");
  }
  out += fmt::format("      </{}>\n", tag);
}

void pointsBlock(std::string& out, const std::vector<Vec3>& pts) {
  // Vec3 is three packed doubles, but copying avoids relying on its layout.
  std::vector<double> xyz;
  xyz.reserve(pts.size() * 3);
  for (const Vec3& p : pts) xyz.insert(xyz.end(), {p.x, p.y, p.z});
  out += "      <Points>\n";
  dataArray(out, "Float64", "Points", 3, xyz.data(), xyz.size(), "        ");
  out += "      </Points>\n";
}

void cellBlock(std::string& out, const char* tag, const std::vector<std::int64_t>& conn,
               const std::vector<std::int64_t>& offsets) {
  out += fmt::format("      <{}>\n", tag);
  dataArray(out, "Int64", "connectivity", 1, conn.data(), conn.size(), "        ");
  dataArray(out, "Int64", "offsets", 1, offsets.data(), offsets.size(), "        ");
  out += fmt::format("      </{}>\n", tag);
}

std::string header(std::size_t points, std::size_t verts, std::size_t polys, std::size_t lines = 0) {
  return fmt::format(
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      "  <PolyData>\n"
      "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"{}\" NumberOfStrips=\"0\" "
      "NumberOfPolys=\"{}\">\n",
      points, verts, lines, polys);
}

constexpr const char* kFooter = "    </Piece>\n  </PolyData>\n</VTKFile>\n";

}  // namespace

std::string base64Encode(std::string_view bytes) {
  std::string out;
  appendBase64(out, bytes);
  return out;
}

std::string vtkPoints(const std::vector<Vec3>& points, const std::vector<VtkArray>& pointData) {
  const std::size_t n = points.size();
  checkArrays(pointData, n, "point");
  std::vector<std::int64_t> conn(n), offsets(n);
  for (std::size_t i = 0; i < n; ++i) {
    conn[i] = static_cast<std::int64_t>(i);
    offsets[i] = static_cast<std::int64_t>(i + 1);
  }
  std::string out = header(n, n, 0);
  // Piece children in the order the spec lists them.
  attributeBlock(out, "PointData", pointData);
  out += "      <CellData/>\n";
  pointsBlock(out, points);
  cellBlock(out, "Verts", conn, offsets);
  out += kFooter;
  return out;
}

std::string vtkTriangles(const std::vector<Vec3>& vertices,
                         const std::vector<std::array<std::int64_t, 3>>& triangles,
                         const std::vector<VtkArray>& cellData) {
  const std::size_t nt = triangles.size();
  checkArrays(cellData, nt, "cell");
  const auto nv = static_cast<std::int64_t>(vertices.size());
  std::vector<std::int64_t> conn, offsets(nt);
  conn.reserve(nt * 3);
  for (std::size_t t = 0; t < nt; ++t) {
    for (const std::int64_t v : triangles[t]) {
      if (v < 0 || v >= nv)
        throw Error(fmt::format("VTK triangle {}: vertex index {} out of range [0, {})", t, v, nv));
      conn.push_back(v);
    }
    offsets[t] = static_cast<std::int64_t>(3 * (t + 1));
  }
  std::string out = header(vertices.size(), 0, nt);
  out += "      <PointData/>\n";
  attributeBlock(out, "CellData", cellData);
  pointsBlock(out, vertices);
  cellBlock(out, "Polys", conn, offsets);
  out += kFooter;
  return out;
}

std::string vtkLines(const std::vector<std::array<Vec3, 2>>& segments, const std::vector<VtkArray>& cellData) {
  const std::size_t n = segments.size();
  checkArrays(cellData, n, "cell");
  std::vector<Vec3> points;
  points.reserve(2 * n);
  std::vector<std::int64_t> conn(2 * n), offsets(n);
  for (std::size_t k = 0; k < n; ++k) {
    points.push_back(segments[k][0]);
    points.push_back(segments[k][1]);
    conn[2 * k] = static_cast<std::int64_t>(2 * k);
    conn[2 * k + 1] = static_cast<std::int64_t>(2 * k + 1);
    offsets[k] = static_cast<std::int64_t>(2 * (k + 1));
  }
  std::string out = header(points.size(), 0, 0, n);
  out += "      <PointData/>\n";
  attributeBlock(out, "CellData", cellData);
  pointsBlock(out, points);
  cellBlock(out, "Lines", conn, offsets);
  out += kFooter;
  return out;
}

}  // namespace grist

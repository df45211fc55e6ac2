#include "grist/geometry/stl_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <unordered_map>

#include "grist/core/error.hpp"

namespace grist {

namespace {

[[noreturn]] void fail(const std::string& path, int line, const std::string& key, const std::string& expected,
                       const std::string& found) {
  throw Error(SourceLocation{path, line, key}, expected, found);
}

std::string facetKey(std::size_t i) { return fmt::format("facet {}", i); }

struct VertexKey {
  std::uint64_t x, y, z;
  bool operator==(const VertexKey&) const = default;
};
struct VertexHash {
  static std::uint64_t mix(std::uint64_t v) {  // splitmix64 finaliser
    v ^= v >> 30;
    v *= 0xbf58476d1ce4e5b9ULL;
    v ^= v >> 27;
    v *= 0x94d049bb133111ebULL;
    return v ^ (v >> 31);
  }
  std::size_t operator()(const VertexKey& k) const { return mix(k.x ^ mix(k.y ^ mix(k.z))); }
};

// Collects facets, merging bit-identical vertices and checking each facet.
class MeshBuilder {
 public:
  MeshBuilder(std::string path, double scale, std::size_t expected) : path_(std::move(path)), scale_(scale) {
    index_.reserve(expected);
    mesh_.vertices.reserve(expected / 2 + 8);
    mesh_.triangles.reserve(expected);
  }
  /// `lines`: the file line of each vertex and of the facet (0 for binary).
  void add(const Vec3 (&raw)[3], const int (&lines)[4]) {
    const std::size_t i = mesh_.triangles.size();
    Vec3 v[3];
    for (int k = 0; k < 3; ++k) {
      // + 0.0 turns -0 into +0 so both merge.
      v[k] = Vec3{raw[k].x * scale_ + 0.0, raw[k].y * scale_ + 0.0, raw[k].z * scale_ + 0.0};
      if (!isFinite(v[k]))
        fail(path_, lines[k], facetKey(i), "finite vertex coordinates",
             fmt::format("vertex {} = ({}, {}, {})", k + 1, raw[k].x, raw[k].y, raw[k].z));
    }
    const double area2 = norm(cross(v[1] - v[0], v[2] - v[0]));
    const double edge2 = std::max({norm2(v[1] - v[0]), norm2(v[2] - v[1]), norm2(v[0] - v[2])});
    if (!(area2 > 1e-12 * edge2))
      fail(path_, lines[3], facetKey(i), "a facet of non-zero area",
           fmt::format("a degenerate facet ({}, {}, {}), ({}, {}, {}), ({}, {}, {})", v[0].x, v[0].y, v[0].z, v[1].x,
                       v[1].y, v[1].z, v[2].x, v[2].y, v[2].z));
    std::array<std::uint32_t, 3> t{};
    for (int k = 0; k < 3; ++k) {
      const VertexKey key{std::bit_cast<std::uint64_t>(v[k].x), std::bit_cast<std::uint64_t>(v[k].y),
                          std::bit_cast<std::uint64_t>(v[k].z)};
      const auto [it, added] = index_.try_emplace(key, static_cast<std::uint32_t>(mesh_.vertices.size()));
      if (added) mesh_.vertices.push_back(v[k]);
      t[k] = it->second;
    }
    mesh_.triangles.push_back(t);
  }
  TriangleMesh take() { return std::move(mesh_); }
  std::size_t count() const { return mesh_.triangles.size(); }

 private:
  std::string path_;
  double scale_;
  TriangleMesh mesh_;
  std::unordered_map<VertexKey, std::uint32_t, VertexHash> index_;
};

// ASCII STL, token by token with line numbers. Structural problems are
// returned (the file may be binary after all); bad values throw.
struct AsciiFailure {
  int line;
  std::string expected, found;
};

class AsciiParser {
 public:
  explicit AsciiParser(const std::string& text) : s_(text) {}

  std::optional<AsciiFailure> parse(MeshBuilder& out) {
    if (!next() || tok_ != "solid") return AsciiFailure{line_, "'solid'", describe()};
    skipLine();
    while (true) {
      if (!next()) return AsciiFailure{line_, "'facet' or 'endsolid'", "the end of the file"};
      if (tok_ == "endsolid") {
        skipLine();
        if (!next()) break;  // end of file: done
        if (tok_ != "solid") return AsciiFailure{line_, "'solid' or the end of the file", describe()};
        skipLine();
        continue;
      }
      if (tok_ != "facet") return AsciiFailure{line_, "'facet' or 'endsolid'", describe()};
      const int facetLine = line_;
      if (!expect("normal")) return failure_;
      for (int k = 0; k < 3; ++k) {
        double dummy;
        if (!number(dummy)) return failure_;
      }
      if (!expect("outer") || !expect("loop")) return failure_;
      Facet f;
      f.lines[3] = facetLine;
      for (int k = 0; k < 3; ++k) {
        if (!expect("vertex")) return failure_;
        f.lines[k] = line_;
        if (!number(f.v[k].x) || !number(f.v[k].y) || !number(f.v[k].z)) return failure_;
      }
      if (!expect("endloop") || !expect("endfacet")) return failure_;
      facets_.push_back(f);
    }
    for (const Facet& f : facets_) out.add(f.v, f.lines);
    return std::nullopt;
  }
  std::size_t facetCount() const { return facets_.size(); }

 private:
  struct Facet {
    Vec3 v[3];
    int lines[4];  // of each vertex, then of 'facet'
  };
  bool next() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) {
      if (s_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= s_.size()) {
      tok_.clear();
      return false;
    }
    const std::size_t b = pos_;
    while (pos_ < s_.size() && !std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
    tok_.assign(s_, b, pos_ - b);
    return true;
  }
  void skipLine() {
    while (pos_ < s_.size() && s_[pos_] != '\n') ++pos_;
  }
  std::string describe() const { return tok_.empty() ? "the end of the file" : fmt::format("'{}'", tok_.substr(0, 40)); }
  bool expect(const char* word) {
    if (next() && tok_ == word) return true;
    failure_ = AsciiFailure{line_, fmt::format("'{}'", word), describe()};
    return false;
  }
  bool number(double& v) {
    if (next()) {
      char* end = nullptr;
      v = std::strtod(tok_.c_str(), &end);
      if (end && *end == '\0' && end != tok_.c_str()) return true;
    }
    failure_ = AsciiFailure{line_, "a number", describe()};
    return false;
  }

  const std::string& s_;
  std::size_t pos_ = 0;
  int line_ = 1;
  std::string tok_;
  AsciiFailure failure_;
  std::vector<Facet> facets_;
};

float readFloat(const char* p) {
  std::uint32_t u;
  std::memcpy(&u, p, 4);
  if constexpr (std::endian::native == std::endian::big) u = __builtin_bswap32(u);
  return std::bit_cast<float>(u);
}
std::uint32_t readU32(const char* p) {
  std::uint32_t u;
  std::memcpy(&u, p, 4);
  if constexpr (std::endian::native == std::endian::big) u = __builtin_bswap32(u);
  return u;
}

}  // namespace

TriangleMesh readStl(const std::string& path, double scale) {
  if (!(scale > 0) || !std::isfinite(scale))
    throw Error(SourceLocation{path, 0, "scale"}, "a positive scale factor", fmt::format("{}", scale));
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, 0, "(file)", "a readable STL file", "a file that cannot be opened");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string data = ss.str();
  if (data.empty()) fail(path, 0, "(file)", "an STL file with facets", "an empty file");

  std::size_t start = 0;
  while (start < data.size() && std::isspace(static_cast<unsigned char>(data[start]))) ++start;
  const bool solidHeader = data.compare(start, 5, "solid") == 0;
  const bool binarySize =
      data.size() >= 84 && data.size() == 84 + 50ULL * readU32(data.data() + 80);
  if (solidHeader) {
    AsciiParser parser(data);
    // The values are checked only once the whole structure parses.
    MeshBuilder ascii(path, scale, 1024);
    const auto failure = parser.parse(ascii);
    if (!failure) {
      if (ascii.count() == 0) fail(path, 1, "(file)", "an STL file with facets", "a solid without facets");
      return ascii.take();
    }
    if (!binarySize)
      fail(path, failure->line, fmt::format("facet {}", parser.facetCount()), failure->expected,
           failure->found + " (not a binary STL either: its size does not match its triangle count)");
  }
  if (data.size() < 84)
    fail(path, 0, "(header)", "a binary STL of at least 84 bytes (80-byte header and triangle count)",
         fmt::format("{} bytes", data.size()));
  const std::uint32_t n = readU32(data.data() + 80);
  const std::size_t want = 84 + 50ULL * n;
  if (data.size() < want)
    fail(path, 0, facetKey((data.size() - 84) / 50), fmt::format("{} bytes for {} triangles", want, n),
         fmt::format("{} bytes: the file is truncated", data.size()));
  if (data.size() > want)
    fail(path, 0, "(file)", fmt::format("{} bytes for {} triangles", want, n),
         fmt::format("{} bytes (trailing data, or not an STL file)", data.size()));
  if (n == 0) fail(path, 0, "(header)", "an STL file with facets", "a triangle count of 0");
  MeshBuilder mesh(path, scale, n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const char* p = data.data() + 84 + 50ULL * i + 12;  // skip the normal
    Vec3 v[3];
    for (int k = 0; k < 3; ++k)
      v[k] = Vec3{readFloat(p + 12 * k), readFloat(p + 12 * k + 4), readFloat(p + 12 * k + 8)};
    mesh.add(v, {0, 0, 0, 0});
  }
  return mesh.take();
}

double meshVolume(const TriangleMesh& m) {
  if (m.vertices.empty()) return 0;
  const Vec3 o = m.vertices[0];  // a vertex as origin keeps the terms small
  double v = 0;
  for (const auto& t : m.triangles)
    v += dot(m.vertices[t[0]] - o, cross(m.vertices[t[1]] - o, m.vertices[t[2]] - o));
  return v / 6;
}

double meshArea(const TriangleMesh& m) {
  double a = 0;
  for (const auto& t : m.triangles)
    a += norm(cross(m.vertices[t[1]] - m.vertices[t[0]], m.vertices[t[2]] - m.vertices[t[0]]));
  return 0.5 * a;
}

bool isClosed(const TriangleMesh& m) {
  if (m.triangles.empty()) return false;
  std::unordered_map<std::uint64_t, int> edges;
  edges.reserve(3 * m.triangles.size());
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t a = t[k], b = t[(k + 1) % 3];
      ++edges[a < b ? (a << 32 | b) : (b << 32 | a)];
    }
  for (const auto& [edge, count] : edges)
    if (count != 2) return false;
  return true;
}

void meshBounds(const TriangleMesh& m, Vec3& lo, Vec3& hi) {
  lo = hi = m.vertices.empty() ? Vec3{} : m.vertices[0];
  for (const Vec3& v : m.vertices) {
    lo = cwiseMin(lo, v);
    hi = cwiseMax(hi, v);
  }
}

}  // namespace grist

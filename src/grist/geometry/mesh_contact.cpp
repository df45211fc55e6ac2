#include "grist/geometry/mesh_contact.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "grist/core/error.hpp"

namespace grist {

namespace {

using Feature = MeshHit::Feature;

// Face < Edge < Vertex: of several hits at the same point, the most specific
// feature has the best-conditioned normal (a face hit's is the exact face normal).
int rank(Feature f) { return static_cast<int>(f); }

double min3(double a, double b, double c) { return std::min(a, std::min(b, c)); }
double max3(double a, double b, double c) { return std::max(a, std::max(b, c)); }

}  // namespace

TrianglePoint closestPointOnTriangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p) {
  // Ericson 2005, sec. 5.1.5: test the Voronoi regions of the vertices, then
  // the edges, and fall through to the face. Edge k joins vertices k, k+1.
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return {a, Feature::Vertex, 0};

  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return {b, Feature::Vertex, 1};

  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return {a + v * ab, Feature::Edge, 0};
  }

  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return {c, Feature::Vertex, 2};

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return {a + w * ac, Feature::Edge, 2};
  }

  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {b + w * (c - b), Feature::Edge, 1};
  }

  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return {a + v * ab + w * ac, Feature::Face, 0};
}

MeshIndex::MeshIndex(TriangleMesh mesh, double cellSize, double coplanarAngle)
    : mesh_(std::move(mesh)), coplanarAngle_(coplanarAngle), coplanarCos_(std::cos(coplanarAngle)) {
  if (!(cellSize > 0) || !std::isfinite(cellSize)) {
    throw Error("mesh index: the cell size must be positive and finite, got " + std::to_string(cellSize));
  }
  if (!(coplanarAngle >= 0 && coplanarAngle < 0.5 * std::numbers::pi)) {
    throw Error("mesh index: the coplanar angle must be in [0, pi/2) radians, got " + std::to_string(coplanarAngle));
  }
  const std::size_t nv = mesh_.vertices.size();
  const std::size_t nt = mesh_.triangles.size();
  if (nt >= kNoMeshHistory || nv >= kNoMeshHistory) {
    throw Error("mesh index: too many triangles or vertices (" + std::to_string(nt) + ", " + std::to_string(nv) + ")");
  }
  for (std::size_t i = 0; i < nv; ++i) {
    if (!isFinite(mesh_.vertices[i])) throw Error("mesh index: vertex " + std::to_string(i) + " is not finite");
  }

  // Bounding box of the referenced vertices, and the length tolerance.
  Vec3 lo{0, 0, 0}, hi{0, 0, 0};
  bool any = false;
  for (std::size_t t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = mesh_.triangles[t][k];
      if (v >= nv) {
        throw Error("mesh index: triangle " + std::to_string(t) + " uses vertex " + std::to_string(v) + " of " +
                    std::to_string(nv));
      }
      const Vec3& x = mesh_.vertices[v];
      lo = any ? cwiseMin(lo, x) : x;
      hi = any ? cwiseMax(hi, x) : x;
      any = true;
    }
  }
  const double maxAbs = max3(std::max(std::abs(lo.x), std::abs(hi.x)), std::max(std::abs(lo.y), std::abs(hi.y)),
                             std::max(std::abs(lo.z), std::abs(hi.z)));
  tol_ = std::max(1e-12 * std::max(norm(hi - lo), maxAbs), std::numeric_limits<double>::min());

  // Triangle geometry; degenerate ones get a zero normal and are skipped.
  tris_.resize(nt);
  std::size_t nValid = 0;
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& tri = mesh_.triangles[t];
    Tri& T = tris_[t];
    T.a = mesh_.vertices[tri[0]];
    T.b = mesh_.vertices[tri[1]];
    T.c = mesh_.vertices[tri[2]];
    const Vec3 cr = cross(T.b - T.a, T.c - T.a);
    const double len = norm(cr);
    const double scale2 = max3(norm2(T.b - T.a), norm2(T.c - T.a), norm2(T.c - T.b));
    if (len > 1e-14 * scale2 && len > 0) {
      T.n = cr / len;
      ++nValid;
    } else {
      T.n = Vec3{};
    }
  }

  // Topology: weld vertices with identical coordinates (an STL file is a
  // triangle soup), then vertex -> triangles.
  std::vector<std::uint32_t> order(nv), weld(nv);
  for (std::size_t i = 0; i < nv; ++i) order[i] = static_cast<std::uint32_t>(i);
  const auto& V = mesh_.vertices;
  std::sort(order.begin(), order.end(), [&V](std::uint32_t i, std::uint32_t j) {
    const Vec3 &p = V[i], &q = V[j];
    if (p.x != q.x) return p.x < q.x;
    if (p.y != q.y) return p.y < q.y;
    if (p.z != q.z) return p.z < q.z;
    return i < j;
  });
  for (std::size_t k = 0; k < nv; ++k) {
    const std::uint32_t i = order[k];
    weld[i] = (k > 0 && V[order[k - 1]] == V[i]) ? weld[order[k - 1]] : i;
  }
  canon_.resize(nt);
  vtStart_.assign(nv + 1, 0);
  for (std::size_t t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) canon_[t][k] = weld[mesh_.triangles[t][k]];
    if (tris_[t].n == Vec3{}) continue;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t w = canon_[t][k];
      ++vtStart_[w + 1];  // a valid triangle has three distinct positions
    }
  }
  for (std::size_t i = 0; i < nv; ++i) vtStart_[i + 1] += vtStart_[i];
  vtList_.resize(vtStart_[nv]);
  {
    std::vector<std::uint32_t> fill(vtStart_.begin(), vtStart_.end() - 1);
    for (std::size_t t = 0; t < nt; ++t) {
      if (tris_[t].n == Vec3{}) continue;
      for (int k = 0; k < 3; ++k) {
        vtList_[fill[canon_[t][k]]++] = static_cast<std::uint32_t>(t);
      }
    }
  }

  // Uniform grid over the bounding box, enlarged until under the cell cap.
  origin_ = lo;
  const Vec3 ext = hi - lo;
  const double cap = static_cast<double>(std::clamp<std::size_t>(8 * nValid, 4096, std::size_t{1} << 22));
  h_ = cellSize;
  for (;;) {
    double total = 1;
    for (int d = 0; d < 3; ++d) total *= std::floor(ext[d] / h_) + 1;
    if (total <= cap) break;
    h_ *= std::max(1.01, std::cbrt(total / cap));
  }
  invH_ = 1.0 / h_;
  for (int d = 0; d < 3; ++d) n_[d] = static_cast<int>(std::floor(ext[d] / h_)) + 1;
  const std::size_t ncells = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];

  // (cell, triangle) pairs: the cells of the triangle's box that its plane
  // crosses (plane-box separating-axis test, inflated by the tolerance), then a
  // stable counting sort, so each cell lists its triangles in index order.
  auto cellRange = [this](double x, int d) {
    const double f = std::floor((x - origin_[d]) * invH_);
    return static_cast<int>(std::clamp(f, 0.0, static_cast<double>(n_[d] - 1)));
  };
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  pairs.reserve(2 * nValid);
  for (std::size_t t = 0; t < nt; ++t) {
    const Tri& T = tris_[t];
    if (T.n == Vec3{}) continue;
    int i0[3], i1[3];
    for (int d = 0; d < 3; ++d) {
      i0[d] = cellRange(min3(T.a[d], T.b[d], T.c[d]) - tol_, d);
      i1[d] = cellRange(max3(T.a[d], T.b[d], T.c[d]) + tol_, d);
    }
    const bool single = i0[0] == i1[0] && i0[1] == i1[1] && i0[2] == i1[2];
    const double r = 0.5 * h_ * (std::abs(T.n.x) + std::abs(T.n.y) + std::abs(T.n.z)) + tol_;
    for (int z = i0[2]; z <= i1[2]; ++z) {
      for (int y = i0[1]; y <= i1[1]; ++y) {
        for (int x = i0[0]; x <= i1[0]; ++x) {
          if (!single) {
            const Vec3 centre = origin_ + Vec3{(x + 0.5) * h_, (y + 0.5) * h_, (z + 0.5) * h_};
            if (std::abs(dot(T.n, centre - T.a)) > r) continue;
          }
          pairs.emplace_back(static_cast<std::uint32_t>((static_cast<std::size_t>(z) * n_[1] + y) * n_[0] + x),
                             static_cast<std::uint32_t>(t));
        }
      }
    }
  }
  cellStart_.assign(ncells + 1, 0);
  for (const auto& pr : pairs) ++cellStart_[pr.first + 1];
  for (std::size_t i = 0; i < ncells; ++i) cellStart_[i + 1] += cellStart_[i];
  cellList_.resize(pairs.size());
  {
    std::vector<std::uint32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (const auto& pr : pairs) cellList_[fill[pr.first]++] = pr.second;
  }
}

bool MeshIndex::hitOn(std::uint32_t t, const Vec3& p, MeshHit& hit) const {
  const Tri& T = tris_[t];
  if (T.n == Vec3{}) return false;
  const TrianglePoint tp = closestPointOnTriangle(T.a, T.b, T.c, p);
  const double s = dot(p - T.a, T.n);  // signed height above the face's plane
  const Vec3 side = s >= 0 ? T.n : -T.n;
  hit.triangle = t;
  hit.feature = tp.feature;
  hit.index = tp.index;
  if (tp.feature == Feature::Face) {
    // Project on the plane: exact for the distance, and the normal is the
    // face normal itself rather than a difference of nearly equal vectors.
    hit.point = p - s * T.n;
    hit.distance = std::abs(s);
    hit.normal = side;
  } else {
    const Vec3 d = p - tp.point;
    const double dist = norm(d);
    hit.point = tp.point;
    hit.distance = dist;
    hit.normal = dist > tol_ ? d / dist : side;
  }
  return true;
}

bool MeshIndex::contains(std::uint32_t t, const Vec3& q) const {
  const Tri& T = tris_[t];
  for (int d = 0; d < 3; ++d) {
    if (q[d] < min3(T.a[d], T.b[d], T.c[d]) - tol_ || q[d] > max3(T.a[d], T.b[d], T.c[d]) + tol_) return false;
  }
  return norm2(closestPointOnTriangle(T.a, T.b, T.c, q).point - q) <= tol_ * tol_;
}

void MeshIndex::gather(const Vec3& c, double reach, std::vector<std::uint32_t>& ids) const {
  ids.clear();
  if (cellList_.empty() || !(reach >= 0) || !isFinite(c)) return;
  int i0[3], i1[3];
  for (int d = 0; d < 3; ++d) {
    const double f0 = std::floor((c[d] - reach - origin_[d]) * invH_);
    const double f1 = std::floor((c[d] + reach - origin_[d]) * invH_);
    if (f1 < 0 || f0 > n_[d] - 1) return;
    i0[d] = static_cast<int>(std::max(f0, 0.0));
    i1[d] = static_cast<int>(std::min(f1, static_cast<double>(n_[d] - 1)));
  }
  for (int z = i0[2]; z <= i1[2]; ++z) {
    for (int y = i0[1]; y <= i1[1]; ++y) {
      for (int x = i0[0]; x <= i1[0]; ++x) {
        const std::size_t cell = (static_cast<std::size_t>(z) * n_[1] + y) * n_[0] + x;
        ids.insert(ids.end(), cellList_.begin() + cellStart_[cell], cellList_.begin() + cellStart_[cell + 1]);
      }
    }
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
}

void MeshIndex::candidates(const Vec3& c, double reach, std::vector<std::uint32_t>& out) const {
  gather(c, reach, out);
  const double r2 = reach * reach;
  std::size_t k = 0;
  for (const std::uint32_t t : out) {
    const Tri& T = tris_[t];
    if (norm2(closestPointOnTriangle(T.a, T.b, T.c, c).point - c) <= r2) out[k++] = t;
  }
  out.resize(k);
}

void MeshIndex::query(const Vec3& c, double reach, std::vector<MeshHit>& out) const {
  thread_local std::vector<std::uint32_t> ids;
  gather(c, reach, ids);
  closestOnTriangles(ids.data(), ids.size(), c, reach, out);
}

// The deduplication (docs/mesh_walls.md). With q_t the closest point of the
// centre on triangle t, the mesh touches the sphere at the points that are
// local minima of the distance over the whole mesh:
//  1. a face point (q_t inside t) is always one;
//  2. an edge or vertex point q_t is not one when another triangle u contains
//     q_t but has its own closest point q_u elsewhere (then closer): u's face
//     or edge continues the surface past q_t towards the centre. This drops
//     the neighbours' edge contacts on a flat or concave fold and keeps a
//     convex ridge or corner, where every triangle at q_t has q_t as its
//     closest point;
//  3. two face points whose normals differ by less than coplanarAngle() are
//     one contact, the nearer (then the lower triangle): on a nearly flat
//     concave fold both faces see the sphere inside a thin wedge, and their
//     two overlaps would double the force there. (On a nearly flat convex fold
//     rule 2 already leaves one ridge contact.) Nearer-wins keeps the distance
//     continuous, as min(dA, dB);
//  4. the survivors at the same point (within tolerance()) are one contact,
//     represented by the most specific feature, then the lowest triangle.
void MeshIndex::closestOnTriangles(const std::uint32_t* tris, std::size_t n, const Vec3& c, double reach,
                                   std::vector<MeshHit>& out) const {
  out.clear();
  if (!(reach >= 0) || !isFinite(c)) return;
  thread_local std::vector<MeshHit> raw;
  thread_local std::vector<std::uint32_t> group;
  raw.clear();
  // Slightly beyond reach, so a triangle that shares the closest point but
  // rounds just past reach still takes part in rule 2.
  const double ext = reach + tol_;
  const std::size_t nt = tris_.size();
  for (std::size_t i = 0; i < n; ++i) {
    MeshHit h;
    if (tris[i] < nt && hitOn(tris[i], c, h) && h.distance <= ext) raw.push_back(h);
  }
  const auto byTriangle = [](const MeshHit& x, const MeshHit& y) { return x.triangle < y.triangle; };
  if (!std::is_sorted(raw.begin(), raw.end(), byTriangle)) std::sort(raw.begin(), raw.end(), byTriangle);
  raw.erase(std::unique(raw.begin(), raw.end(),
                        [](const MeshHit& x, const MeshHit& y) { return x.triangle == y.triangle; }),
            raw.end());
  const std::size_t k = raw.size();
  if (k == 1 && raw[0].distance <= reach) out.push_back(raw[0]);
  if (k <= 1) return;

  constexpr std::uint32_t kDropped = kNoMeshHistory;
  const double tol2 = tol_ * tol_;
  group.assign(k, 0);
  for (std::size_t i = 0; i < k; ++i) {
    group[i] = static_cast<std::uint32_t>(i);
    if (raw[i].feature == Feature::Face) {  // rule 3
      for (std::size_t j = 0; j < k; ++j) {
        if (j == i || raw[j].feature != Feature::Face || dot(raw[i].normal, raw[j].normal) <= coplanarCos_) continue;
        if (raw[j].distance < raw[i].distance || (raw[j].distance == raw[i].distance && j < i)) {
          group[i] = kDropped;
          break;
        }
      }
      continue;
    }
    for (std::size_t j = 0; j < k; ++j) {  // rule 2
      if (j == i || raw[j].distance > raw[i].distance + tol_) continue;
      if (norm2(raw[j].point - raw[i].point) <= tol2) continue;  // same point: merged below
      if (contains(raw[j].triangle, raw[i].point)) {
        group[i] = kDropped;
        break;
      }
    }
  }
  for (std::size_t i = 1; i < k; ++i) {  // rule 4: attach to the first earlier leader at the same point
    if (group[i] == kDropped) continue;
    for (std::size_t j = 0; j < i; ++j) {
      if (group[j] == j && norm2(raw[j].point - raw[i].point) <= tol2) {
        group[i] = static_cast<std::uint32_t>(j);
        break;
      }
    }
  }
  for (std::size_t i = 0; i < k; ++i) {
    if (group[i] != i) continue;
    std::size_t best = i;
    for (std::size_t m = i + 1; m < k; ++m) {
      if (group[m] == i && rank(raw[m].feature) < rank(raw[best].feature)) best = m;
    }
    if (raw[best].distance <= reach) out.push_back(raw[best]);
  }
  if (!std::is_sorted(out.begin(), out.end(), byTriangle)) std::sort(out.begin(), out.end(), byTriangle);
}

std::vector<std::uint32_t> MeshIndex::neighbours(std::uint32_t tri) const {
  std::vector<std::uint32_t> out;
  if (tri >= canon_.size()) return out;
  for (int k = 0; k < 3; ++k) {
    const std::uint32_t w = canon_[tri][k];
    for (std::uint32_t i = vtStart_[w]; i < vtStart_[w + 1]; ++i) {
      if (vtList_[i] != tri) out.push_back(vtList_[i]);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

bool MeshIndex::adjacent(std::uint32_t a, std::uint32_t b) const {
  if (a == b || a >= canon_.size() || b >= canon_.size()) return false;
  const auto &p = canon_[a], &q = canon_[b];
  for (int i = 0; i < 3; ++i) {
    if (p[i] == q[0] || p[i] == q[1] || p[i] == q[2]) return true;
  }
  return false;
}

void handOverMeshHistory(const MeshIndex& index, std::span<const MeshContactMemo> previous,
                         std::span<const MeshHit> hits, std::vector<std::uint32_t>& payloadOut, double maxShift) {
  payloadOut.assign(hits.size(), kNoMeshHistory);
  if (previous.empty() || hits.empty()) return;
  struct Pair {
    double d2;
    std::uint32_t hit, prev;
  };
  thread_local std::vector<std::uint8_t> used;
  thread_local std::vector<Pair> pairs;
  used.assign(previous.size(), 0);

  // 1. Same triangle: the same contact (a triangle has one closest point).
  for (std::size_t i = 0; i < hits.size(); ++i) {
    std::size_t best = previous.size();
    double bestD2 = 0;
    for (std::size_t j = 0; j < previous.size(); ++j) {
      if (used[j] || previous[j].triangle != hits[i].triangle) continue;
      const double d2 = norm2(previous[j].point - hits[i].point);
      if (best == previous.size() || d2 < bestD2) {
        best = j;
        bestD2 = d2;
      }
    }
    if (best < previous.size()) {
      used[best] = 1;
      payloadOut[i] = previous[best].payload;
    }
  }

  // 2. The rest: nearest unclaimed previous contact on a neighbouring triangle,
  // globally nearest pair first.
  pairs.clear();
  const double max2 = maxShift * maxShift;
  for (std::size_t i = 0; i < hits.size(); ++i) {
    if (payloadOut[i] != kNoMeshHistory) continue;
    for (std::size_t j = 0; j < previous.size(); ++j) {
      if (used[j] || !index.adjacent(hits[i].triangle, previous[j].triangle)) continue;
      const double d2 = norm2(previous[j].point - hits[i].point);
      if (d2 <= max2) pairs.push_back({d2, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
    if (x.d2 != y.d2) return x.d2 < y.d2;
    if (x.hit != y.hit) return x.hit < y.hit;
    return x.prev < y.prev;
  });
  for (const Pair& p : pairs) {
    if (payloadOut[p.hit] != kNoMeshHistory || used[p.prev]) continue;
    used[p.prev] = 1;
    payloadOut[p.hit] = previous[p.prev].payload;
  }
}

}  // namespace grist

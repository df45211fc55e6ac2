// Adaptive octree integration of a union of spheres with a rigorous volume
// error bound (method 4 in mass_properties.hpp).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "grist/shape/mass_properties.hpp"

namespace grist::detail {

namespace {

/// Fraction of the unit cube where m1 x1 + m2 x2 + m3 x3 <= alpha, for
/// 0 <= m1 <= m2 <= m3, m1 + m2 + m3 = 1 and 0 < alpha <= 1/2 (Scardovelli &
/// Zaleski 2000). The differences of cubes are expanded so that no term
/// divides by a small m1 except through a ratio (alpha - m2) / m1 <= 1.
double lowerHalfFraction(double a, double m1, double m2, double m3) {
  if (a <= m1) return (a / m1) * a * a / (6 * m2 * m3);
  const double base = 3 * a * a - 3 * a * m1 + m1 * m1;  // (a^3 - (a - m1)^3) / m1
  if (a <= m2) return base / (6 * m2 * m3);
  if (a <= m1 + m2 && a <= m3) {
    const double b = a - m2;  // in (0, m1]
    return (base - b * b * (b / m1)) / (6 * m2 * m3);
  }
  if (a > m3) {  // then a < m1 + m2, as a <= 1/2
    const double b = a - m2, g = a - m3;
    return (base - b * b * (b / m1) - g * g * (g / m1)) / (6 * m2 * m3);
  }
  return (2 * a - m1 - m2) / (2 * m3);  // m1 + m2 <= a <= m3: constant cross-section
}

struct Cell {
  Vec3 lo;
  double h;
  double lower, upper;   // bounds on |cell ∩ union|
  std::uint32_t first;   // the spheres cut by this cell: pool[first, first + count)
  std::uint32_t count;
  int depth;
  double error() const { return 0.5 * (upper - lower); }
  double estimate() const { return 0.5 * (upper + lower); }
};

struct Moments {
  double v = 0;
  Vec3 f;
  double s[6] = {};
  /// Add `weight` times the moments of the cube [lo, lo + h]^3 about ref.
  void addCube(const Vec3& lo, double h, double weight, const Vec3& ref) {
    const double V = h * h * h * weight, q = h * h / 12;
    const Vec3 c = lo - ref + Vec3{0.5 * h, 0.5 * h, 0.5 * h};
    v += V;
    f += c * V;
    s[0] += V * (c.x * c.x + q);
    s[1] += V * (c.y * c.y + q);
    s[2] += V * (c.z * c.z + q);
    s[3] += V * c.x * c.y;
    s[4] += V * c.x * c.z;
    s[5] += V * c.y * c.z;
  }
};

constexpr int kMaxDepth = 22;
constexpr long long kMaxCells = 30'000'000;  // examined cells

}  // namespace

double cubeHalfspaceFraction(const Vec3& n, double d, const Vec3& lo, double h) {
  double m[3], M = 0, nlo = 0;
  for (int k = 0; k < 3; ++k) {
    m[k] = std::abs(n[k]);
    M += m[k];
    nlo += n[k] >= 0 ? n[k] * lo[k] : n[k] * (lo[k] + h);  // min of n.x over the cube
  }
  double a = (d - nlo) / (h * M);
  if (!(a > 0)) return 0;
  if (a >= 1) return 1;
  std::sort(m, m + 3);
  for (double& x : m) x /= M;
  if (a <= 0.5) return lowerHalfFraction(a, m[0], m[1], m[2]);
  return 1 - lowerHalfFraction(1 - a, m[0], m[1], m[2]);
}

MassProperties octreeUnion(const std::vector<SphereElement>& s, double relativeTolerance) {
  Vec3 bmin = s[0].centre, bmax = s[0].centre;
  for (const auto& e : s) {
    bmin = cwiseMin(bmin, e.centre - Vec3{e.radius, e.radius, e.radius});
    bmax = cwiseMax(bmax, e.centre + Vec3{e.radius, e.radius, e.radius});
  }
  const Vec3 ref = 0.5 * (bmin + bmax);
  const double side = std::max({bmax.x - bmin.x, bmax.y - bmin.y, bmax.z - bmin.z}) * (1 + 1e-9);

  std::vector<std::uint32_t> pool;
  for (std::uint32_t k = 0; k < s.size(); ++k) pool.push_back(k);
  Moments inner;
  long long examined = 0;

  // Classify the cube [lo, lo + h]^3 against the spheres cut by its parent:
  // inside one of them (counted whole, returns false), outside all (dropped,
  // returns false), or cut (returns true and fills `out` with its bounds; its
  // cut spheres are appended to the pool).
  const auto classify = [&](const Vec3& lo, double h, std::uint32_t pfirst, std::uint32_t pcount, int depth,
                            Cell& out, Moments& inside) {
    ++examined;
    const Vec3 hi = lo + Vec3{h, h, h};
    const auto first = static_cast<std::uint32_t>(pool.size());
    for (std::uint32_t i = 0; i < pcount; ++i) {
      const std::uint32_t k = pool[pfirst + i];
      const Vec3& c = s[k].centre;
      const double r2 = s[k].radius * s[k].radius;
      double dmin2 = 0, dmax2 = 0;
      for (int a = 0; a < 3; ++a) {
        const double below = lo[a] - c[a], above = c[a] - hi[a];
        const double gap = std::max({below, above, 0.0});
        const double far = std::max(std::abs(c[a] - lo[a]), std::abs(c[a] - hi[a]));
        dmin2 += gap * gap;
        dmax2 += far * far;
      }
      if (dmin2 >= r2) continue;
      if (dmax2 <= r2) {
        pool.resize(first);
        inside.addCube(lo, h, 1.0, ref);
        return false;
      }
      pool.push_back(k);
    }
    const auto count = static_cast<std::uint32_t>(pool.size() - first);
    if (count == 0) return false;
    const double V = h * h * h;
    const Vec3 m = lo + Vec3{0.5 * h, 0.5 * h, 0.5 * h};
    double lower = 0, upper = 0;
    for (std::uint32_t i = 0; i < count; ++i) {
      const SphereElement& e = s[pool[first + i]];
      const double D = norm(m - e.centre);
      if (!(D > 0)) {
        upper = V;
        continue;
      }
      const Vec3 n = (m - e.centre) / D;
      const double nc = dot(n, e.centre);
      // The ball lies in n.(x - c) <= r and, inside the cell, contains
      // n.(x - c) <= r - eps (header, method 4). With x = m + u over the cube,
      // u.n >= -w and |u_t|^2 = |u|^2 - (u.n)^2 is largest at a corner, where
      // |u|^2 = 3 h^2 / 4 and |u.n| >= (h/2) |n1 - n2 - n3| (n1 >= n2 >= n3).
      upper += V * cubeHalfspaceFraction(n, nc + e.radius, lo, h);
      double a[3] = {std::abs(n.x), std::abs(n.y), std::abs(n.z)};
      std::sort(a, a + 3);
      const double w = 0.5 * h * (a[0] + a[1] + a[2]);
      if (D > w) {
        const double minCorner = 0.5 * h * std::abs(a[2] - a[1] - a[0]);
        const double ut2 = 0.75 * h * h - minCorner * minCorner;
        const double eps = ut2 / (2 * (D - w));
        lower = std::max(lower, V * cubeHalfspaceFraction(n, nc + e.radius - eps, lo, h));
      }
    }
    upper = std::min(upper, V);
    lower = std::min(lower, upper);
    out = Cell{lo, h, lower, upper, first, count, depth};
    return true;
  };

  // Phase 1: split the cut cell with the largest error first (a max-heap of
  // (error, cell index)) until the error is within 16x the target. This
  // finds the refinement a threshold rule "split every cell whose error
  // exceeds tau" gives, at a coarse tau.
  std::vector<Cell> cells;
  std::vector<std::pair<double, std::uint32_t>> heap;
  double error = 0, estimate = 0;
  const auto queue = [&](const Cell& c) {
    error += c.error();
    estimate += c.estimate();
    heap.emplace_back(c.depth >= kMaxDepth ? -1.0 : c.error(), static_cast<std::uint32_t>(cells.size()));
    std::push_heap(heap.begin(), heap.end());
    cells.push_back(c);
  };
  Cell cell{};
  if (classify(ref - Vec3{0.5 * side, 0.5 * side, 0.5 * side}, side, 0, static_cast<std::uint32_t>(s.size()), 0,
               cell, inner))
    queue(cell);
  // Cells at the depth limit sort last (key -1) and are never split.
  while (!heap.empty() && heap.front().first >= 0 && examined < kMaxCells &&
         error > 16 * relativeTolerance * (inner.v + estimate)) {
    std::pop_heap(heap.begin(), heap.end());
    const Cell c = cells[heap.back().second];
    heap.pop_back();
    error -= c.error();
    estimate -= c.estimate();
    const double h = 0.5 * c.h;
    for (int k = 0; k < 8; ++k)
      if (classify(c.lo + Vec3{(k & 1) * h, ((k >> 1) & 1) * h, ((k >> 2) & 1) * h}, h, c.first, c.count,
                   c.depth + 1, cell, inner))
        queue(cell);
  }
  std::vector<Cell> leaves;
  for (const auto& entry : heap) leaves.push_back(cells[entry.second]);

  // Phase 2: the threshold tau that meets the target, predicted from the
  // phase-1 cells (a cell cut by one surface has error ~h^4 and 4x more
  // cut children per level; one cut by several, error ~h^3 and 2x more: the
  // error of a cell's descendants falls 4x per level either way), then each
  // phase-1 cell split depth first down to tau, without storing the cells.
  const auto levels = [](const Cell& c, double t) {
    const double e = c.error();
    if (e <= t || c.depth >= kMaxDepth) return 0;
    return static_cast<int>(std::ceil(std::log(e / t) / std::log(c.count == 1 ? 16.0 : 8.0)));
  };
  const auto predicted = [&](double t) {
    double sum = 0;
    for (const Cell& c : leaves) sum += c.error() * std::pow(0.25, levels(c, t));
    return sum;
  };
  Moments fine;
  std::vector<Cell> stack;
  double tau = 0;
  for (const Cell& c : leaves) tau = std::max(tau, c.error());
  if (error > relativeTolerance * (inner.v + estimate)) {
    const double goal = 0.95 * relativeTolerance * (inner.v + estimate);
    double lo = tau * 1e-12, hi = tau;  // predicted(lo) <= goal < predicted(hi), in log space
    for (int it = 0; it < 50 && hi > lo * 1.01; ++it) {
      const double mid = std::sqrt(lo * hi);
      (predicted(mid) <= goal ? lo : hi) = mid;
    }
    tau = lo;
  }
  for (int attempt = 0; attempt < 4; ++attempt) {
    fine = Moments{};
    error = 0;
    for (const Cell& leaf : leaves) {
      const auto mark = pool.size();
      stack.push_back(leaf);
      while (!stack.empty()) {
        const Cell c = stack.back();
        stack.pop_back();
        if (c.error() <= tau || c.depth >= kMaxDepth || examined >= kMaxCells) {
          fine.addCube(c.lo, c.h, c.estimate() / (c.h * c.h * c.h), ref);
          error += c.error();
          continue;
        }
        const double h = 0.5 * c.h;
        for (int k = 0; k < 8; ++k)
          if (classify(c.lo + Vec3{(k & 1) * h, ((k >> 1) & 1) * h, ((k >> 2) & 1) * h}, h, c.first, c.count,
                       c.depth + 1, cell, fine))
            stack.push_back(cell);
      }
      pool.resize(mark);
    }
    const double target = relativeTolerance * (inner.v + fine.v);
    if (error <= target || examined >= kMaxCells) break;
    tau *= 0.5 * (target / error) * (target / error);  // total error ~ sqrt(tau)
  }

  // Cut cells counted at their estimate; the error bound is their sum.
  Moments all = inner;
  all.v += fine.v;
  all.f += fine.f;
  for (int k = 0; k < 6; ++k) all.s[k] += fine.s[k];
  const double bound = error;
  MassProperties p = fromMoments(all.v, all.f, all.s, ref);
  p.volumeError = bound + 1e-12 * all.v;
  p.method = "octree";
  p.cells = examined;
  return p;
}

}  // namespace grist::detail

#include "grist/calibrate/designs.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "grist/core/random.hpp"

namespace grist::calibrate {

std::vector<UnitPoint> gridDesign(const std::vector<int>& levels) {
  std::size_t n = 1;
  for (int l : levels) {
    if (l < 2) throw std::invalid_argument("gridDesign: fewer than 2 levels");
    n *= static_cast<std::size_t>(l);
  }
  std::vector<UnitPoint> points;
  points.reserve(n);
  const std::size_t d = levels.size();
  std::vector<int> index(d, 0);
  for (std::size_t p = 0; p < n; ++p) {
    UnitPoint u(d);
    for (std::size_t i = 0; i < d; ++i) u[i] = static_cast<double>(index[i]) / (levels[i] - 1);
    points.push_back(u);
    for (std::size_t i = d; i-- > 0;) {  // odometer: the last parameter fastest
      if (++index[i] < levels[i]) break;
      index[i] = 0;
    }
  }
  return points;
}

std::vector<UnitPoint> latinHypercubeDesign(int n, int d, std::uint64_t seed) {
  RandomStream rng(seed);
  std::vector<UnitPoint> points(static_cast<std::size_t>(n), UnitPoint(static_cast<std::size_t>(d)));
  std::vector<int> perm(static_cast<std::size_t>(n));
  for (int i = 0; i < d; ++i) {
    std::iota(perm.begin(), perm.end(), 0);
    // Fisher-Yates with our own integer mapping (std::shuffle is
    // implementation-defined, random.hpp).
    for (int k = n - 1; k > 0; --k) {
      const int j = std::min(k, static_cast<int>(rng.uniform() * (k + 1)));
      std::swap(perm[static_cast<std::size_t>(k)], perm[static_cast<std::size_t>(j)]);
    }
    for (int p = 0; p < n; ++p)
      points[static_cast<std::size_t>(p)][static_cast<std::size_t>(i)] =
          (perm[static_cast<std::size_t>(p)] + rng.uniform()) / n;
  }
  return points;
}

namespace {

/// Joe and Kuo, new-joe-kuo-6.21201, dimensions 2..20: degree s, the
/// coefficients a of the primitive polynomial, the initial m_1..m_s.
struct Direction {
  int s;
  unsigned a;
  std::array<unsigned, 7> m;
};
constexpr std::array<Direction, kSobolMaxDimensions - 1> kJoeKuo{{
    {1, 0, {1}},
    {2, 1, {1, 3}},
    {3, 1, {1, 3, 1}},
    {3, 2, {1, 1, 1}},
    {4, 1, {1, 1, 3, 3}},
    {4, 4, {1, 3, 5, 13}},
    {5, 2, {1, 1, 5, 5, 17}},
    {5, 4, {1, 1, 5, 5, 5}},
    {5, 7, {1, 1, 7, 11, 19}},
    {5, 11, {1, 1, 5, 1, 1}},
    {5, 13, {1, 1, 1, 3, 11}},
    {5, 14, {1, 3, 5, 5, 31}},
    {6, 1, {1, 3, 3, 9, 7, 49}},
    {6, 13, {1, 1, 1, 15, 21, 21}},
    {6, 16, {1, 3, 1, 13, 27, 49}},
    {6, 19, {1, 1, 1, 15, 7, 5}},
    {6, 22, {1, 3, 1, 15, 13, 25}},
    {6, 25, {1, 1, 5, 5, 19, 61}},
    {7, 1, {1, 3, 7, 11, 23, 15, 103}},
}};

constexpr int kBits = 32;

/// Direction numbers v_1..v_32 (scaled by 2^32) of one dimension (Joe and
/// Kuo's recurrence; dimension 0 is the van der Corput sequence).
std::array<std::uint64_t, kBits> directions(int dim) {
  std::array<std::uint64_t, kBits> v{};
  if (dim == 0) {
    for (int k = 0; k < kBits; ++k) v[static_cast<std::size_t>(k)] = 1ull << (kBits - 1 - k);
    return v;
  }
  const Direction& dn = kJoeKuo[static_cast<std::size_t>(dim - 1)];
  const int s = dn.s;
  for (int k = 0; k < std::min(s, kBits); ++k)
    v[static_cast<std::size_t>(k)] = static_cast<std::uint64_t>(dn.m[static_cast<std::size_t>(k)]) << (kBits - 1 - k);
  for (int k = s; k < kBits; ++k) {
    std::uint64_t x = v[static_cast<std::size_t>(k - s)] ^ (v[static_cast<std::size_t>(k - s)] >> s);
    for (int j = 1; j < s; ++j)
      if ((dn.a >> (s - 1 - j)) & 1u) x ^= v[static_cast<std::size_t>(k - j)];
    v[static_cast<std::size_t>(k)] = x;
  }
  return v;
}

}  // namespace

std::vector<UnitPoint> sobolDesign(int n, int d) {
  if (d < 1 || d > kSobolMaxDimensions) throw std::invalid_argument("sobolDesign: dimension out of range");
  std::vector<std::array<std::uint64_t, kBits>> v;
  for (int i = 0; i < d; ++i) v.push_back(directions(i));
  std::vector<std::uint64_t> x(static_cast<std::size_t>(d), 0);
  std::vector<UnitPoint> points;
  for (int p = 0; p < n; ++p) {
    UnitPoint u(static_cast<std::size_t>(d));
    for (int i = 0; i < d; ++i) u[static_cast<std::size_t>(i)] = static_cast<double>(x[static_cast<std::size_t>(i)]) * 0x1.0p-32;
    points.push_back(u);
    // Gray code: the next point flips the direction of the lowest zero bit of p.
    int c = 0;
    for (unsigned q = static_cast<unsigned>(p); q & 1u; q >>= 1) ++c;
    for (int i = 0; i < d; ++i) x[static_cast<std::size_t>(i)] ^= v[static_cast<std::size_t>(i)][static_cast<std::size_t>(c)];
  }
  return points;
}

std::vector<UnitPoint> boxBehnkenDesign(int k, int centrePoints) {
  if (k < 3 || k > 7) throw std::invalid_argument("boxBehnkenDesign: k outside 3..7");
  std::vector<UnitPoint> points;
  for (int i = 0; i < k; ++i)
    for (int j = i + 1; j < k; ++j)
      for (int si : {-1, 1})
        for (int sj : {-1, 1}) {
          UnitPoint u(static_cast<std::size_t>(k), 0.5);
          u[static_cast<std::size_t>(i)] = (si + 1) / 2.0;
          u[static_cast<std::size_t>(j)] = (sj + 1) / 2.0;
          points.push_back(u);
        }
  for (int c = 0; c < centrePoints; ++c) points.emplace_back(static_cast<std::size_t>(k), 0.5);
  return points;
}

double rotatableAlpha(int k) { return std::pow(std::ldexp(1.0, k), 0.25); }

std::vector<UnitPoint> centralCompositeDesign(int k, double alpha, int centrePoints) {
  if (k < 1 || !(alpha > 0)) throw std::invalid_argument("centralCompositeDesign: bad k or alpha");
  const double scale = std::max(1.0, alpha);
  const auto unit = [&](double coded) { return 0.5 + 0.5 * coded / scale; };
  std::vector<UnitPoint> points;
  for (int f = 0; f < (1 << k); ++f) {
    UnitPoint u(static_cast<std::size_t>(k));
    for (int i = 0; i < k; ++i) u[static_cast<std::size_t>(i)] = unit(((f >> (k - 1 - i)) & 1) ? 1.0 : -1.0);
    points.push_back(u);
  }
  for (int i = 0; i < k; ++i)
    for (double s : {-alpha, alpha}) {
      UnitPoint u(static_cast<std::size_t>(k), 0.5);
      u[static_cast<std::size_t>(i)] = unit(s);
      points.push_back(u);
    }
  for (int c = 0; c < centrePoints; ++c) points.emplace_back(static_cast<std::size_t>(k), 0.5);
  return points;
}

}  // namespace grist::calibrate

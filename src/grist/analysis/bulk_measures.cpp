#include "grist/analysis/bulk_measures.hpp"

#include <algorithm>
#include <cmath>

#include "grist/core/constants.hpp"

namespace grist {

namespace {
// Antiderivative of sqrt(rho^2 - x^2).
double chordPrimitive(double rho, double x) {
  x = std::clamp(x, -rho, rho);
  return 0.5 * (x * std::sqrt(std::max(0.0, rho * rho - x * x)) + rho * rho * std::asin(x / rho));
}

double adaptiveSimpson(const auto& f, double a, double b, double fa, double fm, double fb, double whole,
                       double tol, int depth) {
  const double m = 0.5 * (a + b);
  const double lm = 0.5 * (a + m), rm = 0.5 * (m + b);
  const double flm = f(lm), frm = f(rm);
  const double left = (m - a) / 6 * (fa + 4 * flm + fm), right = (b - m) / 6 * (fm + 4 * frm + fb);
  if (depth <= 0 || std::abs(left + right - whole) <= 15 * tol) return left + right + (left + right - whole) / 15;
  return adaptiveSimpson(f, a, m, fa, flm, fm, left, tol / 2, depth - 1) +
         adaptiveSimpson(f, m, b, fm, frm, fb, right, tol / 2, depth - 1);
}
}  // namespace

double discRectangleArea(double rho, double x1, double x2, double y1, double y2) {
  if (rho <= 0) return 0;
  x1 = std::max(x1, -rho);
  x2 = std::min(x2, rho);
  if (x1 >= x2 || y1 >= y2) return 0;
  // Between breakpoints the upper edge is y2 or +s(x), the lower y1 or -s(x),
  // with s(x) = sqrt(rho^2 - x^2); integrate each piece in closed form.
  std::vector<double> xs = {x1, x2};
  for (double y : {y1, y2})
    if (std::abs(y) < rho) {
      const double b = std::sqrt(rho * rho - y * y);
      for (double x : {-b, b})
        if (x > x1 && x < x2) xs.push_back(x);
    }
  std::sort(xs.begin(), xs.end());
  double area = 0;
  for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
    const double a = xs[k], b = xs[k + 1];
    if (b <= a) continue;
    const double m = 0.5 * (a + b);
    const double s = std::sqrt(std::max(0.0, rho * rho - m * m));
    const bool upperIsCircle = s < y2, lowerIsCircle = -s > y1;
    const double up = upperIsCircle ? s : y2, lo = lowerIsCircle ? -s : y1;
    if (up <= lo) continue;
    const double circle = chordPrimitive(rho, b) - chordPrimitive(rho, a);
    area += (upperIsCircle ? circle : y2 * (b - a)) - (lowerIsCircle ? -circle : y1 * (b - a));
  }
  return area;
}

double sphereBoxVolume(const Vec3& c, double r, const Vec3& lo, const Vec3& hi) {
  bool inside = true;
  for (int a = 0; a < 3; ++a) {
    if (c[a] + r <= lo[a] || c[a] - r >= hi[a]) return 0;
    if (c[a] - r < lo[a] || c[a] + r > hi[a]) inside = false;
  }
  if (inside) return sphereVolume(r);
  const double z1 = std::max(lo.z, c.z - r), z2 = std::min(hi.z, c.z + r);
  auto area = [&](double z) {
    const double rho = std::sqrt(std::max(0.0, r * r - (z - c.z) * (z - c.z)));
    return discRectangleArea(rho, lo.x - c.x, hi.x - c.x, lo.y - c.y, hi.y - c.y);
  };
  const double fa = area(z1), fb = area(z2), fm = area(0.5 * (z1 + z2));
  const double whole = (z2 - z1) / 6 * (fa + 4 * fm + fb);
  return adaptiveSimpson(area, z1, z2, fa, fm, fb, whole, 1e-10 * r * r * r, 30);
}

double weightedVolumeIn(const ParticleStore& p, const Region& region, const std::vector<double>* weight) {
  double solid = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    double v = 0;
    if (region.kind == Region::Kind::Box) v = sphereBoxVolume(p.position[i], p.radius[i], region.min, region.max);
    else if (region.contains(p.position[i])) v = sphereVolume(p.radius[i]);
    solid += weight ? (*weight)[i] * v : v;
  }
  return solid;
}

BedHeight bedHeight(const ParticleStore& p, const Vec3& gravity, double slice,
                    const std::vector<double>* overlapCorrection) {
  BedHeight out;
  if (p.size() == 0 || !(slice > 0)) return out;
  const Vec3 up = norm(gravity) > 0 ? normalized(-gravity) : Vec3{0, 0, 1};
  double bottom = 1e300, top = -1e300;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double h = dot(p.position[i], up);
    bottom = std::min(bottom, h - p.radius[i]);
    top = std::max(top, h + p.radius[i]);
    out.solidVolume += sphereVolume(p.radius[i]) * (overlapCorrection ? (*overlapCorrection)[i] : 1.0);
  }
  const std::size_t ns = static_cast<std::size_t>(std::ceil((top - bottom) / slice)) + 1;
  std::vector<double> vol(ns, 0.0);
  // Volume of a sphere between heights a and b: pi [r^2 z - (z - h)^3 / 3] from a to b.
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double h = dot(p.position[i], up), r = p.radius[i];
    const auto k0 = static_cast<std::size_t>(std::floor((h - r - bottom) / slice));
    const auto k1 = std::min(ns - 1, static_cast<std::size_t>(std::floor((h + r - bottom) / slice)));
    for (std::size_t k = k0; k <= k1; ++k) {
      const double a = std::max(bottom + k * slice, h - r), b = std::min(bottom + (k + 1) * slice, h + r);
      if (b <= a) continue;
      auto F = [&](double z) { return r * r * z - (z - h) * (z - h) * (z - h) / 3.0; };
      vol[k] += kPi * (F(b) - F(a)) * (overlapCorrection ? (*overlapCorrection)[i] : 1.0);
    }
  }
  std::vector<double> lower(vol.begin(), vol.begin() + std::max<std::size_t>(1, ns * 6 / 10));
  std::nth_element(lower.begin(), lower.begin() + lower.size() / 2, lower.end());
  const double half = 0.5 * lower[lower.size() / 2];
  std::size_t k = ns - 1;
  while (k > 0 && vol[k] < half) --k;
  // Slice k is the last at or above half; interpolate between slice centres k and k+1.
  double level = (static_cast<double>(k) + 0.5) * slice;
  if (k + 1 < ns && vol[k] > vol[k + 1]) level += slice * (vol[k] - half) / (vol[k] - vol[k + 1]);
  out.bottom = bottom;
  out.height = level;
  return out;
}

}  // namespace grist

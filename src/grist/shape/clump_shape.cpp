// Clump templates: principal frame, scaling, and the axisymmetric and
// triaxial builders (methods in clump_shape.hpp; the STL packing is in
// stl_packing.cpp).
#include "grist/shape/clump_shape.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "grist/core/constants.hpp"
#include "grist/core/error.hpp"

namespace grist {

namespace {

[[noreturn]] void fail(const std::string& key, const std::string& expected, double found) {
  throw Error(SourceLocation{"", 0, key}, expected, fmt::format("{}", found));
}

void requireOddCount(int count) {
  if (count < 3 || count % 2 == 0)
    fail("spheres", "an odd number of spheres >= 3 (a central sphere and two tips)", count);
}

/// Properties of a clump built symmetric about the three coordinate planes:
/// the centroid is the origin and the inertia diagonal by symmetry, so the
/// tiny asymmetry of the octree's rounding is removed.
void finishSymmetric(ClumpShape& c) {
  MassProperties p = unionMassProperties(c.spheres);
  p.centroid = Vec3{};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      if (a != b) p.inertia[a][b] = 0;
  p.principalMoments = {p.inertia[0][0], p.inertia[1][1], p.inertia[2][2]};
  p.principalAxes = Quat{};
  c.properties = p;
  c.extent = sphereExtent(c.spheres);
  c.area = unionSurfaceArea(c.spheres);
}

/// Largest R with a sphere of radius R centred at (a - R, 0) inside the
/// superellipsoid of revolution (e >= 2, a > b).
double tipRadius(double a, double b, double e) {
  if (e == 2.0) return b * b / a;  // radius of curvature at the tip
  double lo = 0, hi = a;           // r(lo) < a - lo, r(hi) = a - hi
  for (int it = 0; it < 200 && hi - lo > 1e-15 * a; ++it) {
    const double mid = 0.5 * (lo + hi);
    (superellipsoidInscribedRadius(a, b, e, mid) >= (a - mid) * (1 - 1e-12) ? hi : lo) = mid;
  }
  return a - hi;
}

}  // namespace

Vec3 sphereExtent(const std::vector<SphereElement>& spheres) {
  if (spheres.empty()) return {};
  Vec3 lo = spheres[0].centre, hi = lo;
  for (const auto& s : spheres) {
    const Vec3 r{s.radius, s.radius, s.radius};
    lo = cwiseMin(lo, s.centre - r);
    hi = cwiseMax(hi, s.centre + r);
  }
  return hi - lo;
}

double superellipsoidInscribedRadius(double a, double b, double e, double x) {
  x = std::abs(x);
  if (x >= a) return 0;
  if (e == 2.0) {
    if (a <= b) return a - x;
    if (x <= a - b * b / a) return b * std::sqrt(std::max(0.0, 1 - x * x / (a * a - b * b)));
    return a - x;
  }
  // Squared distance from (x, 0) to the meridian (a cos^(2/e) t, b sin^(2/e) t):
  // sampled, then every local minimum of the samples refined by golden-section
  // search (near the tip's transition a shallow off-axis minimum competes with
  // the tip itself).
  const double p = 2.0 / e;
  const auto g = [&](double t) {
    const double cx = a * std::pow(std::cos(t), p) - x, cr = b * std::pow(std::sin(t), p);
    return cx * cx + cr * cr;
  };
  constexpr int kSamples = 512;
  const double dt = 0.5 * kPi / kSamples;
  double v[kSamples + 1];
  for (int i = 0; i <= kSamples; ++i) v[i] = g(i * dt);
  double best = std::min(v[0], v[kSamples]);
  for (int i = 0; i <= kSamples; ++i) {
    if ((i > 0 && v[i] > v[i - 1]) || (i < kSamples && v[i] > v[i + 1])) continue;
    double lo = std::max(0, i - 1) * dt, hi = std::min(kSamples, i + 1) * dt;
    const double phi = 0.6180339887498949;
    double t1 = hi - phi * (hi - lo), t2 = lo + phi * (hi - lo), g1 = g(t1), g2 = g(t2);
    for (int it = 0; it < 80; ++it) {
      if (g1 < g2) {
        hi = t2; t2 = t1; g2 = g1; t1 = hi - phi * (hi - lo); g1 = g(t1);
      } else {
        lo = t1; t1 = t2; g1 = g2; t2 = lo + phi * (hi - lo); g2 = g(t2);
      }
    }
    best = std::min({best, v[i], g1, g2});
  }
  return std::sqrt(best);
}

double superellipsoidVolume(double a, double b, double e) {
  // 2 pi a b^2 int_0^1 (1 - t^e)^(2/e) dt = 2 pi a b^2 B(1/e, 2/e + 1) / e
  const double beta = std::exp(std::lgamma(1 / e) + std::lgamma(2 / e + 1) - std::lgamma(3 / e + 1));
  return 2 * kPi * a * b * b * beta / e;
}

double superellipsoidArea(double a, double b, double e) {
  if (e == 2.0) return ellipsoidArea(a, b, b);
  // Frusta of a fine inscribed polyline of the meridian (error ~1e-9).
  constexpr int kSegments = 200000;
  const double p = 2.0 / e;
  double area = 0, x0 = a, r0 = 0;
  for (int i = 1; i <= kSegments; ++i) {
    const double t = 0.5 * kPi * i / kSegments;
    const double x1 = a * std::pow(std::cos(t), p), r1 = b * std::pow(std::sin(t), p);
    area += kPi * (r0 + r1) * std::hypot(x1 - x0, r1 - r0);
    x0 = x1;
    r0 = r1;
  }
  return 2 * area;
}

double ellipsoidArea(double a, double b, double c) {
  double s[3] = {a, b, c};
  std::sort(s, s + 3, std::greater<>());
  a = s[0], b = s[1], c = s[2];
  if (a - c <= 1e-14 * a) return 4 * kPi * a * a;
  const double phi = std::acos(c / a), sp = std::sin(phi), cp = c / a;
  const double k = std::min(1.0, std::sqrt(a * a * (b * b - c * c) / (b * b * (a * a - c * c))));
  return 2 * kPi * c * c +
         2 * kPi * a * b / sp * (std::ellint_2(k, phi) * sp * sp + std::ellint_1(k, phi) * cp * cp);
}

ClumpShape normalizedClump(std::vector<SphereElement> spheres, Vec3& centroid, Quat& axes) {
  const MassProperties p = unionMassProperties(spheres);
  centroid = p.centroid;
  axes = p.principalAxes;
  ClumpShape c;
  for (auto& s : spheres) s.centre = axes.rotateInverse(s.centre - centroid);
  c.spheres = std::move(spheres);
  c.properties = p;
  c.properties.centroid = Vec3{};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) c.properties.inertia[a][b] = a == b ? p.principalMoments[a] : 0.0;
  c.properties.principalAxes = Quat{};
  c.extent = sphereExtent(c.spheres);
  c.area = unionSurfaceArea(c.spheres);
  c.referenceSize = std::max({c.extent.x, c.extent.y, c.extent.z});
  c.description = fmt::format("{} spheres (list)", c.spheres.size());
  return c;
}

ClumpShape normalizedClump(std::vector<SphereElement> spheres) {
  Vec3 centroid;
  Quat axes;
  return normalizedClump(std::move(spheres), centroid, axes);
}

ClumpShape scaled(const ClumpShape& shape, double f) {
  if (!(f > 0) || !std::isfinite(f)) fail("scale", "a positive scale factor", f);
  ClumpShape c = shape;
  for (auto& s : c.spheres) {
    s.centre *= f;
    s.radius *= f;
  }
  const double f2 = f * f, f3 = f2 * f, f5 = f3 * f2;
  MassProperties& p = c.properties;
  p.volume *= f3;
  p.volumeError *= f3;
  p.centroid *= f;
  for (auto& row : p.inertia)
    for (double& v : row) v *= f5;
  p.principalMoments *= f5;
  c.referenceSize *= f;
  c.targetVolume *= f3;
  c.targetArea *= f2;
  c.area *= f2;
  c.targetExtent *= f;
  c.extent *= f;
  return c;
}

ClumpShape axisymmetricClump(double length, double diameter, int count, double exponent) {
  if (!(length > 0) || !std::isfinite(length)) fail("length", "a positive length in metres", length);
  if (!(diameter > 0) || !(diameter < length))
    fail("diameter", fmt::format("a diameter in (0, length = {}) m (aspect ratio > 1)", length), diameter);
  if (!(exponent >= 2) || !std::isfinite(exponent))
    fail("exponent", "an exponent >= 2 (below 2 the tips are cusps no inscribed sphere can touch)", exponent);
  requireOddCount(count);
  const double a = 0.5 * length, b = 0.5 * diameter, e = exponent;
  const double R = tipRadius(a, b, e), xt = a - R;
  const int m = (count - 1) / 2;
  ClumpShape c;
  for (int k = -m; k <= m; ++k) {
    const int j = std::abs(k);
    const double x = xt * j / m;
    const double r = j == 0 ? b : (j == m ? R : superellipsoidInscribedRadius(a, b, e, x));
    c.spheres.push_back({{k < 0 ? -x : x, 0, 0}, r});
  }
  finishSymmetric(c);
  c.referenceSize = length;
  c.targetVolume = superellipsoidVolume(a, b, e);
  c.targetArea = superellipsoidArea(a, b, e);
  c.targetExtent = {length, diameter, diameter};
  c.description = fmt::format(
      "axisymmetric: {} spheres on the axis of |x/a|^{} + |rho/b|^{} = 1, length {} m, diameter {} m", count, e,
      e, length, diameter);
  return c;
}

ClumpShape triaxialClump(double length, double width, double height, int count) {
  if (!(height > 0) || !std::isfinite(height)) fail("height", "a positive height in metres", height);
  if (!(width >= height) || !std::isfinite(width))
    fail("width", fmt::format("a width >= height = {} m (length >= width >= height)", height), width);
  if (!(length >= width) || !(length > height) || !std::isfinite(length))
    fail("length", fmt::format("a length >= width = {} m and > height (length >= width >= height)", width), length);
  requireOddCount(count);
  const double A = 0.5 * length, B = 0.5 * width, C = 0.5 * height;
  const double alpha = (A * A - C * C) / A, beta = (B * B - C * C) / B;
  const auto radius = [&](double x, double y) {
    double q = 1 - x * x / (A * A - C * C);
    if (B > C) q -= y * y / (B * B - C * C);
    return C * std::sqrt(std::max(0.0, q));
  };

  // Candidate orbits on the medial region, in the first quadrant.
  struct Orbit {
    std::vector<SphereElement> members;
  };
  const auto orbit = [&](double x, double y) {
    Orbit o;
    for (int sx : {1, -1})
      for (int sy : {1, -1}) {
        if ((x == 0 && sx < 0) || (y == 0 && sy < 0)) continue;
        o.members.push_back({{sx * x, sy * y, 0}, radius(x, y)});
      }
    return o;
  };
  std::vector<Orbit> chosen = {orbit(0, 0), orbit(alpha, 0)};
  const bool widthPair = count >= 5 && beta > 0;
  if (widthPair) chosen.push_back(orbit(0, beta));
  std::vector<Orbit> candidates;
  const int rings = std::max(8, count), angles = beta > 0 ? 8 : 0;
  for (int i = 1; i <= rings; ++i)
    for (int j = 0; j <= angles; ++j) {
      if (i == rings && (j == 0 || j == angles)) continue;  // the tips, already in
      const double rho = static_cast<double>(i) / rings, phi = angles ? 0.5 * kPi * j / angles : 0.0;
      candidates.push_back(orbit(j == angles && angles ? 0.0 : alpha * rho * std::cos(phi),
                                 j == 0 ? 0.0 : beta * rho * std::sin(phi)));
    }

  // Coverage samples: a regular grid of the ellipsoid's first octant.
  constexpr int kGrid = 28;
  std::vector<Vec3> samples;
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j)
      for (int k = 0; k < kGrid; ++k) {
        const Vec3 p{(i + 0.5) / kGrid * A, (j + 0.5) / kGrid * B, (k + 0.5) / kGrid * C};
        if (p.x * p.x / (A * A) + p.y * p.y / (B * B) + p.z * p.z / (C * C) <= 1) samples.push_back(p);
      }
  std::vector<char> covered(samples.size(), 0);
  const auto covers = [](const Orbit& o, const Vec3& p) {
    for (const auto& s : o.members)
      if (norm2(p - s.centre) <= s.radius * s.radius) return true;
    return false;
  };
  const auto mark = [&](const Orbit& o) {
    for (std::size_t k = 0; k < samples.size(); ++k)
      if (!covered[k] && covers(o, samples[k])) covered[k] = 1;
  };
  int placed = 0;
  for (const Orbit& o : chosen) {
    mark(o);
    placed += static_cast<int>(o.members.size());
  }
  std::vector<char> used(candidates.size(), 0);
  while (placed < count) {
    const int room = count - placed;
    int best = -1;
    double bestGain = -1, bestRadius = 0;
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      const Orbit& o = candidates[c];
      if (used[c] || static_cast<int>(o.members.size()) > room) continue;
      long gain = 0;
      for (std::size_t k = 0; k < samples.size(); ++k)
        if (!covered[k] && covers(o, samples[k])) ++gain;
      const double perSphere = static_cast<double>(gain) / o.members.size();
      if (perSphere > bestGain || (perSphere == bestGain && o.members[0].radius > bestRadius)) {
        best = static_cast<int>(c);
        bestGain = perSphere;
        bestRadius = o.members[0].radius;
      }
    }
    if (best < 0) fail("spheres", "fewer spheres (the candidate grid of the medial surface is used up)", count);
    used[best] = 1;
    mark(candidates[best]);
    chosen.push_back(candidates[best]);
    placed += static_cast<int>(candidates[best].members.size());
  }

  ClumpShape c;
  for (const Orbit& o : chosen) c.spheres.insert(c.spheres.end(), o.members.begin(), o.members.end());
  finishSymmetric(c);
  c.referenceSize = length;
  c.targetVolume = 4.0 / 3.0 * kPi * A * B * C;
  c.targetArea = ellipsoidArea(A, B, C);
  c.targetExtent = {length, width, height};
  c.description = fmt::format("triaxial: {} spheres on the medial surface of the ellipsoid {} x {} x {} m", count,
                              length, width, height);
  return c;
}

}  // namespace grist

// Exact paths (single sphere, disjoint spheres, collinear centres), the
// principal frame and the union's surface area. The octree is in
// union_octree.cpp. Method and error bound: see mass_properties.hpp.
#include "grist/shape/mass_properties.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "grist/core/constants.hpp"
#include "grist/core/error.hpp"

namespace grist {

namespace {

void fail(std::size_t i, const std::string& what, const std::string& expected, const std::string& found) {
  throw Error(SourceLocation{"", 0, fmt::format("spheres[{}].{}", i, what)}, expected, found);
}

bool overlap(const SphereElement& a, const SphereElement& b) {
  const double s = a.radius + b.radius;
  return norm2(a.centre - b.centre) < s * s;
}

bool allDisjoint(const std::vector<SphereElement>& s) {
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j)
      if (overlap(s[i], s[j])) return false;
  return true;
}

void setDiagonalFrame(MassProperties& p, double Ixx, double Iyy, double Izz) {
  for (auto& row : p.inertia) row[0] = row[1] = row[2] = 0;
  p.inertia[0][0] = Ixx;
  p.inertia[1][1] = Iyy;
  p.inertia[2][2] = Izz;
  setPrincipalFrame(p);
}

MassProperties sphereProperties(const SphereElement& s) {
  MassProperties p;
  p.volume = sphereVolume(s.radius);
  p.centroid = s.centre;
  const double i = 0.4 * p.volume * s.radius * s.radius;
  setDiagonalFrame(p, i, i, i);
  p.method = "sphere";
  return p;
}

MassProperties disjointProperties(const std::vector<SphereElement>& s) {
  MassProperties p;
  Vec3 first;
  for (const auto& e : s) {
    const double v = sphereVolume(e.radius);
    p.volume += v;
    first += e.centre * v;
  }
  p.centroid = first / p.volume;
  double I[3][3] = {};
  for (const auto& e : s) {
    const double v = sphereVolume(e.radius);
    const Vec3 d = e.centre - p.centroid;
    const double own = 0.4 * v * e.radius * e.radius;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) I[a][b] += (a == b ? own + v * norm2(d) : 0.0) - v * d[a] * d[b];
  }
  std::copy(&I[0][0], &I[0][0] + 9, &p.inertia[0][0]);
  setPrincipalFrame(p);
  p.method = "disjoint";
  return p;
}

// The union of balls with collinear centres, cut into pieces on each of which
// one ball is outermost (see the header, method 3).
struct Piece {
  std::size_t sphere;
  double s0, s1;  // interval in s = t - t_sphere
};
struct AxialUnion {
  Vec3 origin, axis;
  std::vector<double> t;  // axial position of each centre relative to origin
  std::vector<Piece> pieces;
};

std::optional<AxialUnion> collinear(const std::vector<SphereElement>& s) {
  const Vec3 c0 = s[0].centre;
  std::size_t far = 0;
  double rmax = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (norm2(s[k].centre - c0) > norm2(s[far].centre - c0)) far = k;
    rmax = std::max(rmax, s[k].radius);
  }
  const double len = norm(s[far].centre - c0);
  if (!(len > 0)) return std::nullopt;
  AxialUnion u;
  u.axis = (s[far].centre - c0) / len;
  const double tol = 1e-12 * (len + rmax);
  double tmin = 0, tmax = 0;
  for (const auto& e : s) {
    const Vec3 w = e.centre - c0;
    const double t = dot(w, u.axis);
    if (norm(w - u.axis * t) > tol) return std::nullopt;
    tmin = std::min(tmin, t);
    tmax = std::max(tmax, t);
  }
  const double mid = 0.5 * (tmin + tmax);
  u.origin = c0 + u.axis * mid;
  for (const auto& e : s) u.t.push_back(dot(e.centre - c0, u.axis) - mid);

  // rho^2 + t^2 = max_k (2 t_k t + r_k^2 - t_k^2): upper envelope of lines.
  std::vector<std::size_t> order(s.size());
  std::iota(order.begin(), order.end(), 0);
  const auto slope = [&](std::size_t k) { return 2 * u.t[k]; };
  const auto icpt = [&](std::size_t k) { return s[k].radius * s[k].radius - u.t[k] * u.t[k]; };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return slope(a) != slope(b) ? slope(a) < slope(b) : icpt(a) > icpt(b);
  });
  std::vector<std::size_t> hull;
  for (std::size_t k : order) {
    if (!hull.empty() && slope(hull.back()) == slope(k)) continue;  // same slope, lower intercept
    while (hull.size() >= 2) {
      const std::size_t a = hull[hull.size() - 2], b = hull.back();
      // b is never on top if the a-k crossing comes before the a-b crossing.
      if ((icpt(a) - icpt(k)) * (slope(b) - slope(a)) <= (icpt(a) - icpt(b)) * (slope(k) - slope(a)))
        hull.pop_back();
      else
        break;
    }
    hull.push_back(k);
  }
  for (std::size_t h = 0; h < hull.size(); ++h) {
    const std::size_t k = hull[h];
    double lo = -1e300, hi = 1e300;
    if (h > 0) lo = (icpt(hull[h - 1]) - icpt(k)) / (slope(k) - slope(hull[h - 1]));
    if (h + 1 < hull.size()) hi = (icpt(k) - icpt(hull[h + 1])) / (slope(hull[h + 1]) - slope(k));
    lo = std::max(lo, u.t[k] - s[k].radius);
    hi = std::min(hi, u.t[k] + s[k].radius);
    if (hi > lo) u.pieces.push_back({k, lo - u.t[k], hi - u.t[k]});
  }
  return u;
}

MassProperties collinearProperties(const std::vector<SphereElement>& s, const AxialUnion& u) {
  // With q(s) = r^2 - s^2 the disc area is pi q and its polar moment pi q^2 / 2.
  double V = 0, M1 = 0, M2 = 0, P = 0;
  for (const Piece& p : u.pieces) {
    const double r2 = s[p.sphere].radius * s[p.sphere].radius, tk = u.t[p.sphere];
    const auto q0 = [&](double x) { return r2 * x - x * x * x / 3; };                  // int q
    const auto q1 = [&](double x) { return r2 * x * x / 2 - x * x * x * x / 4; };      // int s q
    const auto q2 = [&](double x) { return r2 * x * x * x / 3 - std::pow(x, 5) / 5; };  // int s^2 q
    const auto qq = [&](double x) { return r2 * r2 * x - 2 * r2 * x * x * x / 3 + std::pow(x, 5) / 5; };
    const double i0 = q0(p.s1) - q0(p.s0), i1 = q1(p.s1) - q1(p.s0), i2 = q2(p.s1) - q2(p.s0);
    V += kPi * i0;
    M1 += kPi * (tk * i0 + i1);
    M2 += kPi * (tk * tk * i0 + 2 * tk * i1 + i2);
    P += 0.5 * kPi * (qq(p.s1) - qq(p.s0));
  }
  MassProperties out;
  out.volume = V;
  const double tbar = M1 / V;
  out.centroid = u.origin + u.axis * tbar;
  const double axial = P, perp = (M2 - V * tbar * tbar) + 0.5 * P;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      out.inertia[a][b] = (a == b ? perp : 0.0) + (axial - perp) * u.axis[a] * u.axis[b];
  setPrincipalFrame(out);
  out.method = "collinear";
  return out;
}

}  // namespace

namespace detail {

std::vector<SphereElement> prepareSpheres(const std::vector<SphereElement>& spheres) {
  if (spheres.empty())
    throw Error(SourceLocation{"", 0, "spheres"}, "at least one sphere", "an empty list");
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    if (!isFinite(spheres[i].centre))
      fail(i, "centre", "a finite position in metres",
           fmt::format("[{}, {}, {}]", spheres[i].centre.x, spheres[i].centre.y, spheres[i].centre.z));
    if (!(spheres[i].radius > 0) || !std::isfinite(spheres[i].radius))
      fail(i, "radius", "a positive finite radius in metres", fmt::format("{}", spheres[i].radius));
  }
  // Drop spheres inside another one (of two equal spheres, the later one).
  std::vector<SphereElement> out;
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    bool inside = false;
    for (std::size_t j = 0; j < spheres.size() && !inside; ++j) {
      if (j == i) continue;
      const double room = spheres[j].radius - spheres[i].radius;
      if (room < 0) continue;
      const double d = norm(spheres[i].centre - spheres[j].centre);
      if (d <= room && (room > 0 || d > 0 || j < i)) inside = true;
    }
    if (!inside) out.push_back(spheres[i]);
  }
  return out;
}

MassProperties fromMoments(double volume, const Vec3& first, const double second[6], const Vec3& reference) {
  MassProperties p;
  p.volume = volume;
  const Vec3 c = first / volume;
  p.centroid = reference + c;
  // Second moments about the centroid, then I = tr(S) 1 - S.
  const int ia[6] = {0, 1, 2, 0, 0, 1}, ib[6] = {0, 1, 2, 1, 2, 2};
  double S[3][3];
  for (int k = 0; k < 6; ++k) {
    const double v = second[k] - volume * c[ia[k]] * c[ib[k]];
    S[ia[k]][ib[k]] = S[ib[k]][ia[k]] = v;
  }
  const double tr = S[0][0] + S[1][1] + S[2][2];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) p.inertia[a][b] = (a == b ? tr : 0.0) - S[a][b];
  setPrincipalFrame(p);
  return p;
}

}  // namespace detail

void setPrincipalFrame(MassProperties& p) {
  Eigen::Matrix3d I;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) I(a, b) = 0.5 * (p.inertia[a][b] + p.inertia[b][a]);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I);
  Eigen::Vector3d lambda = es.eigenvalues();  // ascending
  Eigen::Matrix3d R = es.eigenvectors();
  const double scale = std::max(std::abs(lambda(2)), 1e-300);
  const auto same = [&](int a, int b) { return std::abs(lambda(a) - lambda(b)) <= 1e-9 * scale; };
  // Deterministic signs: the largest component of each axis positive.
  for (int c = 0; c < 3; ++c) {
    int k = 0;
    for (int a = 1; a < 3; ++a)
      if (std::abs(R(a, c)) > std::abs(R(k, c))) k = a;
    if (R(k, c) < 0) R.col(c) *= -1;
  }
  // In a degenerate pair only the odd axis is defined: take the pair's first
  // axis as the input axis closest to their plane, so a principal input frame
  // is kept.
  const auto alignPair = [&](int odd, int first, int second) {
    const Eigen::Vector3d n = R.col(odd);
    Eigen::Vector3d best = Eigen::Vector3d::Zero();
    for (int a = 0; a < 3; ++a) {
      Eigen::Vector3d e = Eigen::Vector3d::Unit(a);
      e -= n * n.dot(e);
      if (e.norm() > best.norm() + 1e-12) best = e;
    }
    R.col(first) = best.normalized();
    R.col(second) = n.cross(R.col(first));  // (2,0,1): c1 = c2 x c0; (0,1,2): c2 = c0 x c1
  };
  if (same(0, 2)) {
    R.setIdentity();
    lambda.setConstant(lambda.mean());
  } else if (same(0, 1)) {
    alignPair(2, 0, 1);
    lambda(0) = lambda(1) = 0.5 * (lambda(0) + lambda(1));
  } else if (same(1, 2)) {
    alignPair(0, 1, 2);
    lambda(1) = lambda(2) = 0.5 * (lambda(1) + lambda(2));
  }
  if (R.determinant() < 0) R.col(2) *= -1;
  p.principalMoments = {lambda(0), lambda(1), lambda(2)};
  const Eigen::Quaterniond q(R);
  Quat out{q.w(), q.x(), q.y(), q.z()};
  if (out.w < 0) out = {-out.w, -out.x, -out.y, -out.z};
  p.principalAxes = out.normalized();
}

MassProperties unionMassProperties(const std::vector<SphereElement>& spheres, double relativeTolerance) {
  const std::vector<SphereElement> s = detail::prepareSpheres(spheres);
  if (s.size() == 1) return sphereProperties(s[0]);
  if (allDisjoint(s)) return disjointProperties(s);
  if (const auto axial = collinear(s)) return collinearProperties(s, *axial);
  return detail::octreeUnion(s, relativeTolerance);
}

MassProperties octreeMassProperties(const std::vector<SphereElement>& spheres, double relativeTolerance) {
  return detail::octreeUnion(detail::prepareSpheres(spheres), relativeTolerance);
}

double unionSurfaceArea(const std::vector<SphereElement>& spheres) {
  const std::vector<SphereElement> s = detail::prepareSpheres(spheres);
  if (s.size() > 1 && !allDisjoint(s)) {
    if (const auto axial = collinear(s)) {
      double a = 0;  // a spherical zone of height dt has area 2 pi r dt (Archimedes)
      for (const Piece& p : axial->pieces) a += 2 * kPi * s[p.sphere].radius * (p.s1 - p.s0);
      return a;
    }
  }
  constexpr int kRings = 4096;
  double total = 0;
  struct Cap {
    double wz, wr, phi, cosAlpha;
  };
  std::vector<Cap> caps;
  std::vector<std::pair<double, double>> arcs;
  for (std::size_t i = 0; i < s.size(); ++i) {
    caps.clear();
    for (std::size_t j = 0; j < s.size(); ++j) {
      if (j == i || !overlap(s[i], s[j])) continue;
      const Vec3 d = s[j].centre - s[i].centre;
      const double dist = norm(d), ri = s[i].radius, rj = s[j].radius;
      // Points c_i + r_i n inside ball j: n . d/|d| > cos(alpha).
      const double ca = (dist * dist + ri * ri - rj * rj) / (2 * dist * ri);
      const Vec3 w = d / dist;
      caps.push_back({w.z, std::hypot(w.x, w.y), std::atan2(w.y, w.x), ca});
    }
    double exposed = 0;  // integral over u = cos(theta) of the uncovered angle
    for (int k = 0; k < kRings; ++k) {
      const double u = -1 + (k + 0.5) * (2.0 / kRings), st = std::sqrt(1 - u * u);
      arcs.clear();
      bool full = false;
      for (const Cap& c : caps) {
        // n . w = st wr cos(phi - phi_w) + u wz > cos(alpha)
        const double rhs = c.cosAlpha - u * c.wz, amp = st * c.wr;
        if (amp <= 1e-15) {
          if (rhs < 0) full = true;
          continue;
        }
        const double kappa = rhs / amp;
        if (kappa <= -1) { full = true; break; }
        if (kappa >= 1) continue;
        const double half = std::acos(kappa);
        double a = std::remainder(c.phi - half, 2 * kPi);
        if (a < 0) a += 2 * kPi;
        const double b = a + 2 * half;
        if (b <= 2 * kPi) {
          arcs.emplace_back(a, b);
        } else {
          arcs.emplace_back(a, 2 * kPi);
          arcs.emplace_back(0, b - 2 * kPi);
        }
      }
      if (full) continue;
      std::sort(arcs.begin(), arcs.end());
      double covered = 0, end = -1;
      for (const auto& [a, b] : arcs) {
        if (a > end) {
          covered += b - a;
          end = b;
        } else if (b > end) {
          covered += b - end;
          end = b;
        }
      }
      exposed += 2 * kPi - covered;
    }
    total += s[i].radius * s[i].radius * exposed * (2.0 / kRings);
  }
  return total;
}

}  // namespace grist

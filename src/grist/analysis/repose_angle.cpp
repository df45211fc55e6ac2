#include "grist/analysis/repose_angle.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>

#include "grist/core/constants.hpp"
#include "grist/core/error.hpp"

namespace grist {

namespace {

void validate(const ParticleStore& p, const ReposeAngleOptions& o, const std::vector<double>* weight) {
  auto bad = [](const std::string& what) { throw Error("repose_angle: " + what); };
  if (o.halfPlanes < 1) bad(fmt::format("half_planes must be at least 1, found {}", o.halfPlanes));
  if (!(o.lowerFraction >= 0 && o.lowerFraction < o.upperFraction && o.upperFraction <= 1))
    bad(fmt::format("fit band fractions must satisfy 0 <= lower < upper <= 1, found lower {} upper {}",
                    o.lowerFraction, o.upperFraction));
  if (!(std::isfinite(o.binWidth) && o.binWidth >= 0))
    bad(fmt::format("bin width must be a finite length >= 0 (0 = mean diameter), found {}", o.binWidth));
  if (o.axis && !isFinite(*o.axis)) bad("axis point must be finite");
  if (o.base && !std::isfinite(*o.base)) bad("base level must be finite");
  if (weight && weight->size() != p.size())
    bad(fmt::format("one centre weight per sphere expected, found {} for {} spheres", weight->size(), p.size()));
}

// Marks the fitted points of one half-plane's profile and fits them. The
// band is a radial range: where the fitted line lies between the heights lo
// and hi. It starts from the contiguous run of bins from the first (outwards
// from the axis) at or below hi to the last at or above lo, and is then
// moved to where the fitted line crosses lo and hi, refitting until the set
// of bins repeats (or would hold fewer than kMinFitPoints). Choosing points by their own heights instead keeps those
// that the roughness lifts near the lower level and drops those it lowers
// near the upper one, a selection that flattens the slope (by 1-1.5 deg on
// close-packed cones 40 diameters across; on the 60-diameter cones of the
// verification test the bias stays under its 0.5 deg tolerance).
void fitBand(HalfPlaneProfile& hp, double lo, double hi) {
  std::vector<ProfilePoint>& pr = hp.profile;
  std::size_t first = pr.size(), end = 0;
  for (std::size_t j = 0; j < pr.size(); ++j)
    if (pr[j].z <= hi) {
      first = j;
      break;
    }
  for (std::size_t j = pr.size(); j > 0; --j)
    if (pr[j - 1].z >= lo) {
      end = j;
      break;
    }
  for (std::size_t j = first; j < end; ++j) pr[j].fitted = true;
  hp.fit = fitLine(pr);
  for (int iteration = 0; iteration < 20 && hp.fit.points >= 2; ++iteration) {
    const double m = hp.fit.slope, c = hp.fit.intercept;
    double r1 = -std::numeric_limits<double>::infinity(), r2 = -r1;  // the line inside [lo, hi]
    if (m < 0) r1 = (hi - c) / m, r2 = (lo - c) / m;
    else if (m > 0) r1 = (lo - c) / m, r2 = (hi - c) / m;
    else if (c < lo || c > hi) r2 = r1;
    bool changed = false;
    int count = 0;
    for (const ProfilePoint& q : pr) {
      const bool in = q.r >= r1 && q.r <= r2;
      changed |= in != q.fitted;
      count += in;
    }
    // A nearly level line (a flat bed with a stepped edge) can lie wholly
    // outside [lo, hi]: keep the run it came from rather than lose the fit.
    if (!changed || count < kMinFitPoints) break;
    for (ProfilePoint& q : pr) q.fitted = q.r >= r1 && q.r <= r2;
    hp.fit = fitLine(pr);
  }
  bool any = false;
  for (const ProfilePoint& q : pr)
    if (q.fitted) {
      hp.rMin = any ? std::min(hp.rMin, q.r) : q.r;
      hp.rMax = any ? std::max(hp.rMax, q.r) : q.r;
      any = true;
    }
}

}  // namespace

ReposeAngle reposeAngle(const ParticleStore& p, const Vec3& gravity, const ReposeAngleOptions& o,
                        const std::vector<double>* weight) {
  validate(p, o, weight);
  const GravityFrame F = gravityFrame(gravity);
  ReposeAngle res;
  const std::size_t n = p.size();
  if (n == 0) {
    res.reason = "no particles";
    return res;
  }
  auto height = [&](std::size_t i) { return dot(p.position[i], F.up); };

  double lowest = std::numeric_limits<double>::infinity(), apex = -lowest, diameterSum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    lowest = std::min(lowest, height(i) - p.radius[i]);
    apex = std::max(apex, height(i) + p.radius[i]);
    diameterSum += 2 * p.radius[i];
  }
  res.base = o.base ? *o.base : lowest;
  res.height = apex - res.base;

  // The axis: the given point, or the mass centre (only its horizontal
  // position matters: the axis is vertical).
  Vec3 centre;
  if (o.axis) {
    centre = *o.axis;
  } else {
    double total = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double w = weight ? (*weight)[i] : p.mass[i];
      centre += w * p.position[i];
      total += w;
    }
    if (!(total > 0)) {
      res.reason = "the centre weights sum to zero: no mass centre to place the heap axis";
      return res;
    }
    centre = centre / total;
  }
  res.axis = centre + (res.base - dot(centre, F.up)) * F.up;

  // The mass moments about the axis and above the base (ReposeAngle).
  {
    double total = 0, zSum = 0, r2Sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double w = weight ? (*weight)[i] : p.mass[i];
      const Vec3 off = p.position[i] - centre;
      const double up = dot(off, F.up);
      total += w;
      zSum += w * (height(i) - res.base);
      r2Sum += w * (norm2(off) - up * up);
    }
    if (total > 0) {
      res.centroidHeight = zSum / total;
      res.radialRms = std::sqrt(std::max(0.0, r2Sum / total));
      if (res.radialRms > 0)
        res.angleFromMoments = std::atan(4 * res.centroidHeight / (std::sqrt(10.0 / 3.0) * res.radialRms)) * 180.0 / kPi;
    }
  }

  const double meanDiameter = diameterSum / static_cast<double>(n);
  const double bin = o.binWidth > 0 ? o.binWidth : meanDiameter;
  const int K = o.halfPlanes;
  std::vector<double> outer(K, -1.0);  // outermost section edge per half-plane, m (-1: none)
  res.planes.resize(K);
  double zLow = std::numeric_limits<double>::infinity();
  for (int k = 0; k < K; ++k) {
    HalfPlaneProfile& hp = res.planes[k];
    hp.azimuth = 360.0 * k / K;
    const double phi = hp.azimuth * kPi / 180.0;
    const Vec3 along = std::cos(phi) * F.e1 + std::sin(phi) * F.e2;   // in the half-plane, outwards
    const Vec3 normal = -std::sin(phi) * F.e1 + std::cos(phi) * F.e2;  // of the plane
    std::map<long long, ProfilePoint> top;  // radial bin -> its highest surface point
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 w = p.position[i] - centre;
      const double s = dot(w, along), d = dot(w, normal), r = p.radius[i];
      // The sphere cuts the plane in a circle of radius sqrt(r^2 - d^2)
      // about (s, z_c); its top is the sphere's highest point in the plane.
      // Only spheres centred on this half-plane's side of the axis count.
      if (s < 0 || std::abs(d) >= r) continue;
      const double rho = std::sqrt(r * r - d * d);
      const double z = height(i) + rho;
      const auto b = static_cast<long long>(std::floor(s / bin));
      auto [it, fresh] = top.try_emplace(b, ProfilePoint{s, z, false});
      if (!fresh && z > it->second.z) it->second = {s, z, false};
      outer[k] = std::max(outer[k], s + rho);
    }
    hp.profile.reserve(top.size());
    for (const auto& [b, q] : top) {
      hp.profile.push_back(q);
      zLow = std::min(zLow, q.z);
    }
  }

  // The band: fractions of the relief from the lowest surface point (the
  // toe, about one grain above the floor) to the apex. A relief under two
  // mean diameters is the roughness of a flat bed (one layer's tops and the
  // step of a layer at its edge), not a slope: its heights say nothing about
  // where a slope is, so all of its profile is fitted.
  const double relief = apex - zLow;
  const bool flat = relief < 2 * meanDiameter;
  const double lo = zLow + o.lowerFraction * relief, hi = zLow + o.upperFraction * relief;
  std::vector<double> angles;
  double outerSum = 0;
  int outerCount = 0;
  for (int k = 0; k < K; ++k) {
    HalfPlaneProfile& hp = res.planes[k];
    if (flat) {
      for (ProfilePoint& q : hp.profile) q.fitted = true;
      hp.fit = fitLine(hp.profile);
      if (!hp.profile.empty()) hp.rMin = hp.profile.front().r, hp.rMax = hp.profile.back().r;
    } else {
      fitBand(hp, lo, hi);
    }
    hp.ok = hp.fit.points >= kMinFitPoints;
    // seed 003 eq. 3 takes arctan|k|; the sign is kept so that a flat bed
    // averages to 0 rather than to the mean of its noise's magnitude.
    hp.angle = std::atan(-hp.fit.slope) * 180.0 / kPi;
    if (hp.ok) angles.push_back(hp.angle);
    if (outer[k] >= 0) outerSum += outer[k], ++outerCount;
  }
  if (outerCount > 0) res.baseDiameter = 2 * outerSum / outerCount;
  if (res.baseDiameter > 0) res.angleFromHeight = std::atan(2 * res.height / res.baseDiameter) * 180.0 / kPi;

  const int needed = std::max(1, (K + 1) / 2);
  if (static_cast<int>(angles.size()) < needed) {
    res.reason = fmt::format(
        "only {} of {} half-planes have {} or more surface points in the fit band (heights {:.6g} to {:.6g} m "
        "along -gravity); at least {} are needed",
        angles.size(), K, kMinFitPoints, lo, hi, needed);
    return res;
  }
  const MeanStd ms = meanAndStd(angles);
  res.mean = ms.mean;
  res.std = ms.std;
  res.found = true;
  return res;
}

}  // namespace grist

// Synthetic sphere sets for the surface-angle tests: built directly in a
// ParticleStore, no simulation. A cone of spheres on a floor whose free
// surface is the cone's (a surface layer of spheres touching the cone from
// inside, over a close-packed interior), a flat close-packed bed, and a
// tilted bed inside a drum's circle. Positions are built in a frame with z
// up and mapped into the world by a rotation, so gravity can point anywhere.
#pragma once
#include <cmath>
#include <random>

#include "grist/core/constants.hpp"
#include "grist/particles/particle_store.hpp"

namespace synthetic {

using grist::kPi;
using grist::ParticleStore;
using grist::Vec3;

/// A rotation by `angle` about `axis` (Rodrigues), applied to v.
inline Vec3 rotate(const Vec3& v, const Vec3& axis, double angle) {
  const Vec3 k = grist::normalized(axis);
  return v * std::cos(angle) + grist::cross(k, v) * std::sin(angle) + k * (grist::dot(k, v) * (1 - std::cos(angle)));
}

/// Maps the build frame (z up) into the world: x -> rot(x) + origin.
struct Placement {
  Vec3 origin;
  Vec3 axis{0, 0, 1};
  double angle = 0;
  Vec3 operator()(const Vec3& local) const { return rotate(local, axis, angle) + origin; }
  Vec3 gravity() const { return rotate({0, 0, -9.81}, axis, angle); }
};

/// Close-packed (fcc, ABC) layers of spheres of radius r on the floor z = 0
/// of the build frame, each centre passed to keep(x, y, z) and added if kept.
template <class Keep>
void closePackedLayers(ParticleStore& p, double r, double extent, double top, const Placement& at, Keep keep) {
  const double d = 2 * r, layer = d * std::sqrt(2.0 / 3.0), row = d * std::sqrt(3.0) / 2;
  const int m = static_cast<int>(extent / d) + 3;
  for (int L = 0; r + L * layer + r <= top; ++L) {
    const double ox = (L % 3) * r, oy = (L % 3) * d / (2 * std::sqrt(3.0)), z = r + L * layer;
    for (int j = -m; j <= m; ++j)
      for (int i = -2 * m; i <= 2 * m; ++i) {
        const double x = ox + i * d + j * r, y = oy + j * row;
        if (keep(x, y, z)) p.add(static_cast<std::int64_t>(p.size()), 0, 0, r, 2500, at({x, y, z}), {}, {});
      }
  }
}

/// A cone of slope angle theta and base radius R on the floor, apex on the
/// build frame's z axis. Surface: rings of spheres touching the cone from
/// inside, one diameter apart along the slant, spheres one diameter apart
/// around each ring at a random phase. Interior: close-packed layers at least
/// one diameter below the surface layer. Every sphere lies inside the cone.
inline ParticleStore cone(double thetaDeg, double R, double r, const Placement& at, unsigned seed) {
  ParticleStore p;
  const double th = thetaDeg * kPi / 180, H = R * std::tan(th), d = 2 * r;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> phase(0, 2 * kPi);
  for (double l = r;; l += d) {  // slant distance of the touching point from the apex
    // The touching point moved inwards by r along the surface normal (sin, cos).
    const double s = l * std::cos(th) - r * std::sin(th), z = H - l * std::sin(th) - r * std::cos(th);
    if (z < r) break;
    if (s <= 0) {
      p.add(static_cast<std::int64_t>(p.size()), 0, 0, r, 2500, at({0, 0, z}), {}, {});
      continue;
    }
    const int n = std::max(1, static_cast<int>(std::floor(2 * kPi * s / d)));
    const double ph = phase(rng);
    for (int k = 0; k < n; ++k) {
      const double a = ph + 2 * kPi * k / n;
      p.add(static_cast<std::int64_t>(p.size()), 0, 0, r, 2500, at({s * std::cos(a), s * std::sin(a), z}), {}, {});
    }
  }
  closePackedLayers(p, r, R, H, at, [&](double x, double y, double z) {
    return (H - std::hypot(x, y) * std::tan(th) - z) * std::cos(th) >= r + d;
  });
  return p;
}

/// A flat bed: `layers` close-packed layers inside the disc of radius R.
inline ParticleStore flatBed(double R, double r, int layers, const Placement& at) {
  ParticleStore p;
  const double top = 2 * r + (layers - 1) * 2 * r * std::sqrt(2.0 / 3.0) + 1e-12;
  closePackedLayers(p, r, R, top, at, [&](double x, double y, double) { return std::hypot(x, y) <= R - r; });
  return p;
}

}  // namespace synthetic

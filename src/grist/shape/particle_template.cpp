// Geometry of a particle template at a drawn size: a sphere, or a
// multi-sphere shape scaled from its reference size (lengths x f, volume
// x f^3, inertia x f^5; the aspect ratio stays fixed, seed 004).
#include <algorithm>
#include <cmath>

#include "grist/core/constants.hpp"
#include "grist/shape/particle_template.hpp"

namespace grist {

namespace {
double meanCube(const SizeDistribution& d) { return d.meanVolume() * 6.0 / kPi; }  // E[s^3]
}  // namespace

double ParticleTemplate::density(const Material& m) const {
  if (fragment) return fragmentDensity;
  if (clump && clump->densityFromGrainMass) {
    // seed 004: grain mass divided by the model's volume (at the mean size).
    const double v = clump->shape.properties.volume * meanCube(clump->size) /
                     std::pow(clump->shape.referenceSize, 3);
    return clump->grainMass / v;
  }
  return m.density;
}

BodyGeometry ParticleTemplate::bodyAt(double size, const Material& m) const {
  BodyGeometry g;
  const double rho = density(m);
  if (!clump) {
    const double r = 0.5 * size;
    g.offsets = {Vec3{}};
    g.radii = {r};
    g.mass = rho * sphereVolume(r);
    const double i = 0.4 * g.mass * r * r;
    g.principalInertia = {i, i, i};
    g.boundingRadius = r;
    return g;
  }
  const ClumpShape& s = clump->shape;
  const double f = size / s.referenceSize;
  for (const auto& e : s.spheres) {
    g.offsets.push_back(e.centre * f);
    g.radii.push_back(e.radius * f);
    g.boundingRadius = std::max(g.boundingRadius, (norm(e.centre) + e.radius) * f);
  }
  const double f3 = f * f * f;
  g.mass = rho * s.properties.volume * f3;
  g.principalInertia = s.properties.principalMoments * (rho * f3 * f * f);
  return g;
}

double ParticleTemplate::minElementDiameter() const {
  if (!clump) return diameter.minDiameter();
  double r = 1e300;
  for (const auto& e : clump->shape.spheres) r = std::min(r, e.radius);
  return 2 * r * clump->size.minDiameter() / clump->shape.referenceSize;
}

double ParticleTemplate::maxElementDiameter() const {
  if (!clump) return diameter.maxDiameter();
  double r = 0;
  for (const auto& e : clump->shape.spheres) r = std::max(r, e.radius);
  return 2 * r * clump->size.maxDiameter() / clump->shape.referenceSize;
}

double ParticleTemplate::overlapCorrection() const {
  if (!clump) return 1.0;
  double sum = 0;
  for (const auto& e : clump->shape.spheres) sum += sphereVolume(e.radius);
  return clump->shape.properties.volume / sum;
}

double ParticleTemplate::minEquivalentDiameter() const {
  if (!clump) return diameter.minDiameter();
  const double f = clump->size.minDiameter() / clump->shape.referenceSize;
  return std::cbrt(6.0 / kPi * clump->shape.properties.volume) * f;
}

double ParticleTemplate::maxEquivalentDiameter() const {
  if (!clump) return diameter.maxDiameter();
  const double f = clump->size.maxDiameter() / clump->shape.referenceSize;
  return std::cbrt(6.0 / kPi * clump->shape.properties.volume) * f;
}

double ParticleTemplate::meanVolume() const {
  if (!clump) return diameter.meanVolume();
  return clump->shape.properties.volume * meanCube(clump->size) / std::pow(clump->shape.referenceSize, 3);
}

}  // namespace grist

// A particle template: a sphere of a size distribution, or a multi-sphere
// grain shape with its sizes; its body at a drawn size and its mass properties.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "grist/breakage/breakage_spec.hpp"
#include "grist/core/vec3.hpp"
#include "grist/material/material.hpp"
#include "grist/particles/size_distribution.hpp"
#include "grist/shape/bond_layout.hpp"
#include "grist/shape/shape_spec.hpp"

namespace grist {

/// One body of a template at a given size, ready to place: sphere centres
/// and radii in the principal frame, mass and principal moments.
struct BodyGeometry {
  std::vector<Vec3> offsets;
  std::vector<double> radii;
  double mass = 0;
  Vec3 principalInertia;
  double boundingRadius = 0;  ///< of the spheres about the centre of mass
};

struct ParticleTemplate {
  std::string name;
  int material = -1;
  SizeDistribution diameter = SizeDistribution::fixed(1e-3);  ///< spheres
  std::optional<ClumpTemplateSpec> clump;                      ///< multi-sphere grains
  /// `breakage:` (docs/scenario.md): how its particles break; their
  /// fragments are spheres of template fragmentTemplate.
  std::optional<BreakageSpec> breakage;
  int fragmentTemplate = -1;
  /// A template the scenario made for another's fragments (never inserted):
  /// spheres of the parent's density, breaking as the parent does.
  bool fragment = false;
  double fragmentDensity = 0;
  /// Bonded-sphere grain (multi-sphere only): the spheres are free bodies
  /// held by parallel bonds instead of one rigid body.
  std::optional<BondSpec> bonds;

  bool isClump() const { return clump.has_value(); }
  bool isBonded() const { return bonds.has_value(); }
  /// A multi-sphere template integrated as one rigid body.
  bool isRigidClump() const { return clump.has_value() && !bonds.has_value(); }
  /// Diameter for spheres, the shape's size (e.g. grain length) for clumps.
  const SizeDistribution& sizes() const { return clump ? clump->size : diameter; }
  double density(const Material& m) const;
  /// The body at size s (a value drawn from sizes()).
  BodyGeometry bodyAt(double size, const Material& m) const;
  /// Smallest and largest sphere diameter over the size range (time step, cells).
  double minElementDiameter() const;
  double maxElementDiameter() const;
  /// Number mean of the solid volume of one body, m3.
  double meanVolume() const;
  /// Volume-equivalent diameter (6 V / pi)^(1/3) of the smallest and the largest body, m.
  double minEquivalentDiameter() const;
  double maxEquivalentDiameter() const;
  /// Union volume / sum of sphere volumes (1 for a sphere): weights each
  /// sphere's volume so overlaps inside a grain are counted once.
  double overlapCorrection() const;
};

}  // namespace grist

#include "grist/scenario/bond_spec.hpp"

#include <fmt/format.h>

namespace grist {

void parseBonds(const YamlReader& templ, ParticleTemplate& t) {
  if (!templ.has("bonds")) return;
  if (!t.isClump())
    templ.failKey("bonds", "bonds only on a multisphere template (a sphere has nothing to bond)",
                  "'bonds' on a sphere template");
  const YamlReader b = templ.child("bonds");
  b.requireMap("bond constants {normal_stiffness, shear_stiffness, radius_fraction, gap, tensile_strength, "
               "shear_strength}");
  b.finish({"normal_stiffness", "shear_stiffness", "radius_fraction", "gap", "tensile_strength", "shear_strength"});
  BondSpec s;
  s.params.normalStiffness = b.positive("normal_stiffness");
  s.params.shearStiffness = b.positive("shear_stiffness");
  s.params.tensileStrength = b.positive("tensile_strength");
  s.params.shearStrength = b.positive("shear_strength");
  if (b.has("radius_fraction")) {
    const YamlReader f = b.child("radius_fraction");
    s.radiusFraction = f.asNumber();
    if (!(s.radiusFraction > 0 && s.radiusFraction <= 1))
      f.fail("a bond radius fraction in (0, 1] of the smaller sphere", fmt::format("{}", s.radiusFraction));
  }
  s.gap = b.nonNegative("gap", 0.0);
  // The bonds of one grain at its mean size: a grain that starts in several
  // pieces is never what a bonded template means (docs/scenario.md).
  const ClumpShape& shape = t.clump->shape;
  const double f = t.clump->size.meanDiameter() / shape.referenceSize;
  std::vector<Vec3> c;
  std::vector<double> r;
  for (const auto& e : shape.spheres) c.push_back(e.centre * f), r.push_back(e.radius * f);
  const auto pairs = bondPairs(c, r, s.radiusFraction, s.gap);
  const std::size_t pieces = bondedPieces(c.size(), pairs);
  if (pieces > 1)
    b.failKey("gap",
              fmt::format("a gap that bonds the {} spheres of template '{}' into one grain", c.size(), t.name),
              pairs.empty() ? fmt::format("gap {} m bonds no pair of spheres", s.gap)
                            : fmt::format("gap {} m leaves {} separate pieces ({} bonds)", s.gap, pieces,
                                          pairs.size()),
              "raise the gap to the largest surface gap between neighbouring spheres");
  t.bonds = s;
}

}  // namespace grist

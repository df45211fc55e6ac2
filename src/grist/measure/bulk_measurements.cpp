// packing_fraction, bulk_density and bed_height: what a lab reads off a bed
// at rest (analysis/bulk_measures.hpp has the geometry).
#include <algorithm>

#include "grist/analysis/bulk_measures.hpp"
#include "grist/measure/measurement_types.hpp"
#include "grist/sim/simulation.hpp"

namespace grist {

namespace {

/// Per-sphere weights: the overlap correction of multi-sphere grains (union
/// volume / sum of its sphere volumes, 1 for plain spheres), times the
/// density when `density`.
std::vector<double> sphereWeights(const Simulation& sim, bool density) {
  const Scenario& s = sim.scenario();
  const ParticleStore& P = sim.particles();
  std::vector<double> w(P.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    const ParticleTemplate& t = s.templates[P.templateId[i]];
    w[i] = t.overlapCorrection() * (density ? t.density(s.materials[t.material]) : 1.0);
  }
  return w;
}

nlohmann::json regionJson(const Region& g) {
  return {{"min", {g.min.x, g.min.y, g.min.z}}, {"max", {g.max.x, g.max.y, g.max.z}}};
}

/// A measurement over a region that no particle reaches is no measurement:
/// null with the reason, not 0 (a region off the bed, or every particle gone).
void nullIfEmpty(nlohmann::json& r, double solid, const MeasureSpec& m) {
  if (solid > 0) return;
  r["value"] = nullptr;
  r["reason"] = "no particle in the region at the end of " + (m.at.empty() ? std::string("the run") : "stage '" + m.at + "'");
}

class RegionFraction final : public Measurement {
 public:
  RegionFraction(const MeasureSpec& s, bool density) : Measurement(s), density_(density) {}
  nlohmann::json evaluate(const Simulation& sim, MeasureFiles&) const override {
    const Region& g = *spec().region;
    const std::vector<double> w = sphereWeights(sim, density_);
    const double v = weightedVolumeIn(sim.particles(), g, &w) / g.volume();
    nlohmann::json r = {{"value", v}, {"unit", density_ ? "kg/m3" : "-"}, {"region", regionJson(g)}};
    nullIfEmpty(r, v, spec());
    return r;
  }

 private:
  bool density_;
};

class BedHeightMeasurement final : public Measurement {
 public:
  using Measurement::Measurement;
  nlohmann::json evaluate(const Simulation& sim, MeasureFiles&) const override {
    const Scenario& s = sim.scenario();
    double dmax = 0;
    for (const auto& t : s.templates) dmax = std::max(dmax, t.maxElementDiameter());
    const double slice = spec().slice > 0 ? spec().slice : 0.25 * dmax;
    const std::vector<double> w = sphereWeights(sim, false);
    const BedHeight b = bedHeight(sim.particles(), s.gravity, slice, &w);
    nlohmann::json r = {{"value", b.height}, {"unit", "m"},           {"slice", slice},
                        {"bottom", b.bottom}, {"solid_volume", b.solidVolume}};
    if (sim.particles().size() == 0) r["value"] = nullptr, r["reason"] = "no particles";
    return r;
  }
};

}  // namespace

std::unique_ptr<Measurement> makePackingFraction(const MeasureSpec& s, const Simulation&) {
  return std::make_unique<RegionFraction>(s, false);
}
std::unique_ptr<Measurement> makeBulkDensity(const MeasureSpec& s, const Simulation&) {
  return std::make_unique<RegionFraction>(s, true);
}
std::unique_ptr<Measurement> makeBedHeight(const MeasureSpec& s, const Simulation&) {
  return std::make_unique<BedHeightMeasurement>(s);
}

}  // namespace grist

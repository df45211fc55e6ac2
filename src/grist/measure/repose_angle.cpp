// repose_angle: the static heap's angle from its free surface in K vertical
// half-planes (analysis/repose_angle.hpp; seed 003 eq. 3 reads it off
// images the same way, seed 001 eq. 4 from the height and base diameter).
#include <fmt/format.h>

#include "grist/analysis/repose_angle.hpp"
#include "grist/core/constants.hpp"
#include "grist/measure/measurement_types.hpp"
#include "grist/sim/simulation.hpp"

namespace grist {

namespace {

/// Each sphere's mass (of its material, corrected for the overlap of a
/// multi-sphere grain's spheres): the heap's mass centre.
std::vector<double> sphereMasses(const Simulation& sim) {
  const Scenario& s = sim.scenario();
  const ParticleStore& P = sim.particles();
  std::vector<double> w(P.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    const ParticleTemplate& t = s.templates[P.templateId[i]];
    const double r = P.radius[i];
    w[i] = t.overlapCorrection() * t.density(s.materials[t.material]) * 4.0 / 3.0 * kPi * r * r * r;
  }
  return w;
}

class ReposeAngleMeasurement final : public Measurement {
 public:
  using Measurement::Measurement;
  nlohmann::json evaluate(const Simulation& sim, MeasureFiles& files) const override {
    ReposeAngleOptions o;
    o.halfPlanes = spec().halfPlanes;
    o.axis = spec().axisPoint;
    if (spec().lowerFraction >= 0) o.lowerFraction = spec().lowerFraction, o.upperFraction = spec().upperFraction;
    o.binWidth = spec().binWidth;
    o.base = spec().base;
    const std::vector<double> w = sphereMasses(sim);
    const ReposeAngle a = reposeAngle(sim.particles(), sim.scenario().gravity, o, &w);
    nlohmann::json r = {{"unit", "deg"},
                        {"fit_band", {o.lowerFraction, o.upperFraction}},
                        {"axis", {a.axis.x, a.axis.y, a.axis.z}},
                        {"base", a.base},
                        {"height", a.height},
                        {"base_diameter", a.baseDiameter},
                        {"angle_from_height", a.angleFromHeight},
                        {"centroid_height", a.centroidHeight},
                        {"radial_rms", a.radialRms},
                        {"angle_from_moments", a.angleFromMoments}};
    nlohmann::json planes = nlohmann::json::array();
    std::string csv = "half_plane,azimuth,r,z,fitted\n";
    for (std::size_t k = 0; k < a.planes.size(); ++k) {
      const HalfPlaneProfile& h = a.planes[k];
      nlohmann::json j = {{"azimuth", h.azimuth}, {"ok", h.ok}, {"points", h.fit.points}};
      if (h.ok)
        j.update({{"angle", h.angle}, {"r2", h.fit.r2}, {"slope", h.fit.slope}, {"intercept", h.fit.intercept},
                  {"r_min", h.rMin}, {"r_max", h.rMax}});
      planes.push_back(j);
      for (const auto& p : h.profile) csv += fmt::format("{},{},{},{},{}\n", k, h.azimuth, p.r, p.z, p.fitted ? 1 : 0);
    }
    r["half_planes"] = planes;
    if (a.found) {
      r["value"] = a.mean;
      r["std"] = a.std;
    } else {
      r.update(nothingMeasured(a.reason));
    }
    if (files.enabled()) {
      files.writeFile(spec().name + "_profile.csv", csv);
      r["profile"] = "measurements/" + spec().name + "_profile.csv";
    }
    return r;
  }
};

}  // namespace

std::unique_ptr<Measurement> makeReposeAngle(const MeasureSpec& s, const Simulation&) {
  return std::make_unique<ReposeAngleMeasurement>(s);
}

}  // namespace grist

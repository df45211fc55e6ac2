// contact_forces: the statistics of the contact network (analysis/
// contact_force_stats.hpp: mean, spread, the strong network above the mean
// force after Radjai et al., its orientation) and the force lines as a VTK
// file for ParaView (seed 003 Fig. 7 draws them).
#include <array>

#include "grist/analysis/contact_force_stats.hpp"
#include "grist/io/vtk_writer.hpp"
#include "grist/measure/measurement_types.hpp"
#include "grist/sim/simulation.hpp"

namespace grist {

namespace {

class ContactForces final : public Measurement {
 public:
  using Measurement::Measurement;
  nlohmann::json evaluate(const Simulation& sim, MeasureFiles& files) const override {
    const std::vector<ContactRecord> all = sim.contactRecords();
    std::vector<ContactForceSample> samples;
    std::vector<std::array<Vec3, 2>> lines;
    VtkArray force{"force", 1, {}, {}}, vec{"force_vector", 3, {}, {}}, wall{"wall", 1, {}, {}};
    for (const auto& c : all) {
      const double fn = dot(c.force, c.normal);
      samples.push_back({c.point, c.normal, fn});
      lines.push_back({c.from, c.to});
      force.f64.push_back(fn);
      vec.f64.insert(vec.f64.end(), {c.force.x, c.force.y, c.force.z});
      wall.i64.push_back(c.wall ? 1 : 0);
    }
    const ContactForceStats st = contactForceStats(samples, sim.scenario().gravity, spec().bins);
    nlohmann::json r = {{"unit", "N"},
                        {"count", st.count},
                        {"std", st.std},
                        {"max", st.max},
                        {"strong_fraction", st.strongFraction},
                        {"histogram", {{"edges", st.histogramEdges}, {"counts", st.histogram}}},
                        {"orientation",
                         {{"edges_deg", st.orientationEdgesDeg},
                          {"all", st.orientationAll},
                          {"strong", st.orientationStrong}}}};
    if (st.count == 0) r.update(nothingMeasured("no contact carries a force"));
    else r["value"] = st.mean;
    if (spec().vtk && files.enabled()) {
      const std::string name = spec().name + "_forces.vtp";
      files.writeFile(name, vtkLines(lines, {force, vec, wall}));
      r["vtk"] = "measurements/" + name;
    }
    return r;
  }
};

}  // namespace

std::unique_ptr<Measurement> makeContactForces(const MeasureSpec& s, const Simulation&) {
  return std::make_unique<ContactForces>(s);
}

}  // namespace grist

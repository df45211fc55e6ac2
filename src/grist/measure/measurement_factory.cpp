#include <map>

#include "grist/core/error.hpp"
#include "grist/measure/measurement_types.hpp"

namespace grist {

std::unique_ptr<Measurement> makeMeasurement(const MeasureSpec& spec, const Simulation& sim) {
  using Factory = std::unique_ptr<Measurement> (*)(const MeasureSpec&, const Simulation&);
  static const std::map<std::string, Factory> factories = {
      {"packing_fraction", makePackingFraction},
      {"bulk_density", makeBulkDensity},
      {"bed_height", makeBedHeight},
      {"repose_angle", makeReposeAngle},
      {"dynamic_repose_angle", makeDynamicReposeAngle},
      {"discharge", makeDischarge},
      {"restitution", makeRestitution},
      {"sliding_angle", makeSlidingAngle},
      {"force_displacement", makeForceDisplacement},
      {"contact_forces", makeContactForces},
      {"product_size", makeProductSize},
  };
  const auto it = factories.find(spec.type);
  // parseMeasure accepts only measurementTypes(); each has a factory.
  if (it == factories.end()) throw Error(spec.where, "a measurement type grist knows", spec.type);
  return it->second(spec, sim);
}

}  // namespace grist

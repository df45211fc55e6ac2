// What a finished study says (calibration.json, response_surfaces.csv;
// docs/calibrate.md, "Results"): the objective at each point, the best
// point, per target the full quadratic response surface with its F test
// and Sobol indices, and the optimum of the surrogate objective in the box.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "grist/calibrate/study_spec.hpp"

namespace grist::calibrate {

struct StudyResults {
  nlohmann::json calibration;   ///< calibration.json
  std::string surfacesCsv;      ///< response_surfaces.csv
};

/// `points` are the unit points of the study in order, `measured[p]` the
/// mean of each target at point p (NaN: none).
StudyResults analyseStudy(const StudySpec& spec, const std::vector<UnitPoint>& points,
                          const std::vector<std::vector<double>>& measured);

}  // namespace grist::calibrate

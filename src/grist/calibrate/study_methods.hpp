// The adaptive methods of a study (`method: {type: optimise}` and
// `{type: bayesian}`, docs/calibrate_methods.md): they ask the study runner
// for batches of points as they go, instead of a design fixed in advance.
// Each returns the section it adds to calibration.json and the points it
// measured, in order, for the response surfaces of analyseStudy. A resumed
// study asks for the same batches in the same order, and the runner
// answers the runs it already has from the study folder.
#pragma once
#include <nlohmann/json.hpp>
#include <vector>

#include "grist/calibrate/designs.hpp"
#include "grist/calibrate/study_runner.hpp"
#include "grist/calibrate/study_spec.hpp"

namespace grist::calibrate {

struct MethodOutcome {
  nlohmann::json section;                      ///< calibration.json "optimise" or "bayesian"
  std::vector<UnitPoint> points;               ///< every point measured, in order
  std::vector<std::vector<double>> measured;   ///< their mean target values
};

/// NLopt over the study's parameters (optimise.hpp): best point in the
/// parameters' units, misfit, measured targets, stop reason, history.
MethodOutcome runOptimiseMethod(const StudySpec& spec, StudyRunner& runner);

/// Gaussian-process surrogate posterior, refined (bayesian.hpp): per
/// parameter the posterior mean, standard deviation and 95 % credible
/// interval in its own units, the correlation matrix, a posterior sample,
/// and each round's intervals.
MethodOutcome runBayesianMethod(const StudySpec& spec, StudyRunner& runner);

}  // namespace grist::calibrate

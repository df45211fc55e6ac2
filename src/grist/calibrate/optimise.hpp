// Derivative-free minimisation of the weighted misfit between simulated and
// lab targets over the unit box, with NLopt (docs/calibrate_methods.md):
// BOBYQA (Powell 2009), Nelder-Mead, or a global controlled random search
// (CRS2 with local mutation) polished by BOBYQA. Every point goes through a
// BatchMeasure; a resumed study answers the points it already has.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "grist/calibrate/batch_measure.hpp"

namespace grist::calibrate {

enum class OptimiseAlgorithm { Bobyqa, NelderMead, Global };

/// "bobyqa", "nelder_mead" or "global"; anything else is a grist::Error on key `key`.
OptimiseAlgorithm optimiseAlgorithmFromName(const std::string& name, const std::string& key = "method.algorithm");
std::string optimiseAlgorithmName(OptimiseAlgorithm a);

/// What a target with no value (NaN) adds to the misfit: w_t * kMissingTargetPenalty,
/// as if it had missed by 10 uncertainties. Finite, so the optimiser's model stays usable.
inline constexpr double kMissingTargetPenalty = 100.0;

struct OptimiseOptions {
  OptimiseAlgorithm algorithm = OptimiseAlgorithm::Bobyqa;
  int maxRuns = 100;           ///< evaluations in all (resumed ones included), >= 1
  double xtolRel = 1e-4;       ///< stop when a step changes every coordinate by less than this (relative); 0 = off
  double ftolAbs = 1e-6;       ///< stop when a step changes the misfit by less than this; 0 = off
  std::vector<double> start;   ///< unit-cube start point; empty = the box centre
  std::uint64_t seed = 1;      ///< nlopt::srand for the global stage (resume follows the same path)
  double globalShare = 0.7;    ///< `global`: the share of max_runs for CRS2 before the BOBYQA polish
};

/// Throws grist::Error (key "method.<name>") for a budget < 1, negative or
/// non-finite tolerances, or a start point of the wrong size or outside [0,1].
void checkOptimiseOptions(const OptimiseOptions& options, std::size_t dimension);

/// sum_t w_t ((y_t - value_t) / u_t)^2, a NaN y_t adding w_t * kMissingTargetPenalty.
double weightedMisfit(const std::vector<double>& values, const std::vector<Target>& targets);

struct OptimiseEvaluation {
  std::vector<double> point;   ///< unit cube
  std::vector<double> values;  ///< one per target (NaN where the run gave none)
  double misfit = 0;
};

enum class OptimiseStop { XtolRel, FtolAbs, MaxRuns, Converged, Roundoff, Failure };
std::string optimiseStopName(OptimiseStop s);  ///< "xtol_rel", "ftol_abs", "max_runs", "roundoff", "failure"

struct OptimiseResult {
  std::vector<double> bestPoint;
  double bestMisfit = 0;
  std::vector<double> bestValues;
  int runsUsed = 0;      ///< evaluations in the history (resumed included)
  int runsMeasured = 0;  ///< points sent to BatchMeasure in this call
  OptimiseStop stop = OptimiseStop::Failure;
  std::vector<OptimiseEvaluation> history;  ///< every evaluation, in order
};

/// Minimises weightedMisfit over [0,1]^dimension. Points found (bit for bit)
/// in `resume` are answered from it, so a study killed and restarted with
/// the same options retraces its path and measures only the new points; a
/// point the optimiser asks for twice is measured once. An exception thrown
/// by `measure` propagates (after NLopt has been stopped).
OptimiseResult optimise(std::size_t dimension, const std::vector<Target>& targets, const BatchMeasure& measure,
                        const OptimiseOptions& options, const std::vector<OptimiseEvaluation>& resume = {});

}  // namespace grist::calibrate

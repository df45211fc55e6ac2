#include "grist/calibrate/optimise.hpp"

#include "grist/calibrate/objective.hpp"

#include <cmath>
#include <exception>
#include <fmt/format.h>
#include <map>
#include <nlopt.hpp>

#include "grist/core/error.hpp"

namespace grist::calibrate {

OptimiseAlgorithm optimiseAlgorithmFromName(const std::string& name, const std::string& key) {
  if (name == "bobyqa") return OptimiseAlgorithm::Bobyqa;
  if (name == "nelder_mead") return OptimiseAlgorithm::NelderMead;
  if (name == "global") return OptimiseAlgorithm::Global;
  throw Error(SourceLocation{"", 0, key}, "one of bobyqa, nelder_mead, global", fmt::format("'{}'", name));
}

std::string optimiseAlgorithmName(OptimiseAlgorithm a) {
  switch (a) {
    case OptimiseAlgorithm::Bobyqa: return "bobyqa";
    case OptimiseAlgorithm::NelderMead: return "nelder_mead";
    case OptimiseAlgorithm::Global: return "global";
  }
  return "?";
}

std::string optimiseStopName(OptimiseStop s) {
  switch (s) {
    case OptimiseStop::XtolRel: return "xtol_rel";
    case OptimiseStop::FtolAbs: return "ftol_abs";
    case OptimiseStop::MaxRuns: return "max_runs";
    case OptimiseStop::Converged: return "converged";
    case OptimiseStop::Roundoff: return "roundoff";
    case OptimiseStop::Failure: return "failure";
  }
  return "?";
}

void checkOptimiseOptions(const OptimiseOptions& o, std::size_t dimension) {
  if (dimension == 0) throw Error(SourceLocation{"", 0, "parameters"}, "one parameter at least", "none");
  if (o.maxRuns < 1)
    throw Error(SourceLocation{"", 0, "method.max_runs"}, "an integer >= 1", fmt::format("{}", o.maxRuns));
  if (!(std::isfinite(o.xtolRel) && o.xtolRel >= 0))
    throw Error(SourceLocation{"", 0, "method.xtol_rel"}, "a finite number >= 0", fmt::format("{}", o.xtolRel));
  if (!(std::isfinite(o.ftolAbs) && o.ftolAbs >= 0))
    throw Error(SourceLocation{"", 0, "method.ftol_abs"}, "a finite number >= 0", fmt::format("{}", o.ftolAbs));
  if (!(o.globalShare > 0 && o.globalShare <= 1))
    throw Error(SourceLocation{"", 0, "method.global_share"}, "a number in (0, 1]", fmt::format("{}", o.globalShare));
  if (!o.start.empty()) {
    if (o.start.size() != dimension)
      throw Error(SourceLocation{"", 0, "method.start"}, fmt::format("{} values, one per parameter", dimension),
                  fmt::format("{}", o.start.size()));
    for (double s : o.start)
      if (!(s >= 0 && s <= 1))
        throw Error(SourceLocation{"", 0, "method.start"}, "values inside the parameter ranges",
                    "a value outside them", "the caller maps start into the unit cube");
  }
}

double weightedMisfit(const std::vector<double>& values, const std::vector<Target>& targets) {
  double f = 0;
  for (std::size_t t = 0; t < targets.size(); ++t) {
    // A missing value costs as if it had missed by 10 uncertainties.
    f += std::isnan(values[t]) ? targets[t].weight * kMissingTargetPenalty : weightedSquare(values[t], targets[t]);
  }
  return f;
}

namespace {

// The objective NLopt sees: looks a point up in the resumed/earlier
// evaluations, else measures it; appends every call to the history.
struct Objective {
  const std::vector<Target>& targets;
  const BatchMeasure& measure;
  int maxRuns;
  std::map<std::vector<double>, OptimiseEvaluation> known;  // exact point -> evaluation
  OptimiseResult& result;
  std::exception_ptr error;
  bool budgetHit = false;

  double operator()(const std::vector<double>& x) {
    if (static_cast<int>(result.history.size()) >= maxRuns) {
      budgetHit = true;
      throw nlopt::forced_stop();
    }
    auto it = known.find(x);
    if (it == known.end()) {
      std::vector<std::vector<double>> rows;
      try {
        rows = measureChecked(measure, {x}, targets.size(), "optimise");
      } catch (...) {
        error = std::current_exception();
        throw nlopt::forced_stop();
      }
      ++result.runsMeasured;
      OptimiseEvaluation e{x, rows[0], weightedMisfit(rows[0], targets)};
      it = known.emplace(x, std::move(e)).first;
    }
    result.history.push_back(it->second);
    return it->second.misfit;
  }
};

double callObjective(const std::vector<double>& x, std::vector<double>& /*grad: derivative-free*/, void* data) {
  return (*static_cast<Objective*>(data))(x);
}

OptimiseStop stopOf(nlopt::result r) {
  switch (r) {
    case nlopt::XTOL_REACHED: return OptimiseStop::XtolRel;
    case nlopt::FTOL_REACHED: return OptimiseStop::FtolAbs;
    case nlopt::MAXEVAL_REACHED: return OptimiseStop::MaxRuns;
    case nlopt::SUCCESS: return OptimiseStop::Converged;
    case nlopt::ROUNDOFF_LIMITED: return OptimiseStop::Roundoff;
    default: return OptimiseStop::Failure;
  }
}

// One NLopt stage from x (updated in place) with `budget` evaluations.
OptimiseStop runStage(nlopt::algorithm algorithm, std::size_t d, std::vector<double>& x, int budget,
                      const OptimiseOptions& o, Objective& objective, double initialStep) {
  nlopt::opt opt(algorithm, static_cast<unsigned>(d));
  opt.set_lower_bounds(std::vector<double>(d, 0.0));
  opt.set_upper_bounds(std::vector<double>(d, 1.0));
  opt.set_min_objective(callObjective, &objective);
  opt.set_maxeval(budget);
  if (o.xtolRel > 0) opt.set_xtol_rel(o.xtolRel);
  if (o.ftolAbs > 0) opt.set_ftol_abs(o.ftolAbs);
  if (initialStep > 0) opt.set_initial_step(initialStep);
  double f = 0;
  try {
    return stopOf(opt.optimize(x, f));
  } catch (const nlopt::forced_stop&) {
  } catch (const nlopt::roundoff_limited&) {
    return OptimiseStop::Roundoff;
  } catch (const std::runtime_error&) {  // NLOPT_FAILURE
    if (objective.error) std::rethrow_exception(objective.error);
    return OptimiseStop::Failure;
  }
  if (objective.error) std::rethrow_exception(objective.error);
  return objective.budgetHit ? OptimiseStop::MaxRuns : OptimiseStop::Failure;
}

}  // namespace

OptimiseResult optimise(std::size_t dimension, const std::vector<Target>& targets, const BatchMeasure& measure,
                        const OptimiseOptions& options, const std::vector<OptimiseEvaluation>& resume) {
  checkTargets(targets);
  checkOptimiseOptions(options, dimension);
  OptimiseResult result;
  Objective objective{targets, measure, options.maxRuns, {}, result, nullptr, false};
  for (const OptimiseEvaluation& e : resume) {
    if (e.point.size() != dimension || e.values.size() != targets.size())
      throw Error(SourceLocation{"", 0, "resume"}, fmt::format("points of {} coordinates with {} values", dimension,
                                                               targets.size()),
                  fmt::format("{} coordinates with {} values", e.point.size(), e.values.size()));
    // The misfit is recomputed: targets may have been corrected since.
    objective.known.emplace(e.point, OptimiseEvaluation{e.point, e.values, weightedMisfit(e.values, targets)});
  }
  std::vector<double> x = options.start.empty() ? std::vector<double>(dimension, 0.5) : options.start;

  switch (options.algorithm) {
    case OptimiseAlgorithm::Bobyqa:
      result.stop = runStage(nlopt::LN_BOBYQA, dimension, x, options.maxRuns, options, objective, 0);
      break;
    case OptimiseAlgorithm::NelderMead:
      result.stop = runStage(nlopt::LN_NELDERMEAD, dimension, x, options.maxRuns, options, objective, 0);
      break;
    case OptimiseAlgorithm::Global: {
      // CRS2-LM (Kaelo & Ali 2006): derivative-free, bounded, a population
      // that tolerates the scatter of DEM responses; seeded for a retraceable path.
      nlopt::srand(options.seed);
      const int globalRuns = std::max(1, static_cast<int>(std::floor(options.globalShare * options.maxRuns)));
      result.stop = runStage(nlopt::GN_CRS2_LM, dimension, x, globalRuns, options, objective, 0);
      const int left = options.maxRuns - static_cast<int>(result.history.size());
      if (left > 0 && !result.history.empty()) {
        // BOBYQA polish from the best point of the global stage, small first steps.
        const OptimiseEvaluation* best = &result.history.front();
        for (const OptimiseEvaluation& e : result.history)
          if (e.misfit < best->misfit) best = &e;
        x = best->point;
        objective.budgetHit = false;
        result.stop = runStage(nlopt::LN_BOBYQA, dimension, x, left, options, objective, 0.05);
      }
      break;
    }
  }

  result.runsUsed = static_cast<int>(result.history.size());
  if (result.history.empty()) return result;
  const OptimiseEvaluation* best = &result.history.front();
  for (const OptimiseEvaluation& e : result.history)
    if (e.misfit < best->misfit) best = &e;  // first of equals: a deterministic choice
  result.bestPoint = best->point;
  result.bestMisfit = best->misfit;
  result.bestValues = best->values;
  return result;
}

}  // namespace grist::calibrate

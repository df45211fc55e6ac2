#include "grist/calibrate/study_methods.hpp"

#include <cmath>

#include "grist/calibrate/bayesian.hpp"
#include "grist/calibrate/optimise.hpp"
#include "grist/core/error.hpp"

namespace grist::calibrate {

namespace {

nlohmann::json byName(const std::vector<std::string>& names, const std::vector<double>& v) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < names.size(); ++i) j[names[i]] = std::isfinite(v[i]) ? nlohmann::json(v[i]) : nlohmann::json();
  return j;
}

std::vector<std::string> parameterPaths(const StudySpec& spec) {
  std::vector<std::string> p;
  for (const auto& q : spec.parameters) p.push_back(q.path);
  return p;
}

std::vector<std::string> targetLabels(const StudySpec& spec) {
  std::vector<std::string> t;
  for (const auto& q : spec.targets) t.push_back(q.label());
  return t;
}

/// The runner as the optimisers' callback, recording what it measured.
BatchMeasure recording(StudyRunner& runner, MethodOutcome& out) {
  return [&runner, &out](const std::vector<std::vector<double>>& points) {
    std::vector<std::vector<double>> m = runner.measure(points);
    for (std::size_t k = 0; k < points.size(); ++k) {
      out.points.push_back(points[k]);
      out.measured.push_back(m[k]);
    }
    return m;
  };
}

/// An option's error (key "method.<name>", no file) re-thrown at the study.
template <class F>
void atStudy(const StudySpec& spec, F&& f) {
  try {
    f();
  } catch (const Error& e) {
    if (!e.where().file.empty()) throw;
    throw Error(SourceLocation{spec.file, 0, e.where().key}, e.expected(), e.found());
  }
}

}  // namespace

MethodOutcome runOptimiseMethod(const StudySpec& spec, StudyRunner& runner) {
  MethodOutcome out;
  const StudyMethod& m = spec.method;
  OptimiseOptions o;
  o.algorithm = optimiseAlgorithmFromName(m.algorithm);
  o.maxRuns = m.maxRuns;
  o.xtolRel = m.xtolRel;
  o.ftolAbs = m.ftolAbs;
  o.seed = m.seed;
  if (!m.start.empty()) o.start = spec.unitOf(m.start);
  const std::size_t d = spec.parameters.size();
  atStudy(spec, [&] { checkOptimiseOptions(o, d); });
  const OptimiseResult r = optimise(d, spec.labValues(), recording(runner, out), o);
  const auto paths = parameterPaths(spec);
  const auto labels = targetLabels(spec);
  nlohmann::json& j = out.section;
  j["algorithm"] = optimiseAlgorithmName(o.algorithm);
  j["stopped_by"] = optimiseStopName(r.stop);
  j["runs_used"] = r.runsUsed;
  j["best"] = {{"parameters", byName(paths, spec.values(r.bestPoint))},
               {"measured", byName(labels, r.bestValues)},
               {"misfit", r.bestMisfit}};
  for (const OptimiseEvaluation& e : r.history)
    j["history"].push_back({{"parameters", byName(paths, spec.values(e.point))},
                            {"measured", byName(labels, e.values)},
                            {"misfit", e.misfit}});
  return out;
}

MethodOutcome runBayesianMethod(const StudySpec& spec, StudyRunner& runner) {
  MethodOutcome out;
  const StudyMethod& m = spec.method;
  BayesianOptions o;
  o.initialPoints = m.initialPoints;
  o.batch = m.batch;
  o.maxPoints = m.maxPoints;
  o.tolerance = m.tolerance;
  o.posteriorSamples = m.posteriorSamples;
  o.seed = m.seed;
  const std::size_t d = spec.parameters.size();
  atStudy(spec, [&] { checkBayesianOptions(o, d); });
  const BayesianResult r = bayesianCalibrate(d, spec.labValues(), recording(runner, out), o);
  const auto paths = parameterPaths(spec);
  const PosteriorSummary& post = r.posterior;
  nlohmann::json& j = out.section;
  j["stopped_by"] = r.stop;
  j["points"] = r.data.size();
  j["effective_sample_size"] = post.effectiveSampleSize;
  // Quantiles map through the (monotone) unit-to-value map exactly; mean
  // and standard deviation are those of the sample in the parameters' units.
  std::vector<std::vector<double>> sample;
  for (const auto& u : post.sample) sample.push_back(spec.values(u));
  for (std::size_t i = 0; i < d; ++i) {
    double mean = 0, var = 0;
    for (const auto& v : sample) mean += v[i];
    mean /= static_cast<double>(sample.size());
    for (const auto& v : sample) var += (v[i] - mean) * (v[i] - mean);
    var /= static_cast<double>(sample.size() > 1 ? sample.size() - 1 : 1);
    j["posterior"][paths[i]] = {{"mean", mean},
                                {"sd", std::sqrt(var)},
                                {"lower_95", spec.parameters[i].valueAt(post.lower95[i])},
                                {"upper_95", spec.parameters[i].valueAt(post.upper95[i])}};
  }
  j["correlation"] = post.correlation;
  const auto labels = targetLabels(spec);
  for (std::size_t t = 0; t < r.surrogates.size() && t < labels.size(); ++t) {
    const GpHyperparameters& h = r.surrogates[t];
    j["surrogates"][labels[t]] = {{"length_scales", byName(paths, h.lengthScales)},
                                  {"signal_variance", h.signalVariance},
                                  {"noise_variance", h.noiseVariance}};
  }
  j["sample"] = sample;
  for (const BayesianRound& round : r.rounds) {
    nlohmann::json lo = nlohmann::json::object(), hi = nlohmann::json::object();
    for (std::size_t i = 0; i < d; ++i) {
      lo[paths[i]] = spec.parameters[i].valueAt(round.lower95[i]);
      hi[paths[i]] = spec.parameters[i].valueAt(round.upper95[i]);
    }
    j["rounds"].push_back({{"new_points", round.points.size()},
                           {"total_points", round.totalPoints},
                           {"lower_95", lo},
                           {"upper_95", hi},
                           {"effective_sample_size", round.effectiveSampleSize}});
  }
  return out;
}

}  // namespace grist::calibrate

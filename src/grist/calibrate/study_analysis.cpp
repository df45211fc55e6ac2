#include "grist/calibrate/study_analysis.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "grist/calibrate/objective.hpp"
#include "grist/calibrate/response_surface.hpp"

namespace grist::calibrate {

namespace {

nlohmann::json byName(const std::vector<std::string>& names, const std::vector<double>& v) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < names.size(); ++i) j[names[i]] = std::isnan(v[i]) ? nlohmann::json() : nlohmann::json(v[i]);
  return j;
}

std::vector<double> codedOf(const UnitPoint& u) {
  std::vector<double> x;
  for (double c : u) x.push_back(StudyParameter::coded(c));
  return x;
}

}  // namespace

StudyResults analyseStudy(const StudySpec& spec, const std::vector<UnitPoint>& points,
                          const std::vector<std::vector<double>>& measured) {
  std::vector<std::string> paths, labels;
  for (const auto& p : spec.parameters) paths.push_back(p.path);
  for (const auto& t : spec.targets) labels.push_back(t.label());
  const std::vector<LabValue> lab = spec.labValues();
  const std::vector<double> objective = objectiveValues(measured, lab, spec.objective);
  StudyResults out;
  nlohmann::json& j = out.calibration;
  j["objective"] = spec.objective == ObjectiveKind::Multiplicative ? "multiplicative" : "weighted_squares";
  std::optional<std::size_t> best;
  for (std::size_t p = 0; p < points.size(); ++p) {
    j["points"].push_back({{"point", p},
                           {"parameters", byName(paths, spec.values(points[p]))},
                           {"measured", byName(labels, measured[p])},
                           {"objective", std::isnan(objective[p]) ? nlohmann::json() : nlohmann::json(objective[p])}});
    if (!std::isnan(objective[p]) && (!best || objective[p] < objective[*best])) best = p;
  }
  j["best_point"] = best ? j["points"][*best] : nlohmann::json();

  // One surface per target, over the points with a value.
  std::vector<std::optional<ResponseSurface>> surfaces;
  const std::vector<std::string> terms = quadraticTermNames(paths);
  out.surfacesCsv = "target,term,coefficient,standard_error\n";
  for (std::size_t t = 0; t < spec.targets.size(); ++t) {
    std::vector<std::vector<double>> x;
    std::vector<double> y;
    for (std::size_t p = 0; p < points.size(); ++p)
      if (!std::isnan(measured[p][t])) x.push_back(codedOf(points[p])), y.push_back(measured[p][t]);
    nlohmann::json s{{"target", labels[t]}, {"lab_value", spec.targets[t].value}, {"terms", terms}};
    try {
      if (x.empty()) throw std::invalid_argument("no point has a value");
      const ResponseSurface rs = fitQuadratic(x, y);
      const SobolIndices si = sobolIndices(rs);
      const auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
      nlohmann::json se = nlohmann::json::array();
      for (double v : rs.standardErrors) se.push_back(num(v));
      s["coefficients"] = rs.coefficients;
      s["standard_errors"] = se;
      s["observations"] = rs.observations;
      s["r_squared"] = num(rs.rSquared);
      s["adjusted_r_squared"] = num(rs.adjustedRSquared);
      s["f_statistic"] = std::isinf(rs.fStatistic) ? nlohmann::json("inf") : num(rs.fStatistic);
      s["f_dof"] = {static_cast<int>(terms.size()) - 1, rs.residualDof};
      s["p_value"] = num(rs.pValue);
      s["sobol_first_order"] = byName(paths, si.firstOrder);
      s["sobol_total"] = byName(paths, si.total);
      for (std::size_t c = 0; c < terms.size(); ++c)
        out.surfacesCsv += fmt::format("{},{},{},{}\n", labels[t], terms[c], rs.coefficients[c],
                                       std::isnan(rs.standardErrors[c]) ? std::string() : fmt::format("{}", rs.standardErrors[c]));
      surfaces.push_back(rs);
    } catch (const std::invalid_argument& e) {
      s["error"] = e.what();
      surfaces.push_back(std::nullopt);
    }
    j["surfaces"].push_back(s);
  }

  // The surrogate optimum: the objective of the surfaces' predictions on a
  // dense grid over the box (about 2e5 points), its smallest value.
  const bool all = !surfaces.empty() && std::all_of(surfaces.begin(), surfaces.end(), [](const auto& s) { return s.has_value(); });
  if (!all) {
    j["surrogate_optimum"] = nullptr;
    return out;
  }
  const int k = static_cast<int>(spec.parameters.size());
  const int n = std::clamp(static_cast<int>(std::floor(std::pow(2e5, 1.0 / k))), 3, 401);
  const std::vector<UnitPoint> grid = gridDesign(std::vector<int>(static_cast<std::size_t>(k), n));
  std::vector<std::vector<double>> predicted;
  predicted.reserve(grid.size());
  for (const UnitPoint& u : grid) {
    const std::vector<double> x = codedOf(u);
    std::vector<double> y;
    for (const auto& s : surfaces) y.push_back(s->predict(x));
    predicted.push_back(y);
  }
  const std::vector<double> o = objectiveValues(predicted, lab, spec.objective);
  std::size_t arg = 0;
  for (std::size_t g = 1; g < o.size(); ++g)
    if (o[g] < o[arg]) arg = g;
  j["surrogate_optimum"] = {{"parameters", byName(paths, spec.values(grid[arg]))},
                            {"predicted", byName(labels, predicted[arg])},
                            {"objective", o[arg]},
                            {"grid_levels", n}};
  return out;
}

}  // namespace grist::calibrate

#include "fit_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "grist/breakage/compression_tests.hpp"
#include "grist/breakage/fracture_energy_fit.hpp"
#include "grist/breakage/median_energy_fit.hpp"
#include "grist/breakage/t10_fit.hpp"
#include "grist/core/error.hpp"
#include "grist/io/atomic_file.hpp"
#include "grist/io/csv_reader.hpp"
#include "plot_command.hpp"

namespace fs = std::filesystem;

namespace grist {

namespace {

nlohmann::json toJson(const FittedParameter& p) {
  return {{"value", p.value}, {"standard_error", p.standardError}, {"ci95", {p.lower, p.upper}}};
}

std::string outputFolder(const std::string& file, const std::string& out) {
  if (!out.empty()) return out;
  const fs::path p(file);
  return (p.parent_path() / (p.stem().string() + "_fit")).string();
}

std::vector<double> parseEdges(const std::string& text) {
  std::vector<double> edges;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !(v >= 0) || !std::isfinite(v) || (!edges.empty() && !(v > edges.back())))
      throw Error(SourceLocation{"command line", 0, "--classes"},
                  "increasing size edges in m separated by commas, e.g. 4e-3,4.5e-3,5e-3", "'" + text + "'");
    edges.push_back(v);
  }
  if (edges.size() < 2)
    throw Error(SourceLocation{"command line", 0, "--classes"}, "at least two size edges", "'" + text + "'");
  return edges;
}

struct SizeClass {
  std::optional<double> moisture;
  double size = 0;  ///< representative size: the midpoint of its edges, or the one size
  double lo = 0, hi = 0;
  std::vector<const CompressionTest*> tests;
};

}  // namespace

int runFitBreakage(const FitBreakageRequest& rq) {
  if (!(rq.dropFraction > 0 && rq.dropFraction < 1))
    throw Error(SourceLocation{"command line", 0, "--drop-fraction"}, "a fraction between 0 and 1",
                fmt::format("{}", rq.dropFraction));
  const std::vector<CompressionTest> tests = readCompressionTests(rq.file, rq.dropFraction);
  const std::vector<double> edges = rq.classes.empty() ? std::vector<double>{} : parseEdges(rq.classes);
  // Classes keyed by (moisture, size class); a moisture column splits them.
  std::map<std::pair<double, double>, SizeClass> classes;
  for (const auto& t : tests) {
    SizeClass c;
    c.moisture = t.moisture;
    if (edges.empty()) {
      c.size = c.lo = c.hi = t.size;
    } else {
      const auto it = std::upper_bound(edges.begin(), edges.end(), t.size);
      if (it == edges.begin() || it == edges.end())
        throw Error(SourceLocation{rq.file, t.line, "size"},
                    fmt::format("a size inside the --classes edges {} to {} m", edges.front(), edges.back()),
                    fmt::format("{} m", t.size));
      c.lo = *(it - 1), c.hi = *it, c.size = 0.5 * (c.lo + c.hi);
    }
    auto& slot = classes[{t.moisture.value_or(-INFINITY), c.size}];
    if (slot.tests.empty()) slot = c;
    slot.tests.push_back(&t);
  }
  nlohmann::json classJson = nlohmann::json::array();
  std::string csv =
      "moisture,size,size_min,size_max,n,e50,e50_se,e50_ci_low,e50_ci_high,sigma,sigma_se,sigma_ci_low,sigma_ci_high,"
      "r2,trunc_e50,trunc_sigma,trunc_e_max,trunc_r2\n";
  // Per moisture: the class sizes and medians for the size model.
  std::map<double, std::pair<std::vector<double>, std::vector<double>>> medians;
  std::map<double, std::vector<double>> sigmas;
  for (const auto& [key, c] : classes) {
    if (c.tests.size() < 3)
      throw Error(SourceLocation{rq.file, c.tests.front()->line, "size"},
                  "at least 3 tests in every size class (a fit of 2 parameters)",
                  fmt::format("{} test(s) of size {:.6g} m{}", c.tests.size(), c.size,
                              c.moisture ? fmt::format(" at moisture {}", *c.moisture) : ""));
    std::vector<double> e;
    for (const auto* t : c.tests) e.push_back(t->specificEnergy);
    const FractureEnergyFit ln = fitLogNormal(e), tr = fitTruncatedLogNormal(e);
    nlohmann::json j = {{"size", c.size},
                        {"size_range", {c.lo, c.hi}},
                        {"moisture", c.moisture ? nlohmann::json(*c.moisture) : nlohmann::json()},
                        {"n", ln.n},
                        {"specific_energies", ln.energies},
                        {"plotting_positions", ln.positions},
                        {"lognormal",
                         {{"e50", toJson(ln.e50)},
                          {"sigma", toJson(ln.sigma)},
                          {"r2", ln.rSquared},
                          {"converged", ln.converged},
                          {"interval_method", "bootstrap percentile, 200 resamples"},
                          {"regression", {{"e50", toJson(ln.e50Regression)}, {"sigma", toJson(ln.sigmaRegression)}}}}},
                        {"truncated",
                         {{"e50", toJson(tr.e50)},
                          {"sigma", toJson(tr.sigma)},
                          {"e_max", toJson(tr.eMax)},
                          {"e_max_factor", toJson(tr.eMaxFactor)},
                          {"r2", tr.rSquared},
                          {"converged", tr.converged}}}};
    classJson.push_back(j);
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
                       c.moisture ? fmt::format("{}", *c.moisture) : "", c.size, c.lo, c.hi, ln.n, ln.e50.value,
                       ln.e50.standardError, ln.e50.lower, ln.e50.upper, ln.sigma.value, ln.sigma.standardError,
                       ln.sigma.lower, ln.sigma.upper, ln.rSquared, tr.e50.value, tr.sigma.value, tr.eMax.value,
                       tr.rSquared);
    medians[key.first].first.push_back(c.size);
    medians[key.first].second.push_back(ln.e50.value);
    sigmas[key.first].push_back(ln.sigma.value);
  }
  nlohmann::json models = nlohmann::json::array();
  std::string yaml =
      "# grist fit breakage: Tavares parameters fitted to " + fs::path(rq.file).filename().string() +
      " (docs/fit.md).\n# Paste under a particle template; the PLACEHOLDER values are not fitted: fill them in.\n";
  const MedianEnergyFitOptions opt{rq.k_p, rq.k_st, rq.e_inf, rq.d0, rq.phi};
  for (const auto& [moist, dm] : medians) {
    nlohmann::json m = {{"moisture", std::isinf(moist) ? nlohmann::json() : nlohmann::json(moist)},
                        {"k_p", rq.k_p},
                        {"k_st", rq.k_st}};
    const auto& sg = sigmas[moist];
    double sigma = 0;
    for (double s : sg) sigma += s;
    sigma /= static_cast<double>(sg.size());
    try {
      const MedianEnergyFit f = fitMedianEnergy(dm.first, dm.second, opt);
      m["e_inf"] = toJson(f.e_inf), m["d0"] = toJson(f.d0), m["phi"] = toJson(f.phi);
      m["fixed"] = {{"e_inf", f.fixed[0]}, {"d0", f.fixed[1]}, {"phi", f.fixed[2]}};
      m["r2"] = f.rSquared, m["sse"] = f.sse, m["sizes"] = dm.first, m["medians"] = dm.second;
      m["predicted"] = f.predicted, m["identifiable"] = f.identifiable, m["converged"] = f.converged;
      if (!f.note.empty()) m["note"] = f.note, fmt::print(stderr, "warning: {}\n", f.note);
      yaml += std::isinf(moist) ? "" : fmt::format("# moisture {}\n", moist);
      yaml += fmt::format(
          "breakage:\n  tavares: {{e_inf: {:.6g}, d0: {:.6g}, phi: {:.6g}, sigma: {:.6g}, k_p: {:.6g}, k_st: {:.6g}, "
          "gamma: 5}}  # sigma: mean of the classes'; gamma: PLACEHOLDER (damage, not fitted)\n"
          "  t10: {{max: 0.1}}  # PLACEHOLDER: fit it with grist fit t10 (docs/fit.md)\n"
          "  fragments: {{minimum_size: 1e-3}}  # PLACEHOLDER: the smallest fragment kept, m\n",
          f.e_inf.value, f.d0.value, f.phi.value, sigma, rq.k_p, rq.k_st);
      fmt::print("e50 model{}: e_inf {:.4g} J/kg, d0 {:.4g} m, phi {:.4g}, R^2 {:.4f}\n",
                 std::isinf(moist) ? "" : fmt::format(" (moisture {})", moist), f.e_inf.value, f.d0.value,
                 f.phi.value, f.rSquared);
    } catch (const std::invalid_argument& e) {
      m["note"] = e.what();
      fmt::print(stderr, "warning: no e50 size model: {}\n", e.what());
    }
    models.push_back(m);
  }
  const std::string dir = outputFolder(rq.file, rq.out);
  ensureDirectory(dir);
  const nlohmann::json out = {{"command", "fit breakage"},
                              {"tests", rq.file},
                              {"drop_fraction", rq.dropFraction},
                              {"units", {{"size", "m"}, {"energy", "J/kg"}, {"k", "Pa"}}},
                              {"classes", classJson},
                              {"size_model", models}};
  writeFileAtomic(fs::path(dir) / "fit.json", out.dump(2) + "\n");
  writeFileAtomic(fs::path(dir) / "classes.csv", csv);
  writeFileAtomic(fs::path(dir) / "breakage.yaml", yaml);
  fmt::print("{} classes, {} tests: {}/fit.json, classes.csv, breakage.yaml\n", classes.size(), tests.size(), dir);
  // The probability curves per class and e50 against size (python/grist_plot/breakage_fit.py); a
  // missing matplotlib is a warning, the fit's files are written either way.
  plotAfterRun(dir);
  return 0;
}

int runFitT10(const std::string& file, const std::string& outDir) {
  const CsvDocument doc = readCsv(file);
  const std::size_t ce = doc.require("energy", "specific energy in J/kg"), ct = doc.require("t10", "a fraction");
  std::vector<double> E, t;
  for (const auto& row : doc.rows) {
    E.push_back(doc.number(row, ce, "a positive specific energy in J/kg"));
    t.push_back(doc.number(row, ct, "a t10 fraction between 0 and 1"));
    if (!(E.back() > 0))
      throw Error(SourceLocation{file, row.line, fmt::format("column {} (energy)", ce + 1)},
                  "a positive specific energy in J/kg", fmt::format("{}", E.back()));
    if (!(t.back() >= 0 && t.back() <= 1))
      throw Error(SourceLocation{file, row.line, fmt::format("column {} (t10)", ct + 1)},
                  "a t10 fraction between 0 and 1", fmt::format("{}", t.back()));
  }
  if (E.size() < 3)
    throw Error(SourceLocation{file, doc.headerLine, ""}, "at least 3 tests (a fit of A and b)",
                fmt::format("{}", E.size()));
  const T10Fit f = fitT10(E, t);
  const std::string dir = outputFolder(file, outDir);
  ensureDirectory(dir);
  const nlohmann::json j = {{"command", "fit t10"},     {"tests", file},        {"model", "t10 = A (1 - exp(-b E))"},
                            {"A", toJson(f.A)},         {"b", toJson(f.b)},     {"r2", f.rSquared},
                            {"sse", f.sse},             {"converged", f.converged},
                            {"energy", E},              {"t10", t},             {"units", {{"b", "kg/J"}, {"E", "J/kg"}}}};
  writeFileAtomic(fs::path(dir) / "t10_fit.json", j.dump(2) + "\n");
  fmt::print("t10 = {:.4g} (1 - exp(-{:.4g} E)), R^2 {:.4f}: {}/t10_fit.json\n", f.A.value, f.b.value, f.rSquared, dir);
  return 0;
}

}  // namespace grist

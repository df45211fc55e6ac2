#include "grist/calibrate/study_spec.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "grist/calibrate/parameter_path.hpp"
#include "grist/core/error.hpp"
#include "grist/core/random.hpp"
#include "grist/io/yaml_reader.hpp"
#include "grist/scenario/scenario.hpp"

namespace grist::calibrate {

namespace fs = std::filesystem;

double StudyParameter::valueAt(double u) const {
  if (u <= 0) return min;
  if (u >= 1) return max;
  return log ? min * std::pow(max / min, u) : min + u * (max - min);
}

UnitPoint StudySpec::unitOf(const std::vector<double>& v) const {
  UnitPoint u;
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    const StudyParameter& p = parameters[i];
    const double t = p.log ? std::log(v[i] / p.min) / std::log(p.max / p.min) : (v[i] - p.min) / (p.max - p.min);
    u.push_back(std::clamp(t, 0.0, 1.0));
  }
  return u;
}

std::vector<double> StudySpec::values(const UnitPoint& u) const {
  std::vector<double> v;
  for (std::size_t i = 0; i < parameters.size(); ++i) v.push_back(parameters[i].valueAt(u[i]));
  return v;
}

std::string StudySpec::scenarioText(const std::vector<double>& v) const {
  YAML::Node tree = YAML::Clone(baseTree);
  for (std::size_t i = 0; i < parameters.size(); ++i) setByPath(tree, parameters[i].path, v[i]);
  if (tree["output"] && tree["output"].IsMap()) tree["output"]["plots"] = false;  // a figure per run is not wanted
  YAML::Emitter e;
  e << tree;
  return std::string(e.c_str()) + "\n";
}

std::uint64_t StudySpec::runSeed(int point, int repeat) const {
  // common: every point's repeat r shares one seed (common random numbers),
  // so the differences between points are the parameters' alone.
  const std::uint64_t stream = commonSeeds ? 0 : static_cast<std::uint64_t>(point);
  return repeatSeed(streamSeed(baseSeed, stream), static_cast<std::uint64_t>(repeat));
}

std::vector<LabValue> StudySpec::labValues() const {
  std::vector<LabValue> v;
  for (const auto& t : targets) v.push_back({t.value, t.uncertainty, t.weight});
  return v;
}

std::vector<UnitPoint> StudySpec::designPoints() const {
  const int k = static_cast<int>(parameters.size());
  const std::string& t = method.type;
  if (t == "grid") {
    std::vector<int> levels;
    for (const auto& p : parameters) levels.push_back(p.levels > 0 ? p.levels : method.levels);
    return gridDesign(levels);
  }
  if (t == "latin_hypercube") return latinHypercubeDesign(method.points, k, method.seed);
  if (t == "sobol") return sobolDesign(method.points, k);
  if (t == "box_behnken") return boxBehnkenDesign(k, method.centrePoints);
  if (t == "central_composite")
    return centralCompositeDesign(k, method.alpha == "rotatable" ? rotatableAlpha(k) : 1.0, method.centrePoints);
  return {};
}

namespace {

std::string readText(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int wholeIn(const YamlReader& r, const std::string& key, int lo, int hi, int dflt) {
  if (!r.has(key)) return dflt;
  const long long v = r.integer(key);
  if (v < lo || v > hi) r.failKey(key, fmt::format("a whole number from {} to {}", lo, hi), fmt::format("{}", v));
  return static_cast<int>(v);
}

void parseMethod(const YamlReader& m, StudySpec& s) {
  m.requireMap("the method {type, ...}");
  StudyMethod& me = s.method;
  me.type = m.choice("type", {"grid", "latin_hypercube", "sobol", "box_behnken", "central_composite", "optimise",
                               "bayesian"});
  const int k = static_cast<int>(s.parameters.size());
  if (me.type == "grid") {
    me.levels = wholeIn(m, "levels", 2, 1000, 3);
    m.finish();
  } else if (me.type == "latin_hypercube" || me.type == "sobol") {
    if (!m.has("points")) m.failKey("points", "the number of points", "none");
    me.points = wholeIn(m, "points", 1, 100000, 0);
    if (me.type == "latin_hypercube") {
      me.seed = s.baseSeed;
      if (m.has("seed")) {
        const long long v = m.integer("seed");
        if (v < 0) m.failKey("seed", "a whole number 0 or more", fmt::format("{}", v));
        me.seed = static_cast<std::uint64_t>(v);
      }
    } else if (k > kSobolMaxDimensions) {
      m.failKey("type", fmt::format("sobol with at most {} parameters", kSobolMaxDimensions),
                fmt::format("{} parameters", k));
    }
    m.finish();
  } else if (me.type == "box_behnken") {
    if (k < 3 || k > 7) m.failKey("type", "box_behnken with 3 to 7 parameters", fmt::format("{} parameters", k));
    me.centrePoints = wholeIn(m, "center_points", 0, 100, 3);
    m.finish();
  } else if (me.type == "central_composite") {
    if (k < 2 || k > 10) m.failKey("type", "central_composite with 2 to 10 parameters", fmt::format("{} parameters", k));
    me.alpha = m.choice("alpha", {"face", "rotatable"}, "face");
    me.centrePoints = wholeIn(m, "center_points", 0, 100, 1);
    m.finish();
  } else if (me.type == "optimise") {
    me.algorithm = m.choice("algorithm", {"bobyqa", "nelder_mead", "global"}, "bobyqa");
    me.maxRuns = wholeIn(m, "max_runs", 1, 1000000, 100);
    me.xtolRel = m.nonNegative("xtol_rel", 1e-4);
    me.ftolAbs = m.nonNegative("ftol_abs", 1e-6);
    me.seed = s.baseSeed;
    if (m.has("seed")) {
      const long long v = m.integer("seed");
      if (v < 0) m.failKey("seed", "a whole number 0 or more", fmt::format("{}", v));
      me.seed = static_cast<std::uint64_t>(v);
    }
    if (m.has("start")) {
      const YamlReader st = m.child("start");
      me.start = st.asNumbers();
      if (me.start.size() != s.parameters.size())
        st.fail(fmt::format("one start value per parameter ({})", s.parameters.size()),
                fmt::format("{} values", me.start.size()));
      for (std::size_t i = 0; i < me.start.size(); ++i) {
        const StudyParameter& p = s.parameters[i];
        if (!(me.start[i] >= p.min && me.start[i] <= p.max))
          st.item(i).fail(fmt::format("a value of {} within its range [{}, {}]", p.path, p.min, p.max),
                          fmt::format("{}", me.start[i]));
      }
    }
    m.finish();
  } else {  // bayesian
    const int k2 = std::max(2, 5 * k);
    me.initialPoints = wholeIn(m, "initial_points", 2, 100000, std::max(12, k2));
    me.batch = wholeIn(m, "batch", 1, 100000, 4);
    me.maxPoints = wholeIn(m, "max_points", 1, 1000000, std::max(40, me.initialPoints));
    if (me.maxPoints < me.initialPoints)
      m.failKey("max_points", fmt::format("at least initial_points ({})", me.initialPoints),
                fmt::format("{}", me.maxPoints));
    me.tolerance = m.positive("tolerance", 0.01);
    me.posteriorSamples = wholeIn(m, "posterior_samples", 100, 1000000, 2000);
    me.seed = s.baseSeed;
    if (m.has("seed")) {
      const long long v = m.integer("seed");
      if (v < 0) m.failKey("seed", "a whole number 0 or more", fmt::format("{}", v));
      me.seed = static_cast<std::uint64_t>(v);
    }
    m.finish();
  }
}

}  // namespace

StudySpec loadStudy(const std::string& file) {
  const YamlReader root = YamlReader::fromFile(file);
  root.requireMap("a study {base, parameters, targets, method, ...}");
  StudySpec s;
  s.file = file;
  s.text = readText(file);

  // The base scenario, relative to the study file; its own errors are its own.
  const YamlReader baseNode = root.child("base");
  fs::path base = baseNode.asString();
  if (base.is_relative()) base = fs::path(file).parent_path() / base;
  std::error_code ec;
  if (!fs::is_regular_file(base, ec)) baseNode.fail("a scenario file (relative to the study file)", "'" + base.string() + "', which is not a file");
  s.baseFile = base.string();
  const Scenario scenario = loadScenario(s.baseFile);
  s.baseText = scenario.source;
  s.baseSeed = scenario.seed;
  s.baseTree = YAML::Load(s.baseText);
  resolveFilePaths(s.baseTree, base.parent_path());

  const YamlReader params = root.child("parameters");
  if (!params.isSequence() || params.node().size() == 0) params.fail("a list of parameters {path, min, max, scale}", YamlReader::describe(params.node()));
  std::set<std::string> seen;
  for (const YamlReader& p : params.items()) {
    p.requireMap("a parameter {path, min, max, scale, levels}");
    StudyParameter sp;
    sp.path = p.string("path");
    if (!seen.insert(sp.path).second) p.failKey("path", "each parameter once", fmt::format("'{}' twice", sp.path));
    try {
      valueAtPath(s.baseTree, sp.path);
    } catch (const PathError& e) {
      p.failKey("path", "the path of a number in the base scenario " + s.baseFile, e.what());
    }
    sp.min = p.number("min");
    sp.max = p.number("max");
    if (!std::isfinite(sp.min) || !std::isfinite(sp.max) || !(sp.min < sp.max))
      p.failKey("max", "finite min < max", fmt::format("min {} and max {}", sp.min, sp.max));
    sp.log = p.choice("scale", {"linear", "log"}, "linear") == "log";
    if (sp.log && !(sp.min > 0)) p.failKey("min", "min > 0 on the log scale", fmt::format("{}", sp.min));
    if (p.has("levels")) sp.levels = wholeIn(p, "levels", 2, 1000, 0);
    p.finish();
    s.parameters.push_back(sp);
  }

  std::set<std::string> measures;
  for (const auto& m : scenario.measures) measures.insert(m.name);
  std::vector<std::string> measureOrder;
  for (const auto& m : scenario.measures) measureOrder.push_back(m.name);
  const YamlReader targets = root.child("targets");
  if (!targets.isSequence() || targets.node().size() == 0) targets.fail("a list of targets {measurement, value, uncertainty, weight}", YamlReader::describe(targets.node()));
  std::set<std::string> labels;
  for (const YamlReader& t : targets.items()) {
    t.requireMap("a target {measurement, value, uncertainty, weight}");
    StudyTarget st;
    const std::string m = t.string("measurement");
    const auto dot = m.find('.');
    st.measurement = m.substr(0, dot);
    st.field = dot == std::string::npos ? "value" : m.substr(dot + 1);
    if (!measures.count(st.measurement)) {
      std::string known;
      for (const auto& n : measures) known += (known.empty() ? "" : ", ") + n;
      t.failKey("measurement", "a measure the base scenario defines (" + (known.empty() ? "it defines none" : known) + ")",
                "'" + st.measurement + "'");
    }
    if (st.field.empty()) t.failKey("measurement", "NAME or NAME.field", "'" + m + "'");
    if (!labels.insert(st.label()).second) t.failKey("measurement", "each target once", "'" + m + "' twice");
    st.value = t.number("value");
    if (!std::isfinite(st.value)) t.failKey("value", "a finite lab value", fmt::format("{}", st.value));
    st.uncertainty = t.positive("uncertainty");
    st.weight = t.positive("weight", 1.0);
    t.finish();
    s.targets.push_back(st);
  }
  for (const auto& name : measureOrder)
    if (!labels.count(name)) s.otherMeasurements.push_back(name);

  s.repeats = wholeIn(root, "repeats", 1, 1000, 1);
  s.commonSeeds = root.choice("seeds", {"per_point", "common"}, "per_point") == "common";
  const YamlReader method = root.child("method");
  parseMethod(method, s);
  s.objective = root.choice("objective", {"weighted_squares", "multiplicative"}, "weighted_squares") == "multiplicative"
                    ? ObjectiveKind::Multiplicative
                    : ObjectiveKind::WeightedSquares;
  s.output = root.string("output", "");
  s.plots = root.boolean("plots", false);
  root.finish();

  // Every point's scenario must pass the scenario parser now, not after
  // hours of runs: the design's points, or (optimisers) the corners with
  // every parameter at its minimum and every one at its maximum.
  std::vector<UnitPoint> check = s.method.isDesign() ? s.designPoints() : std::vector<UnitPoint>{};
  if (!s.method.isDesign()) {
    check.emplace_back(s.parameters.size(), 0.0);
    check.emplace_back(s.parameters.size(), 1.0);
  }
  for (std::size_t p = 0; p < check.size(); ++p) {
    const std::vector<double> v = s.values(check[p]);
    try {
      parseScenario(s.scenarioText(v), s.baseFile);
    } catch (const Error& e) {
      std::string at;
      for (std::size_t i = 0; i < v.size(); ++i) at += fmt::format("{}{} = {}", i ? ", " : "", s.parameters[i].path, v[i]);
      throw Error(params.location(), "parameter ranges the base scenario accepts",
                  fmt::format("at point {} ({}) the scenario is refused: {}", p, at, e.what()));
    }
  }
  return s;
}

}  // namespace grist::calibrate

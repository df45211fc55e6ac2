// A calibration study (`grist calibrate STUDY.yaml`, docs/calibrate.md): a
// base scenario, the parameters to vary by their paths and ranges, the lab
// targets, repeats per point and the method. Parsed and checked whole
// before any run: every error names the study file, line and key.
#pragma once
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "grist/calibrate/designs.hpp"
#include "grist/calibrate/objective.hpp"

namespace grist::calibrate {

struct StudyParameter {
  std::string path;  ///< e.g. interactions[rice,rice].static_friction
  double min = 0, max = 1;
  bool log = false;  ///< scale: log (min > 0), else linear
  int levels = 0;    ///< grid only: levels of this parameter (0: the method's)
  /// The value at unit coordinate u in [0, 1]: min + u (max - min), or
  /// min (max/min)^u on the log scale; u = 0 and 1 give min and max exactly.
  double valueAt(double u) const;
  /// The coded value in [-1, 1] of the response surfaces (in log space on
  /// the log scale): 2u - 1.
  static double coded(double u) { return 2 * u - 1; }
};

struct StudyTarget {
  std::string measurement;  ///< the measure's name in the base scenario
  std::string field;        ///< the field of its results.json object (default "value")
  double value = 0, uncertainty = 1, weight = 1;
  /// "name" for field value, else "name.field": the runs.csv column.
  std::string label() const { return field == "value" ? measurement : measurement + "." + field; }
};

struct StudyMethod {
  std::string type;  ///< grid, latin_hypercube, sobol, box_behnken, central_composite, optimise, bayesian
  int levels = 3;            ///< grid
  int points = 0;            ///< latin_hypercube, sobol
  std::uint64_t seed = 0;    ///< latin_hypercube (default: the base scenario's seed)
  std::string alpha = "face";///< central_composite: face | rotatable
  int centrePoints = 0;      ///< box_behnken (default 3), central_composite (default 1)
  // optimise (docs/calibrate_methods.md)
  std::string algorithm = "bobyqa";  ///< bobyqa | nelder_mead | global
  int maxRuns = 100;
  double xtolRel = 1e-4, ftolAbs = 1e-6;
  std::vector<double> start;         ///< in the parameters' own units; empty: the centre of the ranges
  // bayesian
  int initialPoints = 12, batch = 4, maxPoints = 40, posteriorSamples = 2000;
  double tolerance = 0.01;
  bool isDesign() const { return type != "optimise" && type != "bayesian"; }
};

struct StudySpec {
  std::string file;           ///< the study file as given
  std::string baseFile;       ///< the base scenario, resolved against the study's folder
  std::string baseText;       ///< its text
  YAML::Node baseTree;        ///< its parsed tree, relative `file:` values made absolute
  std::uint64_t baseSeed = 0; ///< its simulation.seed
  std::vector<StudyParameter> parameters;
  std::vector<StudyTarget> targets;
  /// The base scenario's other measurements (by name, in its order): their
  /// `value` goes into runs.csv beside the targets.
  std::vector<std::string> otherMeasurements;
  int repeats = 1;
  bool commonSeeds = false;   ///< seeds: common (every point the same seeds) or per_point (the default)
  StudyMethod method;
  ObjectiveKind objective = ObjectiveKind::WeightedSquares;
  std::string output;         ///< output folder ("" : out/<study file stem>)
  bool plots = false;         ///< draw the study's figures (grist plot) when it is done; not in the digest
  std::string text;           ///< the study file's text

  /// The design's points in the unit cube (design methods only).
  std::vector<UnitPoint> designPoints() const;
  /// The unit coordinates of parameter values (the inverse of values()).
  UnitPoint unitOf(const std::vector<double>& values) const;
  /// The parameter values of a unit point.
  std::vector<double> values(const UnitPoint& u) const;
  /// The scenario of a point (base with the values set; output.plots off),
  /// as YAML text.
  std::string scenarioText(const std::vector<double>& values) const;
  /// The seed of repeat r at point p: repeatSeed(streamSeed(base seed, p), r),
  /// or with common seeds repeatSeed(streamSeed(base seed, 0), r) at every point.
  std::uint64_t runSeed(int point, int repeat) const;
  std::vector<LabValue> labValues() const;
};

/// Reads and checks a study. Throws grist::Error (file, line, key, expected,
/// found) for any bad input, including a parameter path that is not in the
/// base scenario, and a scenario the parser refuses at any design point.
StudySpec loadStudy(const std::string& file);

}  // namespace grist::calibrate

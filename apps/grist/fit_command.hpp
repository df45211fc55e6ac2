// `grist fit breakage TESTS.csv` and `grist fit t10 DROPWEIGHT.csv`: lab
// tests to breakage parameters (docs/fit.md).
#pragma once

#include <optional>
#include <string>

namespace grist {

struct FitBreakageRequest {
  std::string file;                   ///< the tests table
  std::string out;                    ///< "" for <file stem>_fit next to it
  double dropFraction = 0.3;          ///< rupture rule of a force record
  std::string classes;                ///< --classes "e0,e1,..." in m, "" for one class per distinct size
  double k_p = 0, k_st = 230e9;       ///< Pa
  std::optional<double> e_inf, d0, phi;  ///< fixed in the e50 size model when given
  bool plots = true;
};

/// Writes fit.json, classes.csv, breakage.yaml (and plots) into the output
/// folder; returns 0. Throws grist::Error for bad input.
int runFitBreakage(const FitBreakageRequest& request);

/// Fits t10 = A (1 - exp(-b E)) to rows energy,t10; writes t10_fit.json.
int runFitT10(const std::string& file, const std::string& out);

}  // namespace grist

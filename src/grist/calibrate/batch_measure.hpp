// The seam between the calibration methods (optimise, bayesian) and the
// study runner that owns the simulations: a method asks for a batch of
// parameter points in the unit cube and gets back one value per target.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace grist::calibrate {

/// Measures a batch of points (each in the unit cube [0,1]^d) and returns, per point, one value per target
/// (NaN where the run gave none). The caller runs them in parallel and stores them; may throw to abort.
using BatchMeasure = std::function<std::vector<std::vector<double>>(const std::vector<std::vector<double>>&)>;

struct Target {
  double value;        ///< lab value
  double uncertainty;  ///< its 1-sigma (> 0)
  double weight = 1;   ///< weight in the misfit (>= 0)
};

/// A point already measured: its unit-cube coordinates and one value per target (NaN where none).
struct MeasuredPoint {
  std::vector<double> point;
  std::vector<double> values;
};

/// Calls `measure` and checks what comes back: one row per point, one value
/// per target. A wrong shape is a grist::Error naming `method` (the caller's
/// bug, not the user's, but never a silent read past the end).
std::vector<std::vector<double>> measureChecked(const BatchMeasure& measure,
                                                const std::vector<std::vector<double>>& points,
                                                std::size_t targets, const std::string& method);

/// Throws grist::Error (key "targets[i].uncertainty" / ".weight") unless every
/// uncertainty is finite and > 0 and every weight finite and >= 0, and there is one target at least.
void checkTargets(const std::vector<Target>& targets);

}  // namespace grist::calibrate

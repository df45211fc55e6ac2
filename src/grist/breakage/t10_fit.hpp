// The t10 - specific energy relation of a drop-weight test, seed 001
// eq. (12): t10 = A (1 - exp(-b E)), fitted by Levenberg-Marquardt.
#pragma once

#include <vector>

#include "grist/analysis/least_squares.hpp"

namespace grist {

struct T10Fit {
  FittedParameter A;  ///< -, the largest t10 (a fraction)
  FittedParameter b;  ///< kg/J
  double rSquared = 0;
  double sse = 0;
  bool converged = false;
};

/// Fits A and b to (E J/kg, t10 fraction) pairs: at least 2, E > 0.
/// Throws std::invalid_argument on fewer.
T10Fit fitT10(const std::vector<double>& energy, const std::vector<double>& t10);

}  // namespace grist

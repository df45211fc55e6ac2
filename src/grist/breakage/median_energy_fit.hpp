// The size model of the median specific fracture energy, seed 000 eq. (4),
//   e50(d) = e_inf / (1 + k_p / k_st) [1 + (d0 / d)^phi],
// fitted to the medians of size classes by Levenberg-Marquardt (unweighted
// residuals in J/kg), evaluated by medianFractureEnergy of tavares.hpp.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "grist/analysis/least_squares.hpp"

namespace grist {

struct MedianEnergyFitOptions {
  double k_p = 0;      ///< Pa, particle stiffness (given, not fitted)
  double k_st = 230e9; ///< Pa, steel (seed 000 Table 6)
  std::optional<double> e_inf, d0, phi;  ///< fixed instead of fitted when given
};

struct MedianEnergyFit {
  FittedParameter e_inf;  ///< J/kg
  FittedParameter d0;     ///< m
  FittedParameter phi;    ///< -
  std::vector<bool> fixed;  ///< e_inf, d0, phi: given rather than fitted
  double rSquared = 0;
  double sse = 0;
  std::vector<double> predicted;  ///< e50 at each size, J/kg
  bool converged = false;
  /// false when the medians cannot tell the parameters apart: with d0 far
  /// above every size, e50 ~ e_inf d0^phi d^-phi is a ridge along which e_inf
  /// and d0 trade off (docs/fit.md, "Identifiability").
  bool identifiable = true;
  std::string note;
};

/// Fits the free parameters to (size m, median J/kg) pairs; needs more
/// pairs than free parameters for intervals, at least as many to fit.
/// Throws std::invalid_argument when there are fewer.
MedianEnergyFit fitMedianEnergy(const std::vector<double>& sizes, const std::vector<double>& medians,
                                const MedianEnergyFitOptions& options);

}  // namespace grist

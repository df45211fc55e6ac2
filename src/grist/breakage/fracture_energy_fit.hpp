// The distribution of specific fracture energy of one class of grains from
// its compression tests (seed 000 Sec. 2.5): the empirical distribution by
// the Hazen plotting position (eq. 7) and Levenberg-Marquardt fits of the
// log-normal CDF of eq. (3), untruncated and upper-truncated (Tavares & King
// 1998), using breakageProbability of tavares.hpp as the model.
#pragma once

#include <cstddef>
#include <vector>

#include "grist/analysis/least_squares.hpp"

namespace grist {

/// Hazen plotting positions P_i = (i - 0.5) / N, i = 1..N (seed 000 eq. 7).
std::vector<double> hazenPlottingPositions(std::size_t n);

struct FractureEnergyFit {
  bool truncated = false;
  /// J/kg, the median (fitted in ln e50) and sigma, the standard deviation
  /// of ln e. Their standard errors and 95 % intervals are by bootstrap
  /// (kBootstrapResamples resamples of the tests, percentile intervals): the
  /// residuals of a CDF fit to plotting positions are strongly correlated,
  /// so the regression covariance s^2 (J^T J)^-1 (e50Regression,
  /// sigmaRegression) understates the spread many times (docs/fit.md).
  FittedParameter e50;
  FittedParameter sigma;
  FittedParameter e50Regression, sigmaRegression;
  FittedParameter eMax;        ///< J/kg, upper truncation; value +inf when untruncated
  FittedParameter eMaxFactor;  ///< e_max / e50 (the breakage.tavares.e_max_factor key)
  double rSquared = 0;         ///< of the CDF against the plotting positions
  std::size_t n = 0;
  bool converged = false;
  std::vector<double> energies;   ///< sorted, J/kg
  std::vector<double> positions;  ///< Hazen positions of `energies`
};

/// Resamples for the bootstrap intervals; their random stream has a fixed
/// seed, so a fit is reproducible.
constexpr int kBootstrapResamples = 200;

/// Fits P0(e) = Phi(ln(e / e50) / sigma) to the plotting positions of the
/// specific energies (J/kg, all > 0, at least 3).
FractureEnergyFit fitLogNormal(std::vector<double> specificEnergies);

/// Fits the upper-truncated form, e* = e e_max / (e_max - e) in place of e.
FractureEnergyFit fitTruncatedLogNormal(std::vector<double> specificEnergies);

}  // namespace grist

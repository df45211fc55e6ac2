// Nonlinear least squares by Levenberg-Marquardt (Eigen's unsupported
// NonLinearOptimization module, a port of MINPACK lmdif) with the
// asymptotic parameter covariance s^2 (J^T J)^-1 and Student-t confidence
// intervals, for the fits of `grist fit` (docs/fit.md).
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

namespace grist {

/// r(x): the m residuals (model - data) at parameters x, written into r
/// (already sized m).
using ResidualFunction = std::function<void(const std::vector<double>& x, std::vector<double>& r)>;

struct LeastSquaresResult {
  std::vector<double> x;              ///< the minimiser
  std::vector<double> standardError;  ///< sqrt(diag(cov)); NaN where dof = 0 or J^T J singular
  std::vector<std::vector<double>> covariance;
  double sse = 0;          ///< sum of squared residuals at x
  int dof = 0;             ///< residuals - parameters
  bool converged = false;  ///< MINPACK reported a tolerance met (not a function-evaluation cap)
  int evaluations = 0;
};

/// Minimises sum r_i(x)^2 from x0 (m residuals, m >= x0.size()). The
/// Jacobian for the covariance is taken by central differences at the
/// minimiser; s^2 = sse / dof.
LeastSquaresResult levenbergMarquardt(const ResidualFunction& r, std::size_t m, std::vector<double> x0);

/// The p quantile of Student's t distribution with dof degrees of freedom
/// (0 < p < 1, dof > 0), from its CDF by the regularised incomplete beta
/// function, inverted by bisection to round-off.
double studentTQuantile(double p, double dof);

/// The half width of the two-sided 95 % confidence interval of a parameter
/// with this standard error: t_{0.975, dof} se (NaN when dof <= 0).
double confidenceHalfWidth95(double standardError, int dof);

/// A fitted parameter with its standard error and 95 % confidence interval
/// [lower, upper] (NaN where the fit has no residual degrees of freedom).
struct FittedParameter {
  double value = 0, standardError = 0, lower = 0, upper = 0;
};

/// Parameter k of a fit with the symmetric interval value +- t se.
FittedParameter fittedParameter(const LeastSquaresResult& fit, std::size_t k);

/// Parameter k of a fit made in ln(value): exp of the interval's ends (an
/// asymmetric interval that stays positive), standard error by the delta
/// method, value * se(ln value).
FittedParameter fittedLogParameter(const LeastSquaresResult& fit, std::size_t k);

/// The coefficient of determination 1 - SSE / sum (y - mean y)^2.
double coefficientOfDetermination(const std::vector<double>& y, double sse);

}  // namespace grist

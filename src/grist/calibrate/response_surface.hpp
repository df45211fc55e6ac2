// Full quadratic response surfaces: a measurement regressed on the coded
// parameters x in [-1, 1]^k (intercept, linear terms, two-factor
// interactions, squares), the second-order polynomial form of the regression
// equations of seed 002 eq. (15)-(33), with the Fisher test of the
// regression those equations are judged by, and the first-order Sobol
// indices of the fitted polynomial. docs/calibrate.md, "Response surfaces".
#pragma once
#include <string>
#include <vector>

namespace grist::calibrate {

/// The terms of the full quadratic in k variables, in this order:
/// 1, x_1..x_k, x_i x_j (i < j, i major), x_1^2..x_k^2; 1 + 2k + k(k-1)/2.
int quadraticTermCount(int k);
/// The values of the terms at x (coded).
std::vector<double> quadraticTerms(const std::vector<double>& x);
/// A readable name of each term, from the parameter names: "1", "a",
/// "a*b", "a^2".
std::vector<std::string> quadraticTermNames(const std::vector<std::string>& names);

struct ResponseSurface {
  int k = 0;                          ///< parameters
  std::vector<double> coefficients;   ///< by quadraticTerms order
  std::vector<double> standardErrors; ///< sqrt(diag(s^2 (X^T X)^-1)); NaN where dof = 0
  int observations = 0;               ///< n
  int residualDof = 0;                ///< n - p
  double sse = 0;                     ///< residual sum of squares
  double ssr = 0;                     ///< regression sum of squares, sum (yhat - mean y)^2
  double rSquared = 0;                ///< 1 - SSE / SST (NaN when SST = 0)
  double adjustedRSquared = 0;        ///< 1 - (1 - R^2)(n - 1)/(n - p) (NaN when n = p)
  double fStatistic = 0;              ///< (SSR / (p - 1)) / (SSE / (n - p)); +inf for SSE = 0
  double pValue = 0;                  ///< P(F(p - 1, n - p) > F)
  /// The prediction at coded x.
  double predict(const std::vector<double>& x) const;
};

/// Least squares of y on the full quadratic of the coded points x (n rows of
/// k values), by a column-pivoted QR decomposition. Needs n >= the number of
/// terms and a design that determines them (else std::invalid_argument
/// naming why: a grid of 2 levels does not determine the squares).
ResponseSurface fitQuadratic(const std::vector<std::vector<double>>& x, const std::vector<double>& y);

/// P(F > f) for Fisher's F distribution with (d1, d2) degrees of freedom, by
/// the regularised incomplete beta: I_{d2/(d2 + d1 f)}(d2/2, d1/2).
double fisherSurvival(double f, double d1, double d2);

/// First-order and total Sobol indices of the fitted quadratic with each
/// coded x_i uniform on [-1, 1] and independent. Analytic: with Var x = 1/3,
/// Var x^2 = 4/45 and Cov(x, x^2) = 0, the main effect of x_i has variance
/// b_i^2/3 + b_ii^2 4/45 and each interaction b_ij^2/9. All zero when the
/// surface is flat.
struct SobolIndices {
  std::vector<double> firstOrder, total;
  double variance = 0;  ///< of the surface over the box
};
SobolIndices sobolIndices(const ResponseSurface& s);

}  // namespace grist::calibrate

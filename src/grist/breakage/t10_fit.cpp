#include "grist/breakage/t10_fit.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace grist {

T10Fit fitT10(const std::vector<double>& E, const std::vector<double>& t10) {
  if (E.size() != t10.size() || E.size() < 2) throw std::invalid_argument("a t10 fit needs at least 2 tests");
  // Start: A a little above the largest t10; b from the point nearest
  // half of it, where 1 - exp(-b E) = t10 / A.
  const double tmax = *std::max_element(t10.begin(), t10.end());
  const double A0 = 1.2 * std::max(tmax, 1e-6);
  double b0 = 0;
  for (std::size_t i = 0; i < E.size(); ++i) b0 += -std::log(std::max(1 - t10[i] / A0, 1e-6)) / E[i];
  b0 /= static_cast<double>(E.size());
  // b as ln b keeps it positive.
  const ResidualFunction r = [&](const std::vector<double>& x, std::vector<double>& res) {
    const double b = std::exp(x[1]);
    for (std::size_t i = 0; i < E.size(); ++i) res[i] = x[0] * (1 - std::exp(-b * E[i])) - t10[i];  // seed 001 eq. (12)
  };
  const LeastSquaresResult f = levenbergMarquardt(r, E.size(), {A0, std::log(std::max(b0, 1e-12))});
  T10Fit out;
  out.A = fittedParameter(f, 0);
  out.b = fittedLogParameter(f, 1);
  out.sse = f.sse;
  out.rSquared = coefficientOfDetermination(t10, f.sse);
  out.converged = f.converged;
  return out;
}

}  // namespace grist

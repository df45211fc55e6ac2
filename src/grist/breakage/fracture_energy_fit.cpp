#include "grist/breakage/fracture_energy_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "grist/breakage/tavares.hpp"
#include "grist/core/random.hpp"

namespace grist {

namespace {

// A single-size Tavares parameter set whose e50 is `e50` for any d: d0 = 0
// with phi = 1 makes the size term of seed 000 eq. (4) vanish, k_p = 0.
TavaresParams singleSize(double e50, double sigma, double eMaxFactor) {
  TavaresParams p;
  p.e_inf = e50;
  p.d0 = 0;
  p.phi = 1;
  p.sigma = sigma;
  p.e_max_factor = eMaxFactor;
  p.k_p = 0;
  return p;
}

FractureEnergyFit fit(std::vector<double> e, bool truncated, bool bootstrap);

// Nonparametric bootstrap of e50 and sigma: refit resampled test sets and
// take the standard deviation and the 2.5 / 97.5 % percentiles.
void bootstrapIntervals(const std::vector<double>& e, FractureEnergyFit& out) {
  RandomStream rng(0x9e3779b97f4a7c15ULL);
  std::vector<double> le50, sig;
  std::vector<double> sample(e.size());
  for (int b = 0; b < kBootstrapResamples; ++b) {
    for (auto& v : sample) v = e[static_cast<std::size_t>(rng.uniform() * static_cast<double>(e.size()))];
    const FractureEnergyFit f = fit(sample, out.truncated, false);
    le50.push_back(std::log(f.e50.value));
    sig.push_back(f.sigma.value);
  }
  const auto summarise = [](std::vector<double> v, double& sd, double& lo, double& hi) {
    double m = 0, s2 = 0;
    for (double x : v) m += x;
    m /= static_cast<double>(v.size());
    for (double x : v) s2 += (x - m) * (x - m);
    sd = std::sqrt(s2 / static_cast<double>(v.size() - 1));
    std::sort(v.begin(), v.end());
    const auto at = [&](double q) { return v[static_cast<std::size_t>(std::lround(q * static_cast<double>(v.size() - 1)))]; };
    lo = at(0.025), hi = at(0.975);
  };
  double sd, lo, hi;
  summarise(le50, sd, lo, hi);
  out.e50.standardError = out.e50.value * sd;
  out.e50.lower = std::exp(lo), out.e50.upper = std::exp(hi);
  summarise(sig, sd, lo, hi);
  out.sigma.standardError = sd;
  out.sigma.lower = lo, out.sigma.upper = hi;
}

FractureEnergyFit fit(std::vector<double> e, bool truncated, bool bootstrap) {
  if (e.size() < 3) throw std::invalid_argument("a fracture energy fit needs at least 3 tests");
  std::sort(e.begin(), e.end());
  FractureEnergyFit out;
  out.truncated = truncated;
  out.n = e.size();
  out.positions = hazenPlottingPositions(e.size());
  // Start from the moments of ln e: its mean and standard deviation are the
  // maximum-likelihood estimates of ln e50 and sigma.
  double mean = 0, var = 0;
  for (double v : e) mean += std::log(v);
  mean /= static_cast<double>(e.size());
  for (double v : e) var += (std::log(v) - mean) * (std::log(v) - mean);
  const double sigma0 = std::max(1e-3, std::sqrt(var / static_cast<double>(e.size() - 1)));
  std::vector<double> x0 = {mean, sigma0};
  // Truncation as q = ln(e_max / e50 - 1), so any q keeps e_max > e50; start
  // e_max at twice the largest energy.
  if (truncated) x0.push_back(std::log(std::max(2 * e.back() / std::exp(mean) - 1, 1e-3)));
  const auto& P = out.positions;
  const ResidualFunction r = [&](const std::vector<double>& x, std::vector<double>& res) {
    const double factor = truncated ? 1 + std::exp(x[2]) : std::numeric_limits<double>::infinity();
    const TavaresParams p = singleSize(std::exp(x[0]), std::abs(x[1]), factor);
    for (std::size_t i = 0; i < e.size(); ++i) res[i] = breakageProbability(p, e[i], 1.0) - P[i];
  };
  const LeastSquaresResult f = levenbergMarquardt(r, e.size(), x0);
  out.converged = f.converged;
  out.e50 = out.e50Regression = fittedLogParameter(f, 0);
  out.sigma = out.sigmaRegression = fittedParameter(f, 1);
  if (f.x[1] < 0) {  // the model uses |sigma|
    out.sigma = {-out.sigma.value, out.sigma.standardError, -out.sigma.upper, -out.sigma.lower};
    out.sigmaRegression = out.sigma;
  }
  if (truncated) {
    const FittedParameter q = fittedLogParameter(f, 2);  // e_max/e50 - 1
    out.eMaxFactor = {1 + q.value, q.standardError, 1 + q.lower, 1 + q.upper};
    // The interval of e_max from that of the factor alone (e50's own spread aside).
    out.eMax = {out.e50.value * out.eMaxFactor.value, out.e50.value * q.standardError,
                out.e50.value * out.eMaxFactor.lower, out.e50.value * out.eMaxFactor.upper};
  } else {
    const double inf = std::numeric_limits<double>::infinity();
    out.eMaxFactor = {inf, 0, inf, inf};
    out.eMax = out.eMaxFactor;
  }
  out.rSquared = coefficientOfDetermination(P, f.sse);
  if (bootstrap) bootstrapIntervals(e, out);
  out.energies = std::move(e);
  return out;
}

}  // namespace

std::vector<double> hazenPlottingPositions(std::size_t n) {
  std::vector<double> p(n);
  // seed 000 eq. (7): P_i = (i - 0.5) / N for the i-th smallest of N.
  for (std::size_t i = 1; i <= n; ++i) p[i - 1] = (static_cast<double>(i) - 0.5) / static_cast<double>(n);
  return p;
}

FractureEnergyFit fitLogNormal(std::vector<double> specificEnergies) { return fit(std::move(specificEnergies), false, true); }

FractureEnergyFit fitTruncatedLogNormal(std::vector<double> specificEnergies) {
  return fit(std::move(specificEnergies), true, true);
}

}  // namespace grist

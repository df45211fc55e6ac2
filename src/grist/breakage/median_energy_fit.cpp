#include "grist/breakage/median_energy_fit.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "grist/breakage/tavares.hpp"

namespace grist {

namespace {

// The linearisation ln(e50/e_inf' - 1) = phi ln d0 - phi ln d, a straight
// line in ln d, gives d0 and phi for a trial e_inf' = e_inf / (1 + k_p/k_st):
// the starting point of the nonlinear fit.
void linearStart(const std::vector<double>& d, const std::vector<double>& e, double einfEff, double& d0, double& phi) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double x = std::log(d[i]), y = std::log(std::max(e[i] / einfEff - 1, 1e-6));
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double slope = n * sxx - sx * sx > 0 ? (n * sxy - sx * sy) / (n * sxx - sx * sx) : -1;
  phi = std::clamp(-slope, 0.1, 20.0);
  d0 = std::exp((sy - slope * sx) / n / phi);
}

}  // namespace

MedianEnergyFit fitMedianEnergy(const std::vector<double>& sizes, const std::vector<double>& medians,
                                const MedianEnergyFitOptions& o) {
  const std::size_t nFree = (o.e_inf ? 0 : 1) + (o.d0 ? 0 : 1) + (o.phi ? 0 : 1);
  if (sizes.size() != medians.size() || sizes.size() < std::max<std::size_t>(nFree, 1))
    throw std::invalid_argument(fmt::format("the e50 size model needs at least {} size classes, found {}",
                                            std::max<std::size_t>(nFree, 1), sizes.size()));
  const double stiff = 1 + o.k_p / o.k_st;
  const double emin = *std::min_element(medians.begin(), medians.end());
  const double dmax = *std::max_element(sizes.begin(), sizes.end());
  // Free parameters in the order e_inf, d0, phi; e_inf and d0 as logarithms.
  const auto unpack = [&](const std::vector<double>& x, TavaresParams& p) {
    std::size_t k = 0;
    p.e_inf = o.e_inf ? *o.e_inf : std::exp(x[k++]);
    p.d0 = o.d0 ? *o.d0 : std::exp(x[k++]);
    p.phi = o.phi ? *o.phi : x[k++];
    p.k_p = o.k_p;
    p.k_st = o.k_st;
  };
  const ResidualFunction r = [&](const std::vector<double>& x, std::vector<double>& res) {
    TavaresParams p;
    unpack(x, p);
    for (std::size_t i = 0; i < sizes.size(); ++i) res[i] = medianFractureEnergy(p, sizes[i]) - medians[i];
  };
  // Several starting e_inf (a fraction of the smallest median), keeping the
  // lowest SSE: the surface has long flat valleys.
  LeastSquaresResult best;
  best.sse = std::numeric_limits<double>::infinity();
  const std::vector<double> fractions = o.e_inf ? std::vector<double>{1} : std::vector<double>{0.5, 0.2, 0.05, 0.01};
  for (double frac : fractions) {
    const double einf = o.e_inf ? *o.e_inf : frac * emin * stiff;
    double d0 = dmax, phi = 2;
    linearStart(sizes, medians, einf / stiff, d0, phi);
    if (o.d0) d0 = *o.d0;
    if (o.phi) phi = *o.phi;
    std::vector<double> x0;
    if (!o.e_inf) x0.push_back(std::log(einf));
    if (!o.d0) x0.push_back(std::log(d0));
    if (!o.phi) x0.push_back(phi);
    LeastSquaresResult f;
    if (nFree > 0) {
      f = levenbergMarquardt(r, sizes.size(), x0);
    } else {
      std::vector<double> res(sizes.size());
      r(x0, res);
      for (double v : res) f.sse += v * v;
      f.converged = true;
      f.dof = static_cast<int>(sizes.size());
    }
    if (f.sse < best.sse) best = f;
  }
  MedianEnergyFit out;
  out.fixed = {o.e_inf.has_value(), o.d0.has_value(), o.phi.has_value()};
  std::size_t k = 0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto next = [&](const std::optional<double>& given, bool log) {
    if (given) return FittedParameter{*given, 0, nan, nan};
    return log ? fittedLogParameter(best, k++) : fittedParameter(best, k++);
  };
  out.e_inf = next(o.e_inf, true);
  out.d0 = next(o.d0, true);
  out.phi = next(o.phi, false);
  out.sse = best.sse;
  out.converged = best.converged;
  TavaresParams p;
  p.e_inf = out.e_inf.value, p.d0 = out.d0.value, p.phi = out.phi.value, p.k_p = o.k_p, p.k_st = o.k_st;
  for (double d : sizes) out.predicted.push_back(medianFractureEnergy(p, d));
  out.rSquared = coefficientOfDetermination(medians, out.sse);
  if (!o.d0 && out.d0.value > 20 * dmax) {
    out.identifiable = false;
    out.note = fmt::format(
        "d0 = {:.4g} m is far above the largest size {:.4g} m: the medians follow a pure power law "
        "e50 ~ d^-{:.3g}, along which e_inf and d0 trade off; fix one of them (--e-inf or --d0) to pin the other",
        out.d0.value, dmax, out.phi.value);
  }
  return out;
}

}  // namespace grist

#include "grist/breakage/tavares.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <string>

#include "grist/core/error.hpp"
#include "grist/core/random.hpp"
#include "grist/particles/size_distribution.hpp"  // normalCdf, normalQuantile

namespace grist {

namespace {
[[noreturn]] void fail(const std::string& field, const std::string& expected, double found) {
  throw Error(SourceLocation{"", 0, "breakage.tavares." + field}, expected, fmt::format("{}", found));
}
}  // namespace

void validate(const TavaresParams& p) {
  if (!(p.e_inf > 0) || !std::isfinite(p.e_inf)) fail("e_inf", "a positive energy in J/kg", p.e_inf);
  if (!(p.d0 >= 0) || !std::isfinite(p.d0)) fail("d0", "a size >= 0 in m", p.d0);
  if (!(p.phi >= 0) || !std::isfinite(p.phi)) fail("phi", "an exponent >= 0", p.phi);
  if (!(p.sigma > 0) || !std::isfinite(p.sigma)) fail("sigma", "a positive standard deviation of ln e", p.sigma);
  if (!(p.e_max_factor > 1)) fail("e_max_factor", "a ratio e_max/e50 > 1 (or infinity: untruncated)", p.e_max_factor);
  if (!(p.k_p >= 0) || !std::isfinite(p.k_p)) fail("k_p", "a particle stiffness >= 0 in Pa", p.k_p);
  if (!(p.k_st > 0) || !std::isfinite(p.k_st)) fail("k_st", "a positive steel stiffness in Pa", p.k_st);
  if (!(p.gamma > 0) || !std::isfinite(p.gamma)) fail("gamma", "a positive damage coefficient", p.gamma);
}

double medianFractureEnergy(const TavaresParams& p, double d) {
  // seed 000 eq. (4): e50 = e_inf / (1 + k_p/k_st) * [1 + (d0/d)^phi]
  return p.e_inf / (1.0 + p.k_p / p.k_st) * (1.0 + std::pow(p.d0 / d, p.phi));
}

double maximumFractureEnergy(const TavaresParams& p, double d) {
  return p.e_max_factor * medianFractureEnergy(p, d);
}

double breakageProbability(const TavaresParams& p, double e, double d) {
  if (!(e > 0)) return 0.0;
  const double e50 = medianFractureEnergy(p, d);
  const double emax = p.e_max_factor * e50;
  if (e >= emax) return 1.0;
  // Tavares & King 1998: relative energy e* = e e_max / (e_max - e), which maps
  // (0, e_max) onto (0, inf); e* = e when untruncated.
  const double estar = std::isinf(emax) ? e : e * emax / (emax - e);
  // seed 000 eq. (3): P0 = 1/2 [1 + erf((ln e* - ln e50) / sqrt(2 sigma^2))]
  return normalCdf(std::log(estar / e50) / p.sigma);
}

double fractureEnergyQuantile(const TavaresParams& p, double u, double d) {
  const double e50 = medianFractureEnergy(p, d);
  const double emax = p.e_max_factor * e50;
  const double estar = e50 * std::exp(p.sigma * normalQuantile(u));
  if (std::isinf(emax)) return estar;
  // e* = e e_max / (e_max - e) solved for e; finite and below e_max for any e*.
  return estar * emax / (emax + estar);
}

double sampleFractureEnergy(const TavaresParams& p, double d, RandomStream& rng) {
  return fractureEnergyQuantile(p, rng.open01(), d);
}

DamageStep applyStressing(double fractureEnergy, double stressEnergy, double gamma) {
  DamageStep s;
  s.fractureEnergy = fractureEnergy;
  if (!(stressEnergy > 0)) return s;
  if (stressEnergy >= fractureEnergy) {
    s.broken = true;
    s.damage = 1.0;
    s.fractureEnergy = 0.0;
    return s;
  }
  const double r = stressEnergy / fractureEnergy;  // in (0, 1)
  const double q = 2.0 * gamma / 5.0;
  // f(D) = D - [2 gamma r / (2 gamma + 5 - 5 D)]^q: f(0) < 0, f(1) = 1 - r^q > 0,
  // and the bracket is convex in D, so f is concave with exactly one root in
  // (0, 1). Bisection is unconditionally safe; 200 halvings reach round-off.
  auto f = [&](double D) { return D - std::pow(2.0 * gamma * r / (2.0 * gamma + 5.0 - 5.0 * D), q); };
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200 && hi - lo > 4 * std::numeric_limits<double>::epsilon(); ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0 ? lo : hi) = mid;
  }
  s.damage = 0.5 * (lo + hi);
  s.fractureEnergy = fractureEnergy * (1.0 - s.damage);  // Tavares 2009: E*_n = E*_{n-1} (1 - D_n)
  return s;
}

}  // namespace grist

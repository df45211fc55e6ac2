#include "grist/breakage/fragment_sizes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "grist/breakage/incomplete_beta.hpp"
#include "grist/core/error.hpp"
#include "grist/core/random.hpp"

namespace grist {

namespace {
[[noreturn]] void fail(const std::string& key, const std::string& expected, double found) {
  throw Error(SourceLocation{"", 0, key}, expected, fmt::format("{}", found));
}
void checkT10(double t10) {
  if (!(t10 > 0 && t10 < 1)) fail("breakage.t10", "a t10 fraction in (0, 1)", t10);
}

// Size with number density proportional to x^(k-1) on [lo, hi] at quantile u.
double powerLawQuantile(double lo, double hi, double k, double u) {
  if (std::fabs(k) < 1e-9) return lo * std::pow(hi / lo, u);
  const double a = std::pow(lo, k), b = std::pow(hi, k);
  return std::clamp(std::pow(a + u * (b - a), 1.0 / k), lo, hi);
}
}  // namespace

FragmentSizeDistribution FragmentSizeDistribution::gaudinSchumann(double t10) {
  checkT10(t10);
  FragmentSizeDistribution f;
  // Two knots make one power law through (1/10, t10) and (1, 1): exactly
  // P = (x/L)^alpha, alpha = ln t10 / ln 0.1, also below 1/10 by extension.
  f.lnX_ = {std::log(0.1), 0.0};
  f.lnP_ = {std::log(t10), 0.0};
  return f;
}

FragmentSizeDistribution FragmentSizeDistribution::incompleteBetaTn(double t10,
                                                                    const std::vector<TnCoefficient>& rows) {
  checkT10(t10);
  std::vector<std::pair<double, double>> knots{{0.1, t10}};  // (x/L, passing)
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const TnCoefficient& r = rows[i];
    const std::string key = fmt::format("breakage.t10_tn[{}]", i);
    if (!(r.n > 1) || r.n == 10 || !std::isfinite(r.n)) fail(key + ".n", "a size ratio > 1 other than 10", r.n);
    if (!(r.alpha > 0) || !std::isfinite(r.alpha)) fail(key + ".alpha", "a positive beta-function parameter", r.alpha);
    if (!(r.beta > 0) || !std::isfinite(r.beta)) fail(key + ".beta", "a positive beta-function parameter", r.beta);
    const double tn = regularizedIncompleteBeta(r.alpha, r.beta, t10);
    if (!(tn > 0 && tn < 1)) fail(key, "t_n = I_t10(alpha, beta) strictly between 0 and 1", tn);
    knots.emplace_back(1.0 / r.n, tn);
  }
  std::sort(knots.begin(), knots.end());
  for (std::size_t i = 1; i < knots.size(); ++i)
    if (!(knots[i].second > knots[i - 1].second) || knots[i].first == knots[i - 1].first)
      fail("breakage.t10_tn", fmt::format("t_n rising with sieve size (t at 1/{:g} above t at 1/{:g})",
                                          1.0 / knots[i].first, 1.0 / knots[i - 1].first),
           knots[i].second);
  FragmentSizeDistribution f;
  for (const auto& [x, p] : knots) {
    f.lnX_.push_back(std::log(x));
    f.lnP_.push_back(std::log(p));
  }
  f.lnX_.push_back(0.0);
  f.lnP_.push_back(0.0);
  return f;
}

double FragmentSizeDistribution::passing(double relativeSize) const {
  if (!(relativeSize > 0)) return 0.0;
  if (relativeSize >= 1) return 1.0;
  const double lx = std::log(relativeSize);
  // Segment holding lx; below the finest knot the finest segment extends.
  std::size_t i = std::upper_bound(lnX_.begin(), lnX_.end(), lx) - lnX_.begin();
  i = std::clamp<std::size_t>(i, 1, lnX_.size() - 1);
  const double slope = (lnP_[i] - lnP_[i - 1]) / (lnX_[i] - lnX_[i - 1]);
  return std::exp(lnP_[i - 1] + slope * (lx - lnX_[i - 1]));
}

FragmentSet sampleFragments(const FragmentSizeDistribution& psd, double parentSize, double parentMass,
                            double minimumSize, RandomStream& rng) {
  if (!(parentSize > 0) || !std::isfinite(parentSize)) fail("breakage.parent_size", "a positive size in m", parentSize);
  if (!(parentMass > 0) || !std::isfinite(parentMass)) fail("breakage.parent_mass", "a positive mass in kg", parentMass);
  if (!(minimumSize > 0 && minimumSize < parentSize))
    fail("breakage.minimum_size", fmt::format("a size in (0, {:g}) m, below the parent's", parentSize), minimumSize);
  const double L = parentSize, M = parentMass;
  auto massOf = [&](double x) { return M * std::pow(x / L, 3); };
  auto sizeOf = [&](double m) { return L * std::cbrt(m / M); };

  FragmentSet out;
  const double ratio = std::pow(2.0, 0.25);
  double carry = 0.0;  // mass the coarser classes left over (> 0) or overdrew (< 0)
  for (double hi = L; hi > minimumSize; hi /= ratio) {
    const double lo = std::max(minimumSize, hi / ratio);
    const double pHi = psd.passing(hi / L), pLo = psd.passing(lo / L);
    double remaining = M * (pHi - pLo) + carry;
    if (pHi > pLo && pLo > 0) {
      // Within the class the mass CDF is taken as the power law through its
      // ends, slope s; the number density is then proportional to x^(s-4).
      const double k = std::log(pHi / pLo) / std::log(hi / lo) - 3.0;
      while (remaining > 0) {
        const double x = powerLawQuantile(lo, hi, k, rng.uniform());
        const double m = massOf(x);
        // Keeping an overdrawing fragment with probability remaining/m makes
        // the class's expected mass exactly its target.
        if (m > remaining && rng.uniform() * m >= remaining) break;
        out.fragments.push_back({x, m});
        remaining -= m;
      }
    }
    carry = remaining;
  }
  // Close the mass: a positive leftover is one last fragment; an overdraw
  // comes out of the fines first and, only beyond them, out of the finest fragments.
  if (carry > 0 && sizeOf(carry) >= minimumSize) out.fragments.push_back({sizeOf(carry), carry});
  double debt = -carry - M * psd.passing(minimumSize / L);
  while (debt > 0 && !out.fragments.empty()) {
    Fragment& last = out.fragments.back();
    if (last.mass > debt) {
      last.mass -= debt;
      last.size = sizeOf(last.mass);
      debt = 0;
      if (last.size < minimumSize) out.fragments.pop_back();  // its mass joins the fines
    } else {
      debt -= last.mass;
      out.fragments.pop_back();
    }
  }
  // The fines are what the fragments leave of M, so the total is M to round-off.
  double fragmentsMass = 0;
  for (const Fragment& f : out.fragments) fragmentsMass += f.mass;
  out.finesMass = std::max(0.0, M - fragmentsMass);
  return out;
}

}  // namespace grist

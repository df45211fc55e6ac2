#include "grist/breakage/psd.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "grist/core/error.hpp"

namespace grist {

namespace {
[[noreturn]] void fail(const std::string& key, const std::string& expected, const std::string& found) {
  throw Error(SourceLocation{"", 0, key}, expected, found);
}
}  // namespace

std::vector<double> cumulativePassing(const std::vector<SizedMass>& items, const std::vector<double>& sieves) {
  double total = 0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (!(items[i].mass >= 0) || !std::isfinite(items[i].mass))
      fail(fmt::format("psd.items[{}].mass", i), "a mass >= 0 in kg", fmt::format("{}", items[i].mass));
    if (!(items[i].size >= 0) || !std::isfinite(items[i].size))
      fail(fmt::format("psd.items[{}].size", i), "a size >= 0 in m", fmt::format("{}", items[i].size));
    total += items[i].mass;
  }
  if (!(total > 0)) fail("psd.items", "at least one item with positive mass", fmt::format("{} items, total 0", items.size()));
  std::vector<double> out;
  out.reserve(sieves.size());
  for (std::size_t j = 0; j < sieves.size(); ++j) {
    if (!(sieves[j] > 0) || !std::isfinite(sieves[j]))
      fail(fmt::format("psd.sieves[{}]", j), "a positive opening in m", fmt::format("{}", sieves[j]));
    double passed = 0;
    for (const SizedMass& it : items)
      if (it.size < sieves[j]) passed += it.mass;
    out.push_back(passed / total);
  }
  return out;
}

std::vector<double> psdRelativeErrors(const std::vector<double>& simulated, const std::vector<double>& measured) {
  if (simulated.size() != measured.size())
    fail("psd.measured", fmt::format("{} values, one per simulated sieve", simulated.size()),
         fmt::format("{}", measured.size()));
  std::vector<double> out;
  out.reserve(measured.size());
  for (std::size_t j = 0; j < measured.size(); ++j) {
    if (!(measured[j] > 0) || !std::isfinite(measured[j]))
      fail(fmt::format("psd.measured[{}]", j), "a positive passing fraction (eq. 13 divides by it)",
           fmt::format("{}", measured[j]));
    out.push_back(std::fabs(simulated[j] - measured[j]) / measured[j]);  // seed 001 eq. (13)
  }
  return out;
}

double meanPsdRelativeError(const std::vector<double>& simulated, const std::vector<double>& measured) {
  const std::vector<double> e = psdRelativeErrors(simulated, measured);
  if (e.empty()) fail("psd.measured", "at least one sieve", "none");
  double sum = 0;
  for (double v : e) sum += v;
  return sum / static_cast<double>(e.size());
}

}  // namespace grist

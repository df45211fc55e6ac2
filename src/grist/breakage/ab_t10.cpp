#include "grist/breakage/ab_t10.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "grist/core/error.hpp"

namespace grist {

namespace {
[[noreturn]] void fail(const std::string& field, const std::string& expected, double found) {
  throw Error(SourceLocation{"", 0, "breakage.ab_t10." + field}, expected, fmt::format("{}", found));
}
bool finiteAtLeast(double v, double lo) { return std::isfinite(v) && v >= lo; }
}  // namespace

void validate(const AbT10Params& p) {
  if (!finiteAtLeast(p.l_ref, 0) || p.l_ref == 0) fail("l_ref", "a positive reference size in m", p.l_ref);
  if (!finiteAtLeast(p.e_min_ref, 0)) fail("e_min_ref", "a specific energy >= 0 in J/kg", p.e_min_ref);
  if (!finiteAtLeast(p.s, 0) || p.s == 0) fail("s", "a positive selection coefficient in kg/J", p.s);
  if (!finiteAtLeast(p.a, 0) || p.a == 0 || p.a > 1) fail("a", "a t10 asymptote in (0, 1]", p.a);
  if (!finiteAtLeast(p.b, 0) || p.b == 0) fail("b", "a positive rate in kg/J", p.b);
  if (!finiteAtLeast(p.t10_max, 0) || p.t10_max == 0 || p.t10_max > 1)
    fail("t10_max", "a maximum t10 in (0, 1]", p.t10_max);
}

double minimumSpecificEnergy(const AbT10Params& p, double size) { return p.e_min_ref * p.l_ref / size; }

double breakageProbability(const AbT10Params& p, double cumulativeEnergy, double size) {
  if (!(cumulativeEnergy > 0) || cumulativeEnergy < minimumSpecificEnergy(p, size)) return 0.0;
  // seed 001 eq. (1); -expm1 keeps precision where S e L / L_ref is small.
  return -std::expm1(-p.s * cumulativeEnergy * size / p.l_ref);
}

double t10(const AbT10Params& p, double specificEnergy) {
  if (!(specificEnergy > 0)) return 0.0;
  return std::min(p.t10_max, -p.a * std::expm1(-p.b * specificEnergy));  // seed 001 eq. (12)
}

}  // namespace grist

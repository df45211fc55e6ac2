#include "grist/breakage/breakage_spec.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "grist/core/error.hpp"
#include "grist/io/yaml_reader.hpp"

namespace grist {

double BreakageSpec::t10(double e) const {
  const double cap = abT10.t10_max;
  if (!t10Law) return cap;
  if (!(e > 0)) return 0.0;
  return std::min(cap, -abT10.a * std::expm1(-abT10.b * e));  // seed 001 eq. (12)
}

FragmentSizeDistribution BreakageSpec::distributionFor(double t) const {
  // A breakage always sends some mass below L/10 and never all of it.
  const double clamped = std::clamp(t, 1e-6, 1.0 - 1e-6);
  if (distribution == Distribution::GaudinSchumann) return FragmentSizeDistribution::gaudinSchumann(clamped);
  return FragmentSizeDistribution::incompleteBetaTn(clamped, tn);
}

namespace {

double fraction(const YamlReader& r, const std::string& key, const std::string& what) {
  const double v = r.number(key);
  if (!(v > 0 && v <= 1)) r.failKey(key, what + " in (0, 1] (a fraction: 0.04 is 4 %)", fmt::format("{}", v));
  return v;
}

TavaresParams parseTavares(const YamlReader& t) {
  t.requireMap("the Tavares parameters {e_inf, d0, phi, sigma, k_p, gamma, ...}");
  TavaresParams p;
  p.e_inf = t.positive("e_inf");
  p.d0 = t.nonNegative("d0", 0.0);
  p.phi = t.nonNegative("phi", 0.0);
  p.sigma = t.positive("sigma");
  p.e_max_factor = std::numeric_limits<double>::infinity();
  if (t.has("e_max_factor")) {
    p.e_max_factor = t.number("e_max_factor");
    if (!(p.e_max_factor > 1))
      t.failKey("e_max_factor", "a ratio e_max / e50 above 1 (leave it out for no truncation)",
                fmt::format("{}", p.e_max_factor));
  }
  p.k_p = t.nonNegative("k_p", 0.0);
  p.k_st = t.positive("k_st", 230e9);
  p.gamma = t.positive("gamma");
  t.finish();
  validate(p);  // what the keyed checks above already refuse; kept as the model's own contract
  return p;
}

void parseAbT10(const YamlReader& a, AbT10Params& p) {
  a.requireMap("the Ab-T10 parameters {reference_size, minimum_specific_energy, selection_coefficient}");
  p.l_ref = a.positive("reference_size");
  p.e_min_ref = a.nonNegative("minimum_specific_energy", 0.0);
  p.s = a.positive("selection_coefficient");
  a.finish();
}

}  // namespace

BreakageSpec parseBreakage(const YamlReader& r, double smallestSize) {
  r.requireMap("a breakage model: {tavares: {...}} or {ab_t10: {...}}, with t10 and fragments");
  BreakageSpec b;
  const std::string model = r.exactlyOne({"tavares", "ab_t10"});
  if (model == "tavares") {
    b.model = BreakageSpec::Model::Tavares;
    b.tavares = parseTavares(r.child("tavares"));
  } else {
    b.model = BreakageSpec::Model::AbT10;
    parseAbT10(r.child("ab_t10"), b.abT10);
  }
  {
    const YamlReader t = r.child("t10");
    t.requireMap("the progeny's t10: {max: 0.04} or {a: 0.5, b: 1e-3, max: 0.3} (fractions; b in kg/J)");
    b.abT10.t10_max = fraction(t, "max", "a maximum t10");
    if (t.has("a") || t.has("b")) {
      b.t10Law = true;
      b.abT10.a = fraction(t, "a", "the t10 asymptote A");
      b.abT10.b = t.positive("b");
    }
    t.finish();
  }
  {
    const YamlReader f = r.child("fragments");
    f.requireMap("the fragments: {minimum_size: m, distribution: gaudin_schumann | incomplete_beta}");
    b.minimumSize = f.positive("minimum_size");
    if (!(b.minimumSize < smallestSize))
      f.failKey("minimum_size",
                fmt::format("a minimum fragment size below the template's smallest particle ({:.4g} m, "
                            "volume-equivalent diameter)",
                            smallestSize),
                fmt::format("{} m", b.minimumSize));
    const std::string d = f.choice("distribution", {"gaudin_schumann", "incomplete_beta"}, "gaudin_schumann");
    if (d == "incomplete_beta") {
      b.distribution = BreakageSpec::Distribution::IncompleteBeta;
      const YamlReader rows = f.child("tn");
      for (const auto& row : rows.items()) {
        const std::vector<double> v = row.asNumbers();
        if (v.size() != 3) row.fail("a row [n, alpha, beta]", fmt::format("{} numbers", v.size()));
        b.tn.push_back({v[0], v[1], v[2]});
      }
      if (b.tn.empty()) rows.fail("at least one row [n, alpha, beta]", "an empty list");
      try {
        (void)FragmentSizeDistribution::incompleteBetaTn(0.1, b.tn);
      } catch (const Error& e) {
        rows.fail("t_n rows that give a size distribution", e.what());
      }
    } else if (f.has("tn")) {
      f.failKey("tn", "no t_n rows for gaudin_schumann (they belong to distribution: incomplete_beta)", "rows");
    }
    f.finish();
  }
  {
    const long long steps = r.integer("relaxation_steps", 0);  // 0: from the event's energy
    if (steps < 0 || steps > 1000000)
      r.failKey("relaxation_steps", "a whole number of steps in [1, 1000000] (leave it out: grist chooses)", fmt::format("{}", steps));
    b.relaxationSteps = static_cast<int>(steps);
  }
  r.finish();
  return b;
}

}  // namespace grist

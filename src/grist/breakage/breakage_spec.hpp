// `breakage:` on a particle template (docs/scenario.md "Breakage"): which
// breakage model decides when a particle breaks (Tavares or Ab-T10), the t10
// of its progeny, their size distribution, the smallest fragment kept, and
// how fragments are relaxed into place.
#pragma once
#include <vector>

#include "grist/breakage/ab_t10.hpp"
#include "grist/breakage/fragment_sizes.hpp"
#include "grist/breakage/tavares.hpp"

namespace grist {

class YamlReader;

struct BreakageSpec {
  enum class Model { Tavares, AbT10 } model = Model::Tavares;
  TavaresParams tavares;
  AbT10Params abT10;  ///< a, b and t10_max are the t10 law below (t10Law tells if A and b were given)
  /// t10 = min(A (1 - exp(-b E)), t10_max) (seed 001 eq. 12); without A and b, t10 = t10_max.
  bool t10Law = false;
  enum class Distribution { GaudinSchumann, IncompleteBeta } distribution = Distribution::GaudinSchumann;
  std::vector<TnCoefficient> tn;  ///< incomplete_beta rows
  double minimumSize = 0;        ///< m: progeny below it are fines (counted, removed)
  /// Steps over which fragments grow from their placed size to full size;
  /// 0: chosen per breakage from its energy (sim/breakage_process.cpp).
  int relaxationSteps = 0;
  double placedScale = 0.5;      ///< fragments are placed at this fraction of their radius, then grow

  /// t10 of the progeny of a breakage at specific energy E (J/kg).
  double t10(double specificEnergy) const;
  /// The fragment size distribution for that t10.
  FragmentSizeDistribution distributionFor(double t10) const;
};

/// Parse a template's `breakage:` mapping. `smallestSize` is the template's
/// smallest volume-equivalent diameter (m): minimum_size must lie below it.
BreakageSpec parseBreakage(const YamlReader& r, double smallestSize);

}  // namespace grist

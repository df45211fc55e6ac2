// Fragment size distributions of one broken parent, given its t10 (the mass
// fraction of progeny finer than a tenth of the parent size), and sampling
// the fragments of one breakage from a random stream with the parent's mass
// conserved to round-off. Pure functions; not yet wired into the Simulation.
#pragma once
#include <vector>

namespace grist {

class RandomStream;

/// One row of the t10-tn family: t_n, the fraction finer than parent/n, is
/// I_{t10}(alpha, beta), the regularized incomplete beta function.
struct TnCoefficient {
  double n = 0;      ///< size ratio parent/sieve, > 1 and not 10 (t10 is given)
  double alpha = 0;  ///< > 0
  double beta = 0;   ///< > 0
};

/// Cumulative mass fraction passing x/L (L the parent size), a power law in
/// x/L between knots (linear in log-log), extended below the finest knot with
/// the slope of the finest segment; 1 at and above x = L.
class FragmentSizeDistribution {
 public:
  /// Gaudin-Schumann P = (x/L)^alpha with alpha = ln t10 / ln 0.1, so that
  /// P(1/10) = t10 (seed 001 sec. 2; Table 4). t10 in (0, 1).
  static FragmentSizeDistribution gaudinSchumann(double t10);
  /// The t10-tn family (Narayanan & Whiten 1988) with each t_n an incomplete
  /// beta function of t10 (Tavares and co-workers' form; docs/comminution.md).
  /// Knots at 1/n for every row and at 1/10 (t10 itself). Throws grist::Error
  /// when a row is invalid or the t_n are not ordered (coarser passes more).
  static FragmentSizeDistribution incompleteBetaTn(double t10, const std::vector<TnCoefficient>& rows);

  /// Mass fraction of the fragments finer than relativeSize = x / L.
  double passing(double relativeSize) const;
  double t10() const { return passing(0.1); }

 private:
  FragmentSizeDistribution() = default;
  std::vector<double> lnX_, lnP_;  // knots, ascending in x; the last is (0, 0): x = L passes all
};

struct Fragment {
  double size = 0;  ///< m, volume-equivalent diameter
  double mass = 0;  ///< kg, parentMass (size / parentSize)^3
};

struct FragmentSet {
  std::vector<Fragment> fragments;  ///< every one at least minimumSize
  double finesMass = 0;             ///< kg, progeny below minimumSize, summed
};

/// The fragments of one parent of volume-equivalent size L and mass M.
/// Size classes of ratio 2^(1/4) from L down to minimumSize each receive
/// their mass M [P(upper) - P(lower)] plus what the coarser classes left
/// over or overdrew; a class draws sizes from its number density (local
/// power law) and keeps the last, overdrawing size with probability
/// remaining / its mass, so every class's expected mass is exact. Mass
/// below minimumSize is fines; what remains at the end is one last fragment
/// sized to close the mass (fines where that is below minimumSize).
/// Fragments' masses plus the fines equal M to round-off. Throws grist::Error
/// for minimumSize outside (0, L) or a non-positive mass.
FragmentSet sampleFragments(const FragmentSizeDistribution& psd, double parentSize, double parentMass,
                            double minimumSize, RandomStream& rng);

}  // namespace grist

// Particle size distributions of a set of particles or fragments as sieve
// analysis reports them, and the relative error of seed 001 eq. (13) against
// a measured PSD.
#pragma once
#include <vector>

namespace grist {

struct SizedMass {
  double size = 0;  ///< m (0 for fines below every sieve)
  double mass = 0;  ///< kg, >= 0
};

/// Mass fraction passing each sieve opening: the mass of items with size
/// strictly below the opening over the total mass. Sieves in any order, > 0.
/// Throws grist::Error for an empty or massless list, a negative mass or size,
/// or a non-positive sieve.
std::vector<double> cumulativePassing(const std::vector<SizedMass>& items, const std::vector<double>& sieves);

/// seed 001 eq. (13) per sieve: |x_s - x_e| / x_e (a fraction; times 100 %
/// in the paper). Throws grist::Error when the lengths differ or a measured
/// value is not positive.
std::vector<double> psdRelativeErrors(const std::vector<double>& simulated, const std::vector<double>& measured);

/// Mean of psdRelativeErrors over the sieves (the paper's "average relative
/// error of the cumulative percentage", 28.43 % for its rice grain).
double meanPsdRelativeError(const std::vector<double>& simulated, const std::vector<double>& measured);

}  // namespace grist

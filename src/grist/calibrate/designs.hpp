// Designs of experiments: the points of a study in the unit cube [0, 1]^d
// (coordinate 0 is a parameter's min, 1 its max; study_spec maps them to
// values, linear or log). docs/calibrate.md, "Designs", gives the formulas.
#pragma once
#include <cstdint>
#include <vector>

namespace grist::calibrate {

using UnitPoint = std::vector<double>;  ///< one point, d coordinates in [0, 1]

/// The full factorial grid: levels[i] >= 2 equally spaced values of
/// parameter i, 0 and 1 included; the last parameter varies fastest.
std::vector<UnitPoint> gridDesign(const std::vector<int>& levels);

/// A Latin hypercube of n points in d dimensions: each coordinate takes one
/// point in each of the n strata [k/n, (k+1)/n), at a uniform place inside
/// it, the strata paired by independent random permutations (seeded).
std::vector<UnitPoint> latinHypercubeDesign(int n, int d, std::uint64_t seed);

/// The first n points of the Sobol sequence in d <= kSobolMaxDimensions
/// dimensions (Joe and Kuo's direction numbers new-joe-kuo-6.21201, Gray-code
/// order, no scrambling), starting with the origin as the published
/// sequence does.
std::vector<UnitPoint> sobolDesign(int n, int d);
inline constexpr int kSobolMaxDimensions = 20;

/// Box-Behnken for k = 3..7 factors: for every pair of factors the four
/// points (+-1, +-1) with all other factors at their centre, then
/// `centrePoints` centres; coded -1, 0, 1 are unit 0, 0.5, 1. For k = 3, 4, 5
/// this is the published design (12, 24, 40 edge points); for k = 6, 7 it is
/// the all-pairs variant (60, 84), not Box and Behnken's 3-factor blocks.
std::vector<UnitPoint> boxBehnkenDesign(int k, int centrePoints);

/// Central composite: the 2^k factorial points at +-1, the 2k axial points
/// at +-alpha on each axis, then `centrePoints` centres, all in coded units
/// divided by max(1, alpha) so the design fits the box: alpha = 1 is the
/// face-centred design; alpha = (2^k)^(1/4) the rotatable one, whose
/// factorial points then sit at +-1/alpha.
std::vector<UnitPoint> centralCompositeDesign(int k, double alpha, int centrePoints);

/// alpha of the rotatable central composite design, (2^k)^(1/4).
double rotatableAlpha(int k);

}  // namespace grist::calibrate

// Particle size distributions for inserting polydisperse packings. Every kind
// samples by inverse CDF from exactly one uniform draw per particle, so a given
// random stream always yields the same diameters, whatever the kind.
//
// YAML forms of a `diameter:` value (SI units, metres):
//   diameter: 2.0e-3                                              (fixed)
//   diameter: {distribution: uniform, min: .., max: ..}           (by number)
//   diameter: {distribution: normal, mean: .., std: .., min: .., max: ..}
//   diameter: {distribution: lognormal, median: .., sigma: .., min: .., max: ..}
//   diameter: {distribution: rosin_rammler, d63: .., n: .., min: .., max: ..}
//   diameter: {distribution: table, sizes: [..], mass_fractions: [..]}
//             (or number_fractions: [..] instead of mass_fractions)
// Continuous kinds are truncated to [min, max]. Default bounds: normal
// mean -/+ 3 std (min must then stay > 0), lognormal median*exp(-/+3 sigma),
// rosin_rammler where the number CDF F(d) = 1 - exp(-(d/d63)^n) is 0.001 and
// 0.999. Table classes with zero fraction are dropped.
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace grist {

class YamlReader;
class RandomStream;

/// Standard normal CDF, via erfc so the lower tail keeps full relative precision.
double normalCdf(double x);
/// Inverse standard normal CDF: Acklam's approximation plus one Halley step
/// (about 1e-15 relative). Returns -inf for p <= 0 and +inf for p >= 1.
double normalQuantile(double p);

class SizeDistribution {
 public:
  enum class Kind { Fixed, Uniform, Normal, Lognormal, RosinRammler, Table };

  // Programmatic constructors; invalid arguments throw grist::Error naming the parameter.
  static SizeDistribution fixed(double diameter);
  static SizeDistribution uniform(double min, double max);
  static SizeDistribution normal(double mean, double std, double min, double max);
  static SizeDistribution lognormal(double median, double sigma, double min, double max);
  static SizeDistribution rosinRammler(double d63, double n, double min, double max);
  /// Discrete classes; `fractions` are by mass (sieve data) or by number, summing to 1.
  static SizeDistribution table(std::vector<double> sizes, std::vector<double> fractions, bool byMass);

  /// Parse the value of a `diameter:` key: a positive number or a mapping (see above).
  static SizeDistribution parse(const YamlReader& node);

  /// One diameter in metres, number-based; consumes exactly one rng.uniform().
  double sample(RandomStream& rng) const;
  double minDiameter() const { return lo_; }  ///< support bounds (fixed: both = d)
  double maxDiameter() const { return hi_; }
  double meanDiameter() const { return moment(1); }  ///< number mean
  double meanVolume() const;                         ///< number mean of pi d^3 / 6
  std::string describe() const;                      ///< e.g. "uniform 1.8e-3..2.2e-3 m"

  Kind kind() const { return kind_; }
  /// Table kind: sizes ascending and their number probabilities (empty otherwise).
  const std::vector<double>& tableSizes() const { return sizes_; }
  const std::vector<double>& tableProbabilities() const { return prob_; }

 private:
  // Reports an invalid parameter (key, expected, found); must throw.
  using Fail = std::function<void(const std::string&, const std::string&, const std::string&)>;

  SizeDistribution(Kind kind, double a, double b, double lo, double hi)
      : kind_(kind), a_(a), b_(b), lo_(lo), hi_(hi) {}
  /// Validate the parameters and precompute the truncated-CDF constants.
  void finalize(const Fail& fail);
  double moment(int k) const;  ///< number mean of d^k, k = 1 or 3

  Kind kind_;
  double a_, b_;    // fixed: d; normal: mean, std; lognormal: median, sigma; rosin_rammler: d63, n
  double lo_, hi_;  // support bounds
  // Normal/lognormal: standardised bounds; inversion runs in the upper tail's
  // survival function when both bounds lie above the median, to keep precision.
  double zlo_ = 0, zhi_ = 0;
  bool upperTail_ = false;
  double cLo_ = 0, cHi_ = 0;  // CDF (or survival) at the bounds
  bool byMass_ = false;       // table input was mass fractions
  std::vector<double> sizes_, prob_, cdf_;
};

}  // namespace grist

// Gaussian-process regression surrogate of one simulated response over the
// unit cube (Rasmussen & Williams 2006, ch. 2 and 5): a constant mean
// estimated by generalised least squares, a Matern 5/2 kernel with one
// length scale per parameter (ARD), a signal and a noise variance (repeats
// of a DEM run scatter), hyperparameters by maximising the log marginal
// likelihood. Outputs are standardised inside; everything the API returns
// is in the response's own units.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace grist::calibrate {

struct GpHyperparameters {
  std::vector<double> lengthScales;  ///< one per input, unit-cube units
  double signalVariance = 1;         ///< response units squared
  double noiseVariance = 0;          ///< response units squared (scatter of one run)
};

struct GpOptions {
  double minLengthScale = 0.02, maxLengthScale = 20;   ///< unit-cube units
  double minSignal = 1e-2, maxSignal = 1e2;            ///< standardised variance
  double minNoise = 1e-8, maxNoise = 1;                ///< standardised variance
  int restarts = 4;          ///< likelihood maximisations beyond the first, from seeded random starts
  std::uint64_t seed = 7;    ///< the restarts' random starts
};

struct GpPrediction {
  double mean = 0;
  double variance = 0;       ///< of the latent response f(x) (the surrogate's own uncertainty)
  double noisyVariance = 0;  ///< of a new run at x: variance + noise
};

class GaussianProcess {
 public:
  /// Fits to points x (each in [0,1]^d) and finite responses y; needs 2 points
  /// at least. Throws grist::Error for mismatched sizes or non-finite data.
  static GaussianProcess fit(const std::vector<std::vector<double>>& x, const std::vector<double>& y,
                             const GpOptions& options = {});

  GpPrediction predict(const std::vector<double>& x) const;
  /// Posterior covariance of f(a) and f(b) (response units squared), for batch acquisition.
  double covariance(const std::vector<double>& a, const std::vector<double>& b) const;
  const GpHyperparameters& hyperparameters() const { return hyper_; }
  double logMarginalLikelihood() const { return logLikelihood_; }  ///< of the standardised data
  std::size_t dimension() const { return dim_; }

  GaussianProcess(const GaussianProcess&);
  GaussianProcess& operator=(const GaussianProcess&);
  GaussianProcess(GaussianProcess&&) noexcept;
  GaussianProcess& operator=(GaussianProcess&&) noexcept;
  ~GaussianProcess();

  struct Fitted;  ///< the Eigen state, defined in the .cpp (not part of the API)

 private:
  GaussianProcess();
  std::unique_ptr<Fitted> fitted_;
  GpHyperparameters hyper_;
  double logLikelihood_ = 0;
  std::size_t dim_ = 0;
};

/// Matern 5/2 correlation at scaled distance r (RW eq. 4.17 with nu = 5/2).
double matern52(double r);

}  // namespace grist::calibrate

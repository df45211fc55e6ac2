// The posterior of the calibrated parameters from Gaussian-process
// surrogates of each target, refined sequentially (what GrainLearning does
// by iterative Bayesian filtering, Cheng et al. 2019, here with GP
// surrogates instead of particle resampling). Prior uniform on the unit box;
// likelihood prod_t N(value_t | mu_t(x), u_t^2 + s_t(x)^2), so the surrogate's
// own uncertainty widens it where the surrogate knows little
// (docs/calibrate_methods.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "grist/calibrate/batch_measure.hpp"
#include "grist/calibrate/gaussian_process.hpp"

namespace grist::calibrate {

struct BayesianOptions {
  int initialPoints = 12;       ///< seeded Latin hypercube, >= 2
  int batch = 4;                ///< new points per refinement round, >= 1
  int maxPoints = 40;           ///< measured points in all (initial included), >= initialPoints
  double tolerance = 0.01;      ///< stop when no 95 % interval end moves more than this (unit coordinates)
  int posteriorSamples = 2000;  ///< N, the returned sample; the importance sample of the box has 20 N points
  std::uint64_t seed = 1;
  GpOptions surrogate;          ///< the GP fits (their restarts are seeded from `seed` too)
};

/// Throws grist::Error (key "method.<name>") for out-of-range options.
void checkBayesianOptions(const BayesianOptions& options, std::size_t dimension);

struct PosteriorSummary {
  std::vector<double> mean, sd, lower95, upper95;   ///< per parameter, unit coordinates
  std::vector<std::vector<double>> correlation;     ///< d x d
  std::vector<std::vector<double>> sample;          ///< N equally weighted points
  double effectiveSampleSize = 0;                   ///< Kish ESS of the importance weights
};

/// The posterior from one surrogate per target, by importance sampling a
/// seeded Latin hypercube of `proposalSize` points of the box (the uniform
/// prior is the proposal, so a point's weight is its likelihood) and
/// systematic resampling to `sampleSize` points. A target's `weight`
/// multiplies its log-likelihood.
PosteriorSummary surrogatePosterior(std::size_t dimension, const std::vector<GaussianProcess>& surrogates,
                                    const std::vector<Target>& targets, int proposalSize, int sampleSize,
                                    std::uint64_t seed);

struct BayesianRound {
  std::vector<std::vector<double>> points;   ///< measured in this round (round 0: the initial design)
  std::vector<double> lower95, upper95;      ///< the posterior after refitting with them
  std::vector<double> intervalWidths;        ///< upper95 - lower95
  double effectiveSampleSize = 0;
  int totalPoints = 0;                       ///< data points after this round
};

struct BayesianResult {
  PosteriorSummary posterior;             ///< after the last round
  std::vector<BayesianRound> rounds;
  std::vector<MeasuredPoint> data;        ///< every point used, in order of measurement (extra data first)
  std::vector<GpHyperparameters> surrogates;  ///< per target, the last fit
  std::string stop;                       ///< "tolerance" or "max_points"
  int runsMeasured = 0;                   ///< points sent to BatchMeasure in this call
};

/// Sequential refinement: measure the initial design, fit a GP per target
/// (points where that target is NaN left out), compute the posterior; then
/// each round measure `batch` posterior-sample points of largest surrogate
/// variance (kept apart by conditioning the variance on the points already
/// picked), refit, until the intervals move less than `tolerance` or
/// `maxPoints` are measured. Points found bit for bit in `resume` are answered
/// from it (a killed study retraces its path); `extraData` are measured points
/// from elsewhere, added to the data before the first fit.
BayesianResult bayesianCalibrate(std::size_t dimension, const std::vector<Target>& targets,
                                 const BatchMeasure& measure, const BayesianOptions& options,
                                 const std::vector<MeasuredPoint>& resume = {},
                                 const std::vector<MeasuredPoint>& extraData = {});

}  // namespace grist::calibrate

#include "grist/calibrate/bayesian.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <numeric>

#include "grist/core/error.hpp"
#include "grist/core/random.hpp"

namespace grist::calibrate {

namespace {

// A Latin hypercube of n points in [0,1]^d: each coordinate takes each of
// the n strata once, in a seeded random order, jittered inside its stratum.
std::vector<std::vector<double>> latinHypercube(int n, std::size_t d, RandomStream& random) {
  std::vector<std::vector<double>> p(n, std::vector<double>(d));
  std::vector<int> order(n);
  for (std::size_t j = 0; j < d; ++j) {
    std::iota(order.begin(), order.end(), 0);
    for (int i = n - 1; i > 0; --i) std::swap(order[i], order[random.next() % static_cast<std::uint64_t>(i + 1)]);
    for (int i = 0; i < n; ++i) p[i][j] = (order[i] + random.uniform()) / n;
  }
  return p;
}

// The weighted 2.5 % / 97.5 % quantiles of coordinate j: the first point in
// sorted order whose cumulative weight reaches p.
std::pair<double, double> credibleInterval(const std::vector<std::vector<double>>& x, const std::vector<double>& w,
                                           std::size_t j) {
  std::vector<std::size_t> idx(x.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return x[a][j] < x[b][j]; });
  double lo = x[idx.front()][j], hi = x[idx.back()][j], cum = 0;
  bool haveLo = false;
  for (std::size_t k : idx) {
    cum += w[k];
    if (!haveLo && cum >= 0.025) lo = x[k][j], haveLo = true;
    if (cum >= 0.975) {
      hi = x[k][j];
      break;
    }
  }
  return {lo, hi};
}

}  // namespace

void checkBayesianOptions(const BayesianOptions& o, std::size_t dimension) {
  auto fail = [](const std::string& key, const std::string& expected, auto found) {
    throw Error(SourceLocation{"", 0, "method." + key}, expected, fmt::format("{}", found));
  };
  if (dimension == 0) throw Error(SourceLocation{"", 0, "parameters"}, "one parameter at least", "none");
  if (o.initialPoints < 2) fail("initial_points", "an integer >= 2", o.initialPoints);
  if (o.batch < 1) fail("batch", "an integer >= 1", o.batch);
  if (o.maxPoints < o.initialPoints) fail("max_points", fmt::format("an integer >= initial_points ({})", o.initialPoints), o.maxPoints);
  if (!(std::isfinite(o.tolerance) && o.tolerance > 0)) fail("tolerance", "a finite number > 0", o.tolerance);
  if (o.posteriorSamples < 100) fail("posterior_samples", "an integer >= 100", o.posteriorSamples);
}

PosteriorSummary surrogatePosterior(std::size_t d, const std::vector<GaussianProcess>& surrogates,
                                    const std::vector<Target>& targets, int proposalSize, int sampleSize,
                                    std::uint64_t seed) {
  RandomStream random(seed);
  const std::vector<std::vector<double>> x = latinHypercube(proposalSize, d, random);
  // log L(x) = sum_t w_t [-(v_t - mu_t)^2 / (2 (u_t^2 + s_t^2)) - ln(u_t^2 + s_t^2) / 2]
  std::vector<double> logL(x.size(), 0.0);
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t t = 0; t < targets.size(); ++t) {
      const GpPrediction p = surrogates[t].predict(x[i]);
      const double var = targets[t].uncertainty * targets[t].uncertainty + p.variance;
      const double r = targets[t].value - p.mean;
      logL[i] += targets[t].weight * (-0.5 * r * r / var - 0.5 * std::log(var));
    }
  const double top = *std::max_element(logL.begin(), logL.end());
  std::vector<double> w(x.size());
  double sum = 0, sum2 = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sum += (w[i] = std::exp(logL[i] - top));
  for (double& wi : w) wi /= sum, sum2 += wi * wi;

  PosteriorSummary s;
  s.effectiveSampleSize = 1 / sum2;
  s.mean.assign(d, 0.0);
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j < d; ++j) s.mean[j] += w[i] * x[i][j];
  std::vector<std::vector<double>> cov(d, std::vector<double>(d, 0.0));
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j < d; ++j)
      for (std::size_t k = 0; k < d; ++k) cov[j][k] += w[i] * (x[i][j] - s.mean[j]) * (x[i][k] - s.mean[k]);
  s.sd.resize(d);
  for (std::size_t j = 0; j < d; ++j) s.sd[j] = std::sqrt(cov[j][j]);
  s.correlation.assign(d, std::vector<double>(d, 0.0));
  for (std::size_t j = 0; j < d; ++j)
    for (std::size_t k = 0; k < d; ++k)
      s.correlation[j][k] = s.sd[j] > 0 && s.sd[k] > 0 ? cov[j][k] / (s.sd[j] * s.sd[k]) : (j == k ? 1.0 : 0.0);
  for (std::size_t j = 0; j < d; ++j) {
    const auto [lo, hi] = credibleInterval(x, w, j);
    s.lower95.push_back(lo);
    s.upper95.push_back(hi);
  }
  // Systematic resampling: one uniform offset, N equally spaced pointers into the cumulative weights.
  const double u0 = random.uniform() / sampleSize;
  double cum = w[0];
  std::size_t i = 0;
  for (int k = 0; k < sampleSize; ++k) {
    const double target = u0 + static_cast<double>(k) / sampleSize;
    while (cum < target && i + 1 < x.size()) cum += w[++i];
    s.sample.push_back(x[i]);
  }
  return s;
}

namespace {

// Picks `count` of the candidate points of largest sum_t s_t^2(x) / u_t^2,
// conditioning each surrogate's variance on the points already picked
// (exact GP update, independent of the values still to come), so a batch
// spreads out instead of piling on one spot.
std::vector<std::vector<double>> acquire(const std::vector<std::vector<double>>& candidates,
                                         const std::vector<GaussianProcess>& gps, const std::vector<Target>& targets,
                                         int count) {
  const std::size_t m = candidates.size(), nt = gps.size();
  std::vector<std::vector<double>> var(nt, std::vector<double>(m));
  std::vector<std::vector<std::vector<double>>> c(nt);  // c[t][j][x]: conditioning vectors of the picks
  for (std::size_t t = 0; t < nt; ++t)
    for (std::size_t i = 0; i < m; ++i) var[t][i] = gps[t].predict(candidates[i]).variance;
  std::vector<bool> taken(m, false);
  std::vector<std::vector<double>> picks;
  for (int k = 0; k < count && static_cast<std::size_t>(k) < m; ++k) {
    std::size_t best = m;
    double bestScore = -1;
    for (std::size_t i = 0; i < m; ++i) {
      if (taken[i]) continue;
      double score = 0;
      for (std::size_t t = 0; t < nt; ++t) score += var[t][i] / (targets[t].uncertainty * targets[t].uncertainty);
      if (score > bestScore) bestScore = score, best = i;
    }
    if (best == m) break;
    taken[best] = true;
    picks.push_back(candidates[best]);
    for (std::size_t t = 0; t < nt; ++t) {
      const double denom = std::sqrt(var[t][best] + gps[t].hyperparameters().noiseVariance + 1e-300);
      std::vector<double> cj(m);
      for (std::size_t i = 0; i < m; ++i) {
        double cov = gps[t].covariance(candidates[i], candidates[best]);
        for (const auto& ci : c[t]) cov -= ci[i] * ci[best];
        cj[i] = cov / denom;
      }
      for (std::size_t i = 0; i < m; ++i) var[t][i] = std::max(0.0, var[t][i] - cj[i] * cj[i]);
      c[t].push_back(std::move(cj));
    }
  }
  return picks;
}

std::vector<GaussianProcess> fitSurrogates(const std::vector<MeasuredPoint>& data, std::size_t nt,
                                           const GpOptions& gpOptions) {
  std::vector<GaussianProcess> gps;
  for (std::size_t t = 0; t < nt; ++t) {
    std::vector<std::vector<double>> x;
    std::vector<double> y;
    for (const MeasuredPoint& p : data)
      if (std::isfinite(p.values[t])) x.push_back(p.point), y.push_back(p.values[t]);
    if (x.size() < 2)
      throw Error(SourceLocation{"", 0, fmt::format("targets[{}]", t)}, "2 runs or more with a value for this target",
                  fmt::format("{} of {}", x.size(), data.size()));
    gps.push_back(GaussianProcess::fit(x, y, gpOptions));
  }
  return gps;
}

}  // namespace

BayesianResult bayesianCalibrate(std::size_t d, const std::vector<Target>& targets, const BatchMeasure& measure,
                                 const BayesianOptions& o, const std::vector<MeasuredPoint>& resume,
                                 const std::vector<MeasuredPoint>& extraData) {
  checkTargets(targets);
  checkBayesianOptions(o, d);
  const std::size_t nt = targets.size();
  auto checkPoint = [&](const MeasuredPoint& p, const char* key) {
    if (p.point.size() != d || p.values.size() != nt)
      throw Error(SourceLocation{"", 0, key}, fmt::format("points of {} coordinates with {} values", d, nt),
                  fmt::format("{} coordinates with {} values", p.point.size(), p.values.size()));
  };
  std::map<std::vector<double>, std::vector<double>> known;
  for (const MeasuredPoint& p : resume) checkPoint(p, "resume"), known.emplace(p.point, p.values);
  BayesianResult result;
  for (const MeasuredPoint& p : extraData) checkPoint(p, "extra_data"), result.data.push_back(p);

  // Measures the points not in `known`, in one batch; answers the rest from it.
  auto measurePoints = [&](const std::vector<std::vector<double>>& points) {
    std::vector<std::vector<double>> fresh;
    for (const auto& p : points)
      if (!known.count(p)) fresh.push_back(p);
    if (!fresh.empty()) {
      const auto rows = measureChecked(measure, fresh, nt, "bayesian");
      for (std::size_t i = 0; i < fresh.size(); ++i) known.emplace(fresh[i], rows[i]);
      result.runsMeasured += static_cast<int>(fresh.size());
    }
    for (const auto& p : points) result.data.push_back({p, known.at(p)});
  };

  RandomStream designRandom(streamSeed(o.seed, 0));
  std::vector<std::vector<double>> points = latinHypercube(o.initialPoints, d, designRandom);
  int measured = 0;
  for (int round = 0;; ++round) {
    measurePoints(points);
    measured += static_cast<int>(points.size());
    GpOptions gpOptions = o.surrogate;
    gpOptions.seed = streamSeed(o.seed, 1000 + static_cast<std::uint64_t>(round));
    const std::vector<GaussianProcess> gps = fitSurrogates(result.data, nt, gpOptions);
    result.posterior = surrogatePosterior(d, gps, targets, 20 * o.posteriorSamples, o.posteriorSamples,
                                          streamSeed(o.seed, 2000 + static_cast<std::uint64_t>(round)));
    BayesianRound r;
    r.points = points;
    r.lower95 = result.posterior.lower95;
    r.upper95 = result.posterior.upper95;
    for (std::size_t j = 0; j < d; ++j) r.intervalWidths.push_back(r.upper95[j] - r.lower95[j]);
    r.effectiveSampleSize = result.posterior.effectiveSampleSize;
    r.totalPoints = static_cast<int>(result.data.size());
    result.surrogates.clear();
    for (const GaussianProcess& gp : gps) result.surrogates.push_back(gp.hyperparameters());
    result.rounds.push_back(r);
    if (round > 0) {
      const BayesianRound& prev = result.rounds[result.rounds.size() - 2];
      double moved = 0;
      for (std::size_t j = 0; j < d; ++j)
        moved = std::max({moved, std::abs(r.lower95[j] - prev.lower95[j]), std::abs(r.upper95[j] - prev.upper95[j])});
      if (moved < o.tolerance) {
        result.stop = "tolerance";
        break;
      }
    }
    if (measured >= o.maxPoints) {
      result.stop = "max_points";
      break;
    }
    // Candidates: the distinct points of the posterior sample.
    std::vector<std::vector<double>> candidates = result.posterior.sample;
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    points = acquire(candidates, gps, targets, std::min(o.batch, o.maxPoints - measured));
    if (points.empty()) {
      result.stop = "max_points";
      break;
    }
  }
  return result;
}

}  // namespace grist::calibrate

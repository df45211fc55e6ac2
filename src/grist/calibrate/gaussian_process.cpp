#include "grist/calibrate/gaussian_process.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <nlopt.hpp>

#include "grist/core/error.hpp"
#include "grist/core/random.hpp"

namespace grist::calibrate {

double matern52(double r) {
  // k(r) = (1 + sqrt5 r + 5 r^2 / 3) exp(-sqrt5 r)  (RW eq. 4.17, nu = 5/2)
  const double s = std::sqrt(5.0) * r;
  return (1 + s + s * s / 3) * std::exp(-s);
}

struct GaussianProcess::Fitted {
  Eigen::MatrixXd x;                 // n x d training inputs
  Eigen::LLT<Eigen::MatrixXd> llt;   // K = s2 R + (sn2 + jitter) I, standardised
  Eigen::VectorXd alpha;             // K^-1 (y - m)
  Eigen::VectorXd kInvOnes;          // K^-1 1
  double onesKInvOnes = 0;           // 1^T K^-1 1
  double mean = 0;                   // GLS constant mean, standardised
  double yMean = 0, yScale = 1;      // standardisation
  Eigen::VectorXd inverseLength;     // 1 / l per input
  double signal = 1, noise = 0;      // standardised variances
};

namespace {

constexpr double kJitter = 1e-10;  // keeps the Cholesky of noise-free data well posed

double correlation(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::VectorXd>& b,
                   const Eigen::VectorXd& inverseLength) {
  return matern52((a - b).cwiseProduct(inverseLength).norm());
}

// Negative log marginal likelihood with the constant mean profiled out by GLS
// (RW eq. 2.30 with m = 1^T K^-1 y / 1^T K^-1 1, RW sec. 2.7); fills `f`.
double negativeLogLikelihood(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, const std::vector<double>& theta,
                             GaussianProcess::Fitted* f) {
  const Eigen::Index n = x.rows(), d = x.cols();
  Eigen::VectorXd inverseLength(d);
  for (Eigen::Index j = 0; j < d; ++j) inverseLength[j] = std::exp(-theta[j]);
  const double signal = std::exp(theta[d]), noise = std::exp(theta[d + 1]);
  Eigen::MatrixXd k(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    k(i, i) = signal + noise + kJitter;
    for (Eigen::Index j = 0; j < i; ++j)
      k(i, j) = k(j, i) = signal * correlation(x.row(i).transpose(), x.row(j).transpose(), inverseLength);
  }
  Eigen::LLT<Eigen::MatrixXd> llt(k);
  if (llt.info() != Eigen::Success) return 1e300;
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(n);
  const Eigen::VectorXd kInvOnes = llt.solve(ones);
  const double onesKInvOnes = ones.dot(kInvOnes);
  const double mean = kInvOnes.dot(y) / onesKInvOnes;
  const Eigen::VectorXd alpha = llt.solve(y - mean * ones);
  const double logDet = 2 * llt.matrixL().toDenseMatrix().diagonal().array().log().sum();
  const double nll = 0.5 * (y - mean * ones).dot(alpha) + 0.5 * logDet + 0.5 * n * std::log(2 * M_PI);
  if (f) {
    f->llt = std::move(llt);
    f->alpha = alpha;
    f->kInvOnes = kInvOnes;
    f->onesKInvOnes = onesKInvOnes;
    f->mean = mean;
    f->inverseLength = inverseLength;
    f->signal = signal;
    f->noise = noise;
  }
  return std::isfinite(nll) ? nll : 1e300;
}

struct LikelihoodData {
  const Eigen::MatrixXd& x;
  const Eigen::VectorXd& y;
};

double nloptObjective(const std::vector<double>& theta, std::vector<double>& /*derivative-free*/, void* data) {
  const auto* d = static_cast<const LikelihoodData*>(data);
  return negativeLogLikelihood(d->x, d->y, theta, nullptr);
}

}  // namespace

GaussianProcess::GaussianProcess() = default;
GaussianProcess::GaussianProcess(const GaussianProcess& o)
    : fitted_(o.fitted_ ? std::make_unique<Fitted>(*o.fitted_) : nullptr),
      hyper_(o.hyper_),
      logLikelihood_(o.logLikelihood_),
      dim_(o.dim_) {}
GaussianProcess& GaussianProcess::operator=(const GaussianProcess& o) {
  if (this != &o) *this = GaussianProcess(o);
  return *this;
}
GaussianProcess::GaussianProcess(GaussianProcess&&) noexcept = default;
GaussianProcess& GaussianProcess::operator=(GaussianProcess&&) noexcept = default;
GaussianProcess::~GaussianProcess() = default;

GaussianProcess GaussianProcess::fit(const std::vector<std::vector<double>>& points, const std::vector<double>& y,
                                     const GpOptions& o) {
  if (points.size() != y.size() || points.size() < 2)
    throw Error(SourceLocation{"", 0, "surrogate"}, "2 points or more, one response each",
                fmt::format("{} points and {} responses", points.size(), y.size()));
  const std::size_t n = points.size(), d = points[0].size();
  if (d == 0) throw Error(SourceLocation{"", 0, "surrogate"}, "points with 1 coordinate or more", "0");
  Eigen::MatrixXd x(n, d);
  Eigen::VectorXd ys(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (points[i].size() != d || !std::isfinite(y[i]))
      throw Error(SourceLocation{"", 0, "surrogate"}, fmt::format("{} coordinates and a finite response", d),
                  fmt::format("point {}: {} coordinates, response {}", i, points[i].size(), y[i]));
    for (std::size_t j = 0; j < d; ++j) x(i, j) = points[i][j];
    ys[i] = y[i];
  }
  GaussianProcess gp;
  gp.dim_ = d;
  gp.fitted_ = std::make_unique<Fitted>();
  Fitted& f = *gp.fitted_;
  f.x = x;
  f.yMean = ys.mean();
  const double sd = std::sqrt((ys.array() - f.yMean).square().sum() / n);
  f.yScale = sd > 0 ? sd : 1;  // constant data: nothing to scale
  const Eigen::VectorXd yStd = (ys.array() - f.yMean) / f.yScale;

  // Hyperparameters in log space, bounded; restarts from seeded random points.
  std::vector<double> lower(d + 2), upper(d + 2);
  for (std::size_t j = 0; j < d; ++j) lower[j] = std::log(o.minLengthScale), upper[j] = std::log(o.maxLengthScale);
  lower[d] = std::log(o.minSignal), upper[d] = std::log(o.maxSignal);
  lower[d + 1] = std::log(o.minNoise), upper[d + 1] = std::log(o.maxNoise);
  std::vector<double> start(d + 2, std::log(0.3));
  start[d] = 0;                 // unit signal variance: the data are standardised
  start[d + 1] = std::log(1e-3);
  for (std::size_t k = 0; k < d + 2; ++k) start[k] = std::clamp(start[k], lower[k], upper[k]);
  LikelihoodData data{x, yStd};
  RandomStream random(o.seed);
  std::vector<double> best;
  double bestValue = std::numeric_limits<double>::infinity();
  for (int r = 0; r <= o.restarts; ++r) {
    std::vector<double> theta = start;
    if (r > 0)
      for (std::size_t k = 0; k < d + 2; ++k) theta[k] = random.uniform(lower[k], upper[k]);
    nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(d + 2));
    opt.set_lower_bounds(lower);
    opt.set_upper_bounds(upper);
    opt.set_min_objective(nloptObjective, &data);
    opt.set_xtol_abs(1e-4);  // log units: 0.01 % in a length scale or variance
    opt.set_maxeval(200 * static_cast<int>(d + 2));
    double value = 0;
    try {
      opt.optimize(theta, value);
    } catch (const std::exception&) {
      value = negativeLogLikelihood(x, yStd, theta, nullptr);  // keep what it reached
    }
    if (value < bestValue) bestValue = value, best = theta;
  }
  gp.logLikelihood_ = -negativeLogLikelihood(x, yStd, best, &f);
  gp.hyper_.lengthScales.resize(d);
  for (std::size_t j = 0; j < d; ++j) gp.hyper_.lengthScales[j] = std::exp(best[j]);
  gp.hyper_.signalVariance = f.signal * f.yScale * f.yScale;
  gp.hyper_.noiseVariance = f.noise * f.yScale * f.yScale;
  return gp;
}

namespace {
struct CrossTerms {
  Eigen::VectorXd v;  // L^-1 k*
  double g = 0;       // 1 - 1^T K^-1 k*  (the mean's share, RW eq. 2.42)
};
CrossTerms crossTerms(const GaussianProcess::Fitted& f, const Eigen::VectorXd& x, Eigen::VectorXd* kStar) {
  const Eigen::Index n = f.x.rows();
  Eigen::VectorXd k(n);
  for (Eigen::Index i = 0; i < n; ++i) k[i] = f.signal * correlation(f.x.row(i).transpose(), x, f.inverseLength);
  CrossTerms c;
  c.v = f.llt.matrixL().solve(k);
  c.g = 1 - f.kInvOnes.dot(k);
  if (kStar) *kStar = std::move(k);
  return c;
}
Eigen::VectorXd toEigen(const std::vector<double>& x, std::size_t d) {
  if (x.size() != d)
    throw Error(SourceLocation{"", 0, "surrogate"}, fmt::format("a point of {} coordinates", d),
                fmt::format("{}", x.size()));
  return Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(d));
}
}  // namespace

GpPrediction GaussianProcess::predict(const std::vector<double>& point) const {
  const Fitted& f = *fitted_;
  Eigen::VectorXd k;
  const CrossTerms c = crossTerms(f, toEigen(point, dim_), &k);
  // Mean and variance with the GLS mean's own uncertainty (RW eqs. 2.25-2.26, 2.42).
  const double mean = f.mean + k.dot(f.alpha);
  const double var = std::max(0.0, f.signal - c.v.squaredNorm() + c.g * c.g / f.onesKInvOnes);
  const double s2 = f.yScale * f.yScale;
  return {f.yMean + f.yScale * mean, var * s2, (var + f.noise) * s2};
}

double GaussianProcess::covariance(const std::vector<double>& a, const std::vector<double>& b) const {
  const Fitted& f = *fitted_;
  const Eigen::VectorXd ea = toEigen(a, dim_), eb = toEigen(b, dim_);
  const CrossTerms ca = crossTerms(f, ea, nullptr), cb = crossTerms(f, eb, nullptr);
  const double c = f.signal * correlation(ea, eb, f.inverseLength) - ca.v.dot(cb.v) + ca.g * cb.g / f.onesKInvOnes;
  return c * f.yScale * f.yScale;
}

}  // namespace grist::calibrate

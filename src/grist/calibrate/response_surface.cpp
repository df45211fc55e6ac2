#include "grist/calibrate/response_surface.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "grist/breakage/incomplete_beta.hpp"

namespace grist::calibrate {

int quadraticTermCount(int k) { return 1 + 2 * k + k * (k - 1) / 2; }

std::vector<double> quadraticTerms(const std::vector<double>& x) {
  const std::size_t k = x.size();
  std::vector<double> t;
  t.reserve(static_cast<std::size_t>(quadraticTermCount(static_cast<int>(k))));
  t.push_back(1.0);
  for (double v : x) t.push_back(v);
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = i + 1; j < k; ++j) t.push_back(x[i] * x[j]);
  for (double v : x) t.push_back(v * v);
  return t;
}

std::vector<std::string> quadraticTermNames(const std::vector<std::string>& names) {
  std::vector<std::string> t{"1"};
  for (const auto& n : names) t.push_back(n);
  for (std::size_t i = 0; i < names.size(); ++i)
    for (std::size_t j = i + 1; j < names.size(); ++j) t.push_back(names[i] + "*" + names[j]);
  for (const auto& n : names) t.push_back(n + "^2");
  return t;
}

double ResponseSurface::predict(const std::vector<double>& x) const {
  const std::vector<double> t = quadraticTerms(x);
  double y = 0;
  for (std::size_t i = 0; i < t.size(); ++i) y += coefficients[i] * t[i];
  return y;
}

double fisherSurvival(double f, double d1, double d2) {
  if (!(f >= 0)) return f < 0 ? 1.0 : std::numeric_limits<double>::quiet_NaN();
  if (std::isinf(f)) return 0.0;
  return regularizedIncompleteBeta(d2 / 2, d1 / 2, d2 / (d2 + d1 * f));
}

ResponseSurface fitQuadratic(const std::vector<std::vector<double>>& x, const std::vector<double>& y) {
  if (x.empty() || x.size() != y.size()) throw std::invalid_argument("no points, or points and values differ in number");
  const int k = static_cast<int>(x[0].size());
  const int p = quadraticTermCount(k);
  const int n = static_cast<int>(x.size());
  if (n < p)
    throw std::invalid_argument("the full quadratic in " + std::to_string(k) + " parameters has " + std::to_string(p) +
                                " terms but the study has " + std::to_string(n) + " points with a value");
  Eigen::MatrixXd X(n, p);
  Eigen::VectorXd Y(n);
  for (int r = 0; r < n; ++r) {
    const auto t = quadraticTerms(x[static_cast<std::size_t>(r)]);
    for (int c = 0; c < p; ++c) X(r, c) = t[static_cast<std::size_t>(c)];
    Y(r) = y[static_cast<std::size_t>(r)];
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
  qr.setThreshold(1e-10);
  if (qr.rank() < p)
    throw std::invalid_argument("the design does not determine all " + std::to_string(p) +
                                " terms of the full quadratic (rank " + std::to_string(qr.rank()) +
                                "; a square needs 3 levels of its parameter)");
  const Eigen::VectorXd b = qr.solve(Y);
  ResponseSurface s;
  s.k = k;
  s.observations = n;
  s.residualDof = n - p;
  s.coefficients.assign(b.data(), b.data() + p);
  const Eigen::VectorXd fitted = X * b;
  const double mean = Y.mean();
  s.sse = (Y - fitted).squaredNorm();
  s.ssr = (fitted.array() - mean).matrix().squaredNorm();
  const double sst = (Y.array() - mean).matrix().squaredNorm();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.rSquared = sst > 0 ? 1 - s.sse / sst : nan;
  s.adjustedRSquared = (sst > 0 && n > p) ? 1 - (1 - s.rSquared) * (n - 1.0) / (n - p) : nan;
  s.standardErrors.assign(static_cast<std::size_t>(p), nan);
  if (n > p) {
    const double s2 = s.sse / (n - p);
    const Eigen::MatrixXd cov = s2 * (X.transpose() * X).inverse();
    for (int c = 0; c < p; ++c) s.standardErrors[static_cast<std::size_t>(c)] = std::sqrt(std::max(0.0, cov(c, c)));
    if (p > 1) {
      s.fStatistic = s.sse > 0 ? (s.ssr / (p - 1)) / s2 : std::numeric_limits<double>::infinity();
      s.pValue = fisherSurvival(s.fStatistic, p - 1, n - p);
    } else {
      s.fStatistic = s.pValue = nan;
    }
  } else {
    s.fStatistic = s.pValue = nan;
  }
  return s;
}

SobolIndices sobolIndices(const ResponseSurface& s) {
  const std::size_t k = static_cast<std::size_t>(s.k);
  const auto& b = s.coefficients;
  std::vector<double> main(k), inter(k, 0.0);
  double total = 0;
  for (std::size_t i = 0; i < k; ++i) {
    const double bi = b[1 + i], bii = b[1 + k + k * (k - 1) / 2 + i];
    main[i] = bi * bi / 3 + bii * bii * 4.0 / 45.0;
    total += main[i];
  }
  std::size_t c = 1 + k;
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = i + 1; j < k; ++j, ++c) {
      const double v = b[c] * b[c] / 9;
      inter[i] += v, inter[j] += v;
      total += v;
    }
  SobolIndices r;
  r.variance = total;
  r.firstOrder.assign(k, 0.0);
  r.total.assign(k, 0.0);
  if (total > 0)
    for (std::size_t i = 0; i < k; ++i) r.firstOrder[i] = main[i] / total, r.total[i] = (main[i] + inter[i]) / total;
  return r;
}

}  // namespace grist::calibrate

#include "grist/analysis/least_squares.hpp"

#include <Eigen/Dense>
#include <unsupported/Eigen/NonLinearOptimization>

#include <cmath>
#include <limits>

#include "grist/breakage/incomplete_beta.hpp"

namespace grist {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The functor shape Eigen's LevenbergMarquardt expects.
struct Functor {
  using Scalar = double;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;

  const ResidualFunction* f;
  int n, m;
  mutable std::vector<double> x, r;
  mutable int calls = 0;
  int inputs() const { return n; }
  int values() const { return m; }
  int operator()(const Eigen::VectorXd& xv, Eigen::VectorXd& fv) const {
    for (int k = 0; k < n; ++k) x[k] = xv[k];
    (*f)(x, r);
    ++calls;
    for (int k = 0; k < m; ++k) fv[k] = r[k];
    return 0;
  }
};

}  // namespace

LeastSquaresResult levenbergMarquardt(const ResidualFunction& residual, std::size_t m, std::vector<double> x0) {
  const int n = static_cast<int>(x0.size());
  Functor functor{&residual, n, static_cast<int>(m), std::vector<double>(x0.size()), std::vector<double>(m)};
  // Central differences: the Jacobian to ~1e-10, so the minimiser is found to
  // ~1e-10 as well (forward differences stop near 1e-8).
  using Diff = Eigen::NumericalDiff<Functor, Eigen::Central>;
  Diff diff(functor);
  Eigen::LevenbergMarquardt<Diff> lm(diff);
  // Tolerances at round-off: the fits are small (<= 3 parameters, <= a few
  // thousand residuals), so the last digits cost nothing and exact data is
  // recovered to ~1e-10.
  lm.parameters.ftol = 1e-15;
  lm.parameters.xtol = 1e-15;
  lm.parameters.maxfev = 20000;
  Eigen::VectorXd x = Eigen::Map<Eigen::VectorXd>(x0.data(), n);
  const auto status = lm.minimize(x);
  LeastSquaresResult out;
  out.converged = status == Eigen::LevenbergMarquardtSpace::RelativeReductionTooSmall ||
                  status == Eigen::LevenbergMarquardtSpace::RelativeErrorTooSmall ||
                  status == Eigen::LevenbergMarquardtSpace::RelativeErrorAndReductionTooSmall ||
                  status == Eigen::LevenbergMarquardtSpace::CosinusTooSmall ||
                  status == Eigen::LevenbergMarquardtSpace::FtolTooSmall ||
                  status == Eigen::LevenbergMarquardtSpace::XtolTooSmall ||
                  status == Eigen::LevenbergMarquardtSpace::GtolTooSmall;
  out.x.assign(x.data(), x.data() + n);
  Eigen::VectorXd fv(m);
  functor(x, fv);
  out.sse = fv.squaredNorm();
  out.dof = static_cast<int>(m) - n;
  out.evaluations = functor.calls;
  // Jacobian by central differences at the minimiser.
  Eigen::MatrixXd J(m, n);
  Eigen::VectorXd fp(m), fm(m);
  for (int j = 0; j < n; ++j) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[j]));
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    functor(xp, fp);
    functor(xm, fm);
    J.col(j) = (fp - fm) / (2 * h);
  }
  out.standardError.assign(n, kNaN);
  out.covariance.assign(n, std::vector<double>(n, kNaN));
  const Eigen::MatrixXd JtJ = J.transpose() * J;
  Eigen::FullPivLU<Eigen::MatrixXd> lu(JtJ);
  if (out.dof > 0 && lu.isInvertible()) {
    // Asymptotic covariance of the least-squares estimate: s^2 (J^T J)^-1.
    const Eigen::MatrixXd cov = (out.sse / out.dof) * lu.inverse();
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) out.covariance[i][j] = cov(i, j);
      out.standardError[i] = cov(i, i) >= 0 ? std::sqrt(cov(i, i)) : kNaN;
    }
  }
  return out;
}

double studentTQuantile(double p, double dof) {
  if (!(p > 0 && p < 1) || !(dof > 0)) return kNaN;
  // CDF(t) for t >= 0: 1 - I_{dof/(dof+t^2)}(dof/2, 1/2) / 2; symmetric.
  const auto cdf = [dof](double t) {
    const double tail = 0.5 * regularizedIncompleteBeta(0.5 * dof, 0.5, dof / (dof + t * t));
    return t >= 0 ? 1 - tail : tail;
  };
  double lo = -1, hi = 1;
  while (cdf(lo) > p) lo *= 2;
  while (cdf(hi) < p) hi *= 2;
  for (int k = 0; k < 200 && hi - lo > 1e-15 * std::max(1.0, std::abs(hi)); ++k) {
    const double mid = 0.5 * (lo + hi);
    (cdf(mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double confidenceHalfWidth95(double standardError, int dof) {
  if (dof <= 0) return kNaN;
  return studentTQuantile(0.975, dof) * standardError;
}

FittedParameter fittedParameter(const LeastSquaresResult& fit, std::size_t k) {
  const double se = fit.standardError[k], h = confidenceHalfWidth95(se, fit.dof);
  return {fit.x[k], se, fit.x[k] - h, fit.x[k] + h};
}

FittedParameter fittedLogParameter(const LeastSquaresResult& fit, std::size_t k) {
  const double se = fit.standardError[k], h = confidenceHalfWidth95(se, fit.dof), v = std::exp(fit.x[k]);
  return {v, v * se, std::exp(fit.x[k] - h), std::exp(fit.x[k] + h)};
}

double coefficientOfDetermination(const std::vector<double>& y, double sse) {
  double mean = 0;
  for (double v : y) mean += v;
  mean /= static_cast<double>(y.size());
  double sst = 0;
  for (double v : y) sst += (v - mean) * (v - mean);
  return sst > 0 ? 1 - sse / sst : kNaN;
}

}  // namespace grist

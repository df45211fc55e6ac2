// Restitution <-> damping maps for the clipped normal contact laws. The method
// and the scaling are documented at the top of restitution_map.hpp.
#include "grist/contact/restitution_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "grist/core/constants.hpp"

namespace grist {

namespace restitution_detail {
namespace {

constexpr double kTolerance = 1e-14;      // per-step abs/rel tolerance of the integrator
constexpr long kMaxSteps = 1'000'000;     // guard; a solve takes ~600 steps
constexpr double kTableMaxDamping = 64.0;  // e(64) = 6.1e-5 < kMinInvertibleRestitution
constexpr std::size_t kTableSize = 65;
constexpr double kInverseTolerance = 1e-13;  // |e(d) - e| at which the inverse stops

struct State {
  double x, v;
};

// The scaled contact: x'' = -force(x, x'); contactOver(x, x') says the contact
// has ended (force zero crossed while x' < 0, or x back at 0).
struct ScaledContact {
  ContactLaw law;
  double damping;  // a = sqrt(5) beta (Hertz) or 2 zeta (linear)
  bool clipped;

  // Unclipped force; only called with x > 0.
  double rawForce(double x, double v) const {
    if (law == ContactLaw::Hertz) {
      const double q = std::sqrt(std::sqrt(x));  // x^{1/4}
      return x * std::sqrt(x) + damping * q * v;
    }
    return x + damping * v;
  }

  double acceleration(double x, double v) const {
    if (x <= 0.0) return 0.0;  // out of contact (only reached inside a final step)
    const double f = rawForce(x, v);
    return clipped ? -std::max(0.0, f) : -f;
  }

  // Positive during the contact, <= 0 once it is over (monotone across the
  // end). Hertz: F = x^{1/4} (x^{5/4} + a v), so g = x^{5/4} + a v has the
  // sign of F without the x^{1/4} factor; for x <= 0 we continue with x + a v
  // (continuous at x = 0, negative there since v < 0).
  double endFunction(const State& s) const {
    if (!clipped) return s.x;
    if (law == ContactLaw::Hertz) {
      if (s.x > 0.0) return s.x * std::sqrt(std::sqrt(s.x)) + damping * s.v;
      return s.x + damping * s.v;
    }
    return s.x + damping * s.v;
  }
};

// One Dormand-Prince 5(4) step; err (may be null) receives the embedded error.
void dopriStep(const ScaledContact& c, const State& y, double h, State& out, State* err) {
  constexpr double a21 = 1.0 / 5.0;
  constexpr double a31 = 3.0 / 40.0, a32 = 9.0 / 40.0;
  constexpr double a41 = 44.0 / 45.0, a42 = -56.0 / 15.0, a43 = 32.0 / 9.0;
  constexpr double a51 = 19372.0 / 6561.0, a52 = -25360.0 / 2187.0, a53 = 64448.0 / 6561.0,
                   a54 = -212.0 / 729.0;
  constexpr double a61 = 9017.0 / 3168.0, a62 = -355.0 / 33.0, a63 = 46732.0 / 5247.0,
                   a64 = 49.0 / 176.0, a65 = -5103.0 / 18656.0;
  constexpr double b1 = 35.0 / 384.0, b3 = 500.0 / 1113.0, b4 = 125.0 / 192.0,
                   b5 = -2187.0 / 6784.0, b6 = 11.0 / 84.0;
  // b - b_hat (5th minus embedded 4th order weights)
  constexpr double e1 = 71.0 / 57600.0, e3 = -71.0 / 16695.0, e4 = 71.0 / 1920.0,
                   e5 = -17253.0 / 339200.0, e6 = 22.0 / 525.0, e7 = -1.0 / 40.0;

  auto f = [&c](double x, double v) { return State{v, c.acceleration(x, v)}; };
  const State k1 = f(y.x, y.v);
  const State k2 = f(y.x + h * a21 * k1.x, y.v + h * a21 * k1.v);
  const State k3 = f(y.x + h * (a31 * k1.x + a32 * k2.x), y.v + h * (a31 * k1.v + a32 * k2.v));
  const State k4 = f(y.x + h * (a41 * k1.x + a42 * k2.x + a43 * k3.x),
                     y.v + h * (a41 * k1.v + a42 * k2.v + a43 * k3.v));
  const State k5 = f(y.x + h * (a51 * k1.x + a52 * k2.x + a53 * k3.x + a54 * k4.x),
                     y.v + h * (a51 * k1.v + a52 * k2.v + a53 * k3.v + a54 * k4.v));
  const State k6 = f(y.x + h * (a61 * k1.x + a62 * k2.x + a63 * k3.x + a64 * k4.x + a65 * k5.x),
                     y.v + h * (a61 * k1.v + a62 * k2.v + a63 * k3.v + a64 * k4.v + a65 * k5.v));
  out.x = y.x + h * (b1 * k1.x + b3 * k3.x + b4 * k4.x + b5 * k5.x + b6 * k6.x);
  out.v = y.v + h * (b1 * k1.v + b3 * k3.v + b4 * k4.v + b5 * k5.v + b6 * k6.v);
  if (err != nullptr) {
    const State k7 = f(out.x, out.v);
    err->x = h * (e1 * k1.x + e3 * k3.x + e4 * k4.x + e5 * k5.x + e6 * k6.x + e7 * k7.x);
    err->v = h * (e1 * k1.v + e3 * k3.v + e4 * k4.v + e5 * k5.v + e6 * k6.v + e7 * k7.v);
  }
}

double integrate(const ScaledContact& c) {
  State y{0.0, 1.0};
  double h = 1e-3;
  for (long step = 0; step < kMaxSteps; ++step) {
    State next{}, err{};
    dopriStep(c, y, h, next, &err);
    auto scaled = [](double e, double a, double b) {
      return std::fabs(e) / (kTolerance + kTolerance * std::max(std::fabs(a), std::fabs(b)));
    };
    const double errNorm = std::max(scaled(err.x, y.x, next.x), scaled(err.v, y.v, next.v));
    if (!(errNorm <= 1.0)) {  // reject (also catches NaN)
      h *= std::isfinite(errNorm) ? std::max(0.2, 0.9 * std::pow(errNorm, -0.2)) : 0.2;
      continue;
    }
    if (c.endFunction(next) <= 0.0) {
      // The contact ended inside [0, h]: bisect on the step length, redoing
      // the step from y, for the first state with endFunction <= 0.
      double lo = 0.0, hi = h;
      State end = next;
      for (int it = 0; it < 60 && hi - lo > 1e-15 * h; ++it) {
        const double mid = 0.5 * (lo + hi);
        State trial{};
        dopriStep(c, y, mid, trial, nullptr);
        if (c.endFunction(trial) <= 0.0) {
          hi = mid;
          end = trial;
        } else {
          lo = mid;
        }
      }
      return -end.v;
    }
    y = next;
    h *= std::min(5.0, 0.9 * std::pow(std::max(errNorm, 1e-10), -0.2));
  }
  throw std::runtime_error("restitution_map: contact ODE did not end within " +
                           std::to_string(kMaxSteps) + " steps");
}

void checkDamping(double d, const char* what) {
  if (!(d >= 0.0) || !std::isfinite(d)) {
    throw std::invalid_argument(std::string("restitution_map: ") + what +
                                " must be finite and >= 0, got " + std::to_string(d));
  }
}

void checkRestitution(double e, const char* fn) {
  if (!(e > 0.0 && e <= 1.0)) {
    throw std::invalid_argument(std::string(fn) + ": restitution must be in (0, 1], got " +
                                std::to_string(e));
  }
}

double invert(ContactLaw law, double e, const char* fn) {
  checkRestitution(e, fn);
  if (e == 1.0) return 0.0;
  if (e < kMinInvertibleRestitution) {
    throw std::invalid_argument(std::string(fn) + ": restitution " + std::to_string(e) +
                                " is below the supported range [1e-4, 1] of the clipped-contact "
                                "inverse (it would need a damping above ~50)");
  }
  const RestitutionTable& t = table(law);
  // restitution is strictly decreasing: first node with e_i < e.
  const auto it = std::lower_bound(t.restitution.begin(), t.restitution.end(), e,
                                   [](double ei, double target) { return ei >= target; });
  if (it == t.restitution.begin() || it == t.restitution.end()) {
    throw std::logic_error("restitution_map: table does not bracket the target");
  }
  const auto i = static_cast<std::size_t>(it - t.restitution.begin());
  double a = t.damping[i - 1], fa = t.restitution[i - 1] - e;  // fa >= 0
  double b = t.damping[i], fb = t.restitution[i] - e;          // fb < 0
  if (fa == 0.0) return a;
  // Illinois iteration on f(d) = e(d) - e, keeping the bracket [a, b].
  double best = std::fabs(fa) < std::fabs(fb) ? a : b;
  double bestF = std::min(std::fabs(fa), std::fabs(fb));
  int side = 0;
  for (int iter = 0; iter < 100 && bestF > kInverseTolerance; ++iter) {
    double c = (a * fb - b * fa) / (fb - fa);
    if (!(c > a && c < b)) c = 0.5 * (a + b);
    if (b - a <= 1e-15 * b) break;
    const double fc = solveRestitution(law, c) - e;
    if (std::fabs(fc) < bestF) {
      bestF = std::fabs(fc);
      best = c;
    }
    if (fc == 0.0) break;
    if (fc > 0.0) {
      a = c;
      fa = fc;
      if (side == -1) fb *= 0.5;
      side = -1;
    } else {
      b = c;
      fb = fc;
      if (side == 1) fa *= 0.5;
      side = 1;
    }
  }
  return best;
}

}  // namespace

double solveRestitution(ContactLaw law, double damping, bool clipped) {
  checkDamping(damping, "damping");
  if (!clipped && damping >= 1.0) {
    throw std::invalid_argument(
        "restitution_map: the unclipped contact does not rebound for damping >= 1");
  }
  if (damping == 0.0) return 1.0;  // conservative: energy conservation gives e = 1 exactly
  const double a = law == ContactLaw::Hertz ? std::sqrt(5.0) * damping : 2.0 * damping;
  return integrate(ScaledContact{law, a, clipped});
}

double clippedRestitutionExact(double z) {
  checkDamping(z, "damping");
  if (z == 0.0) return 1.0;
  if (z == 1.0) return std::exp(-2.0);
  if (z < 1.0) return std::exp(-2.0 * z * std::acos(z) / std::sqrt((1.0 - z) * (1.0 + z)));
  return std::exp(-2.0 * z * std::acosh(z) / std::sqrt((z - 1.0) * (z + 1.0)));
}

RestitutionTable buildTable(ContactLaw law) {
  RestitutionTable t;
  t.damping.resize(kTableSize);
  t.restitution.resize(kTableSize);
  const double du = std::log1p(kTableMaxDamping) / static_cast<double>(kTableSize - 1);
  for (std::size_t i = 0; i < kTableSize; ++i) {
    const double d = i + 1 == kTableSize ? kTableMaxDamping : std::expm1(du * static_cast<double>(i));
    t.damping[i] = d;
    t.restitution[i] = solveRestitution(law, d);
  }
  return t;
}

const RestitutionTable& table(ContactLaw law) {
  if (law == ContactLaw::Hertz) {
    static const RestitutionTable hertz = buildTable(ContactLaw::Hertz);
    return hertz;
  }
  static const RestitutionTable linear = buildTable(ContactLaw::Linear);
  return linear;
}

}  // namespace restitution_detail

double tsujiBeta(double e) {
  restitution_detail::checkRestitution(e, "tsujiBeta");
  if (e == 1.0) return 0.0;
  const double l = std::log(e);
  return -l / std::sqrt(l * l + kPi * kPi);
}

double hertzRestitutionClipped(double beta) {
  return restitution_detail::solveRestitution(restitution_detail::ContactLaw::Hertz, beta);
}

double hertzBetaForRestitution(double e) {
  return restitution_detail::invert(restitution_detail::ContactLaw::Hertz, e,
                                    "hertzBetaForRestitution");
}

double linearRestitutionClipped(double zeta) {
  return restitution_detail::solveRestitution(restitution_detail::ContactLaw::Linear, zeta);
}

double linearZetaForRestitution(double e) {
  return restitution_detail::invert(restitution_detail::ContactLaw::Linear, e,
                                    "linearZetaForRestitution");
}

double linearRestitutionUnclipped(double zeta) {
  restitution_detail::checkDamping(zeta, "zeta");
  if (zeta >= 1.0) return 0.0;
  return std::exp(-kPi * zeta / std::sqrt((1.0 - zeta) * (1.0 + zeta)));
}

}  // namespace grist

// Restitution <-> damping maps for the CLIPPED normal contact laws.
//
// ============================================================================
// Restitution of a clipped contact (method; copied into docs/physics.md)
// ============================================================================
//
// Force laws (overlap delta >= 0, overlap rate ddelta > 0 while approaching,
// effective mass m*):
//   Hertz + Tsuji-type damping (seed 002, eqs. 1, 5, 6):
//     F = K delta^{3/2} + 2 sqrt(5/6) beta sqrt(S_n m*) ddelta,
//     K = 4/3 E* sqrt(R*),  S_n = 2 E* sqrt(R* delta) = (3/2) K delta^{1/2}
//   Linear spring-dashpot:
//     F = k delta + 2 zeta sqrt(k m*) ddelta
// grist clips the force, F_used = max(0, F): a contact never pulls.
//
// Scaling (both laws are scale-free, so e depends on beta resp. zeta only).
// Impact speed v0 > 0; write delta = L x, t = T tau, ' = d/dtau.
//   Hertz: m* delta'' = -max(0, K delta^{3/2} + 2 sqrt(5/6) beta
//                                   sqrt(3/2 K m*) delta^{1/4} ddelta).
//     Take L = v0 T (so x'(0) = 1) and divide by m* L / T^2:
//       x'' = -max(0, Lam x^{3/2} + 2 sqrt(5/6) sqrt(3/2) beta sqrt(Lam) x^{1/4} x'),
//       Lam = K L^{1/2} T^2 / m*   [sqrt(K/m*) L^{1/4} T = sqrt(Lam)].
//     Lam = 1 fixes T = (m* / (K sqrt(v0)))^{2/5}, L = v0 T, and since
//     2 sqrt(5/6) sqrt(3/2) = 2 sqrt(5/4) = sqrt(5):
//       x'' = -max(0, x^{3/2} + a x^{1/4} x'),  a = sqrt(5) beta
//     (i.e. c sqrt(3/2) x^{1/4} x' with c = 2 sqrt(5/6) beta),
//     x(0) = 0, x'(0) = 1.
//   Linear: T = sqrt(m*/k), L = v0 T:  x'' = -max(0, x + 2 zeta x').
// The rebound speed in units of v0 is e = v_out / v0, independent of v0, m*,
// E*, R*, k.
//
// End of contact. While x' >= 0 (and x > 0) the force is positive. After the
// turning point the (unclipped) force first reaches zero with x' < 0 at
// x^{5/4} = -a x' (Hertz) resp. x = -2 zeta x' (linear), before x returns
// to 0. From there on F < 0 would be required, so the clipped force is 0, the
// body moves at constant speed and leaves: e = -x' at that first zero of F
// (for zero damping the zero is at x = 0 and e = 1 exactly by energy
// conservation). Unlike the unclipped model the clipped one never "sticks":
// e > 0 for every finite damping and e -> 0 only as damping -> infinity
// (e ~ 1/(4 zeta^2) for large zeta). Hence the peers' mapping
//   beta = -ln e / sqrt(ln^2 e + pi^2)     (seed 002 eq. 5, tsujiBeta)
// -- the exact inverse of the UNclipped linear law e = exp(-pi zeta /
// sqrt(1 - zeta^2)) -- under-damps a clipped contact: input e = 0.1 rebounds
// at e = 0.2527 (Hertz and linear alike, see below).
//
// Numerical method (hertzRestitutionClipped, linearRestitutionClipped).
// The scaled ODE is integrated with an adaptive Dormand-Prince 5(4) scheme
// (mixed abs/rel tolerance 1e-14 per step; error estimate from the embedded
// 4th-order solution). Adaptivity matters for Hertz: x^{1/4} is not smooth at
// x = 0, so the first steps shrink automatically. After every
// accepted step the sign of the force-zero function g is tested (Hertz:
// g = x^{5/4} + a x', linear: g = x + 2 zeta x'; g <= 0 at the end of a step
// means the force has crossed zero inside it); the crossing is then located by
// bisection on the length of that last step, redone from its start, to
// 1e-15 of the step, and e = -x' there. (At the crossing dx'/dtau = -F = 0,
// so e is insensitive to the crossing time.) Accuracy: |e - e_exact| is about
// 1e-12; a solve costs ~600 steps (~0.1 ms).
//
// Inverse (hertzBetaForRestitution, linearZetaForRestitution). On first use
// each law tabulates e on 65 damping values  d_i = expm1(i ln(65) / 64),
// i = 0..64, i.e. 0 <= d <= 64 (a thread-safe function-local static, built in
// a few ms). e(d) is strictly decreasing; the table brackets the target e
// between two nodes, and an Illinois (modified regula falsi) iteration on the
// direct ODE solve refines the damping until |e(d) - e| <= 1e-13 (a few
// solves, ~0.5 ms). Supported range: kMinInvertibleRestitution = 1e-4 <= e <= 1
// (d ~ 50 at e = 1e-4, d = 64 gives e = 6.1e-5); e = 1 returns 0; e outside
// (0, 1] or below 1e-4 throws std::invalid_argument.
//
// Exact result (found while checking the solver; used as an independent
// check in the tests, see clippedRestitutionExact). For x > 0 substitute
//   X = x^{5/4},  P = x' / lambda,  lambda = 2/sqrt(5),
//   ds = (5/4) lambda x^{1/4} dtau  (a time change, singular only at x = 0).
// Then dX/ds = P and dP/ds = -(X + 2 beta P): the scaled Hertz-Tsuji contact is
// the linear spring-dashpot with zeta = beta in a distorted time, and its
// force-zero condition X + a lambda P = X + 2 beta P = 0 is the linear one too.
// Because the linear phase portrait is homogeneous (scaling (X, P) maps
// solutions to solutions), the restitution -P_end/P_start is the same, so
//   e_Hertz,clipped(beta) = e_linear,clipped(zeta = beta)
//     = exp(-2 z arccos(z)  / sqrt(1 - z^2))   z = beta < 1
//     = exp(-2)                                z = 1
//     = exp(-2 z arccosh(z) / sqrt(z^2 - 1))   z > 1
// (the linear closed form follows from x = e^{-z t} sin(w t)/w, w^2 = 1 - z^2,
// and x + 2 z x' = 0 at w t = 2 arccos z, where e = e^{-z t}). The same map
// also shows that for the UNclipped Hertz-Tsuji contact seed 002 eq. 5 is
// exact: there the trap is the clipping, not eq. 5. The ODE route above is
// the implementation; the closed form agrees with it to ~1e-12.
// ============================================================================
#pragma once

#include <vector>

namespace grist {

/// Smallest restitution the inverse maps accept (the tables reach 6.1e-5).
inline constexpr double kMinInvertibleRestitution = 1e-4;

/// Seed 002 eq. (5), the peers' mapping: beta = -ln e / sqrt(ln^2 e + pi^2).
/// e in (0, 1]; returns 0 for e = 1; throws std::invalid_argument otherwise.
double tsujiBeta(double e);

/// Restitution of the clipped Hertz-Tsuji contact for damping beta >= 0
/// (scaled ODE solve). Returns 1 for beta = 0. Throws std::invalid_argument for
/// beta < 0, NaN or infinity.
double hertzRestitutionClipped(double beta);

/// The beta (for the force law above) whose CLIPPED contact rebounds at exactly
/// e. e in [kMinInvertibleRestitution, 1]; e = 1 returns 0; throws
/// std::invalid_argument otherwise.
double hertzBetaForRestitution(double e);

/// Restitution of the clipped linear spring-dashpot for damping ratio zeta >= 0
/// (scaled ODE solve). Returns 1 for zeta = 0.
double linearRestitutionClipped(double zeta);

/// The zeta whose CLIPPED linear contact rebounds at exactly e; same domain as
/// hertzBetaForRestitution.
double linearZetaForRestitution(double e);

/// Closed form of the UNclipped linear spring-dashpot (contact ends at x = 0):
/// exp(-pi zeta / sqrt(1 - zeta^2)) for 0 <= zeta < 1; 0 for zeta >= 1 (over-
/// and critically damped: x > 0 for all t, the body never comes back out).
double linearRestitutionUnclipped(double zeta);

namespace restitution_detail {

enum class ContactLaw { Hertz, Linear };

/// Restitution from the scaled ODE. clipped = false ends the contact at x = 0
/// instead (the unclipped law; then damping must be < 1, else no rebound).
/// damping is beta (Hertz) or zeta (linear).
double solveRestitution(ContactLaw law, double damping, bool clipped = true);

/// The closed form of the clipped restitution (identical for both laws with
/// zeta = beta, see the comment at the top). Independent check of the solver.
double clippedRestitutionExact(double damping);

struct RestitutionTable {
  std::vector<double> damping;      ///< increasing, damping.front() = 0
  std::vector<double> restitution;  ///< e(damping), strictly decreasing
};

/// Builds a fresh table (what the first use of an inverse map does).
RestitutionTable buildTable(ContactLaw law);

/// The table used by the inverse maps, built once (thread-safe).
const RestitutionTable& table(ContactLaw law);

}  // namespace restitution_detail
}  // namespace grist

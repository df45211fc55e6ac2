// The regularized incomplete beta function I_x(a, b), needed by the t10-tn
// fragment size family (fragment_sizes.hpp).
#pragma once

namespace grist {

/// I_x(a, b) = B(x; a, b) / B(a, b) for a, b > 0 and x in [0, 1], by the
/// continued fraction of Abramowitz & Stegun 26.5.8 evaluated with the
/// modified Lentz method (Press et al., Numerical Recipes, sec. 6.4), using
/// I_x(a, b) = 1 - I_{1-x}(b, a) where that converges faster. About 1e-14.
double regularizedIncompleteBeta(double a, double b, double x);

}  // namespace grist

// The rupture point of a compression test's force record: the running peak
// before the first drop of the force below (1 - drop_fraction) x that peak
// (docs/fit.md, docs/output.md "force_displacement"). Shared by the
// force_displacement measurement and `grist fit breakage`, so a simulated
// and a lab curve are cut by the same rule.
#pragma once

#include <cstddef>
#include <vector>

namespace grist {

/// The index of the rupture point in force[from..], or force.size() when the
/// force never falls below (1 - dropFraction) x its running peak.
std::size_t rupturePoint(const std::vector<double>& force, std::size_t from, double dropFraction);

/// Trapezoidal integral of F dD over points [from, to] (seed 000 eq. 5).
double workIntegral(const std::vector<double>& displacement, const std::vector<double>& force, std::size_t from,
                    std::size_t to);

}  // namespace grist

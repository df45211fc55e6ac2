// How far a point's measurements are from the lab targets, the number a
// study ranks its points by (docs/calibrate.md, "Objective").
#pragma once
#include <vector>

#include "grist/calibrate/batch_measure.hpp"

namespace grist::calibrate {

/// A target as the objective sees it: the lab value, its uncertainty (> 0)
/// and its weight (> 0); the optimisers' Target.
using LabValue = Target;

enum class ObjectiveKind { WeightedSquares, Multiplicative };

/// The deviation of measured y from target t in uncertainties, |y - lab| / u.
double normalisedDeviation(double y, const LabValue& t);

/// One target's term of the weighted squares, w ((y - lab) / u)^2.
inline double weightedSquare(double y, const LabValue& t) {
  const double z = (y - t.value) / t.uncertainty;
  return t.weight * z * z;
}

/// sum_t w_t ((y_t - lab_t) / u_t)^2; NaN if any y_t is NaN.
double weightedSquares(const std::vector<double>& y, const std::vector<LabValue>& targets);

/// The integral criterion of seed 002 eq. (24) and (34) applied to the
/// deviations d_t = |y_t - lab_t| / u_t of a set of points: per point
/// prod_t ((d_t - d_t,min) / (d_t,max - d_t,min))^(w_t), min and max over
/// the points of the set (a target whose deviation is the same at every
/// point gives the factor 1). Points with a NaN get NaN and are left out of
/// the min and max. 0 means some target is met best there, so the
/// criterion ranks by compromise only once no target is met exactly; see
/// docs/calibrate.md.
std::vector<double> multiplicativeCriterion(const std::vector<std::vector<double>>& y,
                                            const std::vector<LabValue>& targets);

/// The objective of each point of a set, by kind.
std::vector<double> objectiveValues(const std::vector<std::vector<double>>& y, const std::vector<LabValue>& targets,
                                    ObjectiveKind kind);

}  // namespace grist::calibrate

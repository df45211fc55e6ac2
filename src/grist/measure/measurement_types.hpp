// The factory of each measurement type, one file each (docs/measurements.md).
#pragma once
#include <memory>

#include "grist/measure/measurement.hpp"

namespace grist {

std::unique_ptr<Measurement> makePackingFraction(const MeasureSpec&, const Simulation&);
std::unique_ptr<Measurement> makeBulkDensity(const MeasureSpec&, const Simulation&);
std::unique_ptr<Measurement> makeBedHeight(const MeasureSpec&, const Simulation&);
std::unique_ptr<Measurement> makeReposeAngle(const MeasureSpec&, const Simulation&);
std::unique_ptr<Measurement> makeDynamicReposeAngle(const MeasureSpec&, const Simulation&);
std::unique_ptr<Measurement> makeDischarge(const MeasureSpec&, const Simulation&);
std::unique_ptr<Measurement> makeRestitution(const MeasureSpec&, const Simulation&);
std::unique_ptr<Measurement> makeSlidingAngle(const MeasureSpec&, const Simulation&);
std::unique_ptr<Measurement> makeForceDisplacement(const MeasureSpec&, const Simulation&);
std::unique_ptr<Measurement> makeContactForces(const MeasureSpec&, const Simulation&);
std::unique_ptr<Measurement> makeProductSize(const MeasureSpec&, const Simulation&);

}  // namespace grist

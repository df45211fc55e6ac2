// One measurement of a run (docs/measurements.md). A snapshot measurement
// reads the state when it is taken; a recorder also follows the run step by
// step (an outflow, an impact, a tilt, a press stroke) and reports what it
// recorded. Either is taken at the end of the run or of a stage, and with an
// interval also writes a time series. A recorder's state is part of the
// checkpoint (state()/restore()), so a resumed run measures the same.
#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "grist/scenario/measure_spec.hpp"

namespace grist {

class Simulation;
class AppendFile;

/// Where a measurement writes its files: <output>/measurements/, or nowhere
/// for a run without an output folder (tests). Series are appended and
/// resumable (their lengths are in the checkpoint); other files are written
/// whole, atomically.
class MeasureFiles {
 public:
  virtual ~MeasureFiles() = default;
  /// The series measurements/<name>.csv, opened with its header on first use.
  virtual void appendRow(const std::string& name, const std::vector<std::string>& columns,
                         const std::vector<double>& row) = 0;
  virtual void writeFile(const std::string& name, const std::string& content) = 0;
  virtual bool enabled() const = 0;
};

class Measurement {
 public:
  explicit Measurement(MeasureSpec spec) : spec_(std::move(spec)) {}
  virtual ~Measurement() = default;
  const MeasureSpec& spec() const { return spec_; }

  /// A fresh run, after setup (the initial particles are in place).
  virtual void begin(const Simulation&) {}
  /// Stage `name` begins.
  virtual void stageBegun(const Simulation&, const std::string& /*name*/) {}
  /// After every step. Recorders only; a snapshot does nothing here.
  virtual void afterStep(const Simulation&, MeasureFiles&) {}
  /// The result now: "value" (null with "reason" when there is nothing to
  /// measure), "unit" and the type's fields (docs/measurements.md).
  virtual nlohmann::json evaluate(const Simulation&, MeasureFiles&) const = 0;
  /// A recorder samples its own series every `interval`; a snapshot's series
  /// is its scalar results, evaluated every `interval` by the set.
  virtual bool recorder() const { return false; }
  virtual nlohmann::json state() const { return nullptr; }
  virtual void restore(const nlohmann::json&) {}

 private:
  MeasureSpec spec_;
};

std::unique_ptr<Measurement> makeMeasurement(const MeasureSpec& spec, const Simulation& sim);

/// A null result with its reason.
inline nlohmann::json nothingMeasured(const std::string& reason) {
  return {{"value", nullptr}, {"reason", reason}};
}

}  // namespace grist

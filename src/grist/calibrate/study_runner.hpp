// Runs a study's points as `grist run` processes, through a RunExecutor
// (the local cores or the ranks of an MPI job), and reads back their
// measurements. measure() has the shape of the
// optimisers' BatchMeasure callback (optimise.hpp, bayesian.hpp): unit-cube
// points in, per point the mean over its repeats of each target out (NaN
// where no repeat gave a value). Every finished run is stored at once
// (study_store.hpp), and a run already in the store is not run again.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "grist/calibrate/run_executor.hpp"
#include "grist/calibrate/study_spec.hpp"
#include "grist/calibrate/study_store.hpp"

namespace grist::calibrate {

class StudyRunner {
 public:
  /// `quiet`: no progress lines. The executor must outlive the runner.
  StudyRunner(const StudySpec& spec, StudyStore& store, RunExecutor& executor, bool quiet);

  /// Measures a batch: point j of the batch gets the study's point index
  /// next + j (indices count up over all batches of a study, so a resumed
  /// study that asks for the same batches finds its runs). Throws
  /// grist::Interrupted on Ctrl-C (the finished runs stay stored) and
  /// grist::Error when a stored run of that index has other parameter values.
  std::vector<std::vector<double>> measure(const std::vector<UnitPoint>& points);

  /// Runs started by this process, and runs found in the store.
  int runsStarted() const { return started_; }
  int runsReused() const { return reused_; }

 private:
  const StudySpec& spec_;
  StudyStore& store_;
  RunExecutor& executor_;
  bool quiet_;
  int nextPoint_ = 0;
  int started_ = 0, reused_ = 0;
};

/// The measured value of each target in a results.json text: NaN where the
/// measurement, or its field, is missing or not a number.
std::vector<double> targetValues(const StudySpec& spec, const std::string& resultsJson);

/// The `value` of each of spec.otherMeasurements in a results.json text (NaN where missing).
std::vector<double> otherValues(const StudySpec& spec, const std::string& resultsJson);

/// Why a run failed: its exit and the last "error:" or "run failed:" line of its console log.
std::string failureReason(const std::filesystem::path& log, const std::string& exit);

/// Per target, the mean over the records (NaN ones left out; NaN if none).
std::vector<double> meanMeasured(const std::vector<const RunRecord*>& records, std::size_t targets);

}  // namespace grist::calibrate

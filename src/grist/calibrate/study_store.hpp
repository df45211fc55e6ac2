// The study folder (docs/output.md, "Calibration studies"): study.json (the
// resolved study and its digest), runs/pNNNN_rKK/ (one folder per run:
// scenario.yaml, results.json, console.log, ...) and runs.csv, one row per
// finished run, rewritten atomically after every run so a killed study loses
// only the runs still going and `--resume` continues with the rest.
#pragma once
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "grist/calibrate/study_spec.hpp"
#include "grist/io/folder_lock.hpp"

namespace grist::calibrate {

struct RunRecord {
  int point = 0, repeat = 0;
  std::uint64_t seed = 0;
  std::vector<double> parameters;  ///< the values, in the study's order
  std::vector<double> measured;    ///< per target; NaN where the run gave none
  std::string status;              ///< "ok" (exit 0) or "failed"
  std::vector<double> others;      ///< the `value` of each of spec.otherMeasurements; NaN where none
  double wallSeconds = 0;          ///< the run's wall time
  std::string reason;              ///< why a failed run failed (its last error line), else empty
};

/// The digest of what shapes a study's runs: the base scenario's text, the
/// parameters, the targets' measurements, repeats and the method (not the
/// lab values, weights, objective or output: changing those re-analyses the
/// same runs on --resume). FNV-1a 64 of their canonical JSON, as 16 hex digits.
std::string studyDigest(const StudySpec& s);

class StudyStore {
 public:
  /// Opens `dir` for the study: creates it, takes its lock, writes
  /// study.json. A folder that already holds a study is refused unless
  /// `resume`, and with `resume` refused when its digest differs; a folder
  /// without study.json cannot be resumed. On resume reads runs.csv.
  StudyStore(const std::filesystem::path& dir, const StudySpec& spec, bool resume);

  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path runFolder(int point, int repeat) const;
  /// The stored run, or nullptr.
  const RunRecord* find(int point, int repeat) const;
  /// Stores a finished run and rewrites runs.csv (rows by point, then repeat).
  void add(const RunRecord& r);
  std::vector<RunRecord> records() const;

  /// runs.csv's text for these records (the header names the parameters'
  /// paths and the targets' labels).
  static std::string csvText(const StudySpec& s, const std::vector<RunRecord>& records);
  /// Reads the rows of a runs.csv text; grist::Error naming `file` and the
  /// line for a row that does not fit the study.
  static std::vector<RunRecord> parseCsv(const StudySpec& s, const std::string& text, const std::string& file);

 private:
  std::filesystem::path dir_;
  const StudySpec& spec_;
  std::unique_ptr<FolderLock> lock_;
  std::map<std::pair<int, int>, RunRecord> records_;
};

}  // namespace grist::calibrate

// `grist calibrate STUDY.yaml [--out DIR] [--jobs N] [--resume] [--threads T] [--check]`
// (docs/calibrate.md): runs a study's design as `grist run` processes and
// writes DIR/calibration.json and DIR/response_surfaces.csv.
#pragma once
#include <optional>
#include <string>

namespace grist {

struct CalibrateRequest {
  std::string file;                  ///< STUDY.yaml
  std::string out;                   ///< --out ("" : the study's output)
  std::optional<std::string> jobs;   ///< --jobs text (default 1)
  std::optional<std::string> threads;///< --threads text of each run (default 1)
  bool resume = false;
  bool quiet = false;
  bool check = false;                ///< --check: validate the study and every point's scenario, run nothing
  std::string argv0;
};

/// Returns the exit code (0). grist::Error for bad input (before any run),
/// grist::Interrupted on Ctrl-C (finished runs stay stored for --resume).
int runCalibrate(const CalibrateRequest& request);

}  // namespace grist

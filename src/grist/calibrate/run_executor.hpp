// Where a study's runs execute: on the local cores (LocalRunExecutor, the
// process pool) or on the ranks of an MPI job (mpi_executor.hpp). The study
// runner hands over what a run needs and gets back, in the run's folder,
// what it produced; it does not know which executor it has.
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace grist::calibrate {

struct RunRequest {
  std::filesystem::path folder;  ///< the run's folder in the study folder; scenario.yaml is there already
  std::string scenarioYaml;      ///< the text of that scenario.yaml (for executors without the folder)
  std::uint64_t seed = 0;        ///< --seed of the run
};

struct RunOutcome {
  bool ok = false;          ///< `grist run` exited with code 0
  std::string description;  ///< "exit code 3", "signal 9 (Killed)"
  double seconds = 0;       ///< wall time of the run
  bool afterStop = false;   ///< it ended after the executor began stopping (Ctrl-C or a refused outcome)
};

class RunExecutor {
 public:
  virtual ~RunExecutor() = default;
  /// Runs at a time, for the progress line.
  virtual int parallel() const = 0;
  /// Runs every request as `grist run FOLDER/scenario.yaml --out FOLDER --seed S`.
  /// `onDone(k, outcome)` is called on this thread as each run ends, once
  /// its files (results.json, console.log, ...) are in its folder; false
  /// from it stops the executor (no new run starts). Returns true when
  /// SIGINT or SIGTERM came (the runs still going were stopped).
  virtual bool execute(const std::vector<RunRequest>& runs,
                       const std::function<bool(std::size_t, const RunOutcome&)>& onDone) = 0;
};

/// The `grist run` command line of one run: into `out`, its console log
/// to out/console.log.
std::vector<std::string> runArguments(const std::string& argv0, const std::filesystem::path& out,
                                      std::uint64_t seed, const std::string& threads);

/// `jobs` `grist run` child processes at a time on this machine.
class LocalRunExecutor final : public RunExecutor {
 public:
  LocalRunExecutor(int jobs, std::string threads, std::string argv0)
      : jobs_(jobs), threads_(std::move(threads)), argv0_(std::move(argv0)) {}
  int parallel() const override { return jobs_; }
  bool execute(const std::vector<RunRequest>& runs,
               const std::function<bool(std::size_t, const RunOutcome&)>& onDone) override;

 private:
  int jobs_;
  std::string threads_, argv0_;
};

}  // namespace grist::calibrate

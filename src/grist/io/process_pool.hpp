// A pool of child processes of this same program (`grist run ...` runs), at
// most P at a time, for `grist run --repeat` and `grist calibrate`. Each
// child writes stdout and stderr to its own log file and runs in a process
// group of its own, so a Ctrl-C on the terminal reaches it once: the pool
// catches SIGINT/SIGTERM and forwards SIGINT to the children still running
// (each writes a checkpoint and stops), starting no new one.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace grist {

struct ProcessJob {
  std::vector<std::string> args;  ///< argv, args[0] the name shown (the program is /proc/self/exe)
  std::filesystem::path log;      ///< stdout and stderr go here (its folder is created)
};

struct ProcessExit {
  bool ok = false;           ///< exited with code 0
  std::string description;   ///< "exit code 3", "signal 9 (Killed)"
  double seconds = 0;        ///< wall time of the child
  bool afterStop = false;    ///< it ended after the pool began stopping (Ctrl-C or a refused exit)
};

struct PoolOutcome {
  bool interrupted = false;    ///< SIGINT or SIGTERM came
  std::vector<bool> finished;  ///< per job: it ran and exited with code 0
};

/// Runs the jobs in order, at most `parallel` at a time. `onExit(k, exit)`
/// is called on this thread as each job ends, in the order they end; when
/// it returns false the pool stops: SIGINT goes to the running children and
/// no new job starts. Throws grist::RunError when a child cannot be started.
/// Restores the previous SIGINT/SIGTERM handlers before it returns.
/// `stopRequested`, when given, is asked about every 20 ms while children
/// run; true stops the pool as a Ctrl-C does (an MPI worker's stop message,
/// calibrate/mpi_executor.hpp), except that `interrupted` stays false.
PoolOutcome runProcesses(const std::vector<ProcessJob>& jobs, int parallel,
                         const std::function<bool(std::size_t, const ProcessExit&)>& onExit,
                         const std::function<bool()>& stopRequested = {});

/// The last lines (up to 2000 bytes) of a child's log, for failure messages.
std::string logTail(const std::filesystem::path& file);

}  // namespace grist

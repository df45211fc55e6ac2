// grist calibrate under mpirun (docs/calibrate.md, "Many machines: mpirun").
// Rank 0 owns the study and its folder and hands runs, one at a time, to
// the worker ranks as they come free; a worker runs each as a `grist run`
// child process in a private temporary folder and sends back every file
// the run wrote, which rank 0 stores in the run's folder. The machines need
// not share a file system. Only `grist calibrate` started by mpirun calls
// MPI_Init: other commands, and the runs a worker starts, never do.
//
// Messages (all from or to rank 0): a job (scenario text, seed, threads,
// run name), a result (exit, seconds, the run folder's files), stop (stop
// the run going, if any, and quit) and stopped (the answer to stop).
//
// Nobody waits in a blocking MPI call: OpenMPI's blocking receive polls at
// full speed and would take a core from the runs, so every wait is
// MPI_Iprobe and a 20 ms sleep.
#pragma once
#include <cstdlib>
#include <string>
#include <vector>

#include "grist/calibrate/run_executor.hpp"

namespace grist::calibrate {

/// True when this process was started by mpirun/mpiexec (OpenMPI's
/// OMPI_COMM_WORLD_SIZE, or PMI_SIZE of MPICH and Slurm, is set).
inline bool launchedByMpirun() { return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE"); }

#if GRIST_HAVE_MPI

/// MPI_Init in the constructor; in the destructor, a stop message to every
/// worker not yet stopped (so none waits for rank 0 forever), then
/// MPI_Finalize.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Rank 0: sends stop to worker `r` (once); it answers "stopped" when
  /// its run, if any, has been stopped and its folder removed.
  void stopWorker(int r);
  /// Rank 0: waits until every worker sent stop has answered; a result
  /// that comes meanwhile (a run that finished first) goes to `onResult`.
  void awaitStopped(const std::function<void(int, const std::string&)>& onResult);
  bool workerStopped(int r) const { return stopped_[static_cast<std::size_t>(r)]; }
  /// Rank 0: worker `r` has quit on its own (after a SIGTERM of its own).
  void markStopped(int r) { stopped_[static_cast<std::size_t>(r)] = true; }

 private:
  int rank_ = 0, size_ = 1;
  std::vector<bool> stopped_, answering_;
};

/// Rank 0's executor: one run at a time on each worker rank 1..size-1.
class MpiRunExecutor final : public RunExecutor {
 public:
  MpiRunExecutor(MpiSession& session, std::string threads) : session_(session), threads_(std::move(threads)) {}
  int parallel() const override { return session_.size() - 1; }
  bool execute(const std::vector<RunRequest>& runs,
               const std::function<bool(std::size_t, const RunOutcome&)>& onDone) override;

 private:
  MpiSession& session_;
  std::string threads_;
};

/// A worker rank's loop: runs the jobs rank 0 sends until it says stop.
/// Returns the exit code (0).
int runMpiWorker(const std::string& argv0);

#endif

}  // namespace grist::calibrate

// SIGINT and SIGTERM caught into a flag while an object of this type lives,
// the previous handlers restored when it goes: how a process pool or an
// MPI scheduler hears Ctrl-C and stops its children in order instead of
// dying with them (io/process_pool.cpp, calibrate/mpi_executor.cpp).
#pragma once
#include <csignal>

namespace grist {

class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  /// SIGINT or SIGTERM came since construction.
  static bool requested();

 private:
  struct sigaction oldInt_ {}, oldTerm_{};
};

}  // namespace grist

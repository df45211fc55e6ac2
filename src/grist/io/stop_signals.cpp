#include "grist/io/stop_signals.hpp"

namespace grist {

namespace {
volatile std::sig_atomic_t gStopRequested = 0;
extern "C" void onPoolOrSchedulerStop(int) { gStopRequested = 1; }
}  // namespace

StopSignals::StopSignals() {
  gStopRequested = 0;
  struct sigaction sa {};
  sa.sa_handler = onPoolOrSchedulerStop;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &oldInt_);
  sigaction(SIGTERM, &sa, &oldTerm_);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &oldInt_, nullptr);
  sigaction(SIGTERM, &oldTerm_, nullptr);
}

bool StopSignals::requested() { return gStopRequested != 0; }

}  // namespace grist

#include "tools/stop_signals.h"

#include <csignal>

namespace deformplan {
namespace {

volatile std::sig_atomic_t g_stop_received = 0;

// Only async-signal-safe calls: a store to a sig_atomic_t and signal().
void OnStopSignal(int) {
  g_stop_received = 1;
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

}  // namespace

void InstallStopSignals() {
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
}

bool StopSignalReceived() { return g_stop_received != 0; }

}  // namespace deformplan

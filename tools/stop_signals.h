// SIGINT and SIGTERM as a request to stop (a user's Ctrl-C, a study's deadline, Slurm's time
// limit): the handler only sets an async-signal-safe flag, which the hybrid loop reads at a
// safe point, after an outer iteration (HybridOptions::stop_requested).
#ifndef DEFORMPLAN_TOOLS_STOP_SIGNALS_H_
#define DEFORMPLAN_TOOLS_STOP_SIGNALS_H_

namespace deformplan {

// Installs the handler for SIGINT and SIGTERM. The first signal sets the flag and restores
// both signals' default action, so that a second one ends the process at once.
void InstallStopSignals();

// Whether SIGINT or SIGTERM arrived since InstallStopSignals.
bool StopSignalReceived();

}  // namespace deformplan

#endif  // DEFORMPLAN_TOOLS_STOP_SIGNALS_H_

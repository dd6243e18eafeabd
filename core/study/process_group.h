// A study's runs as child processes that can be ended whole: each run is started in its own
// process group (so a deadline kills whatever the optimizer started too) and dies with its
// parent (so a sweep killed without warning leaves no orphan optimizing on).
#ifndef DEFORMPLAN_CORE_STUDY_PROCESS_GROUP_H_
#define DEFORMPLAN_CORE_STUDY_PROCESS_GROUP_H_

#include <sys/types.h>

#include <string>
#include <vector>

#include "core/base/status.h"

namespace deformplan {

struct ProcessSpec {
  std::vector<std::string> argv;  // argv[0] is the program's path.
  std::vector<std::string> env;   // "NAME=value" set on top of the inherited environment.
  std::string log_path;           // stdout and stderr go here (truncated); stdin is /dev/null.
};

// Forks and execs `spec` as the leader of a new process group (pgid = its pid), with
// PR_SET_PDEATHSIG = SIGKILL. Returns the pid; the error names the program when fork fails or
// the log cannot be opened. An exec failure shows as exit code 127 with the reason in the log.
StatusOr<pid_t> StartProcessGroup(const ProcessSpec& spec);

// Sends SIGTERM to the group, waits up to `grace_s` for its leader to exit, then SIGKILLs the
// group. Reaps the leader and returns its wait status.
int EndProcessGroup(pid_t leader, double grace_s);

// Runs `argv` to its end and returns what it printed on stdout; an error names the program,
// how it ended and what it printed on stderr (sbatch's and squeue's messages).
StatusOr<std::string> CaptureProgramOutput(const std::vector<std::string>& argv);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_STUDY_PROCESS_GROUP_H_

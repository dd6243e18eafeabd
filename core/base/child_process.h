// Running crash-prone library code (assimp on untrusted files, TetGen on bad input) in a forked
// child process, so that an abort, segfault or endless loop becomes an error message.
#ifndef DEFORMPLAN_CORE_BASE_CHILD_PROCESS_H_
#define DEFORMPLAN_CORE_BASE_CHILD_PROCESS_H_

#include <functional>
#include <string>

#include "core/base/status.h"

namespace deformplan {

// Resource bounds for the child; exceeding either ends it with an error, not a hang.
struct ChildProcessLimits {
  double timeout_s = 60.0;  // Wall-clock seconds before the child is killed; > 0.
  // Address space the child may add to what it inherited, bytes; > 0. Allocations beyond it
  // fail (std::bad_alloc) instead of driving the machine into swap.
  double max_extra_memory_bytes = 4.0 * (1 << 30);

  bool IsValid(std::string* why) const;
};

// Forks; the child runs `work` and sends its result (bytes or an error message) back through
// a pipe, then leaves with _exit (no atexit handlers, no core dump). The parent returns that
// result, or an error naming `what` (e.g. "the importer") if the child crashed
// ("<what> crashed (signal N: <name>)"), exited without a result, or ran out of time (it is
// then killed). CHECKs that `limits` is valid.
//
// `work` runs in a copy of the calling process that has only the calling thread: it must not
// wait for other threads or locks they might hold. Plain computation and file reads are fine.
StatusOr<std::string> RunInChildProcess(const std::string& what,
                                        const std::function<StatusOr<std::string>()>& work,
                                        const ChildProcessLimits& limits);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_BASE_CHILD_PROCESS_H_

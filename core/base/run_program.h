// Running another program (e.g. ffmpeg) as a separate process, so that its libraries and codecs
// stay out of deformplan's binaries.
#ifndef DEFORMPLAN_CORE_BASE_RUN_PROGRAM_H_
#define DEFORMPLAN_CORE_BASE_RUN_PROGRAM_H_

#include <string>
#include <vector>

#include "core/base/status.h"

namespace deformplan {

// The path of `program` as the shell would find it: `program` itself if it contains a '/' and
// is executable, else the first executable <dir>/<program> of $PATH; empty if none.
std::string FindProgram(const std::string& program);

// Runs `argv` (argv[0] the program, looked up as FindProgram does) with no standard input and
// waits for it. Ok when it exits with status 0; otherwise the error names the program, how it
// ended (exit code or signal) and the last lines of what it printed (stdout and stderr).
// CHECKs that argv is not empty.
Status RunProgram(const std::vector<std::string>& argv);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_BASE_RUN_PROGRAM_H_

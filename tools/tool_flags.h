// The start of every tool's main(): logging to stderr and gflags parsing, with a --help that
// lists the tool's own flags instead of gflags' and glog's forty (--helpfull still lists all).
#ifndef DEFORMPLAN_TOOLS_TOOL_FLAGS_H_
#define DEFORMPLAN_TOOLS_TOOL_FLAGS_H_

#include <string>

namespace deformplan {

// The usage line followed by every flag defined in `source_file` (the tool's __FILE__) or in
// tools/scene_flags.cc when the tool links it: name, type, default and description, in name
// order.
std::string ToolHelp(const std::string& usage, const char* source_file);

// Sets glog to log to stderr (before parsing, so --logtostderr=false still wins), parses the
// flags (removing them from argv), prints ToolHelp to stdout and exits 0 on --help or -h,
// handles gflags' other help flags (--helpfull, --helpon=…, --version), exits 1 on a
// positional argument (no tool takes one), then starts glog.
void InitTool(const std::string& usage, const char* source_file, int* argc, char*** argv);

// Prints "<program>: message" to stderr and returns 1, the exit code of a failed tool run.
int Fail(const std::string& message);

}  // namespace deformplan

#endif  // DEFORMPLAN_TOOLS_TOOL_FLAGS_H_

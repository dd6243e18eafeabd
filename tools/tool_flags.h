// The start of every tool's main(): logging to stderr and gflags parsing, with a --help that
// lists the tool's own flags instead of gflags' and glog's forty (--helpfull still lists all).
#ifndef DEFORMPLAN_TOOLS_TOOL_FLAGS_H_
#define DEFORMPLAN_TOOLS_TOOL_FLAGS_H_

#include <string>

namespace deformplan {

// The usage line followed by every flag defined in `source_file` (the tool's __FILE__) or in a
// shared tools/*_flags.cc linked into it (scene_body_flags.cc: --body, --model): name, type,
// default and description, in name order.
std::string ToolHelp(const std::string& usage, const char* source_file);

// Sets glog to log to stderr (before parsing, so --logtostderr=false still wins), parses the
// flags (removing them from argv), prints ToolHelp to stdout and exits 0 on --help or -h,
// handles gflags' other help flags (--helpfull, --helpon=…, --version), exits 1 on more than
// `max_positional` positional arguments (most tools take none; deformplan_sweep takes a verb
// and a path), which are left in argv[1…], then starts glog.
void InitTool(const std::string& usage, const char* source_file, int* argc, char*** argv,
              int max_positional = 0);

// The path of the program `name` in the running tool's own folder (the tools are built side by
// side), e.g. deformplan_optimize for deformplan_sweep.
std::string SiblingProgram(const std::string& name);

// Prints "<tool>: error: <message>" to stderr and returns 1, the exit code of every refusal.
int Fail(const std::string& message);

}  // namespace deformplan

#endif  // DEFORMPLAN_TOOLS_TOOL_FLAGS_H_

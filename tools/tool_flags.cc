#include "tools/tool_flags.h"

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <vector>

#include <gflags/gflags.h>
#include <glog/logging.h>

namespace deformplan {
namespace {

const std::string kSharedFlags = "tools/scene_flags.cc";

// The default as a user would type it: strings quoted, doubles in their shortest form (gflags
// keeps 17 digits: 0.14000000000000001).
std::string DefaultText(const gflags::CommandLineFlagInfo& flag) {
  if (flag.type == "string") return "\"" + flag.default_value + "\"";
  if (flag.type == "double") {
    std::ostringstream shortest;
    shortest << std::stod(flag.default_value);
    return shortest.str();
  }
  return flag.default_value;
}

}  // namespace

std::string ToolHelp(const std::string& usage, const char* source_file) {
  std::vector<gflags::CommandLineFlagInfo> flags;
  gflags::GetAllFlags(&flags);  // Sorted by name.
  std::ostringstream help;
  help << usage << "\n\nFlags:\n";
  for (const gflags::CommandLineFlagInfo& flag : flags) {
    // Shared flags live in one file and are registered only in the tools that link it.
    const bool shared = flag.filename.size() >= kSharedFlags.size() &&
                        flag.filename.compare(flag.filename.size() - kSharedFlags.size(),
                                              kSharedFlags.size(), kSharedFlags) == 0;
    if (flag.filename != source_file && !shared) continue;
    help << "  --" << flag.name << " (" << flag.type << ", default ";
    help << DefaultText(flag);
    help << ")\n      " << flag.description << "\n";
  }
  help << "\n--helpfull lists every flag, glog's and gflags' included.\n";
  return help.str();
}

void InitTool(const std::string& usage, const char* source_file, int* argc, char*** argv) {
  FLAGS_logtostderr = true;
  gflags::SetUsageMessage(usage);
  // -h is gflags' short form too; both get the tool's own list.
  for (int k = 1; k < *argc; ++k)
    if (std::strcmp((*argv)[k], "-h") == 0) (*argv)[k] = const_cast<char*>("--help");
  gflags::ParseCommandLineNonHelpFlags(argc, argv, true);
  std::string help;
  if (gflags::GetCommandLineOption("help", &help) && help == "true") {
    std::cout << ToolHelp(usage, source_file);
    std::exit(0);
  }
  gflags::HandleCommandLineHelpFlags();
  // No tool takes positional arguments: a stray word is a mistyped flag, never ignored.
  if (*argc > 1) {
    std::cerr << (*argv)[0] << ": unexpected argument '" << (*argv)[1]
              << "' (flags are --name=value; see --help)\n";
    std::exit(1);
  }
  google::InitGoogleLogging((*argv)[0]);
}

int Fail(const std::string& message) {
  std::cerr << google::ProgramInvocationShortName() << ": " << message << "\n";
  return 1;
}

}  // namespace deformplan

#include "tools/tool_flags.h"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <vector>

#include <gflags/gflags.h>
#include <glog/logging.h>

namespace deformplan {
namespace {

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
    const std::string& file = flag.filename;
    const std::string shared = "_flags.cc";
    const bool is_shared =
        file.size() >= shared.size() && file.compare(file.size() - shared.size(), shared.size(),
                                                     shared) == 0;
    if (file != source_file && !is_shared) continue;
    help << "  --" << flag.name << " (" << flag.type << ", default ";
    help << DefaultText(flag);
    help << ")\n      " << flag.description << "\n";
  }
  help << "\n--helpfull lists every flag, glog's and gflags' included.\n";
  return help.str();
}

int Fail(const std::string& message) {
  std::cerr << gflags::ProgramInvocationShortName() << ": error: " << message << std::endl;
  return 1;
}

void InitTool(const std::string& usage, const char* source_file, int* argc, char*** argv,
              int max_positional) {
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
  // A stray word beyond the tool's positional arguments is a mistyped flag, never ignored.
  if (*argc > 1 + max_positional) {
    std::cerr << (*argv)[0] << ": unexpected argument '" << (*argv)[1 + max_positional]
              << "' (flags are --name=value; see --help)\n";
    std::exit(1);
  }
  google::InitGoogleLogging((*argv)[0]);
}

std::string SiblingProgram(const std::string& name) {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  return (self.parent_path() / name).string();
}

}  // namespace deformplan

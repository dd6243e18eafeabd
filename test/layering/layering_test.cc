// The dependency direction between folders: tools → solvers → residuals → core, and inside core
// the sub-folder links of core/CMakeLists.txt (written to <build>/layers.txt). Every project
// #include in the source tree must point along an allowed edge or stay in its own folder.
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace deformplan {
namespace {

namespace fs = std::filesystem;

// layer → layers it may include ("core" on the right stands for every core sub-folder).
using Layers = std::map<std::string, std::set<std::string>>;

Layers ReadLayers(const std::string& path) {
  Layers layers;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::istringstream deps(line.substr(colon + 1));
    std::set<std::string>& allowed = layers[line.substr(0, colon)];
    for (std::string dep; deps >> dep;) allowed.insert(dep);
  }
  return layers;
}

// The layer of a repository-relative path: "core/<sub>" inside core, else its top folder.
std::string LayerOf(const std::string& path) {
  const auto first = path.find('/');
  if (first == std::string::npos) return "";
  const std::string top = path.substr(0, first);
  if (top != "core") return top;
  const auto second = path.find('/', first + 1);
  return second == std::string::npos ? "core" : path.substr(0, second);
}

// Empty when `file` (repository-relative) may include `included`, else why not.
std::string CheckInclude(const Layers& layers, const std::string& file,
                         const std::string& included) {
  const std::string from = LayerOf(file);
  const std::string to = LayerOf(included);
  if (to.empty() || from == to) return "";  // a system or third-party header, or same folder
  if (to == "core") return included + " is not in a core sub-folder";
  const auto allowed = layers.find(from);
  if (allowed == layers.end()) return from + " is not a layer of core/CMakeLists.txt";
  const bool into_core = to.rfind("core/", 0) == 0;
  if (into_core && layers.count(to) == 0) return to + " is not a layer of core/CMakeLists.txt";
  // Core's sub-folders name each other without the "core/" prefix; the layers above core
  // may include any of them.
  std::string edge = to;
  if (into_core) edge = from.rfind("core/", 0) == 0 ? to.substr(5) : "core";
  if (allowed->second.count(edge) == 0) return from + " may not include " + to;
  return "";
}

Layers TestLayers() {
  return {{"tools", {"solvers", "residuals", "core"}},
          {"solvers", {"residuals", "core"}},
          {"residuals", {"core"}},
          {"core/base", {}},
          {"core/mesh", {"base"}}};
}

TEST(LayeringCheck, AcceptsAllowedEdges) {
  const Layers layers = TestLayers();
  EXPECT_EQ(CheckInclude(layers, "core/mesh/a.cc", "core/base/status.h"), "");
  EXPECT_EQ(CheckInclude(layers, "core/mesh/a.cc", "core/mesh/b.h"), "");
  EXPECT_EQ(CheckInclude(layers, "solvers/a.cc", "core/mesh/b.h"), "");
  EXPECT_EQ(CheckInclude(layers, "tools/a.cc", "solvers/b.h"), "");
}

TEST(LayeringCheck, RejectsUpwardAndUnknownEdges) {
  const Layers layers = TestLayers();
  EXPECT_THAT(CheckInclude(layers, "core/base/a.cc", "core/mesh/b.h"),
              testing::HasSubstr("core/base may not include core/mesh"));
  EXPECT_THAT(CheckInclude(layers, "residuals/a.cc", "solvers/b.h"),
              testing::HasSubstr("residuals may not include solvers"));
  EXPECT_THAT(CheckInclude(layers, "core/mesh/a.cc", "core/flat.h"),
              testing::HasSubstr("not in a core sub-folder"));
  EXPECT_THAT(CheckInclude(layers, "core/mesh/a.cc", "core/new/b.h"),
              testing::HasSubstr("core/new is not a layer"));
  EXPECT_THAT(CheckInclude(layers, "core/mesh/a.cc", "test/testing/x.h"),
              testing::HasSubstr("may not include test"));
}

TEST(Layering, EveryProjectIncludeFollowsTheLayers) {
  const Layers layers = ReadLayers(DEFORMPLAN_BINARY_DIR "/layers.txt");
  ASSERT_GT(layers.size(), 4u) << "layers.txt missing or empty in " DEFORMPLAN_BINARY_DIR;
  const fs::path root = DEFORMPLAN_SOURCE_DIR;
  const std::regex include_line(R"(^\s*#\s*include\s+"([^"]+)\")");
  int files = 0;
  for (const char* top : {"core", "residuals", "solvers", "tools"}) {
    for (const auto& entry : fs::recursive_directory_iterator(root / top)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".h" && ext != ".cc") continue;
      const std::string file = fs::relative(entry.path(), root).generic_string();
      ++files;
      if (std::string(top) == "core") {
        EXPECT_NE(LayerOf(file), "core") << file << " is not in a core sub-folder";
      }
      std::ifstream in(entry.path());
      std::smatch match;
      for (std::string line; std::getline(in, line);) {
        if (!std::regex_search(line, match, include_line)) continue;
        EXPECT_EQ(CheckInclude(layers, file, match[1].str()), "") << file << ": " << line;
      }
    }
  }
  EXPECT_GT(files, 100);
}

}  // namespace
}  // namespace deformplan

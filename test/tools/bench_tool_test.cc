// deformplan_bench's smoke run: every suite at minimal sizes, and its refusals. The figures
// themselves are not judged here (timings belong in benchmarks, not tests); the test checks that
// every case reports a positive median for every variant and a ratio per goal.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "test/testing/tool_runner.h"

namespace deformplan {
namespace {

namespace fs = std::filesystem;
using testing_util::ReadFile;
using testing_util::RunTool;

const std::string kTool = DEFORMPLAN_BINARY_DIR "/tools/deformplan_bench";

TEST(BenchTool, QuickRunOfEverySuiteReportsEveryCase) {
  const testing_util::ScratchDir scratch("bench_quick");
  const fs::path& dir = scratch.path();
  const fs::path out = dir / "bench.json";
  const auto run = RunTool(kTool, "--suite=all --quick --out=" + out.string(), dir);
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  const nlohmann::json json = nlohmann::json::parse(ReadFile(out));
  EXPECT_FALSE(json.at("commit").get<std::string>().empty());
  EXPECT_GT(json.at("machine").at("cores").get<int>(), 0);
  std::set<std::string> suites;
  for (const nlohmann::json& c : json.at("cases")) {
    suites.insert(c.at("suite").get<std::string>());
    ASSERT_FALSE(c.at("variants").empty()) << c.dump();
    for (const nlohmann::json& v : c.at("variants"))
      EXPECT_GT(v.at("median_seconds").get<double>(), 0) << c.at("name") << ": " << v.dump();
    ASSERT_FALSE(c.at("ratios").empty()) << c.dump();
    for (const nlohmann::json& r : c.at("ratios")) {
      EXPECT_GT(r.at("value").get<double>(), 0) << r.dump();
      if (r.contains("goal")) {
        EXPECT_TRUE(r.contains("met")) << r.dump();
      }
    }
  }
  EXPECT_EQ(suites, (std::set<std::string>{"qcqp", "replay", "threads", "scaling", "table41"}));
  // The table on stdout names every case's goals as met or not.
  EXPECT_NE(run.out.find("goal >= 1.70"), std::string::npos) << run.out;
}

TEST(BenchTool, RefusesAnUnknownSuiteAndAnExistingWorkFolder) {
  const testing_util::ScratchDir scratch("bench_refusals");
  const fs::path& dir = scratch.path();
  auto run = RunTool(kTool, "--suite=fast --out=" + (dir / "b.json").string(), dir);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("--suite=fast"), std::string::npos) << run.err;
  fs::create_directories(dir / "work");
  run = RunTool(kTool, "--suite=threads --quick --work=" + (dir / "work").string() +
                           " --out=" + (dir / "b.json").string(),
                dir);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("exists"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(dir / "b.json"));
  // A controllers folder without any scene's controller.json.
  fs::create_directories(dir / "no_controllers");
  run = RunTool(kTool, "--suite=replay --quick --controllers=" + (dir / "no_controllers").string() +
                           " --out=" + (dir / "b.json").string(),
                dir);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("controller.json"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(dir / "b.json"));
}

}  // namespace
}  // namespace deformplan

#include "core/study/study_gather.h"

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test/testing/scratch_dir.h"

namespace deformplan {
namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;

class StudyGatherTest : public ::testing::Test {
 protected:
  void SetUp() override {
    m_.dir = scratch_.path().string();
    m_.rank_by = "cost.total";
    m_.rank_goal = RankGoal::kMinimize;
    m_.keys = {"weights.eom"};
    // Three runs: two ok with costs 0.5 and 0.25, one failed.
    const double costs[] = {0.5, 0.25, 0};
    for (int k = 0; k < 3; ++k) {
      m_.runs.push_back({k, "000000000000000" + std::to_string(k), {{"weights.eom", "[1,2]"}}});
      fs::create_directories(m_.OutFolder(m_.runs[k]));
      std::ofstream(m_.OutFolder(m_.runs[k]) + "/summary.json")
          << R"({"status": "max_iterations", "cost": {"total": )" << costs[k]
          << R"(}, "frames": [1, 2], "com_rise": )" << k << "}";
      RunResult r;
      r.state = k < 2 ? RunState::kOk : RunState::kFailed;
      r.wall_seconds = 2 + k;
      rows_.push_back({k, r.state, r});
    }
  }
  testing_util::ScratchDir scratch_{"gather"};
  StudyManifest m_;
  std::vector<RunStatusRow> rows_;
};

TEST_F(StudyGatherTest, OneRowPerRunWithEverySummaryScalarAndTheBestRun) {
  StatusOr<StudyGather> g = GatherStudy(m_, rows_);
  ASSERT_TRUE(g.ok()) << g.status().message();
  EXPECT_EQ(g.value().csv,
            "index,id,state,weights.eom,run_wall_seconds,status,cost.total,com_rise\n"
            "0,0000000000000000,ok,\"[1,2]\",2,max_iterations,0.5,0\n"
            "1,0000000000000001,ok,\"[1,2]\",3,max_iterations,0.25,1\n"
            "2,0000000000000002,failed,\"[1,2]\",4,,,\n");
  ASSERT_TRUE(g.value().best);
  EXPECT_EQ(*g.value().best, 1);
  EXPECT_EQ(g.value().best_value, 0.25);
  EXPECT_THAT(g.value().svg, HasSubstr("cost.total (min)"));
  EXPECT_THAT(g.value().svg, HasSubstr("fill=\"#cde8c4\""));  // The best row is marked.
  m_.rank_by = "com_rise";
  m_.rank_goal = RankGoal::kMaximize;
  EXPECT_EQ(*GatherStudy(m_, rows_).value().best, 1);
  m_.rank_goal = RankGoal::kMinimize;
  EXPECT_EQ(*GatherStudy(m_, rows_).value().best, 0);
  m_.rank_by = "status";  // Not a number: no best run.
  EXPECT_FALSE(GatherStudy(m_, rows_).value().best);
}

TEST_F(StudyGatherTest, AnUnreadableSummaryIsAnErrorNamingIt) {
  std::ofstream(m_.OutFolder(m_.runs[0]) + "/summary.json") << "{";
  EXPECT_THAT(GatherStudy(m_, rows_).status().message(), HasSubstr("/out/summary.json"));
}

}  // namespace
}  // namespace deformplan

#include "core/study/study_status.h"

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test/testing/scratch_dir.h"

namespace deformplan {
namespace {

namespace fs = std::filesystem;

class StudyStatusTest : public ::testing::Test {
 protected:
  void SetUp() override {
    m_.dir = scratch_.path().string();
    for (int k = 0; k < 4; ++k) {
      m_.runs.push_back({k, "000000000000000" + std::to_string(k), {{"weights.eom", std::to_string(k)}}});
      fs::create_directories(m_.RunFolder(m_.runs[k]));
    }
    // Batch 0 was submitted as job 17 with runs 0, 1 | 2 | 3; squeue lists tasks 1 and 2.
    fs::create_directories(m_.dir + "/slurm");
    std::ofstream(m_.dir + "/slurm/batch_0.tasks") << "0 1\n2\n3\n";
    std::ofstream(m_.dir + "/slurm/batch_0.job") << "17\n";
    RunResult ok;
    ok.state = RunState::kOk;
    EXPECT_TRUE(WriteRunResult(m_.RunFolder(m_.runs[0]), ok).ok());
    EXPECT_TRUE(WriteRunStart(m_.RunFolder(m_.runs[2]), {"node7", 99, "12_0"}).ok());
    EXPECT_TRUE(WriteRunStart(m_.RunFolder(m_.runs[3]), {"node7", 98, "17_2"}).ok());
  }
  testing_util::ScratchDir scratch_{"status"};
  StudyManifest m_;
};

TEST_F(StudyStatusTest, SqueueTellsQueuedRunningAndLostApart) {
  const std::set<std::string> live = {"17_1", "17_2"};
  StatusOr<std::vector<RunStatusRow>> rows = StudyStatus(m_, live);
  ASSERT_TRUE(rows.ok()) << rows.status().message();
  std::vector<RunState> states;
  for (const RunStatusRow& row : rows.value()) states.push_back(row.state);
  // 0 ok; 1's task 0 is gone and never started it; 2 is queued (its task 1 is alive, and its
  // start record is from an earlier job); 3 runs in task 2.
  EXPECT_THAT(states, testing::ElementsAre(RunState::kOk, RunState::kPending, RunState::kQueued,
                                           RunState::kRunning));
  EXPECT_THAT(RunsIn(rows.value(), {RunState::kPending, RunState::kLost}), testing::ElementsAre(1));
  EXPECT_THAT(StatusReport(m_, rows.value()),
              testing::HasSubstr("\n1 ok, 1 running, 1 queued, 1 pending\n"));

  // Once squeue lists nothing, the started runs are lost.
  rows = StudyStatus(m_, std::set<std::string>());
  ASSERT_TRUE(rows.ok());
  EXPECT_EQ(rows.value()[2].state, RunState::kLost);
  EXPECT_EQ(rows.value()[3].state, RunState::kLost);
}

}  // namespace
}  // namespace deformplan

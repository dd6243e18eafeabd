#include "core/study/run_record.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test/testing/scratch_dir.h"

namespace deformplan {
namespace {

namespace fs = std::filesystem;

class RunRecord : public ::testing::Test {
 protected:
  testing_util::ScratchDir scratch_{"run_record"};
  const std::string dir_ = scratch_.path().string();
};

TEST_F(RunRecord, ResultsRoundTrip) {
  RunResult r;
  r.state = RunState::kFailed;
  r.exit_code = -1;
  r.signal = 6;
  r.wall_seconds = 1.25;
  r.message = "killed by signal 6";
  ASSERT_TRUE(WriteRunResult(dir_, r).ok());
  const StatusOr<std::optional<RunResult>> back = ReadRunResult(dir_);
  ASSERT_TRUE(back.ok() && back.value());
  EXPECT_EQ(back.value()->state, RunState::kFailed);
  EXPECT_EQ(back.value()->signal, 6);
  EXPECT_EQ(back.value()->wall_seconds, 1.25);
  EXPECT_EQ(back.value()->message, r.message);
  EXPECT_EQ(RunStateOf(dir_, std::nullopt).value(), RunState::kFailed);
}

TEST_F(RunRecord, StateFromStartRecordsPendingRunningAndLost) {
  EXPECT_EQ(RunStateOf(dir_, std::nullopt).value(), RunState::kPending);
  ASSERT_TRUE(WriteRunStart(dir_, {HostName(), static_cast<int>(getpid()), ""}).ok());
  EXPECT_EQ(RunStateOf(dir_, std::nullopt).value(), RunState::kRunning);  // This process.
  // A pid that cannot exist (above the kernel's pid_max of 2^22).
  ASSERT_TRUE(WriteRunStart(dir_, {HostName(), 1 << 23, ""}).ok());
  EXPECT_EQ(RunStateOf(dir_, std::nullopt).value(), RunState::kLost);
  ASSERT_TRUE(WriteRunStart(dir_, {"elsewhere", 1, "17_3"}).ok());
  EXPECT_EQ(RunStateOf(dir_, std::set<std::string>{"17_3"}).value(), RunState::kRunning);
  EXPECT_EQ(RunStateOf(dir_, std::set<std::string>{"17_4"}).value(), RunState::kLost);
  EXPECT_EQ(RunStateOf(dir_, std::nullopt).value(), RunState::kRunning);  // No squeue to ask.
}

TEST_F(RunRecord, AMalformedRecordIsAnErrorNamingTheFile) {
  std::ofstream(dir_ + "/result.json") << R"({"state": "done", "exit_code": 0})";
  EXPECT_THAT(ReadRunResult(dir_).status().message(),
              testing::HasSubstr("result.json: state \"done\" is not ok, failed or timeout"));
  std::ofstream(dir_ + "/result.json") << R"({"state": "ok")";
  EXPECT_THAT(RunStateOf(dir_, std::nullopt).status().message(), testing::HasSubstr("result.json"));
}

}  // namespace
}  // namespace deformplan

// deformplan_sweep on a private single-node Slurm (test/testing/private_slurm.h): the six-run
// study as a job array in which one run aborts and one hangs; status, then retry as a second
// array; the four first results stay byte for byte. Skipped when Slurm is not installed
// (.ci/run installs it).
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <regex>
#include <string>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test/testing/private_slurm.h"
#include "test/testing/tiny_study.h"
#include "test/testing/tool_runner.h"

namespace deformplan {
namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;
using testing_util::RunTool;
using testing_util::ToolRun;

// The job id of submit's output, or empty.
std::string JobId(const std::string& submit_output) {
  std::smatch match;
  return std::regex_search(submit_output, match, std::regex(R"(as job (\d+))")) ? match[1].str() : "";
}

// Waits (up to `seconds`) until squeue no longer lists the job; false on time-out.
bool WaitForJob(const std::string& job, const fs::path& scratch, int seconds) {
  for (int k = 0; k < seconds * 4; ++k) {
    if (RunTool("squeue", "-h -j " + job, scratch).out.empty()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  return false;
}

TEST(SweepSlurm, ArrayRecordsAbortAndHangAndRetryResubmitsOnlyThose) {
  const std::string missing = testing_util::PrivateSlurm::MissingPrograms();
  if (!missing.empty())
    GTEST_SKIP() << "Slurm is not installed (missing: " << missing
                 << "); apt-get install slurmctld slurmd slurm-client munge, or run .ci/run";
  if (::geteuid() != 0) GTEST_SKIP() << "the private Slurm runs its daemons as root";
  const testing_util::ScratchDir scratch("deformplan_sweep_slurm", "/tmp");  // /tmp: short socket paths
  const fs::path& dir = scratch.path();
  fs::permissions(dir, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                           fs::perms::others_read | fs::perms::others_exec);
  const auto start = std::chrono::steady_clock::now();
  {
    testing_util::PrivateSlurm slurm(dir / "slurm");
    std::string why;
    ASSERT_TRUE(slurm.Start(&why)) << why;
    const fs::path study = dir / "study";
    const std::string sweep = testing_util::kSweepTool;
    ToolRun plan = RunTool(sweep, "plan " + testing_util::WriteTinyStudy(dir).string() +
                                      " --out=" + study.string(), dir);
    ASSERT_EQ(plan.exit_code, 0) << plan.err;

    const std::string submit_flags = " --engine=slurm " + std::string(testing_util::kSweepDeadline);
    const ToolRun submit = RunTool(std::string(testing_util::kSweepFaults) + " " + sweep,
                                   "submit " + study.string() + submit_flags, dir);
    ASSERT_EQ(submit.exit_code, 0) << submit.err;
    const std::string job = JobId(submit.out);
    ASSERT_FALSE(job.empty()) << submit.out;
    // Submitted runs are queued or running until their task ends: never submitted twice.
    const ToolRun twice = RunTool(sweep, "submit " + study.string() + submit_flags, dir);
    EXPECT_THAT(twice.out, HasSubstr("nothing to submit")) << twice.out << twice.err;
    ASSERT_TRUE(WaitForJob(job, dir, 90)) << slurm.Log("slurmctld.log");
    const ToolRun status = RunTool(sweep, "status " + study.string(), dir);
    EXPECT_THAT(status.out, HasSubstr("\n4 ok, 1 failed, 1 timeout\n"))
        << status.out << status.err << testing_util::ReadFile(study / "slurm/batch_0_task_1.out");
    const std::map<std::string, std::string> finished = testing_util::OkRunFiles(study);
    EXPECT_EQ(testing_util::OkRunCount(finished), 4);

    const ToolRun retry = RunTool(sweep, "retry " + study.string() + submit_flags, dir);
    ASSERT_EQ(retry.exit_code, 0) << retry.err;
    EXPECT_THAT(retry.out, HasSubstr("submitted batch 1 (2 runs in 2 array tasks)"));
    const std::string retry_job = JobId(retry.out);
    ASSERT_TRUE(WaitForJob(retry_job, dir, 60)) << slurm.Log("slurmctld.log");
    EXPECT_THAT(RunTool(sweep, "status " + study.string(), dir).out, HasSubstr("\n6 ok\n"));
    const std::map<std::string, std::string> after = testing_util::OkRunFiles(study);
    for (const auto& [path, bytes] : finished) {
      ASSERT_TRUE(after.count(path)) << path;
      EXPECT_EQ(after.at(path), bytes) << path << " changed";
    }
  }  // The daemons are stopped here.
  std::cout << "private Slurm cycle: "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
            << " s\n";
}

}  // namespace
}  // namespace deformplan

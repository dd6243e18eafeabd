#include "core/study/slurm_batch.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace deformplan {
namespace {

using testing::HasSubstr;

SlurmSubmitOptions Options() {
  SlurmSubmitOptions o;
  o.time_per_run_s = 90;
  o.kill_grace_s = 5;
  return o;
}

StudyManifest Manifest(const std::string& dir) {
  StudyManifest m;
  m.dir = dir;
  return m;
}

TEST(SlurmBatch, GroupsRunsIntoTasksInOrder) {
  SlurmSubmitOptions o = Options();
  o.runs_per_task = 3;
  const SlurmBatch batch = GroupIntoTasks(2, {4, 5, 7, 8, 9, 11, 12}, o);
  EXPECT_EQ(batch.number, 2);
  ASSERT_EQ(batch.tasks.size(), 3u);
  EXPECT_THAT(batch.tasks[0], testing::ElementsAre(4, 5, 7));
  EXPECT_THAT(batch.tasks[2], testing::ElementsAre(12));
}

TEST(SlurmBatch, ScriptHasTheArrayTheBackstopAndTheTaskCommand) {
  SlurmSubmitOptions o = Options();
  o.runs_per_task = 2;
  o.sbatch_args = {"--partition=short"};
  const SlurmBatch batch = GroupIntoTasks(0, {0, 1, 2}, o);
  const StatusOr<std::string> script = SbatchScript(Manifest("/s/study"), batch, o, "/bin/it's");
  ASSERT_TRUE(script.ok()) << script.status().message();
  EXPECT_THAT(script.value(), HasSubstr("#!/bin/bash\n"));
  EXPECT_THAT(script.value(), HasSubstr("#SBATCH --array=0-1\n"));  // No %N without max_parallel.
  EXPECT_THAT(script.value(), HasSubstr("#SBATCH --time=5\n"));     // ceil((2 × 95 + 60) / 60).
  EXPECT_THAT(script.value(), HasSubstr("#SBATCH --output=/s/study/slurm/batch_0_task_%a.out\n"));
  EXPECT_THAT(script.value(), HasSubstr("#SBATCH --partition=short\nexec '/bin/it'\\''s' run-task "
                                        "'/s/study' --batch=0 --index=\"$SLURM_ARRAY_TASK_ID\" "
                                        "--time_per_run=90 --kill_grace=5\n"));
  EXPECT_THAT(SbatchScript(Manifest("/my study"), batch, o, "/bin/x").status().message(),
              HasSubstr("'/my study': a folder for Slurm must have no blanks"));
}

TEST(SlurmBatch, OptionsAreChecked) {
  std::string why;
  EXPECT_TRUE(Options().IsValid(&why)) << why;
  SlurmSubmitOptions o = Options();
  o.time_per_run_s = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_THAT(why, HasSubstr("--time-per-run"));
  o = Options();
  o.runs_per_task = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_THAT(why, HasSubstr("--runs-per-task = 0"));
  o = Options();
  o.max_parallel = -1;
  EXPECT_FALSE(o.IsValid(&why));
  o = Options();
  o.sbatch_args = {"partition=short"};
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_THAT(why, HasSubstr("--sbatch-arg 'partition=short'"));
  o.sbatch_args = {"--comment=a\n#SBATCH --x"};
  EXPECT_FALSE(o.IsValid(&why));
}

}  // namespace
}  // namespace deformplan

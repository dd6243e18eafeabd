// HybridOptions::checkpoint and ::resume (solvers/hybrid_checkpoint.h) through the checkpoint
// file (solvers/hybrid_checkpoint_file.h): a run continued from the file written after outer
// iteration k repeats the uninterrupted run bit for bit, for a non-periodic DMP and for the
// periodic one with its τ candidates; a damaged file or another run's is refused by name.
#include <optional>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "solvers/hybrid_checkpoint_file.h"
#include "solvers/hybrid_optimizer.h"
#include "test/testing/tiny_contact_plan.h"

namespace deformplan {
namespace {

using ::testing::HasSubstr;

HybridOptions Options(int outer_iterations) {
  HybridOptions options;
  options.outer_iterations = outer_iterations;
  options.lm.max_iterations = 5;
  options.lm.num_threads = 1;
  options.relative_tolerance = 0;
  options.controller.multistart.num_candidates = 3;
  options.controller.multistart.restart_interval = 2;
  options.controller.multistart.first_step_iterations = 10;
  return options;
}

// The file bytes of the checkpoint written after outer iteration `after` (1-based).
std::string CheckpointAfter(const PlanProblem& plan, const Trajectory& start, int after,
                            int outer_iterations) {
  HybridOptions options = Options(outer_iterations);
  options.checkpoint_every = 1;
  std::string bytes;
  options.checkpoint = [&](const HybridCheckpoint& checkpoint) {
    if (checkpoint.next_iteration == after) bytes = SerializeHybridCheckpoint({"{}", 2, "s"}, checkpoint);
    return Status::Ok();
  };
  EXPECT_TRUE(RunHybridOptimizer(plan, options, start).ok());
  return bytes;
}

void ExpectSameRun(const HybridResult& a, const HybridResult& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_TRUE(a.frames == b.frames) << "trajectories differ";
  EXPECT_TRUE(a.dmp_parameters == b.dmp_parameters) << "controllers differ";
  EXPECT_EQ(a.tau, b.tau);
  ASSERT_EQ(a.state.forces.size(), b.state.forces.size());
  for (size_t i = 0; i < a.state.forces.size(); ++i)
    EXPECT_TRUE(a.state.forces[i] == b.state.forces[i]) << "forces of frame " << i;
  EXPECT_EQ(a.state.contacts, b.state.contacts);
  ASSERT_EQ(a.log.size(), b.log.size());
  for (size_t k = 0; k < a.log.size(); ++k) {
    EXPECT_EQ(a.log[k].total_cost, b.log[k].total_cost) << "iteration " << k;
    EXPECT_EQ(a.log[k].terms, b.log[k].terms) << "iteration " << k;
    EXPECT_EQ(a.log[k].dmp_cost, b.log[k].dmp_cost) << "iteration " << k;
    EXPECT_EQ(a.log[k].contacts, b.log[k].contacts) << "iteration " << k;
    EXPECT_EQ(a.log[k].candidates, b.log[k].candidates) << "iteration " << k;
    EXPECT_EQ(a.log[k].event, b.log[k].event) << "iteration " << k;
  }
}

void ExpectResumeRepeatsTheRun(const PlanProblem& plan, const Trajectory& start) {
  constexpr int kIterations = 6;
  const StatusOr<HybridResult> whole = RunHybridOptimizer(plan, Options(kIterations), start);
  ASSERT_TRUE(whole.ok()) << whole.status().message();
  for (int after : {1, 3}) {
    const std::string bytes = CheckpointAfter(plan, start, after, kIterations);
    ASSERT_FALSE(bytes.empty());
    const StatusOr<CheckpointFile> file = DeserializeHybridCheckpoint(bytes, "checkpoint.bin");
    ASSERT_TRUE(file.ok()) << file.status().message();
    HybridOptions options = Options(kIterations);
    options.resume = &file.value().checkpoint;
    const StatusOr<HybridResult> resumed = RunHybridOptimizer(plan, options, start);
    ASSERT_TRUE(resumed.ok()) << resumed.status().message();
    SCOPED_TRACE("resumed after iteration " + std::to_string(after));
    ExpectSameRun(whole.value(), resumed.value());
  }
}

TEST(HybridCheckpoint, ResumingRepeatsTheUninterruptedRunBitForBit) {
  testing_util::TinyContactPlan scene;
  ExpectResumeRepeatsTheRun(scene.plan, scene.StaticStart());
}

TEST(HybridCheckpoint, ResumingAPeriodicControllerKeepsItsPeriodCandidates) {
  testing_util::TinyContactPlan scene;
  scene.plan.dmp.kind = DmpKind::kPeriodic;
  ExpectResumeRepeatsTheRun(scene.plan, scene.StaticStart());
}

TEST(HybridCheckpoint, TheFileKeepsEveryFieldAndItsProvenance) {
  testing_util::TinyContactPlan scene;
  const std::string bytes = CheckpointAfter(scene.plan, scene.StaticStart(), 2, 3);
  const StatusOr<CheckpointFile> file = DeserializeHybridCheckpoint(bytes, "c.bin");
  ASSERT_TRUE(file.ok()) << file.status().message();
  EXPECT_EQ(file.value().provenance.scene, "{}");
  EXPECT_EQ(file.value().provenance.body_hash, 2u);
  EXPECT_EQ(file.value().provenance.settings, "s");
  EXPECT_EQ(file.value().checkpoint.next_iteration, 2);
  EXPECT_EQ(file.value().checkpoint.log.size(), 2u);
  EXPECT_EQ(SerializeHybridCheckpoint(file.value().provenance, file.value().checkpoint), bytes);
}

TEST(HybridCheckpoint, ATruncatedOrCorruptFileIsRefusedNamingIt) {
  testing_util::TinyContactPlan scene;
  const std::string bytes = CheckpointAfter(scene.plan, scene.StaticStart(), 1, 2);
  ASSERT_FALSE(bytes.empty());
  for (size_t size : {size_t{0}, size_t{10}, bytes.size() / 2, bytes.size() - 1}) {
    const StatusOr<CheckpointFile> file =
        DeserializeHybridCheckpoint(bytes.substr(0, size), "out/checkpoint.bin");
    ASSERT_FALSE(file.ok()) << size << " bytes";
    EXPECT_THAT(file.status().message(), HasSubstr("out/checkpoint.bin: ")) << size;
    EXPECT_THAT(file.status().message(),
                size < 36 ? HasSubstr("bad magic") : HasSubstr("truncated checkpoint"));
  }
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x20;
  EXPECT_THAT(DeserializeHybridCheckpoint(flipped, "c.bin").status().message(),
              HasSubstr("c.bin: checksum mismatch"));
  std::string version = bytes;
  version[16] = 9;
  EXPECT_THAT(DeserializeHybridCheckpoint(version, "c.bin").status().message(),
              HasSubstr("c.bin: checkpoint format version 9"));
}

TEST(HybridCheckpoint, AnotherRunsCheckpointIsRefusedSayingWhatDiffers) {
  const std::string scene = R"({"solver": {"threads": 1, "seed": 3}, "task": [1, 2]})";
  const CheckpointProvenance stored{scene, 2, "patience=5"};
  EXPECT_TRUE(CheckCheckpointProvenance(stored, stored, "c.bin").ok());
  EXPECT_THAT(CheckCheckpointProvenance(
                  stored, {R"({"solver": {"threads": 2, "seed": 3}, "task": [1, 2]})", 2,
                           "patience=5"},
                  "c.bin")
                  .message(),
              HasSubstr("c.bin: made from another scene (after flag overrides): solver.threads "
                        "is 2 here, 1 in the checkpoint"));
  EXPECT_THAT(CheckCheckpointProvenance(
                  stored, {R"({"solver": {"threads": 1, "seed": 3}, "task": [1, 5]})", 2,
                           "patience=5"},
                  "c.bin")
                  .message(),
              HasSubstr("task[1] is 5 here, 2 in the checkpoint"));
  EXPECT_THAT(CheckCheckpointProvenance(stored, {scene, 7, "patience=5"}, "c.bin").message(),
              HasSubstr("c.bin: made with another body"));
  EXPECT_THAT(CheckCheckpointProvenance(stored, {scene, 2, "patience=6"}, "c.bin").message(),
              HasSubstr("checkpoint [patience=5], this run [patience=6]"));
}

TEST(HybridCheckpoint, ACheckpointOfAnotherPlanIsRefusedByTheRun) {
  testing_util::TinyContactPlan scene;
  const std::string bytes = CheckpointAfter(scene.plan, scene.StaticStart(), 1, 2);
  StatusOr<CheckpointFile> file = DeserializeHybridCheckpoint(bytes, "c.bin");
  ASSERT_TRUE(file.ok());
  testing_util::TinyContactPlan longer;
  longer.plan.num_frames = 14;
  longer.plan.dmp.t_end = longer.plan.t_end();
  HybridOptions options = Options(2);
  options.resume = &file.value().checkpoint;
  const StatusOr<HybridResult> run = RunHybridOptimizer(longer.plan, options, longer.StaticStart());
  ASSERT_FALSE(run.ok());
  EXPECT_THAT(run.status().message(), HasSubstr("the checkpoint has a trajectory of another size"));
}

TEST(HybridCheckpoint, AStopRequestWritesACheckpointEvenWhenNoneIsDue) {
  testing_util::TinyContactPlan scene;
  HybridOptions options = Options(10);
  int written = 0, asked = 0;
  options.checkpoint = [&](const HybridCheckpoint& checkpoint) {
    ++written;
    EXPECT_EQ(checkpoint.next_iteration, 2);
    return Status::Ok();
  };
  options.stop_requested = [&] { return ++asked == 2; };
  const StatusOr<HybridResult> run = RunHybridOptimizer(scene.plan, options, scene.StaticStart());
  ASSERT_TRUE(run.ok());
  EXPECT_EQ(run.value().status, HybridStatus::kInterrupted);
  EXPECT_EQ(written, 1);
}

TEST(HybridCheckpoint, AFailedCheckpointEndsTheRunWithItsReason) {
  testing_util::TinyContactPlan scene;
  HybridOptions options = Options(4);
  options.checkpoint_every = 2;
  options.checkpoint = [](const HybridCheckpoint&) { return Status::Error("disk full"); };
  const StatusOr<HybridResult> run = RunHybridOptimizer(scene.plan, options, scene.StaticStart());
  ASSERT_TRUE(run.ok());
  EXPECT_EQ(run.value().status, HybridStatus::kFailed);
  EXPECT_EQ(run.value().message, "checkpoint: disk full");
  EXPECT_EQ(run.value().log.size(), 2u);
}

}  // namespace
}  // namespace deformplan

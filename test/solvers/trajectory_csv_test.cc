#include "solvers/trajectory_csv.h"

#include <random>
#include <string>

#include <gtest/gtest.h>

#include "test/testing/tiny_contact_plan.h"

namespace deformplan {
namespace {

Trajectory RandomTrajectory(const PlanProblem& plan) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Trajectory frames = plan.initial.replicate(1, plan.num_frames + 1);
  for (int i = 1; i <= plan.num_frames; ++i)
    for (int k = 0; k < plan.dof(); ++k) frames(k, i) += unit(rng) / 3.0;
  return frames;
}

TEST(TrajectoryCsv, RoundTripsExactlyWithOrWithoutClearance) {
  testing_util::TinyContactPlan scene;
  const Trajectory frames = RandomTrajectory(scene.plan);
  const std::vector<double> clearance(scene.plan.num_frames + 1, 0.25);
  for (const std::vector<double>& column : {std::vector<double>(), clearance}) {
    const std::string text = TrajectoryToCsv(scene.plan, frames, column);
    const StatusOr<Trajectory> read = TrajectoryFromCsv(scene.plan, text, "t.csv");
    ASSERT_TRUE(read.ok()) << read.status().message();
    EXPECT_EQ(read.value(), frames);  // 17 significant digits: bit for bit.
  }
}

TEST(TrajectoryCsv, BadFilesNameTheFileLineAndValue) {
  testing_util::TinyContactPlan scene;
  const PlanProblem& plan = scene.plan;
  const std::string good = TrajectoryToCsv(plan, RandomTrajectory(plan), {});
  const std::string header = good.substr(0, good.find('\n') + 1);
  const auto replace = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  Trajectory moved_start = RandomTrajectory(plan);
  moved_start(0, 0) += 0.1;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "t.csv: empty file"},
      {replace("u0", "v0"), "does not match the scene's body"},
      {header, "t.csv: 0 frames, the scene has 13"},
      {good + "13,0.65" + std::string(plan.dof(), ',') + "\n", "t.csv:15: more rows"},
      {replace("\n3,", "\n4,"), "t.csv:5: frame = '4', expected 3"},
      {replace(",", ",x"), "does not match"},
      {good.substr(0, good.rfind(',')) + ",nan\n", "t.csv:14: w_z = 'nan' is not a finite number"},
      // Finite but beyond what the objective's squares can hold.
      {good.substr(0, good.rfind(',')) + ",1e300\n",
       "t.csv:14: w_z = 1e300 is outside [-1e6, 1e6]"},
      {TrajectoryToCsv(plan, moved_start, {}), "frame 0 differs from the scene's initial pose"},
  };
  for (const auto& [text, message] : cases) {
    const StatusOr<Trajectory> read = TrajectoryFromCsv(plan, text, "t.csv");
    ASSERT_FALSE(read.ok()) << message;
    EXPECT_NE(read.status().message().find(message), std::string::npos)
        << read.status().message() << "\nexpected: " << message;
  }
}

// What deformplan_render reads: a replay twice the horizon long from another start, bit for
// bit; a file with no rows still fails, and so does a gap in the frame numbers.
TEST(TrajectoryCsv, AnyLengthReadsMoreFramesThanTheHorizonFromAnyStart) {
  testing_util::TinyContactPlan scene;
  const PlanProblem& plan = scene.plan;
  Trajectory twice(plan.dof(), 2 * plan.num_frames + 1);
  twice << RandomTrajectory(plan), RandomTrajectory(plan).rightCols(plan.num_frames);
  twice(0, 0) += 0.1;  // Not the scene's initial pose.
  const std::string text = TrajectoryToCsv(plan, twice, {});
  EXPECT_FALSE(TrajectoryFromCsv(plan, text, "t.csv").ok());
  const StatusOr<Trajectory> read = TrajectoryOfAnyLengthFromCsv(plan, text, "t.csv");
  ASSERT_TRUE(read.ok()) << read.status().message();
  EXPECT_EQ(read.value(), twice);

  const std::string header = text.substr(0, text.find('\n') + 1);
  const StatusOr<Trajectory> empty = TrajectoryOfAnyLengthFromCsv(plan, header, "t.csv");
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.status().message(), "t.csv: 0 frames");
  std::string gap = text;
  gap.replace(gap.find("\n20,"), 4, "\n21,");
  const StatusOr<Trajectory> skipped = TrajectoryOfAnyLengthFromCsv(plan, gap, "t.csv");
  ASSERT_FALSE(skipped.ok());
  EXPECT_NE(skipped.status().message().find("frame = '21', expected 20"), std::string::npos)
      << skipped.status().message();
}

}  // namespace
}  // namespace deformplan

#include "solvers/contact_force_batch.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <vector>

#include "solvers/qcqp_solver.h"
#include "test/testing/contact_test_problems.h"

namespace deformplan {
namespace {

std::vector<QcqpProblem> RandomFrames(int num_frames, std::mt19937* rng) {
  std::vector<QcqpProblem> frames;
  for (int i = 0; i < num_frames; ++i)
    frames.push_back(RandomContactFrame(2 + i % 5, i % 3 == 0, rng));
  return frames;
}

// The next outer iteration: every frame's g moves by 0.1% of its RMS entry.
void PerturbObjectives(std::vector<QcqpProblem>* frames, std::mt19937* rng) {
  std::normal_distribution<double> normal;
  for (QcqpProblem& frame : *frames) {
    const double step = 1e-3 * frame.gradient().norm() / std::sqrt(frame.num_variables());
    const Eigen::VectorXd g =
        frame.gradient() +
        step * Eigen::VectorXd::NullaryExpr(frame.num_variables(), [&]() { return normal(*rng); });
    ASSERT_TRUE(frame.UpdateObjective(frame.hessian(), g).ok());
  }
}

TEST(ContactForceBatch, SolvesEveryFrameLikeTheSerialSolver) {
  std::mt19937 rng(41);
  const std::vector<QcqpProblem> frames = RandomFrames(10, &rng);
  ContactForceBatch batch = ContactForceBatch::Create(QcqpSettings()).value();
  const std::vector<QcqpResult> results = batch.Solve(frames);
  ASSERT_EQ(results.size(), frames.size());
  EXPECT_EQ(batch.num_warm_started(), 0);
  for (size_t i = 0; i < frames.size(); ++i) {
    const QcqpResult serial = SolveQcqp(frames[i], QcqpSettings()).value();
    ASSERT_EQ(results[i].status, QcqpStatus::kSolved) << "frame " << i;
    EXPECT_EQ(results[i].iterations, serial.iterations) << "frame " << i;
    EXPECT_LE((results[i].forces - serial.forces).norm(), 1e-12 * serial.forces.norm());
  }
}

TEST(ContactForceBatch, NextOuterIterationStartsWarmAndSavesIterations) {
  std::mt19937 rng(43);
  std::vector<QcqpProblem> frames = RandomFrames(10, &rng);
  ContactForceBatch batch = ContactForceBatch::Create(QcqpSettings()).value();
  batch.Solve(frames);
  PerturbObjectives(&frames, &rng);
  const std::vector<QcqpResult> warm = batch.Solve(frames);
  EXPECT_EQ(batch.num_warm_started(), 10);
  int warm_total = 0, cold_total = 0;
  for (size_t i = 0; i < frames.size(); ++i) {
    ASSERT_EQ(warm[i].status, QcqpStatus::kSolved) << "frame " << i;
    warm_total += warm[i].iterations;
    cold_total += SolveQcqp(frames[i], QcqpSettings()).value().iterations;
  }
  LOG(INFO) << "iterations over 10 frames: cold " << cold_total << ", warm " << warm_total;
  EXPECT_LE(warm_total, 0.8 * cold_total);
}

TEST(ContactForceBatch, FrameWithChangedContactsStartsCold) {
  std::mt19937 rng(47);
  std::vector<QcqpProblem> frames = RandomFrames(4, &rng);
  ContactForceBatch batch = ContactForceBatch::Create(QcqpSettings()).value();
  batch.Solve(frames);
  frames[2] = RandomContactFrame(frames[2].num_contacts() + 1, false, &rng);
  batch.Solve(frames);
  EXPECT_EQ(batch.num_warm_started(), 3);
  batch.Reset();
  batch.Solve(frames);
  EXPECT_EQ(batch.num_warm_started(), 0);
}

TEST(ContactForceBatch, RejectsInvalidSettings) {
  QcqpSettings settings;
  settings.gap_tolerance = 0;
  const StatusOr<ContactForceBatch> batch = ContactForceBatch::Create(settings);
  ASSERT_FALSE(batch.ok());
  EXPECT_NE(batch.status().message().find("gap_tolerance"), std::string::npos);
}

}  // namespace
}  // namespace deformplan

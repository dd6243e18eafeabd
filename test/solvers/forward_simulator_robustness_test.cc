// The forward simulator where plain Newton is not enough: an indefinite step, a long periodic
// replay with contacts, the planar restriction, and a step that cannot meet its tolerance.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <optional>
#include <utility>

#include "solvers/forward_simulator.h"
#include "solvers/modified_hessian.h"
#include "test/testing/rigid_box_body.h"
#include "test/testing/stiff_box.h"

namespace deformplan {
namespace {

using testing_util::MakeStiffBox;

Environment Ground() { return std::move(Environment::Create(GroundPlane(), {}).value()); }
Environment Empty() { return std::move(Environment::Create(std::nullopt, {}).value()); }

ForwardSimulationOptions Options(double time_step) {
  ForwardSimulationOptions options;
  options.time_step = time_step;
  options.friction = 0.5;
  options.contact_distance = 1e-3;
  return options;
}

TEST(ModifiedHessian, KeepsAPositiveDefiniteMatrixAndModifiesAnIndefiniteOne) {
  Eigen::Matrix3d spd;
  spd << 4, 1, 0, 1, 3, 1, 0, 1, 2;
  const Eigen::Vector3d b(1, -2, 0.5);
  // Scales 1e6 and 1 (metres and radians): coordinate 0 is decoupled and positive, the other
  // two form an indefinite block.
  Eigen::Matrix3d indefinite;
  indefinite << 1e6, 0, 0, 0, -2, 0.5, 0, 0.5, 1e-3;
  const Eigen::Vector3d uphill(0, 1, 0);
  // The plain Newton direction goes uphill along the negative eigenvector.
  EXPECT_LT(uphill.dot(indefinite.inverse() * uphill), 0.0);
  for (HessianModification how : {HessianModification::kShift, HessianModification::kFlip}) {
    const ModifiedHessian kept(spd, how);
    EXPECT_FALSE(kept.modified());
    EXPECT_LT((spd * kept.Solve(b) - b).norm(), 1e-12);
    const ModifiedHessian modified(indefinite, how);
    EXPECT_TRUE(modified.modified());
    // −H̃⁻¹ g is a descent direction for any g: gᵀ H̃⁻¹ g > 0.
    for (const Eigen::Vector3d& g : {Eigen::Vector3d(1, 1, 1), uphill, Eigen::Vector3d(0, 0, -1)})
      EXPECT_GT(g.dot(modified.Solve(g)), 0.0);
    // HalfSolve is L⁻¹ of H̃ = L Lᵀ: (L⁻¹ B)ᵀ (L⁻¹ B) = Bᵀ H̃⁻¹ B, the contact solve's
    // low-rank Delassus matrix, for B of more columns than rows.
    Eigen::Matrix<double, 3, 5> b_wide;
    b_wide << 1, 0, 2, -1, 0.5, 0, 1, 1, 3, -2, 0.25, 0, -1, 1, 1;
    for (const ModifiedHessian* h : {&kept, &modified}) {
      const Eigen::Matrix<double, 3, 5> half = h->HalfSolve(b_wide);
      const Eigen::Matrix<double, 5, 5> schur = b_wide.transpose() * h->Solve(b_wide);
      EXPECT_LT((half.transpose() * half - schur).norm(), 1e-9 * schur.norm());
    }
  }
  // The flip keeps the stiff, positive coordinate's exact Newton step, which the shift λ D
  // shortens by 1 / (1 + λ).
  const Eigen::Vector3d along_stiff(1e6, 0, 0);
  EXPECT_NEAR(ModifiedHessian(indefinite, HessianModification::kFlip).Solve(along_stiff)[0], 1.0,
              1e-12);
  EXPECT_LT(ModifiedHessian(indefinite, HessianModification::kShift).Solve(along_stiff)[0],
            0.99);
  // The flip's H̃ = D^{1/2} Q Λ̃ Qᵀ D^{1/2}: in D-scaled coordinates the eigenvalues
  // (−λ, 1, λ) of this matrix become (λ, 1, λ), the negative one raised to the largest.
  const Eigen::Vector3d root = indefinite.diagonal().cwiseAbs().cwiseSqrt();
  const Eigen::Matrix3d flipped_inverse =
      ModifiedHessian(indefinite, HessianModification::kFlip)
          .Solve(Eigen::Matrix3d::Identity().eval());
  const Eigen::Matrix3d scaled_flipped =
      (root.asDiagonal() * flipped_inverse * root.asDiagonal()).inverse();
  const Eigen::Vector3d scaled_values =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(
          root.cwiseInverse().asDiagonal() * indefinite * root.cwiseInverse().asDiagonal())
          .eigenvalues();
  const Eigen::Vector3d flipped_values =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scaled_flipped).eigenvalues();
  EXPECT_LT(scaled_values[0], 0.0);
  EXPECT_NEAR(flipped_values[0], 1.0, 1e-9);
  EXPECT_NEAR(flipped_values[1], scaled_values[2], 1e-9 * scaled_values[2]);
  EXPECT_NEAR(flipped_values[2], scaled_values[2], 1e-9 * scaled_values[2]);
}

TEST(ForwardSimulatorRobustness, SolvesIndefiniteStepsOfAFastSpinningBody) {
  // The box spins at 60 rad/s with h = 50 ms: 3 rad per step. At the constant-velocity guess the
  // step's Hessian is indefinite (the rotation's curvature times the large inertial
  // mismatch), so plain Newton heads for a saddle of E; the modified Newton must reach a
  // minimizer. Without gravity or contact the centre of mass moves exactly at constant velocity
  // (the c-rows of g are M (c − 2 c_i + c_{i−1}) / h², Σ_j m_j x̂_j = 0).
  const testing_util::RigidBoxBody box = testing_util::MakeRigidBoxBody(
      {1, 1, 1}, {0.3, 0.2, 0.2}, 8.0, Eigen::Vector3d::Zero());
  const ReducedModel* model = box.model.get();
  const Environment empty = Empty();
  const double h = 0.05;
  const ForwardSimulator simulator =
      std::move(ForwardSimulator::Create(*model, empty, Options(h)).value());
  const int c = model->layout().c(), w = model->layout().w();
  Eigen::VectorXd p_0 = Eigen::VectorXd::Zero(model->dof());
  p_0.segment<3>(c) << 0, 0, 5;
  Eigen::VectorXd p_previous = p_0;
  p_previous.segment<3>(w) = -h * Eigen::Vector3d(20, 50, 30);  // |ω| ≈ 61 rad/s.
  p_previous.segment<3>(c) -= h * Eigen::Vector3d(0.5, 0, 0);
  // The premise: at step 0's guess the Hessian of E is indefinite.
  {
    const KineticSum all{{0, 1, 2, 3, 4, 5, 6, 7}, Eigen::VectorXd::Ones(8)};
    const Eigen::VectorXd control = Eigen::VectorXd::Zero(0);
    const StepPotential potential(*model, all, h, control, p_0, p_previous, nullptr);
    Eigen::VectorXd g;
    Eigen::MatrixXd hessian;
    HeldForces none;
    none.forces.resize(3, 0);
    potential.Gradient(2 * p_0 - p_previous, none, &g, &hessian);
    EXPECT_LT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(hessian).eigenvalues().minCoeff(),
              0.0);
  }
  const int steps = 40;
  const auto run = simulator.Run(p_0, p_previous, MakeZeroController(0), steps);
  ASSERT_TRUE(run.ok()) << run.status().message();
  const ForwardSimulationResult& result = run.value();
  ASSERT_TRUE(result.AllConverged()) << result.BriefReport();
  ASSERT_EQ(result.trajectory.cols(), steps + 1);
  LOG(INFO) << result.BriefReport();
  for (int i = 0; i <= steps; ++i) {
    const Eigen::Vector3d expected(0.5 * h * i, 0, 5);
    EXPECT_LT((result.trajectory.col(i).segment<3>(c) - expected).norm(), 1e-9) << "frame " << i;
  }
  // Each step ends at a minimizer of its E: the Hessian there is positive semidefinite.
  const KineticSum all{{0, 1, 2, 3, 4, 5, 6, 7}, Eigen::VectorXd::Ones(8)};
  const Eigen::VectorXd control = Eigen::VectorXd::Zero(0);
  HeldForces none;
  none.forces.resize(3, 0);
  for (int i = 0; i < steps; ++i) {  // Step i: p_i → p_{i+1}.
    const Eigen::VectorXd current = result.trajectory.col(i);
    const Eigen::VectorXd prior = i == 0 ? p_previous : result.trajectory.col(i - 1).eval();
    const StepPotential potential(*model, all, h, control, current, prior, nullptr);
    Eigen::VectorXd g;
    Eigen::MatrixXd hessian;
    potential.Gradient(result.trajectory.col(i + 1), none, &g, &hessian);
    const Eigen::VectorXd eigenvalues =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(hessian).eigenvalues();
    EXPECT_GT(eigenvalues.minCoeff(), -1e-9 * eigenvalues.cwiseAbs().maxCoeff()) << "step " << i;
    EXPECT_LT(g.lpNorm<Eigen::Infinity>(), 1e-9 * model->total_mass()) << "step " << i;
  }
}

TEST(ForwardSimulatorRobustness, LongPeriodicReplayOnTheGroundStaysFinite) {
  // A periodic DMP kicking the box's modes at 2 Hz while it rests on the ground, for 20 s
  // (2000 steps): every step must converge, and the box must stay on the ground, near where it
  // started (its modes are stiff, so it can only rock and shuffle).
  const auto model = MakeStiffBox();
  const Environment ground = Ground();
  const double h = 0.01;
  const ForwardSimulator simulator =
      std::move(ForwardSimulator::Create(*model, ground, Options(h)).value());
  DmpShape shape;
  shape.kind = DmpKind::kPeriodic;
  shape.num_neurons = 4;
  shape.num_outputs = 2;
  const Dmp dmp(shape);
  DmpInitOptions init;
  init.tau = 0.5;
  init.beta_scale = 2e3;  // Forces of kN on modes of 1e6 N/m: millimetre strains.
  init.seed = 7;
  Eigen::VectorXd p_0 = Eigen::VectorXd::Zero(model->dof());
  p_0[model->layout().c() + 2] = 0.1005;
  const int steps = 2000;
  const auto run =
      simulator.Run(p_0, p_0, MakeDmpController(dmp, dmp.InitialParameters(init)), steps);
  ASSERT_TRUE(run.ok()) << run.status().message();
  const ForwardSimulationResult& result = run.value();
  LOG(INFO) << result.BriefReport();
  EXPECT_TRUE(result.AllConverged()) << result.BriefReport();
  ASSERT_EQ(result.trajectory.cols(), steps + 1);
  EXPECT_TRUE(result.trajectory.allFinite());
  const Eigen::VectorXd heights = result.trajectory.row(model->layout().c() + 2);
  EXPECT_GT(heights.minCoeff(), 0.09);
  EXPECT_LT(heights.maxCoeff(), 0.2);
  EXPECT_LT(result.trajectory.middleRows(model->layout().c(), 2).cwiseAbs().maxCoeff(), 1.0);
}

TEST(ForwardSimulatorRobustness, PlanarModeHoldsTheFixedCoordinates) {
  // Motion in the x-z plane: c_y, w_x and w_z stay at p_0's values, even when the start
  // velocity has out-of-plane parts (they are not solved for).
  const auto model = MakeStiffBox();
  const Environment ground = Ground();
  const int c = model->layout().c(), w = model->layout().w();
  SimulationCoupling coupling;
  coupling.fixed_coordinates = {c + 1, w, w + 2};
  const ForwardSimulator simulator =
      std::move(ForwardSimulator::Create(*model, ground, Options(0.01), coupling).value());
  Eigen::VectorXd p_0 = Eigen::VectorXd::Zero(model->dof());
  p_0.segment<3>(c) << 0, 0.3, 0.2;
  Eigen::VectorXd p_previous = p_0;
  p_previous.segment<3>(c) -= 0.01 * Eigen::Vector3d(1, 1, 0);
  p_previous.segment<3>(w) -= 0.01 * Eigen::Vector3d(2, 3, 4);
  const auto run = simulator.Run(p_0, p_previous, MakeZeroController(2), 30);
  ASSERT_TRUE(run.ok());
  ASSERT_TRUE(run.value().AllConverged()) << run.value().BriefReport();
  for (int k : coupling.fixed_coordinates)
    EXPECT_EQ((run.value().trajectory.row(k).array() - p_0[k]).abs().maxCoeff(), 0.0) << k;
  // The in-plane rotation did move.
  EXPECT_GT(std::abs(run.value().trajectory(w + 1, 30)), 1e-3);
}

TEST(ForwardSimulatorRobustness, AStepThatCannotConvergeIsHalvedThenReported) {
  // One Newton iteration per attempt cannot meet 1e-9 F on a falling box from a wrong guess;
  // each step is halved max_halvings times and then reported, and the simulation goes on.
  const auto model = MakeStiffBox();
  const Environment empty = Empty();
  ForwardSimulationOptions options = Options(0.01);
  options.max_newton_iterations = 1;
  options.max_halvings = 2;
  const ForwardSimulator simulator =
      std::move(ForwardSimulator::Create(*model, empty, options).value());
  Eigen::VectorXd p_0 = Eigen::VectorXd::Zero(model->dof());
  p_0[model->layout().c() + 2] = 1.0;
  const auto run = simulator.Run(p_0, p_0, MakeZeroController(2), 5);
  ASSERT_TRUE(run.ok());
  const ForwardSimulationResult& result = run.value();
  ASSERT_EQ(result.trajectory.cols(), 6);
  EXPECT_FALSE(result.AllConverged());
  for (const SimulationStep& step : result.steps) {
    EXPECT_EQ(step.status, StepStatus::kNotConverged);
    EXPECT_EQ(step.halvings, 2);
    EXPECT_EQ(step.newton_iterations, 1 + 2 + 4);  // One per attempt: h, 2 × h/2, 4 × h/4.
  }
  EXPECT_EQ(result.StatusCounts().at("NotConverged"), 5);
  // With its iterations back, the same simulator converges every step in one piece.
  options.max_newton_iterations = 40;
  const ForwardSimulator patient =
      std::move(ForwardSimulator::Create(*model, empty, options).value());
  const auto solved = patient.Run(p_0, p_0, MakeZeroController(2), 5);
  ASSERT_TRUE(solved.ok());
  EXPECT_EQ(solved.value().StatusCounts().at("Converged"), 5);
}

}  // namespace
}  // namespace deformplan

#include "solvers/qcqp_problem.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <limits>
#include <string>

namespace deformplan {
namespace {

// Two valid contacts; each test breaks one input.
struct Inputs {
  Eigen::MatrixXd hessian = Eigen::MatrixXd::Identity(6, 6);
  Eigen::VectorXd gradient = Eigen::VectorXd::Ones(6);
  Eigen::Matrix3Xd normals = Eigen::Matrix3Xd::Zero(3, 2);
  Eigen::VectorXd friction = Eigen::VectorXd::Constant(2, 0.5);
  Eigen::MatrixXd linear_rows = Eigen::MatrixXd::Zero(1, 6);
  Eigen::VectorXd linear_bounds = Eigen::VectorXd::Ones(1);

  Inputs() { normals.row(2).setOnes(); }
  StatusOr<QcqpProblem> Create() const {
    return QcqpProblem::Create(QcqpHessian::Dense(hessian), gradient, normals, friction, linear_rows, linear_bounds);
  }
};

void ExpectRejected(const Inputs& inputs, const std::string& field) {
  const StatusOr<QcqpProblem> problem = inputs.Create();
  ASSERT_FALSE(problem.ok());
  EXPECT_NE(problem.status().message().find("QcqpProblem." + field), std::string::npos)
      << problem.status().message();
}

TEST(QcqpProblem, AcceptsValidInputsAndBuildsOrthonormalContactFrames) {
  Inputs inputs;
  inputs.normals.col(1) = Eigen::Vector3d(1, 2, 3).normalized();
  const StatusOr<QcqpProblem> problem = inputs.Create();
  ASSERT_TRUE(problem.ok()) << problem.status().message();
  for (int j = 0; j < 2; ++j) {
    const Eigen::Matrix3d frame = problem.value().ContactFrame(j);
    EXPECT_LE((frame * frame.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-14);
    EXPECT_LE((frame.row(0).transpose() - inputs.normals.col(j)).norm(), 1e-15);
  }
}

TEST(QcqpProblem, AcceptsNoLinearConstraints) {
  Inputs inputs;
  inputs.linear_rows.resize(0, 0);
  inputs.linear_bounds.resize(0);
  const StatusOr<QcqpProblem> problem = inputs.Create();
  ASSERT_TRUE(problem.ok()) << problem.status().message();
  EXPECT_EQ(problem.value().num_linear_constraints(), 0);
}

TEST(QcqpProblem, RejectsHessianOfTheWrongSize) {
  Inputs inputs;
  inputs.hessian = Eigen::MatrixXd::Identity(5, 5);
  ExpectRejected(inputs, "hessian");
}

TEST(QcqpProblem, RejectsAsymmetricHessian) {
  Inputs inputs;
  inputs.hessian(0, 1) = 0.1;
  ExpectRejected(inputs, "hessian");
}

TEST(QcqpProblem, RejectsGradientOfTheWrongSize) {
  Inputs inputs;
  inputs.gradient = Eigen::VectorXd::Ones(7);
  ExpectRejected(inputs, "gradient");
}

TEST(QcqpProblem, RejectsNonFiniteGradient) {
  Inputs inputs;
  inputs.gradient[3] = std::numeric_limits<double>::infinity();
  ExpectRejected(inputs, "gradient");
}

TEST(QcqpProblem, RejectsNonUnitNormal) {
  Inputs inputs;
  inputs.normals(2, 1) = 1.01;
  ExpectRejected(inputs, "normals");
}

TEST(QcqpProblem, RejectsNegativeFriction) {
  Inputs inputs;
  inputs.friction[1] = -0.2;
  ExpectRejected(inputs, "friction");
}

TEST(QcqpProblem, RejectsZeroFrictionWhoseConeHasNoInterior) {
  Inputs inputs;
  inputs.friction[0] = 0;
  ExpectRejected(inputs, "friction");
}

TEST(QcqpProblem, RejectsFrictionOfTheWrongSize) {
  Inputs inputs;
  inputs.friction = Eigen::VectorXd::Constant(3, 0.5);
  ExpectRejected(inputs, "friction");
}

TEST(QcqpProblem, RejectsLinearRowsOfTheWrongWidth) {
  Inputs inputs;
  inputs.linear_rows = Eigen::MatrixXd::Zero(1, 5);
  ExpectRejected(inputs, "linear_rows");
}

TEST(QcqpProblem, RejectsLinearBoundsOfTheWrongSize) {
  Inputs inputs;
  inputs.linear_bounds = Eigen::VectorXd::Ones(2);
  ExpectRejected(inputs, "linear_bounds");
}

TEST(QcqpProblem, UpdateObjectiveChecksSizesAndKeepsTheOldDataOnError) {
  StatusOr<QcqpProblem> problem = Inputs().Create();
  ASSERT_TRUE(problem.ok());
  const Status bad =
      problem.value().UpdateObjective(QcqpHessian::Dense(Eigen::MatrixXd::Identity(3, 3)),
                                      Eigen::VectorXd::Zero(3));
  EXPECT_FALSE(bad.ok());
  EXPECT_EQ(problem.value().hessian().size(), 6);
  ASSERT_TRUE(problem.value()
                  .UpdateObjective(QcqpHessian::Dense(2 * Eigen::MatrixXd::Identity(6, 6)),
                                   Eigen::VectorXd::Zero(6))
                  .ok());
  EXPECT_EQ(problem.value().hessian().dense()(0, 0), 2);
}

}  // namespace
}  // namespace deformplan

#include "solvers/pyramid_qp_solver.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "solvers/qcqp_solver.h"
#include "test/testing/contact_test_problems.h"

namespace deformplan {
namespace {

QcqpResult SolvePyramidOrDie(const QcqpProblem& problem, int num_sides) {
  PyramidQpSettings settings;
  settings.num_sides = num_sides;
  StatusOr<QcqpResult> result = SolvePyramidQp(problem, settings);
  CHECK(result.ok()) << result.status().message();
  return result.value();
}

TEST(PyramidQpSolver, StickingForceInsideThePyramidIsKept) {
  const Eigen::Vector3d normal = Eigen::Vector3d(0.1, 0.2, 1).normalized();
  // Half the friction limit is inside even the square pyramid (its inradius is μ cos 45°).
  const Eigen::Vector3d tangent = normal.cross(Eigen::Vector3d::UnitY()).normalized();
  const Eigen::Vector3d desired = 8 * normal + 0.5 * 0.6 * 8 * tangent;
  const QcqpResult result = SolvePyramidOrDie(OneContactProblem(desired, normal, 0.6, 1.0), 4);
  ASSERT_EQ(result.status, QcqpStatus::kSolved) << result.BriefReport();
  EXPECT_LE((result.forces - desired).norm(), 1e-7 * desired.norm());
}

TEST(PyramidQpSolver, SlidingTowardAFacetIsTheConeProjectionWithInscribedFriction) {
  // A push along facet 0's outward direction d_0 stays in the symmetry plane span(n, d_0),
  // where the pyramid's section is the cone's with μ replaced by μ cos(π/m).
  const Eigen::Vector3d normal = Eigen::Vector3d(-0.2, 0.1, 1).normalized();
  const double mu = 0.5;
  for (const int m : {4, 8, 16}) {
    const QcqpProblem problem = OneContactProblem(Eigen::Vector3d::Zero(), normal, mu, 1.0);
    const Eigen::Matrix3d frame = problem.ContactFrame(0);
    const Eigen::Vector3d facet_direction = std::cos(EIGEN_PI / m) * frame.row(1).transpose() +
                                            std::sin(EIGEN_PI / m) * frame.row(2).transpose();
    const Eigen::Vector3d desired = 10 * normal + 20 * facet_direction;
    const Eigen::Vector3d expected =
        ProjectOntoFrictionCone(desired, normal, mu * std::cos(EIGEN_PI / m));
    const QcqpResult result = SolvePyramidOrDie(OneContactProblem(desired, normal, mu, 1.0), m);
    ASSERT_EQ(result.status, QcqpStatus::kSolved) << result.BriefReport();
    EXPECT_LE((result.forces - expected).norm(), 1e-7 * desired.norm()) << "m = " << m;
  }
}

TEST(PyramidQpSolver, ConvergesToTheQcqpAsTheSidesIncrease) {
  std::mt19937 rng(31);
  const QcqpProblem problem = RandomContactFrame(6, false, &rng);
  const QcqpResult cone = SolveQcqp(problem, QcqpSettings()).value();
  ASSERT_EQ(cone.status, QcqpStatus::kSolved);
  double previous_error = std::numeric_limits<double>::infinity();
  for (const int m : {4, 16, 64}) {
    const QcqpResult pyramid = SolvePyramidOrDie(problem, m);
    ASSERT_EQ(pyramid.status, QcqpStatus::kSolved) << pyramid.BriefReport();
    // The inscribed pyramid is a subset of the cone: never a lower objective.
    EXPECT_GE(pyramid.objective, cone.objective - 1e-7 * std::abs(cone.objective));
    const double error = (pyramid.forces - cone.forces).norm() / cone.forces.norm();
    EXPECT_LT(error, previous_error) << "m = " << m;
    previous_error = error;
  }
  EXPECT_LT(previous_error, 1e-2);  // 1 − cos(π/64) ≈ 1.2e-3 of the friction limit
}

TEST(PyramidQpSolver, InfeasibleTwinIsReportedPrimalInfeasible) {
  // μ = 0.5, n = z, n·f ≤ f_max, f_x ≥ 1. Whatever the pyramid's orientation, its friction
  // limit along x lies between μ cos 45° f_n and μ f_n: at f_max = 10 that is ≥ 3.5 > 1
  // (feasible), at f_max = 1.5 it is ≤ 0.75 < 1 (infeasible). Only f_max changes.
  Eigen::MatrixXd rows(2, 3);
  rows << 0, 0, 1, -1, 0, 0;
  for (const double f_max : {10.0, 1.5}) {
    const QcqpProblem problem =
        OneContactProblem(Eigen::Vector3d(0, 0, 20), Eigen::Vector3d::UnitZ(), 0.5, 1.0, rows,
                          Eigen::Vector2d(f_max, -1));
    const QcqpResult result = SolvePyramidOrDie(problem, 4);
    EXPECT_EQ(result.status, f_max == 10.0 ? QcqpStatus::kSolved : QcqpStatus::kPrimalInfeasible)
        << "f_max = " << f_max << ": " << result.BriefReport();
  }
}

TEST(PyramidQpSolver, RejectsFewerThanThreeSides) {
  PyramidQpSettings settings;
  settings.num_sides = 2;
  std::string why;
  EXPECT_FALSE(settings.IsValid(&why));
  EXPECT_NE(why.find("PyramidQpSettings.num_sides"), std::string::npos) << why;
}

TEST(PyramidQpSolver, RejectsInvalidInteriorPointSettings) {
  PyramidQpSettings settings;
  settings.interior_point.step_fraction = 1.5;
  std::string why;
  EXPECT_FALSE(settings.IsValid(&why));
  EXPECT_NE(why.find("QcqpSettings.step_fraction"), std::string::npos) << why;
}

}  // namespace
}  // namespace deformplan

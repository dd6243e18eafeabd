#include "solvers/qcqp_problem.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace deformplan {
namespace {

// Normals are unit to this accuracy; a looser vector means the caller forgot to normalize.
constexpr double kUnitNormalTolerance = 1e-9;

Status Error(const std::string& field, const std::string& detail) {
  return Status::Error("QcqpProblem." + field + ": " + detail);
}

std::string Shape(const Eigen::MatrixXd& m) {
  std::ostringstream s;
  s << m.rows() << " x " << m.cols();
  return s.str();
}

Status ValidateObjective(const QcqpHessian& hessian, const Eigen::VectorXd& gradient,
                         int num_variables) {
  if (Status s = hessian.Validate(num_variables, "QcqpProblem.hessian"); !s.ok()) return s;
  if (gradient.size() != num_variables)
    return Error("gradient", "has " + std::to_string(gradient.size()) +
                                 " entries, expected 3k = " + std::to_string(num_variables));
  if (!gradient.allFinite()) return Error("gradient", "has a non-finite entry");
  return Status::Ok();
}

}  // namespace

StatusOr<QcqpProblem> QcqpProblem::Create(QcqpHessian hessian, Eigen::VectorXd gradient,
                                          Eigen::Matrix3Xd normals, Eigen::VectorXd friction,
                                          Eigen::MatrixXd linear_rows,
                                          Eigen::VectorXd linear_bounds) {
  const int k = static_cast<int>(normals.cols());
  if (friction.size() != k)
    return Error("friction", "has " + std::to_string(friction.size()) +
                                 " entries, expected one per contact (" + std::to_string(k) + ")");
  for (int j = 0; j < k; ++j) {
    const double length = normals.col(j).norm();
    if (!(std::abs(length - 1.0) <= kUnitNormalTolerance))
      return Error("normals", "column " + std::to_string(j) + " has length " +
                                  std::to_string(length) + ", expected a unit normal");
    if (!(std::isfinite(friction[j]) && friction[j] > 0))
      return Error("friction", "entry " + std::to_string(j) + " = " + std::to_string(friction[j]) +
                                   ", expected a finite mu > 0");
  }
  if (Status s = ValidateObjective(hessian, gradient, 3 * k); !s.ok()) return s;
  if (linear_rows.rows() == 0 && linear_bounds.size() == 0) linear_rows.resize(0, 3 * k);
  if (linear_rows.cols() != 3 * k)
    return Error("linear_rows", "is " + Shape(linear_rows) +
                                    ", expected m x 3k with 3k = " + std::to_string(3 * k));
  if (linear_bounds.size() != linear_rows.rows())
    return Error("linear_bounds", "has " + std::to_string(linear_bounds.size()) +
                                      " entries, expected one per row of linear_rows (" +
                                      std::to_string(linear_rows.rows()) + ")");
  if (!linear_rows.allFinite() || !linear_bounds.allFinite())
    return Error("linear_rows", "or linear_bounds has a non-finite entry");

  QcqpProblem problem;
  problem.tangents_.resize(3, 2 * k);
  for (int j = 0; j < k; ++j) {
    const Eigen::Vector3d n = normals.col(j);
    // Cross with the axis least aligned with n, so the first tangent is well conditioned.
    Eigen::Index axis;
    n.cwiseAbs().minCoeff(&axis);
    const Eigen::Vector3d t1 = n.cross(Eigen::Vector3d::Unit(axis)).normalized();
    problem.tangents_.col(2 * j) = t1;
    problem.tangents_.col(2 * j + 1) = n.cross(t1);
  }
  problem.hessian_ = std::move(hessian);
  problem.gradient_ = std::move(gradient);
  problem.normals_ = std::move(normals);
  problem.friction_ = std::move(friction);
  problem.linear_rows_ = std::move(linear_rows);
  problem.linear_bounds_ = std::move(linear_bounds);
  return problem;
}

Status QcqpProblem::UpdateObjective(QcqpHessian hessian, Eigen::VectorXd gradient) {
  if (Status s = ValidateObjective(hessian, gradient, num_variables()); !s.ok()) return s;
  hessian_ = std::move(hessian);
  gradient_ = std::move(gradient);
  return Status::Ok();
}

Eigen::Matrix3d QcqpProblem::ContactFrame(int contact) const {
  CHECK(contact >= 0 && contact < num_contacts()) << "contact " << contact;
  Eigen::Matrix3d frame;
  frame.row(0) = normals_.col(contact).transpose();
  frame.row(1) = tangents_.col(2 * contact).transpose();
  frame.row(2) = tangents_.col(2 * contact + 1).transpose();
  return frame;
}

double QcqpProblem::Objective(const Eigen::VectorXd& forces) const {
  CHECK_EQ(forces.size(), num_variables());
  return 0.5 * forces.dot(hessian_.Times(forces)) + gradient_.dot(forces);
}

}  // namespace deformplan

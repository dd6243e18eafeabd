// Contact-force problems with known answers, shared by the solvers' tests.
#ifndef DEFORMPLAN_TEST_SOLVERS_CONTACT_TEST_PROBLEMS_H_
#define DEFORMPLAN_TEST_SOLVERS_CONTACT_TEST_PROBLEMS_H_

#include <Eigen/Dense>
#include <random>

#include "solvers/qcqp_problem.h"

namespace deformplan {

// Closed-form Euclidean projection onto {f : |f − (nᵀf) n| ≤ μ nᵀf}: keep f inside the cone,
// send f in the polar cone to 0, otherwise move it to the nearest generator in its
// (n, tangent) half-plane.
inline Eigen::Vector3d ProjectOntoFrictionCone(const Eigen::Vector3d& f, const Eigen::Vector3d& n,
                                               double mu) {
  const double normal = n.dot(f);
  const Eigen::Vector3d tangent = f - normal * n;
  const double slip = tangent.norm();
  if (slip <= mu * normal) return f;
  if (mu * slip <= -normal) return Eigen::Vector3d::Zero();
  const double projected_normal = (normal + mu * slip) / (1 + mu * mu);
  return projected_normal * n + mu * projected_normal * tangent / slip;
}

// One contact, objective |f − f_desired|² / (2 m²): the EOM residual of a point mass m whose
// desired contact force is f_desired. Isotropic H, so the optimum is the projection.
inline QcqpProblem OneContactProblem(const Eigen::Vector3d& f_desired,
                                     const Eigen::Vector3d& normal, double mu, double mass,
                                     Eigen::MatrixXd linear_rows = Eigen::MatrixXd(),
                                     Eigen::VectorXd linear_bounds = Eigen::VectorXd()) {
  const double weight = 1 / (mass * mass);
  return QcqpProblem::Create(QcqpHessian::Dense(weight * Eigen::Matrix3d::Identity()), -weight * f_desired, normal,
                             Eigen::VectorXd::Constant(1, mu), linear_rows, linear_bounds)
      .value();
}

// k contacts with tilted normals and μ ∈ [0.3, 0.9], g = −H f° with f° a target that loads every
// contact and lies outside about half of the cones; with `bounded`, an upper bound on each
// normal force below its target, so those rows bind. rank < 0: H = BᵀB with B random
// (3k × 3k), dense. rank ≥ 0: H = D + F Fᵀ with F random 3k × rank and D a random diagonal in
// [0.01, 0.1] (the planner's form), low-rank.
inline QcqpProblem RandomContactFrame(int k, bool bounded, std::mt19937* rng, int rank = -1) {
  std::uniform_real_distribution<double> uniform(-1, 1);
  const auto random_matrix = [&](int rows, int cols) {
    return Eigen::MatrixXd::NullaryExpr(rows, cols, [&]() { return uniform(*rng); }).eval();
  };
  Eigen::Matrix3Xd normals = random_matrix(3, k);
  normals.row(2).array() += 2.5;
  normals.colwise().normalize();
  const Eigen::VectorXd mu = (random_matrix(k, 1).array() * 0.3 + 0.6).matrix();
  Eigen::VectorXd target(3 * k);
  Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(bounded ? k : 0, 3 * k);
  Eigen::VectorXd bounds(bounded ? k : 0);
  for (int j = 0; j < k; ++j) {
    const Eigen::Vector3d n = normals.col(j);
    const Eigen::Vector3d tangent = n.cross(Eigen::Vector3d(random_matrix(3, 1))).normalized();
    const double normal_force = 5 + 2 * uniform(*rng);
    target.segment<3>(3 * j) =
        normal_force * n + (1 + uniform(*rng)) * mu[j] * normal_force * tangent;
    if (bounded) {
      rows.block<1, 3>(j, 3 * j) = n.transpose();
      bounds[j] = 0.8 * normal_force;
    }
  }
  QcqpHessian hessian = QcqpHessian::Dense(Eigen::MatrixXd());
  if (rank < 0) {
    const Eigen::MatrixXd b = random_matrix(3 * k, 3 * k);
    hessian = QcqpHessian::Dense(b.transpose() * b);
  } else {
    const Eigen::VectorXd diagonal = (random_matrix(3 * k, 1).array() * 0.045 + 0.055).matrix();
    hessian = QcqpHessian::LowRank(diagonal, random_matrix(3 * k, rank));
  }
  const Eigen::VectorXd gradient = -hessian.Times(target);
  return QcqpProblem::Create(std::move(hessian), gradient, normals, mu, rows, bounds).value();
}

// The same problem with H formed densely.
inline QcqpProblem WithDenseHessian(const QcqpProblem& problem) {
  return QcqpProblem::Create(QcqpHessian::Dense(problem.hessian().ToDense()), problem.gradient(),
                             problem.normals(), problem.friction(), problem.linear_rows(),
                             problem.linear_bounds())
      .value();
}

}  // namespace deformplan

#endif  // DEFORMPLAN_TEST_SOLVERS_CONTACT_TEST_PROBLEMS_H_

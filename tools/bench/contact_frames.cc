#include "tools/bench/contact_frames.h"

#include <Eigen/Dense>

namespace deformplan {
namespace {

constexpr double kMass = 10;
constexpr double kWarmPerturbation = 1e-3;

Eigen::Matrix3d Cross(const Eigen::Vector3d& r) {
  Eigen::Matrix3d m;
  m << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return m;
}

QcqpHessian FrameHessian(const Eigen::MatrixXd& jacobian, bool low_rank) {
  const Eigen::Index n = jacobian.cols();
  if (low_rank)
    return QcqpHessian::LowRank(Eigen::VectorXd::Constant(n, 1e-4), jacobian.transpose());
  return QcqpHessian::Dense(jacobian.transpose() * jacobian +
                            1e-4 * Eigen::MatrixXd::Identity(n, n));
}

ContactFrame MakeFrame(int k, bool low_rank, std::mt19937* rng) {
  std::uniform_real_distribution<double> uniform(-1, 1);
  Eigen::Matrix3Xd normals(3, k);
  Eigen::VectorXd mu(k);
  Eigen::MatrixXd jacobian(6, 3 * k);  // wrench = J f
  for (int j = 0; j < k; ++j) {
    normals.col(j) = Eigen::Vector3d(0.25 * uniform(*rng), 0.25 * uniform(*rng), 1).normalized();
    mu[j] = 0.6 + 0.2 * uniform(*rng);
    const Eigen::Vector3d lever(0.5 * uniform(*rng), 0.5 * uniform(*rng), -0.4);
    jacobian.block<3, 3>(0, 3 * j).setIdentity();
    jacobian.block<3, 3>(3, 3 * j) = Cross(lever);
  }
  Eigen::VectorXd wrench(6);
  wrench << kMass * 2 * uniform(*rng), kMass * 2 * uniform(*rng), kMass * (9.81 + uniform(*rng)),
      5 * uniform(*rng), 5 * uniform(*rng), 2 * uniform(*rng);
  const Eigen::VectorXd moved = wrench * (1 + kWarmPerturbation * uniform(*rng));
  return ContactFrame{QcqpProblem::Create(FrameHessian(jacobian, low_rank),
                                          -jacobian.transpose() * wrench, normals, mu)
                          .value(),
                      QcqpProblem::Create(FrameHessian(jacobian, low_rank),
                                          -jacobian.transpose() * moved, normals, mu)
                          .value()};
}

}  // namespace

std::vector<ContactFrame> MakeContactFrames(int k, bool low_rank, int count) {
  std::mt19937 rng(1000 + k);
  std::vector<ContactFrame> frames;
  for (int i = 0; i < count; ++i) frames.push_back(MakeFrame(k, low_rank, &rng));
  return frames;
}

StatusOr<QcqpResult> SolveContactFrame(const QcqpProblem& problem, int sides,
                                       const QcqpWarmStart* warm) {
  if (sides == 0) return SolveQcqp(problem, QcqpSettings(), warm);
  PyramidQpSettings settings;
  settings.num_sides = sides;
  return SolvePyramidQp(problem, settings, warm);
}

}  // namespace deformplan

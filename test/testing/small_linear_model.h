// A small linear modal model for residual tests: a 2 × 1 × 1-cell box (0.4 × 0.2 × 0.2 m,
// 12 vertices) with uneven masses and a random 3-mode basis, so that no test can pass thanks
// to symmetry or orthogonality.
#ifndef DEFORMPLAN_TEST_TESTING_SMALL_LINEAR_MODEL_H_
#define DEFORMPLAN_TEST_TESTING_SMALL_LINEAR_MODEL_H_

#include <memory>
#include <numeric>
#include <random>
#include <vector>

#include "core/mesh/box_tet_mesh.h"
#include "core/model/linear_modal_model.h"

namespace deformplan {
namespace testing_util {

inline std::unique_ptr<LinearModalModel> MakeSmallLinearModel(
    const Eigen::Vector3d& gravity = Eigen::Vector3d(0.0, 0.0, -9.81)) {
  const TetMesh mesh = MakeBoxTetMesh({2, 1, 1}, {0.4, 0.2, 0.2});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int v = mesh.num_vertices();
  const Eigen::VectorXd masses = Eigen::VectorXd::NullaryExpr(v, [&] { return 2.0 + unit(rng); });
  const Eigen::MatrixXd basis =
      Eigen::MatrixXd::NullaryExpr(3 * v, 3, [&] { return 0.2 * unit(rng); });
  LinearModalModelOptions options;
  options.gravity = gravity;
  auto model =
      LinearModalModel::Create(mesh.rest, masses, basis, Eigen::Vector3d(40, 90, 150), options);
  CHECK(model.ok()) << model.status().message();
  return std::move(model).value();
}

// p = (u = 0, c, w): the rest shape moved rigidly.
inline Eigen::VectorXd RigidPose(const ReducedModel& model, const Eigen::Vector3d& c,
                                 const Eigen::Vector3d& w) {
  Eigen::VectorXd p = Eigen::VectorXd::Zero(model.dof());
  p.segment<3>(model.layout().c()) = c;
  p.segment<3>(model.layout().w()) = w;
  return p;
}

inline std::vector<int> AllVertices(const ReducedModel& model) {
  std::vector<int> all(model.num_vertices());
  std::iota(all.begin(), all.end(), 0);
  return all;
}

}  // namespace testing_util
}  // namespace deformplan

#endif  // DEFORMPLAN_TEST_TESTING_SMALL_LINEAR_MODEL_H_

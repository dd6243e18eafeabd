// The stiff box the forward-simulator test and benchmark share: a 0.3 × 0.2 × 0.2 m box of
// 6 tets (8 vertices of 1 kg) with two random, stiff modes (seeded, so every caller gets the
// same model). Its centred rest shape spans z ∈ [−0.1, 0.1], so it rests with c_z = 0.1 on the
// ground z = 0; the modes are stiff enough that it stays close to rigid under gravity.
#ifndef DEFORMPLAN_TEST_TESTING_STIFF_BOX_H_
#define DEFORMPLAN_TEST_TESTING_STIFF_BOX_H_

#include <glog/logging.h>

#include <memory>
#include <random>
#include <utility>

#include "core/mesh/box_tet_mesh.h"
#include "core/model/linear_modal_model.h"

namespace deformplan {
namespace testing_util {

// Λ of the two modes (N/m per unit modal amplitude); exposed for closed-form bounds.
inline Eigen::Vector2d StiffBoxStiffness() { return Eigen::Vector2d(1e6, 3e6); }

inline std::unique_ptr<LinearModalModel> MakeStiffBox() {
  const TetMesh mesh = MakeBoxTetMesh({1, 1, 1}, {0.3, 0.2, 0.2});
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  // 3V × 2 = 24 × 2, entries uniform in [−0.1, 0.1].
  const Eigen::MatrixXd basis =
      Eigen::MatrixXd::NullaryExpr(3 * mesh.num_vertices(), 2, [&] { return 0.1 * unit(rng); });
  auto model = LinearModalModel::Create(mesh.rest, Eigen::VectorXd::Ones(mesh.num_vertices()),
                                        basis, StiffBoxStiffness(), LinearModalModelOptions());
  CHECK(model.ok()) << model.status().message();
  return std::move(model).value();
}

}  // namespace testing_util
}  // namespace deformplan

#endif  // DEFORMPLAN_TEST_TESTING_STIFF_BOX_H_

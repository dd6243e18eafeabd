// A body that folds onto itself, for the self-collision tests: a strip
// [0, 0.8] × [0, 0.2] × [0, 0.1] m (8 × 2 × 2 cells, so it has interior vertices) whose one
// linear mode turns its right half (x > 0.4) over about the y-parallel line
// (x = 0.4, z = 0.1 + gap/2): at u = 1 that half lies mirrored `gap` above the left half.
#ifndef DEFORMPLAN_TEST_TESTING_FOLDING_STRIP_H_
#define DEFORMPLAN_TEST_TESTING_FOLDING_STRIP_H_

#include <memory>

#include <glog/logging.h>

#include "core/mesh/box_tet_mesh.h"
#include "core/model/linear_modal_model.h"
#include "core/mesh/surface_patches.h"

namespace deformplan {
namespace testing_util {

struct FoldingStrip {
  static constexpr double kLength = 0.8, kWidth = 0.2, kThickness = 0.1;

  TetMesh mesh;
  std::unique_ptr<LinearModalModel> model;  // Unit masses, Λ = 1, no gravity.
  Eigen::Matrix3Xi surface;                 // 3 × F boundary triangles, model numbering.
};

inline FoldingStrip MakeFoldingStrip(double gap) {
  FoldingStrip strip;
  constexpr double kL = FoldingStrip::kLength, kH = FoldingStrip::kThickness;
  strip.mesh = MakeBoxTetMesh({8, 2, 2}, {kL, FoldingStrip::kWidth, kH});
  const int v = strip.mesh.num_vertices();
  Eigen::MatrixXd fold = Eigen::MatrixXd::Zero(3 * v, 1);
  for (int j = 0; j < v; ++j) {
    const Eigen::Vector3d x = strip.mesh.rest.col(j);
    if (x.x() <= kL / 2 + 1e-9) continue;
    const Eigen::Vector3d turned(kL - x.x(), x.y(), 2 * kH + gap - x.z());
    fold.block<3, 1>(3 * j, 0) = turned - x;
  }
  LinearModalModelOptions options;
  options.gravity.setZero();
  auto model = LinearModalModel::Create(strip.mesh.rest, Eigen::VectorXd::Ones(v), fold,
                                        Eigen::VectorXd::Constant(1, 1.0), options);
  CHECK(model.ok()) << model.status().message();
  strip.model = std::move(model).value();
  strip.surface = ExtractSurfacePatches(strip.mesh).value().triangles;
  return strip;
}

}  // namespace testing_util
}  // namespace deformplan

#endif  // DEFORMPLAN_TEST_TESTING_FOLDING_STRIP_H_

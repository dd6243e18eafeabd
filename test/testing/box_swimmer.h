// An elongated soft box with the swimmer's proportions (0.6 × 0.12 × 0.08 m, the bounding box
// of scenes/meshes/swimmer.obj) as a linear modal model with real FEM modes, and its surface
// patches: the body of the drag cubature tests and benchmark.
#ifndef DEFORMPLAN_TEST_TESTING_BOX_SWIMMER_H_
#define DEFORMPLAN_TEST_TESTING_BOX_SWIMMER_H_

#include <glog/logging.h>

#include <Eigen/Core>
#include <cmath>
#include <memory>

#include "core/box_tet_mesh.h"
#include "core/fem.h"
#include "core/linear_modal_model.h"
#include "core/modal_analysis.h"
#include "core/surface_patches.h"

namespace deformplan {
namespace testing_util {

struct BoxSwimmer {
  SurfacePatches patches;
  Eigen::VectorXd frequencies;  // r, rad/s.
  std::unique_ptr<LinearModalModel> model;
};

// `cells` along x, y, z; `num_modes` linear modes; no gravity (neutral buoyancy).
inline BoxSwimmer MakeBoxSwimmer(const Eigen::Vector3i& cells, int num_modes) {
  const TetMesh mesh = MakeBoxTetMesh(cells, Eigen::Vector3d(0.6, 0.12, 0.08));
  Material material;  // As scenes/swimmer.json.
  material.youngs_modulus = 2e4;
  material.poisson_ratio = 0.45;
  material.density = 1000;
  StatusOr<FemModel> fem = BuildFemModel(mesh, material);
  CHECK(fem.ok()) << fem.status().message();
  ModalAnalysisOptions modal;
  modal.num_modes = num_modes;
  StatusOr<LinearModes> modes = ComputeLinearModes(fem.value(), modal);
  CHECK(modes.ok()) << modes.status().message();
  BoxSwimmer swimmer;
  StatusOr<SurfacePatches> patches = ExtractSurfacePatches(mesh);
  CHECK(patches.ok()) << patches.status().message();
  swimmer.patches = std::move(patches).value();
  swimmer.frequencies = modes.value().eigenvalues.cwiseSqrt();
  LinearModalModelOptions options;
  options.gravity.setZero();
  auto model = LinearModalModel::Create(mesh.rest, fem.value().vertex_masses, modes.value().modes,
                                        modes.value().eigenvalues, options);
  CHECK(model.ok()) << model.status().message();
  swimmer.model = std::move(model).value();
  return swimmer;
}

}  // namespace testing_util
}  // namespace deformplan

#endif  // DEFORMPLAN_TEST_TESTING_BOX_SWIMMER_H_

// A rigid box body for drag tests: a structured box tet mesh, its surface patches and a
// LinearModalModel without deformation modes (p = (c, w)) of a given total mass, spread evenly
// over the vertices.
#ifndef DEFORMPLAN_TEST_TESTING_RIGID_BOX_BODY_H_
#define DEFORMPLAN_TEST_TESTING_RIGID_BOX_BODY_H_

#include <glog/logging.h>

#include <Eigen/Core>
#include <memory>

#include "core/mesh/box_tet_mesh.h"
#include "core/model/linear_modal_model.h"
#include "core/mesh/surface_patches.h"

namespace deformplan {
namespace testing_util {

struct RigidBoxBody {
  TetMesh mesh;
  SurfacePatches patches;
  std::unique_ptr<LinearModalModel> model;
};

inline RigidBoxBody MakeRigidBoxBody(const Eigen::Vector3i& cells, const Eigen::Vector3d& size,
                                     double total_mass, const Eigen::Vector3d& gravity) {
  RigidBoxBody body;
  body.mesh = MakeBoxTetMesh(cells, size);
  StatusOr<SurfacePatches> patches = ExtractSurfacePatches(body.mesh);
  CHECK(patches.ok()) << patches.status().message();
  body.patches = std::move(patches).value();
  const int v = body.mesh.num_vertices();
  LinearModalModelOptions options;
  options.gravity = gravity;
  auto model =
      LinearModalModel::Create(body.mesh.rest, Eigen::VectorXd::Constant(v, total_mass / v),
                               Eigen::MatrixXd(3 * v, 0), Eigen::VectorXd(0), options);
  CHECK(model.ok()) << model.status().message();
  body.model = std::move(model).value();
  return body;
}

}  // namespace testing_util
}  // namespace deformplan

#endif  // DEFORMPLAN_TEST_TESTING_RIGID_BOX_BODY_H_

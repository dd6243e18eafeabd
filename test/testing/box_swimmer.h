// A soft swimmer body as a linear modal model with real FEM modes, and its surface patches:
// the body of the drag cubature tests and benchmark. Either the box 0.6 × 0.12 × 0.08 m (the
// bounding box of scenes/meshes/swimmer.obj) or the cubes of that box inside its inscribed
// ellipsoid (semi-axes 0.3 × 0.06 × 0.04 m, the shape of swimmer.obj, voxelized).
#ifndef DEFORMPLAN_TEST_TESTING_BOX_SWIMMER_H_
#define DEFORMPLAN_TEST_TESTING_BOX_SWIMMER_H_

#include <glog/logging.h>

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <vector>

#include "core/mesh/box_tet_mesh.h"
#include "core/fem/fem.h"
#include "core/model/linear_modal_model.h"
#include "core/fem/modal_analysis.h"
#include "core/mesh/surface_patches.h"

namespace deformplan {
namespace testing_util {

struct BoxSwimmer {
  SurfacePatches patches;
  Eigen::VectorXd frequencies;  // r, rad/s.
  std::unique_ptr<LinearModalModel> model;
};

// The cubes (six tets each, MakeBoxTetMesh's order) of `box` whose centres lie inside the
// ellipsoid inscribed in the box, with the unused vertices dropped.
inline TetMesh CarveInscribedEllipsoid(const TetMesh& box, const Eigen::Vector3i& cells) {
  std::vector<int> kept_tets;
  for (int cube = 0; cube < cells.prod(); ++cube) {
    const Eigen::Vector3d index(cube % cells.x(), (cube / cells.x()) % cells.y(),
                                cube / (cells.x() * cells.y()));
    const Eigen::Vector3d centre = (index.array() + 0.5) / cells.cast<double>().array() - 0.5;
    if ((2.0 * centre).squaredNorm() > 1.0) continue;  // Unit-ball test in box coordinates.
    for (int t = 0; t < 6; ++t) kept_tets.push_back(6 * cube + t);
  }
  std::vector<int> new_index(box.num_vertices(), -1);
  TetMesh mesh;
  mesh.tets.resize(4, kept_tets.size());
  std::vector<int> kept_vertices;
  for (size_t e = 0; e < kept_tets.size(); ++e)
    for (int c = 0; c < 4; ++c) {
      int& j = new_index[box.tets(c, kept_tets[e])];
      if (j < 0) {
        j = static_cast<int>(kept_vertices.size());
        kept_vertices.push_back(box.tets(c, kept_tets[e]));
      }
      mesh.tets(c, e) = j;
    }
  mesh.rest.resize(3, kept_vertices.size());
  for (size_t j = 0; j < kept_vertices.size(); ++j)
    mesh.rest.col(j) = box.rest.col(kept_vertices[j]);
  return mesh;
}

// `cells` along x, y, z; `num_modes` linear modes; no gravity (neutral buoyancy).
inline BoxSwimmer MakeBoxSwimmer(const Eigen::Vector3i& cells, int num_modes,
                                 bool ellipsoid = false) {
  const Eigen::Vector3d size(0.6, 0.12, 0.08);
  const TetMesh box = MakeBoxTetMesh(cells, size);
  const TetMesh mesh = ellipsoid ? CarveInscribedEllipsoid(box, cells) : box;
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

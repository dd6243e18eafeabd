#include "residuals/self_collision_residual.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "core/mesh/box_tet_mesh.h"
#include "test/testing/cost_function_checker.h"
#include "test/testing/small_linear_model.h"

namespace deformplan {
namespace {

using testing_util::ExpectJacobiansMatchFiniteDifferences;

// The boundary of the small model's 2 × 1 × 1-cell box: the tet faces that appear once, each
// oriented outward (faces (1,2,3), (0,3,2), (0,1,3), (0,2,1) of a positively oriented tet).
SurfaceMesh BoxBoundary() {
  const TetMesh mesh = MakeBoxTetMesh({2, 1, 1}, {0.4, 0.2, 0.2});
  constexpr int kFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  std::map<std::array<int, 3>, std::pair<int, std::array<int, 3>>> faces;  // sorted → count, face.
  for (int e = 0; e < mesh.num_tets(); ++e)
    for (const auto& f : kFaces) {
      std::array<int, 3> face = {mesh.tets(f[0], e), mesh.tets(f[1], e), mesh.tets(f[2], e)};
      std::array<int, 3> key = face;
      std::sort(key.begin(), key.end());
      auto& entry = faces[key];
      ++entry.first;
      entry.second = face;
    }
  std::vector<std::array<int, 3>> boundary;
  for (const auto& [key, entry] : faces)
    if (entry.first == 1) boundary.push_back(entry.second);
  SurfaceMesh surface;
  surface.vertices = mesh.rest;
  surface.triangles.resize(3, static_cast<int>(boundary.size()));
  for (size_t t = 0; t < boundary.size(); ++t)
    surface.triangles.col(t) = Eigen::Vector3i(boundary[t][0], boundary[t][1], boundary[t][2]);
  return surface;
}

TEST(SelfCollisionResidual, JacobianMatchesFiniteDifferences) {
  const auto model = testing_util::MakeSmallLinearModel();
  std::mt19937 rng(4);
  // Vertex 0 against a triangle of the far face x = 0.4 (vertices 2, 5, 11), margin 1 m so
  // the hinge is active; deformed and rotated poses.
  const SelfCollisionResidual residual(*model, 0, {2, 5, 11}, {0.5, 0.3, 0.2}, 1.0, 3.0);
  for (int trial = 0; trial < 4; ++trial) {
    const Eigen::VectorXd p = testing_util::RandomVector(model->dof(), 0.5, &rng);
    const double* blocks[] = {p.data()};
    double r = 0;
    ASSERT_TRUE(residual.Evaluate(blocks, &r, nullptr));
    ASSERT_GT(r, 0.0) << "the hinge must be active for the check to mean anything";
    ExpectJacobiansMatchFiniteDifferences(residual, {p});
  }
}

TEST(SelfCollisionResidual, HandComputedGapAtRest) {
  // At rest (rigidly moved) vertex 0 sits at the box corner (0, 0, 0) and the barycentric point
  // (½, ¼, ¼) of (0.4, 0, 0), (0.4, 0.2, 0), (0.4, 0.2, 0.2) at (0.4, 0.1, 0.05):
  // d = sqrt(0.16 + 0.01 + 0.0025); r = sqrt(4) (0.5 − d).
  const auto model = testing_util::MakeSmallLinearModel();
  const SelfCollisionResidual residual(*model, 0, {2, 5, 11}, {0.5, 0.25, 0.25}, 0.5, 4.0);
  const Eigen::VectorXd p = testing_util::RigidPose(*model, {1.0, -2.0, 0.3}, {0.2, 0.4, -0.1});
  const double* blocks[] = {p.data()};
  double r = -1;
  ASSERT_TRUE(residual.Evaluate(blocks, &r, nullptr));
  EXPECT_NEAR(r, 2.0 * (0.5 - std::sqrt(0.1725)), 1e-12);
  // Beyond the margin the residual and its Jacobian vanish.
  const SelfCollisionResidual far(*model, 0, {2, 5, 11}, {0.5, 0.25, 0.25}, 0.4, 4.0);
  Eigen::VectorXd jacobian = Eigen::VectorXd::Ones(model->dof());
  double* jacobians[] = {jacobian.data()};
  ASSERT_TRUE(far.Evaluate(blocks, &r, jacobians));
  EXPECT_EQ(r, 0.0);
  EXPECT_EQ(jacobian.norm(), 0.0);
}

TEST(SelfCollisionResidual, FromCandidateMatchesTheSurfaceQuery) {
  // With one-ring neighbourhoods the box's opposite faces (0.2 m apart) see each other: every
  // candidate's residual is sqrt(weight) (δ − the distance the surface query found).
  const auto model = testing_util::MakeSmallLinearModel();
  DeformingSurfaceOptions options;
  options.neighbourhood_rings = 1;
  DeformingSurface surface(BoxBoundary(), 1, options);
  std::mt19937 rng(8);
  const Eigen::VectorXd p = testing_util::RandomVector(model->dof(), 0.05, &rng);
  VertexEvaluation eval;
  model->EvaluateVertices(p, testing_util::AllVertices(*model), Derivatives::kNone, &eval);
  surface.Update(0, eval.positions);
  const std::vector<SelfContactCandidate> candidates = surface.FindSelfContactCandidates(0, 0.3);
  ASSERT_FALSE(candidates.empty());
  const double* blocks[] = {p.data()};
  for (const SelfContactCandidate& pair : candidates) {
    const auto residual =
        SelfCollisionResidual::FromCandidate(*model, pair, surface.triangles(), 0.3, 4.0);
    double r = -1;
    ASSERT_TRUE(residual->Evaluate(blocks, &r, nullptr));
    EXPECT_NEAR(r, 2.0 * (0.3 - pair.closest.distance), 1e-12) << "vertex " << pair.vertex;
  }
}

}  // namespace
}  // namespace deformplan

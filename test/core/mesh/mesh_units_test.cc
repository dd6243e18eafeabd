#include "core/mesh/mesh_units.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace deformplan {
namespace {

using ::testing::HasSubstr;
using Mode = MeshScaleOptions::Mode;

// Two points spanning a 2 × 3 × 6 box (diagonal 7) from (1, 1, 1).
SurfaceMesh Box236() {
  SurfaceMesh m;
  m.vertices.resize(3, 2);
  m.vertices << 1, 3, 1, 4, 1, 7;
  m.triangles.resize(3, 0);
  return m;
}

TEST(MeshUnits, EachModeGivesTheRequestedSize) {
  MeshScaleOptions o;
  EXPECT_EQ(ComputeMeshScale(Box236(), o).value(), 1.0);
  o.mode = Mode::kUniformScale;
  o.uniform_scale = 1e-3;
  EXPECT_EQ(ComputeMeshScale(Box236(), o).value(), 1e-3);
  o.mode = Mode::kTargetHeight;
  o.height_axis = 1;
  o.target_height_m = 0.6;
  EXPECT_NEAR(ComputeMeshScale(Box236(), o).value(), 0.2, 1e-15);
  o.mode = Mode::kTargetDiagonal;
  o.target_diagonal_m = 1.4;
  EXPECT_NEAR(ComputeMeshScale(Box236(), o).value(), 0.2, 1e-15);
}

TEST(MeshUnits, ApplyScalesAboutTheOrigin) {
  MeshScaleOptions o;
  o.mode = Mode::kTargetHeight;  // z by default.
  o.target_height_m = 3.0;
  SurfaceMesh m = Box236();
  ASSERT_NEAR(ApplyMeshScale(o, &m).value(), 0.5, 1e-15);
  EXPECT_TRUE(m.vertices.isApprox(
      (Eigen::Matrix<double, 3, 2>() << 0.5, 1.5, 0.5, 2, 0.5, 3.5).finished()));
  EXPECT_NEAR(m.vertices(2, 1) - m.vertices(2, 0), 3.0, 1e-15);
}

TEST(MeshUnits, InvalidOptionsNameTheField) {
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    MeshScaleOptions options;
    const char* field;
  };
  std::vector<Case> cases(5);
  cases[0].options.mode = Mode::kUniformScale;
  cases[0].options.uniform_scale = 0;
  cases[0].field = "uniform_scale";
  cases[1].options.mode = Mode::kTargetHeight;
  cases[1].options.height_axis = 3;
  cases[1].field = "height_axis";
  cases[2].options.mode = Mode::kTargetHeight;
  cases[2].options.target_height_m = -1;
  cases[2].field = "target_height_m";
  cases[3].options.mode = Mode::kTargetDiagonal;
  cases[3].options.target_diagonal_m = inf;
  cases[3].field = "target_diagonal_m";
  cases[4].options.mode = Mode::kUniformScale;
  cases[4].options.uniform_scale = std::nan("");
  cases[4].field = "uniform_scale";
  for (const Case& c : cases) {
    std::string why;
    EXPECT_FALSE(c.options.IsValid(&why)) << c.field;
    EXPECT_THAT(why, HasSubstr(c.field));
    SurfaceMesh m = Box236();
    const StatusOr<double> s = ApplyMeshScale(c.options, &m);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(m.vertices, Box236().vertices);  // Unchanged on error.
  }
}

TEST(MeshUnits, FlatOrEmptyMeshesCannotBeSized) {
  MeshScaleOptions o;
  o.mode = Mode::kTargetHeight;
  o.height_axis = 0;
  SurfaceMesh flat = Box236();
  flat.vertices.row(0).setConstant(2.0);
  const StatusOr<double> s = ComputeMeshScale(flat, o);
  ASSERT_FALSE(s.ok());
  EXPECT_THAT(s.status().message(), HasSubstr("height along axis 0 is 0"));
  o.mode = Mode::kTargetDiagonal;
  EXPECT_FALSE(ComputeMeshScale(SurfaceMesh(), o).ok());
  // Keeping or a uniform scale needs no extent.
  o.mode = Mode::kUniformScale;
  EXPECT_TRUE(ComputeMeshScale(SurfaceMesh(), o).ok());
}

}  // namespace
}  // namespace deformplan

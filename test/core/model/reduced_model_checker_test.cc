// The shared derivative checker must reject wrong derivatives and derivatives that are
// themselves central differences.
#include "test/testing/reduced_model_checker.h"

#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "core/mesh/box_tet_mesh.h"
#include "core/model/linear_modal_model.h"

namespace deformplan {
namespace {

Eigen::VectorXd Cubic(const Eigen::VectorXd& x) {
  return Eigen::Vector2d(x[0] * x[0] * x[1], std::sin(x[1]) + x[0]);
}
Eigen::MatrixXd CubicJacobian(const Eigen::VectorXd& x) {
  Eigen::Matrix2d j;
  j << 2 * x[0] * x[1], x[0] * x[0], 1.0, std::cos(x[1]);
  return j;
}

TEST(ReducedModelChecker, AcceptsCorrectAndRejectsWrongJacobians) {
  const Eigen::Vector2d x(0.7, -1.3);
  EXPECT_TRUE(testing::CheckJacobian(Cubic, CubicJacobian(x), x, {}, "cubic"));
  Eigen::MatrixXd wrong = CubicJacobian(x);
  wrong(1, 1) *= 1.0001;
  EXPECT_FALSE(testing::CheckJacobian(Cubic, wrong, x, {}, "cubic"));
  EXPECT_FALSE(testing::CheckJacobian(Cubic, Eigen::Matrix3d::Zero(), x, {}, "cubic"));
}

TEST(ReducedModelChecker, RejectsAnAnalyticSideThatIsTheSameCentralDifference) {
  const Eigen::Vector2d x(0.7, -1.3);
  const testing::DerivativeCheckOptions options;
  Eigen::MatrixXd numeric(2, 2);
  for (int k = 0; k < 2; ++k) {
    Eigen::VectorXd xp = x, xm = x;
    xp[k] += options.step;
    xm[k] -= options.step;
    numeric.col(k) = (Cubic(xp) - Cubic(xm)) / (2.0 * options.step);
  }
  const ::testing::AssertionResult result =
      testing::CheckJacobian(Cubic, numeric, x, options, "cubic");
  EXPECT_FALSE(result);
  EXPECT_NE(std::string(result.message()).find("bit for bit"), std::string::npos);
}

// A model whose vertex Hessians carry a small error in one entry.
class WrongHessianModel final : public ReducedModel {
 public:
  explicit WrongHessianModel(std::unique_ptr<LinearModalModel> model) : model_(std::move(model)) {}
  int num_modes() const override { return model_->num_modes(); }
  int num_vertices() const override { return model_->num_vertices(); }
  const Eigen::VectorXd& vertex_masses() const override { return model_->vertex_masses(); }
  double total_mass() const override { return model_->total_mass(); }
  void EvaluateVertices(const Eigen::VectorXd& p, const std::vector<int>& vertices,
                        Derivatives derivatives, VertexEvaluation* out) const override {
    model_->EvaluateVertices(p, vertices, derivatives, out);
    if (!out->hessians.empty()) out->hessians[0](dof() - 1, dof() - 1) *= 1.01;
  }
  double Potential(const Eigen::VectorXd& p, Eigen::VectorXd* gradient,
                   Eigen::MatrixXd* hessian) const override {
    return model_->Potential(p, gradient, hessian);
  }

 private:
  std::unique_ptr<LinearModalModel> model_;
};

TEST(ReducedModelChecker, CatchesAOnePercentErrorInOneVertexHessianEntry) {
  const TetMesh mesh = MakeBoxTetMesh({2, 1, 1}, {1.0, 0.5, 0.5});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::MatrixXd basis =
      Eigen::MatrixXd::NullaryExpr(3 * mesh.num_vertices(), 2, [&] { return unit(rng); });
  auto model = LinearModalModel::Create(mesh.rest, Eigen::VectorXd::Ones(mesh.num_vertices()),
                                        basis, Eigen::Vector2d(1.0, 2.0), {});
  ASSERT_TRUE(model.ok());
  const WrongHessianModel wrong(std::move(model).value());
  const Eigen::VectorXd p = testing::RandomConfiguration(wrong, 5, 0.5);
  const ::testing::AssertionResult result = testing::CheckVertexDerivatives(wrong, p, {0, 3}, {});
  EXPECT_FALSE(result);
  EXPECT_NE(std::string(result.message()).find("Hessian"), std::string::npos);
  EXPECT_TRUE(testing::CheckPotentialDerivatives(wrong, p, {}));
}

}  // namespace
}  // namespace deformplan

#include "core/export/vtu_series.h"

#include <gtest/gtest.h>

#include <regex>
#include <sstream>
#include <string>

#include "core/mesh/box_tet_mesh.h"
#include "test/testing/small_linear_model.h"

namespace deformplan {
namespace {

// The numbers of the DataArray named `name` (or, for "", the Points array) as 3 × N.
Eigen::Matrix3Xd ReadArray(const std::string& vtu, const std::string& name) {
  const size_t at = name.empty() ? vtu.find("<DataArray", vtu.find("<Points>"))
                                 : vtu.find("Name=\"" + name + "\"");
  EXPECT_NE(at, std::string::npos) << name;
  if (at == std::string::npos) return Eigen::Matrix3Xd();
  const size_t begin = vtu.find('>', at) + 1, end = vtu.find("</DataArray>", begin);
  std::istringstream in(vtu.substr(begin, end - begin));
  std::vector<double> values;
  for (double x; in >> x;) values.push_back(x);
  EXPECT_EQ(values.size() % 3, 0u) << name;
  return Eigen::Map<Eigen::Matrix3Xd>(values.data(), 3, values.size() / 3);
}

class VtuSeriesTest : public ::testing::Test {
 protected:
  VtuSeriesTest()
      : mesh_(MakeBoxTetMesh({2, 1, 1}, {0.4, 0.2, 0.2})),
        model_(testing_util::MakeSmallLinearModel()),
        frames_(Eigen::MatrixXd::Random(model_->dof(), 4) * 0.3) {}

  TetMesh mesh_;
  std::unique_ptr<LinearModalModel> model_;
  Eigen::MatrixXd frames_;
};

TEST_F(VtuSeriesTest, FramesHoldTheModelsPositionsAndTheCollectionListsEveryFrame) {
  std::vector<Eigen::Matrix3Xd> forces;
  for (int i = 0; i < 4; ++i) forces.push_back(Eigen::Matrix3Xd::Random(3, 12));
  StatusOr<ExportFiles> files = AnimationToVtuSeries(mesh_, *model_, frames_, 0.025, forces);
  ASSERT_TRUE(files.ok()) << files.status().message();
  ASSERT_EQ(files.value().size(), 5u);
  VertexEvaluation first;
  model_->EvaluateVertices(frames_.col(0), testing_util::AllVertices(*model_), Derivatives::kNone,
                           &first);
  for (int i : {0, 1, 3}) {
    const auto& [path, vtu] = files.value()[i];
    EXPECT_EQ(path, "vtu/frame_000" + std::to_string(i) + ".vtu");
    EXPECT_NE(vtu.find("NumberOfPoints=\"12\" NumberOfCells=\"12\""), std::string::npos);
    VertexEvaluation expected;
    model_->EvaluateVertices(frames_.col(i), testing_util::AllVertices(*model_), Derivatives::kNone,
                             &expected);
    ASSERT_EQ(ReadArray(vtu, "").cols(), 12);
    EXPECT_LT((ReadArray(vtu, "") - expected.positions).cwiseAbs().maxCoeff(), 1e-12) << i;
    EXPECT_LT((ReadArray(vtu, "displacement") - (expected.positions - first.positions))
                  .cwiseAbs()
                  .maxCoeff(),
              1e-12)
        << i;
    EXPECT_LT((ReadArray(vtu, "contact_force") - forces[i]).cwiseAbs().maxCoeff(), 1e-12) << i;
  }
  const auto& [pvd_path, pvd] = files.value().back();
  EXPECT_EQ(pvd_path, "animation.pvd");
  const std::regex dataset(
      "<DataSet timestep=\"([^\"]+)\" group=\"\" part=\"0\" file=\"([^\"]+)\"");
  int count = 0;
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), dataset);
       it != std::sregex_iterator(); ++it, ++count) {
    EXPECT_NEAR(std::stod((*it)[1]), 0.025 * count, 1e-15);
    EXPECT_EQ((*it)[2], files.value()[count].first);
  }
  EXPECT_EQ(count, 4);
}

TEST_F(VtuSeriesTest, WithoutForcesThereIsNoContactForceField) {
  StatusOr<ExportFiles> files = AnimationToVtuSeries(mesh_, *model_, frames_, 0.025, {});
  ASSERT_TRUE(files.ok()) << files.status().message();
  EXPECT_EQ(files.value()[0].second.find("contact_force"), std::string::npos);
}

TEST_F(VtuSeriesTest, RejectsForcesForTheWrongFrameCount) {
  StatusOr<ExportFiles> files =
      AnimationToVtuSeries(mesh_, *model_, frames_, 0.025,
                           std::vector<Eigen::Matrix3Xd>(3, Eigen::Matrix3Xd::Zero(3, 12)));
  ASSERT_FALSE(files.ok());
  EXPECT_NE(files.status().message().find("3 frames of contact forces for 4"), std::string::npos)
      << files.status().message();
}

}  // namespace
}  // namespace deformplan

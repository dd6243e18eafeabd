#include "core/mesh/tet_mesh_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/mesh/box_tet_mesh.h"

namespace deformplan {
namespace {

using ::testing::HasSubstr;

class TetMeshIoTest : public ::testing::Test {
 protected:
  TetMeshIoTest()
      : dir_(std::filesystem::temp_directory_path() /
             ("deformplan_tet_mesh_io_" + std::to_string(getpid()))) {
    std::filesystem::create_directories(dir_);
  }
  ~TetMeshIoTest() override { std::filesystem::remove_all(dir_); }

  // Writes <name>.node and <name>.ele and returns the basename.
  std::string WritePair(const std::string& name, const std::string& node,
                        const std::string& ele) const {
    const std::string base = (dir_ / name).string();
    std::ofstream(base + ".node") << node;
    std::ofstream(base + ".ele") << ele;
    return base;
  }

  // Expects ReadTetGen to fail with a message containing every piece.
  void ExpectReadError(const std::string& node, const std::string& ele,
                       const std::vector<std::string>& pieces) const {
    const StatusOr<TetGenMesh> m = ReadTetGen(WritePair("bad", node, ele));
    ASSERT_FALSE(m.ok());
    for (const std::string& p : pieces) EXPECT_THAT(m.status().message(), HasSubstr(p));
  }

  std::filesystem::path dir_;
};

// One unit tet, written 1-based with comments, attributes, markers and a region attribute.
const char kUnitTetNode[] =
    "# a unit tetrahedron\n"
    "4 3 1 1  # points, dim, attributes, markers\n"
    "1 0 0 0  0.5 1\n"
    "\n"
    "2 1 0 0  1.5 0   # second\n"
    "3 0 1 0  2.5 0\n"
    "4 0 0 1  3.5 7\n";
const char kUnitTetEle[] =
    "1 4 1\n"
    "# corners listed with negative orientation\n"
    "1 1 2 4 3 42\n";

TEST_F(TetMeshIoTest, BoxRoundTripIsExact) {
  TetGenMesh data;
  // Irrational-looking sizes so that 17 significant digits are really needed.
  data.mesh = MakeBoxTetMesh({3, 2, 2}, {1.0 / 3.0, 0.7, std::sqrt(2.0)}, {-0.1, 0.2, 1e-3});
  const int nv = data.mesh.num_vertices(), ne = data.mesh.num_tets();
  data.node_attributes = Eigen::MatrixXd::Random(2, nv);
  data.node_markers = Eigen::VectorXi::LinSpaced(nv, 0, nv - 1);
  data.tet_attributes = Eigen::MatrixXd::Random(1, ne);
  const std::string base = (dir_ / "box").string();
  ASSERT_TRUE(WriteTetGen(base, data).ok());

  const StatusOr<TetGenMesh> read = ReadTetGen(base);
  ASSERT_TRUE(read.ok()) << read.status().message();
  EXPECT_EQ(read.value().mesh.rest, data.mesh.rest);
  EXPECT_EQ(read.value().mesh.tets, data.mesh.tets);
  EXPECT_EQ(read.value().node_attributes, data.node_attributes);
  EXPECT_EQ(read.value().node_markers, data.node_markers);
  EXPECT_EQ(read.value().tet_attributes, data.tet_attributes);
  EXPECT_EQ(read.value().num_reoriented_tets, 0);
  // No temporaries left next to the output.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir_), {}), 2);
}

TEST_F(TetMeshIoTest, ReadsOneBasedFilesWithCommentsAndFixesOrientation) {
  const StatusOr<TetGenMesh> m = ReadTetGen(WritePair("unit", kUnitTetNode, kUnitTetEle));
  ASSERT_TRUE(m.ok()) << m.status().message();
  const TetGenMesh& d = m.value();
  ASSERT_EQ(d.mesh.num_vertices(), 4);
  ASSERT_EQ(d.mesh.num_tets(), 1);
  EXPECT_EQ(d.mesh.tets.col(0), Eigen::Vector4i(0, 1, 2, 3));
  EXPECT_EQ(d.num_reoriented_tets, 1);
  EXPECT_EQ(d.mesh.rest.col(3), Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(d.node_attributes, (Eigen::MatrixXd(1, 4) << 0.5, 1.5, 2.5, 3.5).finished());
  EXPECT_EQ(d.node_markers, Eigen::Vector4i(1, 0, 0, 7));
  ASSERT_EQ(d.tet_attributes.rows(), 1);
  EXPECT_EQ(d.tet_attributes(0, 0), 42);
}

double TetVolume(const TetMesh& m, int t) {
  Eigen::Matrix3d edges;
  for (int k = 0; k < 3; ++k)
    edges.col(k) = m.rest.col(m.tets(k + 1, t)) - m.rest.col(m.tets(0, t));
  return edges.determinant() / 6.0;
}

TEST_F(TetMeshIoTest, ReadsRealTetGenOutput) {
  // See test/data/README.md: TetGen's tetrahedralization of the unit cube, region 3.
  const StatusOr<TetGenMesh> m =
      ReadTetGen(std::string(DEFORMPLAN_SOURCE_DIR) + "/test/data/tetgen_cube.1");
  ASSERT_TRUE(m.ok()) << m.status().message();
  const TetGenMesh& d = m.value();
  EXPECT_EQ(d.mesh.num_vertices(), 66);
  ASSERT_EQ(d.mesh.num_tets(), 128);
  double total = 0;
  for (int t = 0; t < d.mesh.num_tets(); ++t) {
    const double v = TetVolume(d.mesh, t);
    EXPECT_GT(v, 0) << "tet " << t;
    total += v;
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
  EXPECT_EQ(d.mesh.tets.minCoeff(), 0);
  EXPECT_EQ(d.mesh.tets.maxCoeff(), 65);
  ASSERT_EQ(d.tet_attributes.rows(), 1);
  EXPECT_TRUE((d.tet_attributes.array() == 3).all());
  // TetGen's corner order already matches the TetMesh orientation contract.
  EXPECT_EQ(d.num_reoriented_tets, 0);
}

TEST_F(TetMeshIoTest, ShortHeadersTakeTetGenDefaults) {
  const StatusOr<TetGenMesh> m =
      ReadTetGen(WritePair("short", "4\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n", "1\n0 0 1 2 3\n"));
  ASSERT_TRUE(m.ok()) << m.status().message();
  EXPECT_EQ(m.value().node_attributes.rows(), 0);
  EXPECT_EQ(m.value().node_markers.size(), 0);
  EXPECT_EQ(m.value().tet_attributes.rows(), 0);
  EXPECT_EQ(m.value().num_reoriented_tets, 0);
}

TEST_F(TetMeshIoTest, ReadErrorsNameFileLineAndReason) {
  const std::string ok_ele = "1 4 0\n0 0 1 2 3\n";
  const std::string node = "4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n";
  ExpectReadError("4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 x 0\n3 0 0 1\n", ok_ele, {"bad.node:4:", "'x'"});
  ExpectReadError("4 3 0 0\n0 0 0 0\n1 1 0 0\n", ok_ele, {"bad.node:3:", "2 of 4 points"});
  ExpectReadError("4 3 0 0\n0 0 0 0\n1 1 0\n2 0 1 0\n3 0 0 1\n", ok_ele,
                  {"bad.node:3:", "4 values, got 3"});
  ExpectReadError("4 2 0 0\n", ok_ele, {"bad.node:1:", "dimension"});
  ExpectReadError("4 3 0 0\n2 0 0 0\n", ok_ele, {"bad.node:2:", "0 or 1"});
  ExpectReadError("4 3 0 0\n0 0 0 0\n2 1 0 0\n", ok_ele, {"bad.node:3:", "out of sequence"});
  ExpectReadError(node, "1 4 0\n0 0 1 2 4\n", {"bad.ele:2:", "corner index 4"});
  ExpectReadError(node, "1 10 0\n", {"bad.ele:1:", "4-node"});
  ExpectReadError(node, "1 4 0\n0 0 1 2 2\n", {"bad.ele:2:", "zero volume"});
  ExpectReadError(node, "1 4 0\n0 0 1 2 3\n1 0 1 2 3\n", {"bad.ele:3:", "after the last"});
  ExpectReadError(node, "# only a comment\n", {"bad.ele:1:", "no header"});
  const StatusOr<TetGenMesh> missing = ReadTetGen((dir_ / "missing").string());
  ASSERT_FALSE(missing.ok());
  EXPECT_THAT(missing.status().message(), HasSubstr("missing.node: cannot open"));
}

TEST_F(TetMeshIoTest, FailedWriteLeavesNoFiles) {
  TetGenMesh data;
  data.mesh = MakeBoxTetMesh({1, 1, 1}, {1, 1, 1});
  const std::string base = (dir_ / "no_such_folder" / "box").string();
  const Status s = WriteTetGen(base, data);
  ASSERT_FALSE(s.ok());
  EXPECT_THAT(s.message(), HasSubstr(base + ".node"));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir_), {}), 0);
}

TEST_F(TetMeshIoTest, FailedRenameKeepsTheExistingTarget) {
  TetGenMesh data;
  data.mesh = MakeBoxTetMesh({1, 1, 1}, {1, 1, 1});
  // The .ele target is a non-empty folder: rename cannot replace it.
  const std::string base = (dir_ / "box").string();
  std::filesystem::create_directories(base + ".ele/keep");
  const Status s = WriteTetGen(base, data);
  ASSERT_FALSE(s.ok());
  EXPECT_THAT(s.message(), HasSubstr(base + ".ele"));
  EXPECT_TRUE(std::filesystem::is_directory(base + ".ele/keep"));
  for (const auto& entry : std::filesystem::directory_iterator(dir_)) {
    EXPECT_THAT(entry.path().string(), ::testing::Not(HasSubstr(".tmp.")));
  }
}

}  // namespace
}  // namespace deformplan

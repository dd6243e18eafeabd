#include "core/mesh/vtk_export.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/mesh/box_tet_mesh.h"

namespace deformplan {
namespace {

using ::testing::HasSubstr;

class VtkExportTest : public ::testing::Test {
 protected:
  VtkExportTest()
      : dir_(std::filesystem::temp_directory_path() /
             ("deformplan_vtk_export_" + std::to_string(getpid()))),
        mesh_(MakeBoxTetMesh({2, 1, 1}, {2, 1, 1})) {
    std::filesystem::create_directories(dir_);
    displacement_.values = Eigen::MatrixXd::Random(3, mesh_.num_vertices());
    displacement_.name = "displacement";
    region_.values = Eigen::MatrixXd::Constant(1, mesh_.num_tets(), 7.0);
    region_.name = "region";
  }
  ~VtkExportTest() override { std::filesystem::remove_all(dir_); }

  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  std::filesystem::path dir_;
  TetMesh mesh_;
  VtkField displacement_, region_;
};

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Reads the legacy file back section by section, independently of how it was written.
TEST_F(VtkExportTest, LegacyFileHoldsTheMeshAndFields) {
  const std::string path = Path("box.vtk");
  ASSERT_TRUE(WriteVtk(path, mesh_, {displacement_}, {region_}).ok());
  std::istringstream in(ReadAll(path));
  std::string line, word, type;
  std::getline(in, line);
  EXPECT_EQ(line, "# vtk DataFile Version 3.0");
  std::getline(in, line);
  std::getline(in, line);
  EXPECT_EQ(line, "ASCII");
  std::getline(in, line);
  EXPECT_EQ(line, "DATASET UNSTRUCTURED_GRID");
  int count = 0, size = 0;
  in >> word >> count >> type;
  ASSERT_EQ(word, "POINTS");
  ASSERT_EQ(count, mesh_.num_vertices());
  Eigen::Matrix3Xd points(3, count);
  for (int i = 0; i < count; ++i) in >> points(0, i) >> points(1, i) >> points(2, i);
  EXPECT_EQ(points, mesh_.rest);
  in >> word >> count >> size;
  ASSERT_EQ(word, "CELLS");
  ASSERT_EQ(count, mesh_.num_tets());
  EXPECT_EQ(size, 5 * count);
  for (int t = 0; t < count; ++t) {
    int n = 0;
    Eigen::Vector4i c;
    in >> n >> c[0] >> c[1] >> c[2] >> c[3];
    EXPECT_EQ(n, 4);
    EXPECT_EQ(c, mesh_.tets.col(t));
  }
  in >> word >> count;
  ASSERT_EQ(word, "CELL_TYPES");
  for (int t = 0; t < count; ++t) {
    int cell_type = 0;
    in >> cell_type;
    EXPECT_EQ(cell_type, 10);
  }
  in >> word >> count >> type >> word;
  EXPECT_EQ(type, "VECTORS");
  EXPECT_EQ(word, "displacement");
  in >> word;  // "double"
  Eigen::Matrix3Xd u(3, count);
  for (int i = 0; i < count; ++i) in >> u(0, i) >> u(1, i) >> u(2, i);
  EXPECT_EQ(u, displacement_.values);
  in >> word >> count >> type >> word;
  EXPECT_EQ(type, "SCALARS");
  EXPECT_EQ(word, "region");
  std::getline(in, line);
  std::getline(in, line);
  EXPECT_EQ(line, "LOOKUP_TABLE default");
  double value = 0;
  for (int t = 0; t < count; ++t) {
    in >> value;
    EXPECT_EQ(value, 7.0);
  }
  EXPECT_TRUE(in);
  in >> word;
  EXPECT_TRUE(in.eof());
}

TEST_F(VtkExportTest, XmlFileDeclaresCountsAndTetraCells) {
  const std::string path = Path("box.vtu");
  ASSERT_TRUE(WriteVtk(path, mesh_, {displacement_}).ok());
  const std::string xml = ReadAll(path);
  EXPECT_THAT(xml, HasSubstr("<VTKFile type=\"UnstructuredGrid\""));
  EXPECT_THAT(xml, HasSubstr("NumberOfPoints=\"" + std::to_string(mesh_.num_vertices()) +
                             "\" NumberOfCells=\"" + std::to_string(mesh_.num_tets()) + "\""));
  EXPECT_THAT(xml, HasSubstr("Name=\"displacement\" NumberOfComponents=\"3\""));
  // The types array lists 10 once per tet, and the last offset is 4 E.
  const size_t types = xml.find("Name=\"types\"");
  ASSERT_NE(types, std::string::npos);
  std::istringstream in(xml.substr(xml.find('\n', types) + 1));
  for (int t = 0; t < mesh_.num_tets(); ++t) {
    int cell_type = 0;
    in >> cell_type;
    EXPECT_EQ(cell_type, 10);
  }
  std::string end;
  in >> end;
  EXPECT_EQ(end, "</DataArray>");
  EXPECT_THAT(xml, HasSubstr("\n" + std::to_string(4 * mesh_.num_tets()) + "\n</DataArray>"));
}

TEST_F(VtkExportTest, BadRequestsFailAndWriteNothing) {
  VtkField wrong_size = displacement_;
  wrong_size.values.conservativeResize(3, mesh_.num_vertices() - 1);
  VtkField two_components{"uv", Eigen::MatrixXd::Zero(2, mesh_.num_vertices())};
  VtkField spaced_name{"my field", Eigen::MatrixXd::Zero(1, mesh_.num_vertices())};
  struct Case {
    std::string file;
    std::vector<VtkField> point_data;
    std::string reason;
  };
  for (const Case& c : std::vector<Case>{{"a.vtk", {wrong_size}, "columns"},
                                         {"b.vtu", {two_components}, "1 or 3 components"},
                                         {"c.vtk", {spaced_name}, "without whitespace"},
                                         {"d.ply", {}, "unknown VTK extension"}}) {
    const Status s = WriteVtk(Path(c.file), mesh_, c.point_data);
    ASSERT_FALSE(s.ok()) << c.file;
    EXPECT_THAT(s.message(), HasSubstr(Path(c.file)));
    EXPECT_THAT(s.message(), HasSubstr(c.reason));
  }
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir_), {}), 0);
}

}  // namespace
}  // namespace deformplan

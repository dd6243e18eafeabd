#include "core/body/body_file.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "test/testing/scratch_dir.h"

#include "core/base/binary_io.h"
#include "core/mesh/box_tet_mesh.h"

namespace deformplan {
namespace {

Body MakeTestBody() {
  Body body;
  body.source_mesh = "scenes/meshes/box.obj";
  body.mesh = MakeBoxTetMesh({2, 1, 1}, {2, 1, 1});
  const int n = 3 * body.mesh.num_vertices();
  body.eigenvalues = Eigen::Vector3d(1.5, 2.5, 7.0);
  body.modes = Eigen::MatrixXd::Random(n, 3);
  body.extended_basis = Eigen::MatrixXd::Random(n, 5);
  SurfaceEmbedding embedding;
  embedding.surface.vertices = Eigen::Matrix3Xd::Random(3, 4);
  embedding.surface.triangles = (Eigen::Matrix3Xi(3, 2) << 0, 1, 2, 0, 2, 3).finished();
  embedding.tet = Eigen::Vector4i(0, 3, 5, 11);
  embedding.barycentric = Eigen::Matrix4Xd::Constant(4, 4, 0.25);
  body.embedding = embedding;
  body.material.youngs_modulus = 3e5;
  body.cubature.push_back({"kinetic", Eigen::Vector2i(3, 7), Eigen::Vector2d(0.5, 2.0), 0.1, 0.02});
  return body;
}

TEST(BodyFile, RoundTripsEveryField) {
  const Body body = MakeTestBody();
  const StatusOr<Body> loaded = DeserializeBody(SerializeBody(body), "memory");
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  const Body& b = loaded.value();
  EXPECT_EQ(b.source_mesh, body.source_mesh);
  EXPECT_EQ(b.mesh.rest, body.mesh.rest);
  EXPECT_EQ(b.mesh.tets, body.mesh.tets);
  ASSERT_TRUE(b.embedding.has_value());
  EXPECT_EQ(b.embedding->surface.vertices, body.embedding->surface.vertices);
  EXPECT_EQ(b.embedding->tet, body.embedding->tet);
  EXPECT_EQ(b.material.youngs_modulus, 3e5);
  EXPECT_EQ(b.eigenvalues, body.eigenvalues);
  EXPECT_EQ(b.modes, body.modes);
  EXPECT_EQ(b.extended_basis, body.extended_basis);
  ASSERT_EQ(b.cubature.size(), 1u);
  EXPECT_EQ(b.cubature[0].name, "kinetic");
  EXPECT_EQ(b.cubature[0].weights, body.cubature[0].weights);
  EXPECT_EQ(b.cubature[0].heldout_error, 0.02);
}

TEST(BodyFile, RejectsWrongTruncatedCorruptAndOldFiles) {
  const std::string good = SerializeBody(MakeTestBody());
  auto message = [](const std::string& bytes) {
    StatusOr<Body> b = DeserializeBody(bytes, "f.body");
    EXPECT_FALSE(b.ok());
    return b.ok() ? std::string() : b.status().message();
  };
  EXPECT_NE(message("# not a body file at all\n").find("bad magic"), std::string::npos);
  EXPECT_NE(message(good.substr(0, good.size() - 9)).find("truncated"), std::string::npos);
  EXPECT_NE(message(good.substr(0, 20)).find("f.body"), std::string::npos);
  std::string corrupt = good;
  corrupt[corrupt.size() - 3] ^= 0x5a;
  EXPECT_NE(message(corrupt).find("checksum"), std::string::npos);
  std::string old_version = good;
  old_version[16] = static_cast<char>(kBodyFileVersion + 1);
  EXPECT_NE(message(old_version).find("version"), std::string::npos);
}

// `payload` under a header with the right size and checksum: what a buggy or hostile writer
// could produce, which only the consistency checks can refuse.
std::string Resealed(const std::string& payload) {
  BinaryWriter header;
  header.WriteU32(kBodyFileVersion);
  header.WriteU64(payload.size());
  header.WriteU64(Fnv1a64(payload.data(), payload.size()));
  return std::string("DEFORMPLAN-BODY\0", 16) + header.bytes() + payload;
}

TEST(BodyFile, RefusesInconsistentMatricesUnderAValidChecksum) {
  const auto message = [](const std::string& bytes) {
    StatusOr<Body> b = DeserializeBody(bytes, "f.body");
    EXPECT_FALSE(b.ok());
    return b.ok() ? std::string() : b.status().message();
  };
  // The eigenvalue block with zero columns (0 x 0 instead of 3 x 1): used to segfault.
  const std::string good = SerializeBody(MakeTestBody());
  std::string payload = good.substr(36);
  BinaryWriter eigenvalues, empty;
  eigenvalues.WriteMatrix(Eigen::Vector3d(1.5, 2.5, 7.0));
  empty.WriteMatrix(Eigen::MatrixXd(0, 0));
  const size_t at = payload.find(eigenvalues.bytes());
  ASSERT_NE(at, std::string::npos);
  payload.replace(at, eigenvalues.bytes().size(), empty.bytes());
  EXPECT_EQ(message(Resealed(payload)), "f.body: field 'eigenvalues' has 0 columns, expected 1");

  const auto refused = [&](void (*change)(Body*), const std::string& expected) {
    Body body = MakeTestBody();
    change(&body);
    const std::string why = message(SerializeBody(body));
    EXPECT_NE(why.find(expected), std::string::npos) << why << "\nexpected: " << expected;
  };
  refused([](Body* b) { b->eigenvalues.resize(0); b->modes.resize(b->modes.rows(), 0); },
          "field 'eigenvalues' has 0 entries and 'modes' 0 columns");
  refused([](Body* b) { b->modes(4, 1) = std::nan(""); }, "is not finite");
  refused([](Body* b) { b->mesh.tets.resize(4, 0); }, "expected at least 4 and 1");
  refused([](Body* b) { b->material.density = -1; }, "field 'material'");
  refused([](Body* b) { b->cubature[0].indices(1) = 10000; },
          "cubature set 'kinetic' has an index outside [0, 12)");
  refused([](Body* b) { b->extended_basis.resize(b->extended_basis.rows(), 2); },
          "field 'extended_basis' has 2 columns, fewer than the 3 modes");
}

TEST(BodyFile, SaveIsAtomicAndLoadNamesMissingFiles) {
  const testing_util::ScratchDir scratch("body_file");
  const std::filesystem::path& folder = scratch.path();
  const std::string path = (folder / "x.body").string();
  ASSERT_TRUE(SaveBody(MakeTestBody(), path).ok());
  EXPECT_TRUE(LoadBody(path).ok());
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    EXPECT_EQ(entry.path().string(), path) << "temporary file left behind";
    ++files;
  }
  EXPECT_EQ(files, 1);
  std::remove(path.c_str());
  const StatusOr<Body> missing = LoadBody(path);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find(path), std::string::npos);
  EXPECT_FALSE(SaveBody(MakeTestBody(), "/nonexistent-folder/x.body").ok());
}

}  // namespace
}  // namespace deformplan

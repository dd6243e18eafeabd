#include "core/mesh/mesh_import.h"

#include <assimp/config.h>
#include <assimp/mesh.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <vector>

#include "core/base/child_process.h"

namespace deformplan {
namespace {

// The triangle soup the child sends back: every triangle mesh of the file, node transforms
// applied, concatenated, with triangle indices already offset into the joint vertex list.
// Wire layout: int32 meshes, int64 V, int64 F, 3V doubles (x, y, z per vertex), 3F int32.
struct TriangleSoup {
  int32_t num_meshes = 0;
  std::vector<double> xyz;       // 3V.
  std::vector<int32_t> corners;  // 3F.
};

template <typename T>
void Append(const T* data, size_t count, std::string* out) {
  out->append(reinterpret_cast<const char*>(data), count * sizeof(T));
}

std::string Serialize(const TriangleSoup& soup) {
  std::string out;
  const int64_t nv = static_cast<int64_t>(soup.xyz.size() / 3);
  const int64_t nf = static_cast<int64_t>(soup.corners.size() / 3);
  Append(&soup.num_meshes, 1, &out);
  Append(&nv, 1, &out);
  Append(&nf, 1, &out);
  Append(soup.xyz.data(), soup.xyz.size(), &out);
  Append(soup.corners.data(), soup.corners.size(), &out);
  return out;
}

// Both ends are this program, so a malformed reply is a programmer error.
TriangleSoup Deserialize(const std::string& bytes) {
  TriangleSoup soup;
  size_t at = 0;
  auto take = [&](void* dst, size_t size) {
    CHECK_LE(at + size, bytes.size()) << "truncated mesh reply from the importer process";
    std::memcpy(dst, bytes.data() + at, size);
    at += size;
  };
  int64_t nv = 0, nf = 0;
  take(&soup.num_meshes, sizeof(soup.num_meshes));
  take(&nv, sizeof(nv));
  take(&nf, sizeof(nf));
  soup.xyz.resize(3 * nv);
  soup.corners.resize(3 * nf);
  take(soup.xyz.data(), soup.xyz.size() * sizeof(double));
  take(soup.corners.data(), soup.corners.size() * sizeof(int32_t));
  CHECK_EQ(at, bytes.size()) << "oversized mesh reply from the importer process";
  return soup;
}

// Runs in the child process: everything assimp touches stays there.
StatusOr<std::string> ReadWithAssimp(const std::string& path) {
  Assimp::Importer importer;
  // Only positions matter: without normals, UVs and colours, JoinIdenticalVertices merges
  // the vertices that seams of those attributes had split. Cameras and lights go too: Debian's
  // assimp 5.2 aborts in PreTransformVertices on OpenGEX files whose cameras lack a node.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                              aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                  aiComponent_COLORS | aiComponent_TEXCOORDS |
                                  aiComponent_BONEWEIGHTS | aiComponent_CAMERAS |
                                  aiComponent_LIGHTS);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_RemoveComponent | aiProcess_PreTransformVertices | aiProcess_Triangulate |
                aiProcess_SortByPType | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr) {
    return Status::Error(std::string("assimp cannot read it: ") + importer.GetErrorString());
  }
  if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) {
    return Status::Error("assimp read it only partially (scene flagged incomplete)");
  }

  TriangleSoup soup;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh& mesh = *scene->mMeshes[m];
    if (!(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    const int32_t offset = static_cast<int32_t>(soup.xyz.size() / 3);
    ++soup.num_meshes;
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      for (int k = 0; k < 3; ++k) soup.xyz.push_back(mesh.mVertices[v][k]);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (int k = 0; k < 3; ++k) {
        soup.corners.push_back(offset + static_cast<int32_t>(face.mIndices[k]));
      }
    }
  }
  return Serialize(soup);
}

// The checks that need no importer, with messages a user can act on.
Status CheckReadableFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (!fs::exists(status)) return Status::Error(path + ": no such file");
  if (fs::is_directory(status)) return Status::Error(path + ": is a directory, not a mesh file");
  if (!fs::is_regular_file(status)) return Status::Error(path + ": is not a regular file");
  const auto size = fs::file_size(path, error);
  if (error) return Status::Error(path + ": cannot read its size: " + error.message());
  if (size == 0) return Status::Error(path + ": the file is empty");
  if (!std::ifstream(path, std::ios::binary)) {
    return Status::Error(path + ": cannot be opened for reading: " + std::strerror(errno));
  }
  return Status::Ok();
}

}  // namespace

bool MeshImportOptions::IsValid(std::string* why) const {
  return weld.IsValid(why) && units.IsValid(why) && importer_limits.IsValid(why);
}

StatusOr<ImportedMesh> ImportSurfaceMesh(const std::string& path,
                                         const MeshImportOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) return Status::Error(path + ": " + why);
  if (Status readable = CheckReadableFile(path); !readable.ok()) return readable;

  StatusOr<std::string> reply = RunInChildProcess(
      "the importer", [&path] { return ReadWithAssimp(path); }, options.importer_limits);
  if (!reply.ok()) return Status::Error(path + ": " + reply.status().message());
  const TriangleSoup soup = Deserialize(reply.value());

  ImportedMesh result;
  MeshImportReport& report = result.report;
  SurfaceMesh& mesh = result.mesh;
  report.num_meshes = soup.num_meshes;
  mesh.vertices = Eigen::Map<const Eigen::Matrix3Xd>(soup.xyz.data(), 3, soup.xyz.size() / 3);
  mesh.triangles =
      Eigen::Map<const Eigen::Matrix3Xi>(soup.corners.data(), 3, soup.corners.size() / 3);
  report.num_raw_vertices = mesh.num_vertices();
  report.num_raw_triangles = mesh.num_triangles();
  if (report.num_raw_triangles == 0) return Status::Error(path + ": contains no triangles");

  report.weld = WeldVertices(options.weld, &mesh);
  if (mesh.num_triangles() == 0) {
    return Status::Error(path + ": all " + std::to_string(report.num_raw_triangles) +
                         " triangles are degenerate (zero area after welding)");
  }
  StatusOr<double> scale = ApplyMeshScale(options.units, &mesh);
  if (!scale.ok()) return Status::Error(path + ": " + scale.status().message());
  report.scale = scale.value();
  report.topology = ComputeMeshTopology(mesh);
  return result;
}

}  // namespace deformplan

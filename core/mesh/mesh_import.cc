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
#include <sstream>
#include <system_error>
#include <vector>

#include "core/base/child_process.h"

namespace deformplan {
namespace {

// The triangle soup the child sends back: every triangle mesh of the file, node transforms
// applied, concatenated, with triangle indices already offset into the joint vertex list.
// Wire layout: int32 meshes, int64 V, int64 F, int64 UV count (0 or 2V), 3V doubles (x, y, z
// per vertex), 3F int32, then the UV doubles.
struct TriangleSoup {
  int32_t num_meshes = 0;
  std::vector<double> xyz;       // 3V.
  std::vector<int32_t> corners;  // 3F.
  std::vector<double> uv;        // 2V (u, v per vertex) or empty.
};

template <typename T>
void Append(const T* data, size_t count, std::string* out) {
  out->append(reinterpret_cast<const char*>(data), count * sizeof(T));
}

std::string Serialize(const TriangleSoup& soup) {
  std::string out;
  const int64_t nv = static_cast<int64_t>(soup.xyz.size() / 3);
  const int64_t nf = static_cast<int64_t>(soup.corners.size() / 3);
  const int64_t nuv = static_cast<int64_t>(soup.uv.size());
  Append(&soup.num_meshes, 1, &out);
  Append(&nv, 1, &out);
  Append(&nf, 1, &out);
  Append(&nuv, 1, &out);
  Append(soup.xyz.data(), soup.xyz.size(), &out);
  Append(soup.corners.data(), soup.corners.size(), &out);
  Append(soup.uv.data(), soup.uv.size(), &out);
  return out;
}

// Both ends are this program, so a malformed reply is a programmer error.
TriangleSoup Deserialize(const std::string& bytes) {
  TriangleSoup soup;
  size_t at = 0;
  auto take = [&](void* dst, size_t size) {
    CHECK_LE(at + size, bytes.size()) << "truncated mesh reply from the importer process";
    if (size == 0) return;  // An empty vector's data() may be null, which memcpy must not see.
    std::memcpy(dst, bytes.data() + at, size);
    at += size;
  };
  int64_t nv = 0, nf = 0, nuv = 0;
  take(&soup.num_meshes, sizeof(soup.num_meshes));
  take(&nv, sizeof(nv));
  take(&nf, sizeof(nf));
  take(&nuv, sizeof(nuv));
  CHECK(nuv == 0 || nuv == 2 * nv) << "mesh reply with " << nuv << " UV values for " << nv
                                   << " vertices";
  soup.xyz.resize(3 * nv);
  soup.corners.resize(3 * nf);
  soup.uv.resize(nuv);
  take(soup.xyz.data(), soup.xyz.size() * sizeof(double));
  take(soup.corners.data(), soup.corners.size() * sizeof(int32_t));
  take(soup.uv.data(), soup.uv.size() * sizeof(double));
  CHECK_EQ(at, bytes.size()) << "oversized mesh reply from the importer process";
  return soup;
}

// Runs in the child process: everything assimp touches stays there.
StatusOr<std::string> ReadWithAssimp(const std::string& path, bool keep_uvs) {
  Assimp::Importer importer;
  // Only positions matter to the body: without normals, UVs and colours, JoinIdenticalVertices
  // merges the vertices that seams of those attributes had split (with keep_uvs the UV seams
  // stay split here and the weld by position joins them). Cameras and lights go too: Debian's
  // assimp 5.2 aborts in PreTransformVertices on OpenGEX files whose cameras lack a node.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                              aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                  aiComponent_COLORS | (keep_uvs ? 0 : static_cast<int>(aiComponent_TEXCOORDS)) |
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
  bool every_mesh_has_uvs = keep_uvs;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh& mesh = *scene->mMeshes[m];
    if (!(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    const int32_t offset = static_cast<int32_t>(soup.xyz.size() / 3);
    ++soup.num_meshes;
    every_mesh_has_uvs = every_mesh_has_uvs && mesh.HasTextureCoords(0);
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      for (int k = 0; k < 3; ++k) soup.xyz.push_back(mesh.mVertices[v][k]);
      if (every_mesh_has_uvs) {
        soup.uv.push_back(mesh.mTextureCoords[0][v].x);
        soup.uv.push_back(mesh.mTextureCoords[0][v].y);
      }
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (int k = 0; k < 3; ++k) {
        soup.corners.push_back(offset + static_cast<int32_t>(face.mIndices[k]));
      }
    }
  }
  if (!every_mesh_has_uvs) soup.uv.clear();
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

// Coordinates beyond this magnitude (in file units) are refused: the bounding box's diagonal,
// the welding grid's cell indices and every later length must stay finite.
constexpr double kMaxCoordinate = 1e100;

Status CheckCoordinates(const std::string& path, const Eigen::Matrix3Xd& vertices) {
  for (int v = 0; v < vertices.cols(); ++v) {
    const Eigen::Vector3d x = vertices.col(v);
    if (x.allFinite() && x.cwiseAbs().maxCoeff() <= kMaxCoordinate) continue;
    std::ostringstream message;
    message << path << ": vertex " << v + 1 << " is at (" << x.x() << ", " << x.y() << ", "
            << x.z() << "); every coordinate must be finite and at most " << kMaxCoordinate
            << " in magnitude";
    return Status::Error(message.str());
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
      "the importer", [&] { return ReadWithAssimp(path, options.keep_uvs); },
      options.importer_limits);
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
  if (Status finite = CheckCoordinates(path, mesh.vertices); !finite.ok()) return finite;

  std::vector<int> source_triangles;
  report.weld = WeldVertices(options.weld, &mesh, &source_triangles);
  if (!soup.uv.empty()) {
    result.corner_uvs.resize(2, 3 * mesh.num_triangles());
    for (int f = 0; f < mesh.num_triangles(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int32_t raw = soup.corners[3 * source_triangles[f] + k];
        result.corner_uvs.col(3 * f + k) << soup.uv[2 * raw], soup.uv[2 * raw + 1];
      }
  }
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

// Importing a user's render mesh from any format assimp reads, as one welded SurfaceMesh.
//
// assimp runs in a forked child process: Debian's build aborts (ai_assert) or segfaults on
// some files, and a bad file must produce an error, not take the whole program down.
#ifndef DEFORMPLAN_CORE_MESH_MESH_IMPORT_H_
#define DEFORMPLAN_CORE_MESH_MESH_IMPORT_H_

#include <string>

#include "core/base/child_process.h"
#include "core/mesh/mesh_topology.h"
#include "core/mesh/mesh_units.h"
#include "core/mesh/mesh_weld.h"
#include "core/base/status.h"
#include "core/mesh/surface_mesh.h"

namespace deformplan {

struct MeshImportOptions {
  WeldOptions weld;                    // Merging coincident vertices across sub-meshes.
  MeshScaleOptions units;              // Real size, applied after the weld.
  ChildProcessLimits importer_limits;  // Time and memory for the isolated assimp process.
  // Also read the first texture-coordinate set into ImportedMesh::corner_uvs (for exports;
  // the weld by position is the same either way).
  bool keep_uvs = false;

  bool IsValid(std::string* why) const;
};

// What happened to the file on its way in.
struct MeshImportReport {
  int num_meshes = 0;         // Triangle meshes in the file after node transforms were applied.
  int num_raw_vertices = 0;   // Vertices as assimp delivered them, before the weld.
  int num_raw_triangles = 0;  // Triangles as assimp delivered them (polygons triangulated).
  WeldReport weld;
  double scale = 1.0;     // Factor applied by `units`.
  MeshTopology topology;  // Of the final mesh, in meters.
};

struct ImportedMesh {
  SurfaceMesh mesh;
  MeshImportReport report;
  // With MeshImportOptions::keep_uvs and a file whose every triangle mesh has UVs: 2 × 3F,
  // column 3f + k the (u, v) of corner k of mesh.triangles' column f (seams keep their two
  // UVs, one per side). Empty otherwise.
  Eigen::Matrix2Xd corner_uvs;
};

// Reads every triangle of every mesh of `path` into one body: node transforms applied,
// polygons triangulated, points and lines discarded, normals/colours (and UVs unless
// options.keep_uvs) dropped, vertices welded by position, degenerate triangles dropped, then scaled by `options.units`.
// Every failure (missing file, directory, empty, malformed, unsupported, no triangles,
// importer crash or timeout) is an error whose message starts with `path`.
StatusOr<ImportedMesh> ImportSurfaceMesh(const std::string& path,
                                         const MeshImportOptions& options = {});

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MESH_MESH_IMPORT_H_

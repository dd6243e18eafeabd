#include "core/export/obj_sequence.h"

#include <sstream>

#include "core/export/surface_uvs.h"
#include "core/mesh/surface_obj.h"

namespace deformplan {
namespace {

// The ground and obstacles as one mesh (their vertex lists appended).
SurfaceMesh MergedEnvironment(const SceneGeometry& geometry) {
  std::vector<const SurfaceMesh*> parts;
  if (geometry.ground) parts.push_back(&*geometry.ground);
  for (const SurfaceMesh& obstacle : geometry.obstacles) parts.push_back(&obstacle);
  int vertices = 0, triangles = 0;
  for (const SurfaceMesh* part : parts) {
    vertices += part->num_vertices();
    triangles += part->num_triangles();
  }
  SurfaceMesh merged;
  merged.vertices.resize(3, vertices);
  merged.triangles.resize(3, triangles);
  vertices = triangles = 0;
  for (const SurfaceMesh* part : parts) {
    merged.vertices.middleCols(vertices, part->num_vertices()) = part->vertices;
    merged.triangles.middleCols(triangles, part->num_triangles()) =
        part->triangles.array() + vertices;
    vertices += part->num_vertices();
    triangles += part->num_triangles();
  }
  return merged;
}

}  // namespace

ExportFiles AnimationToObjSequence(const SurfaceAnimation& animation, const SceneGeometry& geometry,
                                   double time_step) {
  ExportFiles files;
  SurfaceMesh frame;
  frame.triangles = animation.triangles;
  // With UVs, every frame shares one "vt" list: the UVs split at seams, indexed per corner.
  const bool has_uvs = animation.corner_uvs.cols() > 0;
  const UvSeamSplit split = has_uvs ? SplitAtUvSeams(animation.triangles, animation.corner_uvs)
                                    : UvSeamSplit();
  ObjUvs uvs;
  if (has_uvs) uvs = {&split.uvs, &split.triangles};
  for (int i = 0; i < animation.num_frames(); ++i) {
    frame.vertices = animation.positions[i];
    std::ostringstream header;
    header << "deformplan frame " << i << " of " << animation.num_frames()
           << ", t = " << i * time_step << " s (world coordinates, m, z up)";
    files.push_back({"obj/" + FrameStem(i) + ".obj",
                     SurfaceMeshToObj(frame, header.str(), &animation.normals[i], uvs)});
  }
  const SurfaceMesh environment = MergedEnvironment(geometry);
  if (environment.num_vertices() > 0)
    files.push_back({"obj/environment.obj",
                     SurfaceMeshToObj(environment, "deformplan ground patch and obstacles")});
  return files;
}

}  // namespace deformplan

#include "core/mesh/surface_patches.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <map>
#include <sstream>
#include <vector>

namespace deformplan {
namespace {

// For a positively oriented tet (x3 on the side of (x1 − x0) × (x2 − x0)), the face opposite
// corner k with its corners ordered so that its normal points away from corner k.
constexpr int kOutwardFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

}  // namespace

StatusOr<SurfacePatches> ExtractSurfacePatches(const TetMesh& mesh) {
  if (mesh.num_tets() == 0)
    return Status::Error("ExtractSurfacePatches: the tet mesh has no tetrahedra");
  // Sorted corner triple → (number of tets holding the face, first holder's oriented face).
  struct FaceUse {
    int count = 0;
    int order = 0;  // Position of the first holder: tet · 4 + opposite corner.
    std::array<int, 3> oriented;
  };
  std::map<std::array<int, 3>, FaceUse> faces;
  for (int t = 0; t < mesh.num_tets(); ++t) {
    for (int k = 0; k < 4; ++k) {
      std::array<int, 3> oriented;
      for (int a = 0; a < 3; ++a) oriented[a] = mesh.tets(kOutwardFaces[k][a], t);
      std::array<int, 3> key = oriented;
      std::sort(key.begin(), key.end());
      FaceUse& use = faces[key];
      if (use.count++ == 0) {
        use.order = 4 * t + k;
        use.oriented = oriented;
      }
      if (use.count > 2) {
        std::ostringstream s;
        s << "ExtractSurfacePatches: face (" << key[0] << ", " << key[1] << ", " << key[2]
          << ") is shared by more than two tetrahedra (tet " << t << ")";
        return Status::Error(s.str());
      }
    }
  }
  std::vector<const FaceUse*> boundary;
  for (const auto& entry : faces)
    if (entry.second.count == 1) boundary.push_back(&entry.second);
  std::sort(boundary.begin(), boundary.end(),
            [](const FaceUse* a, const FaceUse* b) { return a->order < b->order; });

  SurfacePatches patches;
  const int f = static_cast<int>(boundary.size());
  patches.triangles.resize(3, f);
  patches.rest_areas.resize(f);
  for (int i = 0; i < f; ++i) {
    const std::array<int, 3>& corners = boundary[i]->oriented;
    for (int a = 0; a < 3; ++a) patches.triangles(a, i) = corners[a];
    const Eigen::Vector3d e1 = mesh.rest.col(corners[1]) - mesh.rest.col(corners[0]);
    const Eigen::Vector3d e2 = mesh.rest.col(corners[2]) - mesh.rest.col(corners[0]);
    patches.rest_areas[i] = 0.5 * e1.cross(e2).norm();
  }
  return patches;
}

}  // namespace deformplan

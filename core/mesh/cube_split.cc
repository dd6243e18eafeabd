#include "core/mesh/cube_split.h"

#include <utility>

#include <Eigen/Geometry>

#include "core/mesh/box_tet_mesh.h"

namespace deformplan {
namespace {

int OrientedVolumeSign(const CubeSplitTet& tet) {
  const Eigen::Vector3i a = tet[1] - tet[0], b = tet[2] - tet[0], c = tet[3] - tet[0];
  const int det = a.dot(b.cross(c));
  return (det > 0) - (det < 0);
}

std::vector<CubeSplitTet> FreudenthalTets() {
  std::vector<CubeSplitTet> tets;
  for (const auto& cube_tet : kCubeTets) {
    CubeSplitTet tet;
    for (int k = 0; k < 4; ++k) {
      const int corner = cube_tet[k];
      tet[k] = 2 * Eigen::Vector3i(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
    }
    tets.push_back(tet);
  }
  return tets;
}

std::vector<CubeSplitTet> CentredTets() {
  const Eigen::Vector3i centre(1, 1, 1);
  // A face's corners in cyclic order, as offsets along its two in-plane axes.
  const int cycle[4][2] = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  std::vector<CubeSplitTet> tets;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (const int side : {0, 2}) {
      Eigen::Vector3i face = centre;
      face[axis] = side;
      for (int e = 0; e < 4; ++e) {
        Eigen::Vector3i a, b;
        a[axis] = b[axis] = side;
        a[u] = cycle[e][0];
        a[v] = cycle[e][1];
        b[u] = cycle[(e + 1) % 4][0];
        b[v] = cycle[(e + 1) % 4][1];
        CubeSplitTet tet = {centre, face, a, b};
        if (OrientedVolumeSign(tet) < 0) std::swap(tet[2], tet[3]);
        tets.push_back(tet);
      }
    }
  }
  return tets;
}

}  // namespace

const std::vector<CubeSplitTet>& CubeSplitTets(CubeSplit split) {
  static const std::vector<CubeSplitTet> freudenthal = FreudenthalTets();
  static const std::vector<CubeSplitTet> centred = CentredTets();
  return split == CubeSplit::kCentred ? centred : freudenthal;
}

const char* CubeSplitName(CubeSplit split) {
  return split == CubeSplit::kCentred ? "centred24" : "freudenthal6";
}

std::optional<CubeSplit> CubeSplitFromName(const std::string& name) {
  if (name == "freudenthal6") return CubeSplit::kFreudenthal;
  if (name == "centred24") return CubeSplit::kCentred;
  return std::nullopt;
}

}  // namespace deformplan

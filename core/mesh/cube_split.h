// How the voxel path cuts one cube cell into tetrahedra. Linear tets are too stiff in bending
// when a part is only a few cells thick (a 20:1 beam with 3 cells across its section is +11.7%
// in its first frequency with six tets per cell); the centred split cuts each cell finer
// without a finer grid, so the inside test and the snapping see the same cells.
#ifndef DEFORMPLAN_CORE_MESH_CUBE_SPLIT_H_
#define DEFORMPLAN_CORE_MESH_CUBE_SPLIT_H_

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace deformplan {

enum class CubeSplit {
  kFreudenthal,  // Six tets on the cube's eight corners (kCubeTets).
  kCentred,      // 24 tets: the cube's centre joined to each face, the face cut into four
                 // triangles around its centre; adds a vertex at every face and cell centre.
};

// One tet of a cube's split in doubled lattice coordinates: the cube spans [0, 2]³, corners
// have even coordinates, a face centre two odd ones, the cube's centre three.
using CubeSplitTet = std::array<Eigen::Vector3i, 4>;

// The tets of one cube, each positively oriented. Neighbouring cubes split alike share
// their faces' triangles, so a grid of them is conforming.
const std::vector<CubeSplitTet>& CubeSplitTets(CubeSplit split);

// The scene file's names: "freudenthal6" and "centred24".
const char* CubeSplitName(CubeSplit split);
std::optional<CubeSplit> CubeSplitFromName(const std::string& name);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MESH_CUBE_SPLIT_H_

// TetGen's .node/.ele file pair: the exchange format for tetrahedral meshes made by TetGen
// (`tetgen -pq mesh.poly` writes mesh.1.node and mesh.1.ele) or by other meshers.
//
// .node: header "<#points> <dimension = 3> <#attributes> <#boundary markers: 0 or 1>", then
//        one line per point "<index> <x> <y> <z> [attributes...] [marker]".
// .ele:  header "<#tets> <nodes per tet = 4> <#attributes>", then one line per tet
//        "<index> <n1> <n2> <n3> <n4> [attributes...]"; the first attribute is the region
//        number when TetGen ran with -A.
// '#' starts a comment anywhere on a line. Indices start at 0 or 1: the first point's index
// sets the base for both files, and indices must then be consecutive.
#ifndef DEFORMPLAN_CORE_MESH_TET_MESH_IO_H_
#define DEFORMPLAN_CORE_MESH_TET_MESH_IO_H_

#include <Eigen/Core>
#include <string>

#include "core/base/status.h"
#include "core/mesh/tet_mesh.h"

namespace deformplan {

struct TetGenMesh {
  TetMesh mesh;                     // Positively oriented, 0-based.
  Eigen::MatrixXd node_attributes;  // A × V per-point attributes (A may be 0).
  Eigen::VectorXi node_markers;     // V boundary markers; size 0 when the file has none.
  Eigen::MatrixXd tet_attributes;   // B × E per-tet attributes (B may be 0); row 0 = region.
  // Tets read with negative orientation whose corners 3 and 4 were swapped to meet the TetMesh
  // contract, since meshers differ in their orientation convention.
  int num_reoriented_tets = 0;
};

// Reads "<basename>.node" and "<basename>.ele". Errors name the file, the line and the reason
// (malformed number, wrong count of values, index out of range, degenerate tet, early end).
StatusOr<TetGenMesh> ReadTetGen(const std::string& basename);

// Writes "<basename>.node" and "<basename>.ele" atomically, 0-based, with 17 significant digits
// so that ReadTetGen returns exactly the same numbers. CHECKs that the attribute and marker
// shapes match the mesh.
Status WriteTetGen(const std::string& basename, const TetGenMesh& data);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MESH_TET_MESH_IO_H_

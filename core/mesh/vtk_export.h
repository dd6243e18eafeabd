// Writing a tet mesh with per-point and per-tet fields for ParaView: legacy ASCII ".vtk"
// (DATASET UNSTRUCTURED_GRID) or XML ASCII ".vtu", both with VTK cell type 10 (VTK_TETRA).
#ifndef DEFORMPLAN_CORE_MESH_VTK_EXPORT_H_
#define DEFORMPLAN_CORE_MESH_VTK_EXPORT_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/base/status.h"
#include "core/mesh/tet_mesh.h"

namespace deformplan {

// A named field over points (C × V) or tets (C × E). C = 1 is written as a scalar, C = 3 as a
// vector (which ParaView's "Warp By Vector" accepts, e.g. a displacement).
struct VtkField {
  std::string name;        // Non-empty; no whitespace, quotes, '<' or '&'.
  Eigen::MatrixXd values;  // C × N, C in {1, 3}.
};

// The text of the file `path` would hold (the format follows its extension, ".vtk" or ".vtu"),
// for writers that put many files in place together. Errors name the path and the field at
// fault: unknown extension, bad field name, wrong component count, wrong number of columns.
StatusOr<std::string> VtkText(const std::string& path, const TetMesh& mesh,
                              const std::vector<VtkField>& point_data = {},
                              const std::vector<VtkField>& cell_data = {});

// VtkText written to `path` atomically; the same errors.
Status WriteVtk(const std::string& path, const TetMesh& mesh,
                const std::vector<VtkField>& point_data = {},
                const std::vector<VtkField>& cell_data = {});

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MESH_VTK_EXPORT_H_

// The robust tetrahedralization path: voxelize, keep the cells inside or on the surface,
// split each into six conforming tetrahedra. Works for open, multi-part and
// self-intersecting surfaces, which real assets often are.
#ifndef DEFORMPLAN_CORE_MESH_VOXEL_TETRAHEDRALIZER_H_
#define DEFORMPLAN_CORE_MESH_VOXEL_TETRAHEDRALIZER_H_

#include <string>

#include <Eigen/Core>

#include "core/base/status.h"
#include "core/mesh/surface_mesh.h"
#include "core/mesh/tet_mesh.h"

namespace deformplan {

struct VoxelTetrahedralizerOptions {
  // Cells spanning the longest bounding-box extent; used when voxel_size is 0. Each axis gets
  // one spare cell so the surface never lies on the grid boundary.
  int resolution = 32;
  // Cell edge length h in meters; > 0 overrides resolution.
  double voxel_size = 0.0;
  // A cell is inside when the |generalized winding number| at its center reaches this (0.5 =
  // the surface covers more than half the view; |·| accepts inside-out parts too).
  double winding_threshold = 0.5;
  // true: join every separate piece to the largest one by a one-cell-wide bridge of cells
  // (the body stays one piece and no part is lost); false: drop all but the largest piece.
  bool connect_components = true;
  // Refuse grids larger than this many cells (peak memory is about 40 bytes per cell).
  int max_cells = 50'000'000;

  bool IsValid(std::string* why) const;
};

// What the voxelization did, for logs and for error bounds in tests.
struct VoxelTetrahedralizerReport {
  double voxel_size = 0.0;                           // Cell edge length h, meters.
  Eigen::Vector3i cells = Eigen::Vector3i::Zero();   // Grid size in cells per axis.
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // Grid corner with the smallest coordinates.
  int num_surface_cells = 0;  // Cells the surface passes through; always kept (thin parts).
  int num_winding_cells = 0;  // Other cells whose center passed the winding-number test.
  int num_components = 0;     // Face-connected pieces formed by those cells.
  int num_bridge_cells = 0;   // Cells added to join pieces (connect_components).
  int num_dropped_cells = 0;  // Cells of dropped pieces (!connect_components).
  int num_kept_cells = 0;     // Cells turned into tetrahedra, six each.
};

// Tetrahedralizes `surface` on a regular grid covering its bounding box. A cell is kept when
// the surface passes through it or its center is inside by the winding number, so the kept
// cells contain the whole surface and the enclosed volume; pieces are then joined or dropped
// so the result is one face-connected mesh. Cells become six tets of the Freudenthal split
// (kCubeTets), conforming across cells; grid corners no tet uses are removed. Errors for an
// invalid surface or options, a flat bounding box, or a grid above max_cells.
StatusOr<TetMesh> VoxelTetrahedralize(const SurfaceMesh& surface,
                                      const VoxelTetrahedralizerOptions& options,
                                      VoxelTetrahedralizerReport* report = nullptr);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MESH_VOXEL_TETRAHEDRALIZER_H_

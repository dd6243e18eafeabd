// The robust tetrahedralization path: voxelize, keep the cells inside or on the surface,
// split each into conforming tetrahedra (six, or 24 around the cell's and faces' centres).
// Works for open, multi-part and self-intersecting surfaces, which real assets often are. For
// a closed surface the body matches the enclosed volume (issue 10): cells are kept by the
// winding number at their centre alone and the boundary vertices are moved onto the surface.
#ifndef DEFORMPLAN_CORE_MESH_VOXEL_TETRAHEDRALIZER_H_
#define DEFORMPLAN_CORE_MESH_VOXEL_TETRAHEDRALIZER_H_

#include <string>

#include <Eigen/Core>

#include "core/base/status.h"
#include "core/mesh/cube_split.h"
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
  // For a closed surface (every edge shared by two triangles): keep only the cells whose
  // centre passes the winding test, plus the surface cells with no such cell among their 26
  // neighbours (parts thinner than a cell stay, as full cells; the surface cells would add about half a cell of material
  // all round: +58% volume and +27% bending frequency on a 20:1 beam), then move every
  // boundary vertex of the kept cells to its closest surface point within one cell, undoing
  // the moves of tets that would keep less than a quarter of their volume. Mass, volume and
  // stiffness then all come from the snapped tets, so they stay consistent. Open surfaces
  // keep the surface cells and are not snapped (their winding number is not an inside test).
  bool snap_closed_surfaces = true;
  // How each kept cell is cut (core/mesh/cube_split.h). kCentred gives 4× the tets and about
  // 3.6× the vertices of kFreudenthal at the same grid, and is as much more accurate in bending
  // as a grid with that many more vertices would be (a 20:1 beam with 3 cells across:
  // +3.6% against Euler–Bernoulli instead of +11.7%; kFreudenthal with 5 cells, 3,636
  // vertices, +3.9%): useful where the grid must stay coarse, e.g. for thin parts.
  CubeSplit cell_split = CubeSplit::kFreudenthal;
  // Refuse grids larger than this many cells (peak memory is about 40 bytes per cell).
  int max_cells = 50'000'000;

  bool IsValid(std::string* why) const;
};

// What the voxelization did, for logs and for error bounds in tests.
struct VoxelTetrahedralizerReport {
  double voxel_size = 0.0;                           // Cell edge length h, meters.
  Eigen::Vector3i cells = Eigen::Vector3i::Zero();   // Grid size in cells per axis.
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // Grid corner with the smallest coordinates.
  // Cells the surface passes through, kept (thin parts); when snapping, only those with no
  // winding cell among their neighbours.
  int num_surface_cells = 0;
  int num_winding_cells = 0;  // Other cells whose center passed the winding-number test.
  int num_components = 0;     // Face-connected pieces formed by those cells.
  int num_bridge_cells = 0;   // Cells added to join pieces (connect_components).
  int num_dropped_cells = 0;  // Cells of dropped pieces (!connect_components).
  int num_kept_cells = 0;     // Cells turned into tetrahedra (six or 24 each).
  int num_snapped_vertices = 0;   // Boundary corners moved onto the surface.
  int num_unsnapped_vertices = 0; // Boundary corners left on the grid (no surface within a
                                  // cell, or their move would have flattened a tet).
};

// Tetrahedralizes `surface` on a regular grid covering its bounding box. A cell is kept when
// the surface passes through it or its center is inside by the winding number, so the kept
// cells contain the whole surface and the enclosed volume (closed surfaces with
// snap_closed_surfaces: by the winding number alone, then snapped, see above); pieces are then joined or dropped
// so the result is one face-connected mesh. Cells become the tets of options.cell_split,
// conforming across cells; lattice points no tet uses are left out. Errors for an invalid
// surface or options, a flat bounding box, a grid above max_cells, or more tets than
// max_cells six-tet cells would have.
StatusOr<TetMesh> VoxelTetrahedralize(const SurfaceMesh& surface,
                                      const VoxelTetrahedralizerOptions& options,
                                      VoxelTetrahedralizerReport* report = nullptr);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MESH_VOXEL_TETRAHEDRALIZER_H_

#include "core/mesh/voxel_tetrahedralizer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>
#include <glog/logging.h>

#include "core/math/triangle_distance.h"
#include "core/mesh/cube_split.h"
#include "core/mesh/mesh_topology.h"
#include "core/mesh/surface_mesh_validation.h"
#include "core/math/triangle_box_overlap.h"
#include "core/mesh/winding_number.h"

namespace deformplan {
namespace {

// The regular grid: cell (i, j, k) spans origin + h [i, i+1] × [j, j+1] × [k, k+1] and has
// index i + nx (j + ny k).
struct Grid {
  Eigen::Vector3i n;
  Eigen::Vector3d origin;
  double h;

  int size() const { return n.prod(); }
  int Index(int i, int j, int k) const { return i + n.x() * (j + n.y() * k); }
  Eigen::Vector3i Coordinates(int index) const {
    return {index % n.x(), (index / n.x()) % n.y(), index / (n.x() * n.y())};
  }
  // The cell holding x, clamped into the grid.
  Eigen::Vector3i CellOf(const Eigen::Vector3d& x) const {
    const Eigen::Array3i c = ((x - origin) / h).array().floor().cast<int>();
    return c.max(0).min(n.array() - 1).matrix();
  }
  Eigen::Vector3d Center(int index) const {
    return origin + h * (Coordinates(index).cast<double>().array() + 0.5).matrix();
  }
  // Calls visit(neighbour) for each face neighbour of cell `index` inside the grid.
  template <typename Visit>
  void ForEachFaceNeighbour(int index, Visit visit) const {
    const Eigen::Vector3i c = Coordinates(index);
    const int stride[3] = {1, n.x(), n.x() * n.y()};
    for (int axis = 0; axis < 3; ++axis) {
      if (c[axis] > 0) visit(index - stride[axis]);
      if (c[axis] + 1 < n[axis]) visit(index + stride[axis]);
    }
  }
};

enum CellState : uint8_t { kEmpty = 0, kSurface, kWinding, kBridge };

StatusOr<Grid> MakeGrid(const SurfaceMesh& surface, const VoxelTetrahedralizerOptions& options) {
  const Eigen::Vector3d lo = surface.vertices.rowwise().minCoeff();
  const Eigen::Vector3d extent = surface.vertices.rowwise().maxCoeff() - lo;
  if (!(extent.maxCoeff() > 0)) return Status::Error("surface bounding box has zero extent");
  Grid grid;
  grid.h = options.voxel_size > 0 ? options.voxel_size : extent.maxCoeff() / options.resolution;
  const Eigen::Array3d cells = (extent / grid.h).array().floor() + 1.0;
  if (cells.prod() > options.max_cells) {
    return Status::Error("VoxelTetrahedralizerOptions: grid of " + std::to_string(cells.prod()) +
                         " cells exceeds max_cells = " + std::to_string(options.max_cells));
  }
  grid.n = cells.cast<int>().matrix();
  // Center the body so the spare cell splits into half a cell of margin on each side.
  grid.origin = lo - 0.5 * (grid.h * cells.matrix() - extent);
  return grid;
}

// Calls visit(f, triangle, cell) for every cell of the grid that triangle f's bounding box
// touches (the candidates for the triangle's exact box test and for closest-point queries).
template <typename Visit>
void ForEachCellNearTriangle(const SurfaceMesh& surface, const Grid& grid, Visit visit) {
  for (int f = 0; f < surface.num_triangles(); ++f) {
    Eigen::Matrix3d triangle;
    for (int c = 0; c < 3; ++c) triangle.col(c) = surface.vertices.col(surface.triangles(c, f));
    const Eigen::Vector3i lo = grid.CellOf(triangle.rowwise().minCoeff());
    const Eigen::Vector3i hi = grid.CellOf(triangle.rowwise().maxCoeff());
    for (int k = lo.z(); k <= hi.z(); ++k)
      for (int j = lo.y(); j <= hi.y(); ++j)
        for (int i = lo.x(); i <= hi.x(); ++i) visit(f, triangle, grid.Index(i, j, k));
  }
}

// Marks the cells whose closed box meets a triangle; returns how many.
int MarkSurfaceCells(const SurfaceMesh& surface, const Grid& grid, std::vector<uint8_t>* state) {
  const Eigen::Vector3d half(0.5 * grid.h, 0.5 * grid.h, 0.5 * grid.h);
  int count = 0;
  ForEachCellNearTriangle(surface, grid, [&](int, const Eigen::Matrix3d& triangle, int cell) {
    if ((*state)[cell] == kSurface) return;
    if (TriangleOverlapsBox(triangle, grid.Center(cell), half)) {
      (*state)[cell] = kSurface;
      ++count;
    }
  });
  return count;
}

// Marks the remaining cells whose center has |w| ≥ threshold; returns how many.
int MarkWindingCells(const SurfaceMesh& surface, const Grid& grid, double threshold,
                     std::vector<uint8_t>* state) {
  std::vector<int> candidates;
  for (int cell = 0; cell < grid.size(); ++cell)
    if ((*state)[cell] == kEmpty) candidates.push_back(cell);
  Eigen::Matrix3Xd centers(3, candidates.size());
  for (size_t c = 0; c < candidates.size(); ++c) centers.col(c) = grid.Center(candidates[c]);
  const Eigen::VectorXd w = WindingNumber(surface).Evaluate(centers);
  int count = 0;
  for (size_t c = 0; c < candidates.size(); ++c) {
    if (std::abs(w[c]) >= threshold) {
      (*state)[candidates[c]] = kWinding;
      ++count;
    }
  }
  return count;
}

// With the winding cells marked: marks the cells the surface passes through that have no
// winding cell among their 26 neighbours (parts thinner than a cell, which no cell centre
// lies inside); returns how many.
int MarkIsolatedSurfaceCells(const SurfaceMesh& surface, const Grid& grid,
                             std::vector<uint8_t>* state) {
  std::vector<uint8_t> touched(grid.size(), kEmpty);
  MarkSurfaceCells(surface, grid, &touched);
  int count = 0;
  for (int cell = 0; cell < grid.size(); ++cell) {
    if (touched[cell] != kSurface || (*state)[cell] != kEmpty) continue;
    const Eigen::Vector3i c = grid.Coordinates(cell);
    bool near_winding = false;
    for (int k = std::max(c.z() - 1, 0); k <= std::min(c.z() + 1, grid.n.z() - 1); ++k)
      for (int j = std::max(c.y() - 1, 0); j <= std::min(c.y() + 1, grid.n.y() - 1); ++j)
        for (int i = std::max(c.x() - 1, 0); i <= std::min(c.x() + 1, grid.n.x() - 1); ++i)
          near_winding = near_winding || (*state)[grid.Index(i, j, k)] == kWinding;
    if (!near_winding) {
      (*state)[cell] = kSurface;
      ++count;
    }
  }
  return count;
}

// Labels the face-connected pieces of non-empty cells (label -1 for empty cells); returns
// the cell count of each piece.
std::vector<int> LabelPieces(const Grid& grid, const std::vector<uint8_t>& state,
                             std::vector<int>* label) {
  label->assign(grid.size(), -1);
  std::vector<int> sizes, queue;
  for (int seed = 0; seed < grid.size(); ++seed) {
    if (state[seed] == kEmpty || (*label)[seed] >= 0) continue;
    const int piece = static_cast<int>(sizes.size());
    queue.assign(1, seed);
    (*label)[seed] = piece;
    for (size_t head = 0; head < queue.size(); ++head) {
      grid.ForEachFaceNeighbour(queue[head], [&](int nb) {
        if (state[nb] != kEmpty && (*label)[nb] < 0) {
          (*label)[nb] = piece;
          queue.push_back(nb);
        }
      });
    }
    sizes.push_back(static_cast<int>(queue.size()));
  }
  return sizes;
}

// Fills the shortest face-connected path of empty cells from piece `main` to the nearest other
// piece (breadth-first search from all cells of `main`); returns the number of cells filled.
int BridgeNearestPiece(const Grid& grid, const std::vector<int>& label, int main,
                       std::vector<uint8_t>* state) {
  std::vector<int> parent(grid.size(), -2), queue;  // -2: unvisited, -1: in `main`.
  for (int cell = 0; cell < grid.size(); ++cell) {
    if (label[cell] == main) {
      parent[cell] = -1;
      queue.push_back(cell);
    }
  }
  for (size_t head = 0; head < queue.size(); ++head) {
    const int cell = queue[head];
    int reached = -1;
    grid.ForEachFaceNeighbour(cell, [&](int nb) {
      if (reached >= 0 || parent[nb] != -2) return;
      if (label[nb] >= 0) {
        reached = nb;  // A cell of another piece (cells of `main` are all visited).
      } else {
        parent[nb] = cell;
        queue.push_back(nb);
      }
    });
    if (reached < 0) continue;
    int filled = 0;
    for (int c = cell; parent[c] != -1; c = parent[c]) {
      (*state)[c] = kBridge;
      ++filled;
    }
    return filled;
  }
  LOG(FATAL) << "no path between pieces of a grid";
}

// Joins or drops pieces until one remains; fills the piece counts of `report`.
void MakeOnePiece(const Grid& grid, bool connect, std::vector<uint8_t>* state,
                  VoxelTetrahedralizerReport* report) {
  std::vector<int> label;
  std::vector<int> sizes = LabelPieces(grid, *state, &label);
  report->num_components = static_cast<int>(sizes.size());
  while (sizes.size() > 1) {
    const int main = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
    if (!connect) {
      for (int cell = 0; cell < grid.size(); ++cell) {
        if (label[cell] >= 0 && label[cell] != main) {
          (*state)[cell] = kEmpty;
          ++report->num_dropped_cells;
        }
      }
      return;
    }
    report->num_bridge_cells += BridgeNearestPiece(grid, label, main, state);
    sizes = LabelPieces(grid, *state, &label);
  }
}

// The tet mesh of the kept cells with where each vertex sits on the grid.
struct VoxelTets {
  TetMesh mesh;
  // Each vertex's doubled lattice coordinate (see CubeSplitTet): grid corner c is 2c, so the
  // grid position is origin + h lattice / 2.
  std::vector<Eigen::Vector3i> lattice;
  // For a face or cell centre (centred split), the corners it is the mean of; empty for a
  // corner.
  std::vector<std::vector<int>> corners_of;
};

// The tets of every kept cell, split by `split`, numbering only the lattice points in use.
VoxelTets BuildTets(const Grid& grid, const std::vector<uint8_t>& state, CubeSplit split) {
  const std::vector<CubeSplitTet>& pattern = CubeSplitTets(split);
  // Corners (even coordinates) in a dense table, as many as the grid has; face and cell
  // centres, which only the centred split uses, in a map.
  const Eigen::Vector3i corners = grid.n.array() + 1;
  std::vector<int> vertex_of_corner(corners.prod(), -1);
  std::unordered_map<int64_t, int> vertex_of_centre;
  const auto is_corner = [](const Eigen::Vector3i& d) {
    return d.x() % 2 == 0 && d.y() % 2 == 0 && d.z() % 2 == 0;
  };
  const auto vertex = [&](const Eigen::Vector3i& d) -> int& {
    if (is_corner(d)) {
      const Eigen::Vector3i c = d / 2;
      return vertex_of_corner[c.x() + corners.x() * (c.y() + corners.y() * c.z())];
    }
    const int64_t side = 2 * static_cast<int64_t>(corners.maxCoeff());
    return vertex_of_centre.try_emplace(d.x() + side * (d.y() + side * d.z()), -1).first->second;
  };
  VoxelTets out;
  const auto number = [&](const Eigen::Vector3i& d) {
    int& v = vertex(d);
    if (v >= 0) return;
    v = static_cast<int>(out.lattice.size());
    out.lattice.push_back(d);
    std::vector<int> parents;
    if (!is_corner(d)) {
      // The corners around a centre: both neighbours along each odd coordinate.
      for (int k = -1; k <= 1; k += 2)
        for (int j = -1; j <= 1; j += 2)
          for (int i = -1; i <= 1; i += 2) {
            const Eigen::Vector3i step(d.x() % 2 ? i : 0, d.y() % 2 ? j : 0, d.z() % 2 ? k : 0);
            const int corner = vertex(d + step);
            if (std::find(parents.begin(), parents.end(), corner) == parents.end())
              parents.push_back(corner);
          }
    }
    out.corners_of.push_back(std::move(parents));
  };
  int num_cells = 0;
  for (int cell = 0; cell < grid.size(); ++cell) {
    if (state[cell] == kEmpty) continue;
    ++num_cells;
    const Eigen::Vector3i base = 2 * grid.Coordinates(cell);
    // The corners first, in the order x + 2y + 4z, then the pattern's centres: the
    // Freudenthal split numbers its vertices as the corner lattice always has.
    for (int corner = 0; corner < 8; ++corner)
      number(base + 2 * Eigen::Vector3i(corner & 1, (corner >> 1) & 1, corner >> 2));
    for (const CubeSplitTet& tet : pattern)
      for (const Eigen::Vector3i& offset : tet) number(base + offset);
  }
  TetMesh& mesh = out.mesh;
  mesh.rest.resize(3, out.lattice.size());
  for (size_t v = 0; v < out.lattice.size(); ++v)
    mesh.rest.col(v) = grid.origin + 0.5 * grid.h * out.lattice[v].cast<double>();
  mesh.tets.resize(4, static_cast<Eigen::Index>(pattern.size()) * num_cells);
  int t = 0;
  for (int cell = 0; cell < grid.size(); ++cell) {
    if (state[cell] == kEmpty) continue;
    const Eigen::Vector3i base = 2 * grid.Coordinates(cell);
    for (const CubeSplitTet& tet : pattern) {
      for (int k = 0; k < 4; ++k) mesh.tets(k, t) = vertex(base + tet[k]);
      ++t;
    }
  }
  return out;
}

// The triangles whose bounding box meets each cell (clamped into the grid).
std::vector<std::vector<int>> BucketTriangles(const SurfaceMesh& surface, const Grid& grid) {
  std::vector<std::vector<int>> buckets(grid.size());
  ForEachCellNearTriangle(surface, grid, [&](int f, const Eigen::Matrix3d&, int cell) {
    buckets[cell].push_back(f);
  });
  return buckets;
}

// Moves the boundary corners of the Freudenthal `tets` (corners of the kept cells that touch a
// dropped or outside cell) to their closest surface point when it lies within one cell h,
// then undoes the moves of every tet left with less than a quarter of its grid volume
// (repeated until none is), so no tet inverts or flattens. Cells are kept by the winding
// number at their centre, so the surface lies within about half a cell of the staircase
// boundary and the snapped boundary approximates it to O(h²) in volume.
void SnapBoundaryToSurface(const SurfaceMesh& surface, const Grid& grid,
                           const std::vector<uint8_t>& state, VoxelTets* tets,
                           VoxelTetrahedralizerReport* report) {
  TetMesh* mesh = &tets->mesh;
  CHECK_EQ(mesh->num_tets(), 6 * report->num_kept_cells) << "snapping works on six-tet cells";
  const auto kept = [&](const Eigen::Vector3i& c) {
    return (c.array() >= 0).all() && (c.array() < grid.n.array()).all() &&
           state[grid.Index(c.x(), c.y(), c.z())] != kEmpty;
  };
  const std::vector<std::vector<int>> buckets = BucketTriangles(surface, grid);
  const Eigen::Matrix3Xd grid_positions = mesh->rest;
  std::vector<char> moved(mesh->num_vertices(), 0);
  int num_boundary = 0;
  for (int v = 0; v < mesh->num_vertices(); ++v) {
    const Eigen::Vector3d x = grid_positions.col(v);
    const Eigen::Vector3i corner = tets->lattice[v] / 2;
    bool boundary = false;
    for (int c = 0; c < 8 && !boundary; ++c)
      boundary = !kept(corner - Eigen::Vector3i(c & 1, (c >> 1) & 1, c >> 2));
    if (!boundary) continue;
    ++num_boundary;
    double best = grid.h * grid.h;
    Eigen::Vector3d target = x;
    for (int k = corner.z() - 2; k <= corner.z() + 1; ++k)
      for (int j = corner.y() - 2; j <= corner.y() + 1; ++j)
        for (int i = corner.x() - 2; i <= corner.x() + 1; ++i) {
          const Eigen::Vector3i c(i, j, k);
          if ((c.array() < 0).any() || (c.array() >= grid.n.array()).any()) continue;
          for (int f : buckets[grid.Index(i, j, k)]) {
            const TriangleClosestPoint closest = ClosestPointOnTriangle(
                x, surface.vertices.col(surface.triangles(0, f)),
                surface.vertices.col(surface.triangles(1, f)),
                surface.vertices.col(surface.triangles(2, f)));
            if (closest.squared_distance < best) {
              best = closest.squared_distance;
              target = closest.point;
            }
          }
        }
    moved[v] = target != x;
    mesh->rest.col(v) = target;
  }
  const double min_volume = 0.25 * grid.h * grid.h * grid.h / 6.0;
  for (bool changed = true; changed;) {
    changed = false;
    for (int t = 0; t < mesh->num_tets(); ++t) {
      const auto x = [&](int k) -> Eigen::Vector3d { return mesh->rest.col(mesh->tets(k, t)); };
      const double volume = (x(1) - x(0)).dot((x(2) - x(0)).cross(x(3) - x(0))) / 6.0;
      if (volume >= min_volume) continue;
      for (int k = 0; k < 4; ++k) {
        const int v = mesh->tets(k, t);
        if (!moved[v]) continue;
        moved[v] = 0;
        mesh->rest.col(v) = grid_positions.col(v);
        changed = true;
      }
    }
  }
  for (int v = 0; v < mesh->num_vertices(); ++v) report->num_snapped_vertices += moved[v];
  report->num_unsnapped_vertices = num_boundary - report->num_snapped_vertices;
}

// The centred split of the same cells on the (snapped) corners of the Freudenthal `six`:
// every face and cell centre at the mean of its corners. Snapping decides on the six-tet
// cells, so both splits have the same boundary; a centred tet left with less than an eighth
// of its grid volume (a face bent by unequal corner moves) has its cell's corners put back on
// the grid, and the centres placed again, until none is.
VoxelTets SplitAroundCentres(const Grid& grid, const std::vector<uint8_t>& state,
                             const VoxelTets& six, VoxelTetrahedralizerReport* report) {
  VoxelTets out = BuildTets(grid, state, CubeSplit::kCentred);
  TetMesh& mesh = out.mesh;
  const Eigen::Matrix3Xd grid_positions = mesh.rest;
  // Both builds number the corners in the same order (cells in order, corners first).
  int next_corner = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (out.corners_of[v].empty()) mesh.rest.col(v) = six.mesh.rest.col(next_corner++);
  CHECK_EQ(next_corner, six.mesh.num_vertices());
  const auto place_centres = [&] {
    for (int v = 0; v < mesh.num_vertices(); ++v) {
      const std::vector<int>& corners = out.corners_of[v];
      if (corners.empty()) continue;
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int c : corners) sum += mesh.rest.col(c);
      mesh.rest.col(v) = sum / static_cast<double>(corners.size());
    }
  };
  place_centres();
  const double min_volume = 0.125 * grid.h * grid.h * grid.h / 24.0;
  for (bool changed = true; changed;) {
    changed = false;
    for (int t = 0; t < mesh.num_tets(); ++t) {
      const auto x = [&](int k) -> Eigen::Vector3d { return mesh.rest.col(mesh.tets(k, t)); };
      const double volume = (x(1) - x(0)).dot((x(2) - x(0)).cross(x(3) - x(0))) / 6.0;
      if (volume >= min_volume) continue;
      const int centre = mesh.tets(0, t);  // Every centred tet starts at its cell's centre.
      for (int c : out.corners_of[centre]) {
        if (mesh.rest.col(c) == grid_positions.col(c)) continue;
        mesh.rest.col(c) = grid_positions.col(c);
        --report->num_snapped_vertices;
        ++report->num_unsnapped_vertices;
        changed = true;
      }
    }
    if (changed) place_centres();
  }
  return out;
}

}  // namespace

bool VoxelTetrahedralizerOptions::IsValid(std::string* why) const {
  if (resolution < 1) {
    *why = "VoxelTetrahedralizerOptions.resolution = " + std::to_string(resolution) +
           " must be at least 1";
    return false;
  }
  if (!(voxel_size >= 0) || !std::isfinite(voxel_size)) {
    *why = "VoxelTetrahedralizerOptions.voxel_size = " + std::to_string(voxel_size) +
           " must be finite and >= 0 (0: use resolution)";
    return false;
  }
  if (!(winding_threshold > 0 && winding_threshold < 1)) {
    *why = "VoxelTetrahedralizerOptions.winding_threshold = " + std::to_string(winding_threshold) +
           " must lie in (0, 1)";
    return false;
  }
  if (max_cells < 1) {
    *why = "VoxelTetrahedralizerOptions.max_cells = " + std::to_string(max_cells) +
           " must be at least 1";
    return false;
  }
  return true;
}

StatusOr<TetMesh> VoxelTetrahedralize(const SurfaceMesh& surface,
                                      const VoxelTetrahedralizerOptions& options,
                                      VoxelTetrahedralizerReport* report) {
  std::string why;
  if (!options.IsValid(&why)) return Status::Error(why);
  if (Status valid = ValidateSurfaceMesh(surface); !valid.ok()) return valid;
  StatusOr<Grid> made = MakeGrid(surface, options);
  if (!made.ok()) return made.status();
  const Grid& grid = made.value();

  VoxelTetrahedralizerReport local;
  VoxelTetrahedralizerReport& r = report != nullptr ? *report : local;
  r = VoxelTetrahedralizerReport();
  r.voxel_size = grid.h;
  r.cells = grid.n;
  r.origin = grid.origin;

  std::vector<uint8_t> state(grid.size(), kEmpty);
  const bool snap = options.snap_closed_surfaces && ComputeMeshTopology(surface).closed;
  if (snap) {
    r.num_winding_cells = MarkWindingCells(surface, grid, options.winding_threshold, &state);
    r.num_surface_cells = MarkIsolatedSurfaceCells(surface, grid, &state);
  } else {
    r.num_surface_cells = MarkSurfaceCells(surface, grid, &state);
    r.num_winding_cells = MarkWindingCells(surface, grid, options.winding_threshold, &state);
  }
  MakeOnePiece(grid, options.connect_components, &state, &r);
  r.num_kept_cells = static_cast<int>(
      std::count_if(state.begin(), state.end(), [](uint8_t c) { return c != kEmpty; }));
  const double tets_per_cell = static_cast<double>(CubeSplitTets(options.cell_split).size());
  if (r.num_kept_cells * tets_per_cell > 6.0 * options.max_cells) {
    return Status::Error(
        "VoxelTetrahedralizerOptions: " + std::to_string(r.num_kept_cells) + " cells of " +
        std::to_string(static_cast<int>(tets_per_cell)) + " tets each (" +
        CubeSplitName(options.cell_split) + ") exceed the tets of max_cells = " +
        std::to_string(options.max_cells) + " six-tet cells");
  }
  VoxelTets tets = BuildTets(grid, state, CubeSplit::kFreudenthal);
  if (snap) SnapBoundaryToSurface(surface, grid, state, &tets, &r);
  if (options.cell_split == CubeSplit::kCentred) tets = SplitAroundCentres(grid, state, tets, &r);
  return std::move(tets.mesh);
}

}  // namespace deformplan

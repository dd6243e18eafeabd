#include "core/mesh/voxel_tetrahedralizer.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "core/mesh/surface_embedding.h"
#include "core/mesh/tet_mesh_stats.h"
#include "test/testing/procedural_surfaces.h"

namespace deformplan {
namespace {

using testing_util::BoxShellVolume;
using testing_util::Concatenate;
using testing_util::MakeBoxSurface;
using testing_util::MakeOpenBoxSurface;
using testing_util::MakeUvSphere;
using testing_util::SurfaceVolume;

// Most tests below pin the covering path (snap_closed_surfaces = false; open surfaces always
// take it), whose kept cells contain the body; the snapped path for closed surfaces is tested
// at the end and, for volume, mass and frequency, in test/core/fem/voxel_body_test.cc.
// Error bound of the covering path. Kept cells = cells the surface meets ∪ other cells whose center
// is inside. For a closed surface a cell the surface misses lies wholly inside or outside, so
// the kept cells cover the body (V_voxel ≥ V), and what they add lies outside the body within
// one cell diagonal √3 h of the surface: V_voxel − V ≤ |outer parallel shell of width √3 h|.
// For a convex body that shell is A ε + M ε² + (4/3) π ε³ (Steiner), M = π (a + b + c) for
// an a × b × c box; for a polyhedron inscribed in a ball of radius R it lies within the
// ball of radius R + ε. So the error is O(h) and halves as the resolution doubles.
struct Voxelized {
  TetMesh mesh;
  VoxelTetrahedralizerReport report;
  TetMeshStats stats;
  double volume;  // Of the tets (kept cells × h³ on the covering path).
};

Voxelized Voxelize(const SurfaceMesh& surface, const VoxelTetrahedralizerOptions& options) {
  Voxelized v;
  StatusOr<TetMesh> mesh = VoxelTetrahedralize(surface, options, &v.report);
  EXPECT_TRUE(mesh.ok()) << mesh.status().message();
  v.mesh = std::move(mesh).value();
  v.stats = ComputeTetMeshStats(v.mesh);
  v.volume = v.stats.total_volume;
  if (!options.snap_closed_surfaces) {
    const double cells = v.report.num_kept_cells * std::pow(v.report.voxel_size, 3);
    EXPECT_NEAR(v.volume, cells, 1e-12 * cells);
  }
  EXPECT_EQ(v.stats.num_components, 1);
  return v;
}

VoxelTetrahedralizerOptions Resolution(int resolution, bool snap = false) {
  VoxelTetrahedralizerOptions options;
  options.resolution = resolution;
  options.snap_closed_surfaces = snap;
  return options;
}

TEST(VoxelTetrahedralizer, BoxVolumeIsWithinTheShellBoundAndConverges) {
  const Eigen::Vector3d lo(0.03, 0.07, 0.11), size(1.0, 0.6, 0.4);
  const SurfaceMesh box = MakeBoxSurface(lo, lo + size);
  const double exact = size.prod();
  double previous_error = 0;
  for (int resolution : {10, 20, 40}) {
    const Voxelized v = Voxelize(box, Resolution(resolution));
    const double error = v.volume - exact;
    EXPECT_GE(error, 0) << "resolution " << resolution;
    EXPECT_LE(error, BoxShellVolume(size, std::sqrt(3.0) * v.report.voxel_size));
    if (previous_error > 0) {
      EXPECT_LT(error, 0.7 * previous_error) << resolution;
    }
    previous_error = error;
  }
}

TEST(VoxelTetrahedralizer, SphereVolumeIsWithinTheShellBoundAndConverges) {
  const double radius = 1.0;
  const SurfaceMesh sphere = MakeUvSphere({0.1, -0.2, 0.05}, radius, 24, 48);
  const double exact = SurfaceVolume(sphere);
  double previous_error = 0;
  for (int resolution : {12, 24}) {
    const Voxelized v = Voxelize(sphere, Resolution(resolution));
    const double error = v.volume - exact;
    const double eps = std::sqrt(3.0) * v.report.voxel_size;
    EXPECT_GE(error, 0) << "resolution " << resolution;
    EXPECT_LE(v.volume, 4.0 / 3.0 * M_PI * std::pow(radius + eps, 3));
    if (previous_error > 0) {
      EXPECT_LT(error, 0.7 * previous_error) << resolution;
    }
    previous_error = error;
  }
}

TEST(VoxelTetrahedralizer, ElementsAreCongruentPositiveFreudenthalTets) {
  const Voxelized v = Voxelize(MakeUvSphere({0, 0, 0}, 1.0, 12, 24), Resolution(10));
  const double h = v.report.voxel_size;
  EXPECT_NEAR(v.stats.min_volume, h * h * h / 6, 1e-15);
  EXPECT_NEAR(v.stats.max_volume, h * h * h / 6, 1e-15);
  const double freudenthal_quality = std::sqrt(2.0) * std::pow(0.6, 1.5);
  EXPECT_NEAR(v.stats.min_quality, freudenthal_quality, 1e-12);
  EXPECT_NEAR(v.stats.max_quality, freudenthal_quality, 1e-12);
  EXPECT_EQ(v.mesh.num_tets(), 6 * v.report.num_kept_cells);
  // Compacted: every vertex is a corner of some tet.
  Eigen::VectorXi used = Eigen::VectorXi::Zero(v.mesh.num_vertices());
  for (int t = 0; t < v.mesh.num_tets(); ++t)
    for (int k = 0; k < 4; ++k) used[v.mesh.tets(k, t)] = 1;
  EXPECT_EQ(used.sum(), v.mesh.num_vertices());
}

// The centred split: 24 tets of h³ / 24 per kept cell, each cell adding its centre and its
// faces' centres (shared with the neighbour), so a box of n³ cells has (n+1)³ corners,
// 3 n² (n+1) face centres and n³ cell centres; the same cells and volume as six tets each.
TEST(VoxelTetrahedralizer, CentredSplitCutsTheSameCellsInto24EqualTets) {
  VoxelTetrahedralizerOptions options = Resolution(4);
  const SurfaceMesh box = MakeBoxSurface({0, 0, 0}, {1, 1, 1});
  const Voxelized six = Voxelize(box, options);
  options.cell_split = CubeSplit::kCentred;
  const Voxelized centred = Voxelize(box, options);
  const double h = centred.report.voxel_size;
  EXPECT_EQ(centred.report.num_kept_cells, six.report.num_kept_cells);
  EXPECT_EQ(centred.mesh.num_tets(), 24 * centred.report.num_kept_cells);
  EXPECT_NEAR(centred.stats.min_volume, h * h * h / 24, 1e-15);
  EXPECT_NEAR(centred.stats.max_volume, h * h * h / 24, 1e-15);
  EXPECT_NEAR(centred.volume, six.volume, 1e-12 * six.volume);
  const Eigen::Vector3i n = centred.report.cells;  // Every cell of the grid is kept here.
  ASSERT_EQ(centred.report.num_kept_cells, n.prod());
  const int face_centres = (n.x() + 1) * n.y() * n.z() + n.x() * (n.y() + 1) * n.z() +
                           n.x() * n.y() * (n.z() + 1);
  EXPECT_EQ(centred.mesh.num_vertices(), six.mesh.num_vertices() + face_centres + n.prod());
}

// From inside the open box the missing face subtends less than a hemisphere (w > 1/2), from
// outside it less too (w < 1/2), so the open box fills like the closed one.
TEST(VoxelTetrahedralizer, OpenBoxFillsWithinTheClosedBoxBound) {
  const Eigen::Vector3d lo(0.03, 0.07, 0.11), size(1.0, 0.6, 0.4);
  const Voxelized v = Voxelize(MakeOpenBoxSurface(lo, lo + size), Resolution(20));
  EXPECT_GE(v.volume, size.prod());
  EXPECT_LE(v.volume - size.prod(), BoxShellVolume(size, std::sqrt(3.0) * v.report.voxel_size));
}

// Two overlapping UV spheres: self-intersecting, w = 2 in the lens, which ray parity would
// call outside. Each polyhedron lies between the balls of its inradius and its radius.
TEST(VoxelTetrahedralizer, OverlappingSpheresKeepTheirLens) {
  const double radius = 1.0, distance = 1.0;
  const SurfaceMesh a = MakeUvSphere({0, 0, 0}, radius, 16, 32);
  const SurfaceMesh both = Concatenate(a, MakeUvSphere({distance, 0, 0}, radius, 16, 32));
  double inradius = radius;
  for (int f = 0; f < a.num_triangles(); ++f) {
    const Eigen::Vector3d p0 = a.vertices.col(a.triangles(0, f));
    const Eigen::Vector3d n = (a.vertices.col(a.triangles(1, f)) - p0)
                                  .cross(a.vertices.col(a.triangles(2, f)) - p0)
                                  .normalized();
    inradius = std::min(inradius, std::abs(n.dot(p0)));
  }
  const auto union_of_balls = [&](double r) {
    const double lens = M_PI * (4 * r + distance) * std::pow(2 * r - distance, 2) / 12;
    return 2 * 4.0 / 3.0 * M_PI * std::pow(r, 3) - lens;
  };
  const Voxelized v = Voxelize(both, Resolution(24));
  EXPECT_EQ(v.report.num_components, 1);
  EXPECT_GE(v.volume, union_of_balls(inradius));
  EXPECT_LE(v.volume, union_of_balls(radius + std::sqrt(3.0) * v.report.voxel_size));
}

// Unit box and a half box 1 apart on a 0.25 grid with origin −0.125: the unit box fills 5³
// cells, the half box 3³, and the gap between cell columns 4 and 8 takes a 3-cell bridge.
SurfaceMesh TwoBoxes() {
  return Concatenate(MakeBoxSurface({0, 0, 0}, {1, 1, 1}),
                     MakeBoxSurface({2, 0, 0}, {2.5, 0.5, 0.5}));
}

TEST(VoxelTetrahedralizer, SeparatePartsAreBridgedIntoOnePiece) {
  VoxelTetrahedralizerOptions options;
  options.voxel_size = 0.25;
  options.snap_closed_surfaces = false;
  const Voxelized v = Voxelize(TwoBoxes(), options);
  EXPECT_EQ(v.report.cells, Eigen::Vector3i(11, 5, 5));
  EXPECT_EQ(v.report.num_components, 2);
  EXPECT_EQ(v.report.num_bridge_cells, 3);
  EXPECT_EQ(v.report.num_dropped_cells, 0);
  EXPECT_EQ(v.report.num_kept_cells, 125 + 27 + 3);
}

TEST(VoxelTetrahedralizer, SmallerPartIsDroppedWithoutConnecting) {
  VoxelTetrahedralizerOptions options;
  options.voxel_size = 0.25;
  options.snap_closed_surfaces = false;
  options.connect_components = false;
  const Voxelized v = Voxelize(TwoBoxes(), options);
  EXPECT_EQ(v.report.num_components, 2);
  EXPECT_EQ(v.report.num_bridge_cells, 0);
  EXPECT_EQ(v.report.num_dropped_cells, 27);
  EXPECT_EQ(v.report.num_kept_cells, 125);
}

// A leg 0.002 thick on a 0.125 grid encloses no cell center, but the cells it passes through
// are kept, so it stays attached and every vertex of it lies in a tet.
TEST(VoxelTetrahedralizer, ThinLegDoesNotVanish) {
  const SurfaceMesh body = Concatenate(MakeBoxSurface({0, 0, 0}, {1, 1, 1}),
                                       MakeBoxSurface({0.8, 0.5, 0.5}, {2.0, 0.502, 0.502}));
  const Voxelized v = Voxelize(body, Resolution(16));
  EXPECT_EQ(v.report.num_components, 1);
  EXPECT_GE(v.mesh.rest.row(0).maxCoeff(), 2.0);
  SurfaceEmbeddingReport embedding;
  ASSERT_TRUE(EmbedSurface(v.mesh, body, {}, &embedding).ok());
  EXPECT_EQ(embedding.num_outside, 0);
}

// The snapped path: the box's boundary vertices land on its faces, so the volume error is far
// below the covering path's half-cell shell (+33% at resolution 10); the tets stay positive.
// Near the box's edges some moves are undone (they would flatten a tet), which leaves an
// error of about 1% at these resolutions.
TEST(VoxelTetrahedralizer, SnappedBoxHasTheEnclosedVolume) {
  const Eigen::Vector3d lo(0.03, 0.07, 0.11), size(1.0, 0.6, 0.4);
  for (int resolution : {10, 16, 23}) {
    const Voxelized v = Voxelize(MakeBoxSurface(lo, lo + size), Resolution(resolution, true));
    std::printf("snapped box, resolution %d: volume %+.3f%%, %d snapped, %d unsnapped\n",
                resolution, 100 * (v.volume / size.prod() - 1), v.report.num_snapped_vertices,
                v.report.num_unsnapped_vertices);
    EXPECT_NEAR(v.volume, size.prod(), 0.02 * size.prod()) << "resolution " << resolution;
    EXPECT_GT(v.stats.min_volume, 0);
    EXPECT_GT(v.report.num_snapped_vertices, 0);
    EXPECT_EQ(v.report.num_surface_cells, 0);
  }
  // The centred split snaps its boundary face centres too: the same volume bound.
  VoxelTetrahedralizerOptions options = Resolution(10, true);
  options.cell_split = CubeSplit::kCentred;
  const Voxelized centred = Voxelize(MakeBoxSurface(lo, lo + size), options);
  EXPECT_NEAR(centred.volume, size.prod(), 0.02 * size.prod());
  EXPECT_GT(centred.stats.min_volume, 0);
}

// Snapped multi-part bodies: the thin leg keeps its surface cells (no winding cell near
// them) and the two boxes are still bridged into one piece.
TEST(VoxelTetrahedralizer, SnappedMultiPartBodiesStayOnePiece) {
  const SurfaceMesh leg = Concatenate(MakeBoxSurface({0, 0, 0}, {1, 1, 1}),
                                      MakeBoxSurface({0.8, 0.5, 0.5}, {2.0, 0.502, 0.502}));
  const Voxelized v = Voxelize(leg, Resolution(16, true));
  EXPECT_GT(v.report.num_surface_cells, 0);
  EXPECT_GE(v.mesh.rest.row(0).maxCoeff(), 2.0 - 1e-12);
  EXPECT_GT(v.stats.min_volume, 0);
  VoxelTetrahedralizerOptions options;
  options.voxel_size = 0.25;
  const Voxelized boxes = Voxelize(TwoBoxes(), options);
  EXPECT_EQ(boxes.report.num_components, 2);
  EXPECT_GT(boxes.report.num_bridge_cells, 0);
  EXPECT_GT(boxes.stats.min_volume, 0);
}

TEST(VoxelTetrahedralizer, VoxelSizeOverridesResolution) {
  VoxelTetrahedralizerOptions options = Resolution(3);
  options.voxel_size = 0.1;
  const Voxelized v = Voxelize(MakeBoxSurface({0, 0, 0}, {1, 0.5, 0.5}), options);
  EXPECT_EQ(v.report.voxel_size, 0.1);
  EXPECT_EQ(v.report.cells, Eigen::Vector3i(11, 6, 6));
}

TEST(VoxelTetrahedralizer, RejectsInvalidOptionsAndSurfaces) {
  const SurfaceMesh box = MakeBoxSurface({0, 0, 0}, {1, 1, 1});
  std::string why;
  VoxelTetrahedralizerOptions options;
  options.resolution = 0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("resolution = 0"), std::string::npos) << why;
  EXPECT_FALSE(VoxelTetrahedralize(box, options).ok());
  options = {};
  options.winding_threshold = 1.5;
  EXPECT_FALSE(options.IsValid(&why));
  options = {};
  options.voxel_size = -1;
  EXPECT_FALSE(options.IsValid(&why));
  options = Resolution(1000);
  options.max_cells = 1000;
  const StatusOr<TetMesh> too_big = VoxelTetrahedralize(box, options);
  ASSERT_FALSE(too_big.ok());
  EXPECT_NE(too_big.status().message().find("max_cells"), std::string::npos);

  SurfaceMesh bad = box;
  bad.triangles(1, 3) = 8;
  const StatusOr<TetMesh> out_of_range = VoxelTetrahedralize(bad, {});
  ASSERT_FALSE(out_of_range.ok());
  EXPECT_NE(out_of_range.status().message().find("triangles(1, 3) = 8"), std::string::npos)
      << out_of_range.status().message();
  SurfaceMesh flat = box;
  flat.vertices.setZero();
  EXPECT_FALSE(VoxelTetrahedralize(flat, {}).ok());
}

}  // namespace
}  // namespace deformplan

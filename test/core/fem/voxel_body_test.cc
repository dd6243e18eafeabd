// Mass matches the body (issue 10): closed surfaces through the voxel path give the enclosed
// volume and a mass of ρ × that volume, and a 20:1 beam the bending frequency of a conforming
// mesh of the same element counts; with the centred cell split, Euler–Bernoulli's.
#include <cmath>
#include <cstdio>
#include <utility>

#include <glog/logging.h>
#include <gtest/gtest.h>

#include "core/fem/fem.h"
#include "core/fem/modal_analysis.h"
#include "core/mesh/box_tet_mesh.h"
#include "core/mesh/cube_split.h"
#include "core/mesh/tet_mesh_stats.h"
#include "core/mesh/voxel_tetrahedralizer.h"
#include "test/testing/procedural_surfaces.h"

namespace deformplan {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct VoxelBody {
  FemModel fem;
  double volume = 0;  // Of the tets, m³.
  double mass = 0;    // Σ lumped vertex masses, kg.
};

VoxelBody MakeVoxelBody(const SurfaceMesh& surface, int resolution, const Material& material,
                        CubeSplit split = CubeSplit::kFreudenthal) {
  VoxelTetrahedralizerOptions options;
  options.resolution = resolution;
  options.cell_split = split;
  StatusOr<TetMesh> mesh = VoxelTetrahedralize(surface, options);
  CHECK(mesh.ok()) << mesh.status().message();
  VoxelBody body;
  body.volume = ComputeTetMeshStats(mesh.value()).total_volume;
  StatusOr<FemModel> fem = BuildFemModel(mesh.value(), material);
  CHECK(fem.ok()) << fem.status().message();
  body.fem = std::move(fem).value();
  body.mass = body.fem.vertex_masses.sum();
  return body;
}

// Free-free Euler–Bernoulli beam bending in the direction of thickness t:
// f₁ = (β₁L)² / (2π L²) · √(E I / (ρ A)), β₁L = 4.7300407, I / A = t² / 12.
double EulerBernoulliFirstHz(const Material& material, double length, double thickness) {
  const double beta_l = 4.730040745;
  return beta_l * beta_l / (2 * kPi * length * length) *
         std::sqrt(material.youngs_modulus * thickness * thickness / (12 * material.density));
}

double FirstFrequencyHz(const FemModel& fem) {
  ModalAnalysisOptions options;
  options.num_modes = 1;
  const StatusOr<LinearModes> modes = ComputeLinearModes(fem, options);
  CHECK(modes.ok()) << modes.status().message();
  EXPECT_EQ(modes.value().num_rigid_modes, 6);
  return modes.value().frequencies_hz(0);
}

Material Beam() {
  Material material;
  material.youngs_modulus = 1e6;
  material.poisson_ratio = 0.3;
  material.density = 1000;
  return material;
}

// The beam: 1.0 × 0.05 × 0.05 m, E = 1e6 Pa, ν = 0.3, ρ = 1000 (Euler–Bernoulli
// 1.625 Hz). Before snapping, resolution 80 gave +58% volume and +27% frequency. The
// geometry is now right; what is left of the frequency error is the linear tets' bending
// stiffness with 3–4 cells across the section, which the voxel path shares with a conforming
// box mesh of the same element counts (ComputeLinearModes' own Euler–Bernoulli test measures
// +11.7% with 3 cells and +6.5% with 4 on the exact geometry at ν = 0). So the frequency is
// checked against that mesh: what the voxel path adds must stay within 5%.
TEST(VoxelBody, ClosedBeamMatchesVolumeMassAndTheConformingMeshFrequency) {
  const Eigen::Vector3d size(1.0, 0.05, 0.05);
  const SurfaceMesh beam = testing_util::MakeBoxSurface(Eigen::Vector3d::Zero(), size);
  const Material material = Beam();
  const double volume = size.prod(), euler_bernoulli = EulerBernoulliFirstHz(material, 1.0, 0.05);
  for (const int resolution : {64}) {  // (At 48, 2.4 cells across: volume +3.1%.)
    const VoxelBody body = MakeVoxelBody(beam, resolution, material);
    // Cells across the section: the mesh's extent before snapping is a whole number of cells.
    const double h = 1.0 / resolution;
    const int across = static_cast<int>(std::lround(std::ceil(0.05 / h - 1e-9)));
    const FemModel conforming =
        BuildFemModel(MakeBoxTetMesh({resolution, across, across}, size), material).value();
    const double hz = FirstFrequencyHz(body.fem), reference = FirstFrequencyHz(conforming);
    std::printf("beam, resolution %d: %d tets, volume %+.2f%%, f1 %.4f Hz: %+.2f%% vs the "
                "%d×%d×%d box mesh (%.4f Hz), %+.2f%% vs Euler–Bernoulli (%.4f Hz)\n",
                resolution, body.fem.num_tets(), 100 * (body.volume / volume - 1), hz,
                100 * (hz / reference - 1), resolution, across, across, reference,
                100 * (hz / euler_bernoulli - 1), euler_bernoulli);
    EXPECT_NEAR(body.volume, volume, 0.03 * volume) << "resolution " << resolution;
    EXPECT_NEAR(body.mass, material.density * body.volume, 1e-9 * body.mass);
    EXPECT_NEAR(hz, reference, 0.05 * reference) << "resolution " << resolution;
  }
}

// The goal on the same beam, the same grid: within 5% of Euler–Bernoulli and 3% in
// volume. Six tets per cell cannot (+8.9%: see above); the centred split, 24 per cell, does,
// with about 3.6× the vertices (a six-tet grid of as many vertices does about as well: the
// split buys accuracy at a coarse grid, not accuracy per vertex).
TEST(VoxelBody, CentredSplitBeamMatchesEulerBernoulli) {
  const Eigen::Vector3d size(1.0, 0.05, 0.05);
  const SurfaceMesh beam = testing_util::MakeBoxSurface(Eigen::Vector3d::Zero(), size);
  const Material material = Beam();
  const double volume = size.prod(), euler_bernoulli = EulerBernoulliFirstHz(material, 1.0, 0.05);
  const int resolution = 64;
  const VoxelBody six = MakeVoxelBody(beam, resolution, material);
  const VoxelBody centred = MakeVoxelBody(beam, resolution, material, CubeSplit::kCentred);
  const double hz_six = FirstFrequencyHz(six.fem), hz = FirstFrequencyHz(centred.fem);
  std::printf("beam, resolution %d: six tets per cell %d vertices, f1 %+.2f%%; centred %d "
              "vertices, %d tets, volume %+.2f%%, f1 %.4f Hz, %+.2f%% vs Euler–Bernoulli\n",
              resolution, six.fem.num_vertices(), 100 * (hz_six / euler_bernoulli - 1),
              centred.fem.num_vertices(), centred.fem.num_tets(),
              100 * (centred.volume / volume - 1), hz, 100 * (hz / euler_bernoulli - 1));
  EXPECT_NEAR(centred.volume, volume, 0.03 * volume);
  EXPECT_NEAR(centred.mass, material.density * centred.volume, 1e-9 * centred.mass);
  EXPECT_NEAR(hz, euler_bernoulli, 0.05 * euler_bernoulli);
  EXPECT_LT(hz, hz_six);  // Finer tets on the same grid bend more easily.
}

// A thin plate 0.6 × 0.15 × 0.03 m, 2.4–3.6 cells thick at these resolutions (at 16 it is
// thinner than a cell and the body loses about 10%: snapping needs a cell centre inside).
TEST(VoxelBody, ThinPlateMatchesTheEnclosedVolume) {
  const Eigen::Vector3d lo(0.01, -0.02, 0.03), size(0.6, 0.15, 0.03);
  const SurfaceMesh plate = testing_util::MakeBoxSurface(lo, lo + size);
  // The centred split at the coarser grid only: its 4× tets make the FEM build slow.
  const std::pair<CubeSplit, int> cases[] = {
      {CubeSplit::kFreudenthal, 48}, {CubeSplit::kFreudenthal, 64}, {CubeSplit::kCentred, 48}};
  for (const auto& [split, resolution] : cases) {
    const VoxelBody body = MakeVoxelBody(plate, resolution, Beam(), split);
    std::printf("plate, resolution %d, %s: %d tets, volume %+.2f%%\n", resolution,
                CubeSplitName(split), body.fem.num_tets(), 100 * (body.volume / size.prod() - 1));
    EXPECT_NEAR(body.volume, size.prod(), 0.03 * size.prod()) << "resolution " << resolution;
    EXPECT_NEAR(body.mass, 1000 * body.volume, 1e-9 * body.mass);
  }
}

TEST(VoxelBody, SphereMatchesTheEnclosedVolume) {
  const SurfaceMesh sphere = testing_util::MakeUvSphere({0.1, -0.2, 0.05}, 0.3, 24, 48);
  const double enclosed = testing_util::SurfaceVolume(sphere);
  const std::pair<CubeSplit, int> cases[] = {
      {CubeSplit::kFreudenthal, 16}, {CubeSplit::kFreudenthal, 24}, {CubeSplit::kCentred, 16}};
  for (const auto& [split, resolution] : cases) {
    const VoxelBody body = MakeVoxelBody(sphere, resolution, Beam(), split);
    std::printf("sphere, resolution %d, %s: %d tets, volume %+.2f%%\n", resolution,
                CubeSplitName(split), body.fem.num_tets(), 100 * (body.volume / enclosed - 1));
    EXPECT_NEAR(body.volume, enclosed, 0.03 * enclosed) << "resolution " << resolution;
    EXPECT_NEAR(body.mass, 1000 * body.volume, 1e-9 * body.mass);
  }
}

}  // namespace
}  // namespace deformplan

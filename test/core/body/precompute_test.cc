#include "core/body/precompute.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "test/testing/procedural_surfaces.h"

namespace deformplan {
namespace {

using testing_util::MakeBoxSurface;

// Small and fast: a coarse grid, a few modes, few cubature samples.
PrecomputeOptions SmallOptions() {
  PrecomputeOptions options;
  options.tetrahedralize.voxel.resolution = 6;
  options.material.density = 750.0;
  options.modes.num_modes = 4;
  options.extended_basis.max_derivatives = 4;
  options.cubature_training.training_samples = 12;
  options.cubature_training.heldout_samples = 4;
  return options;
}

TEST(Precompute, BoxVolumeAndMassMatchTheClosedForm) {
  const Eigen::Vector3d lo(0.02, -0.1, 0.05), size(0.8, 0.5, 0.3);
  const PrecomputeOptions options = SmallOptions();
  PrecomputeReport report;
  const StatusOr<Body> body =
      PrecomputeFromSurface(MakeBoxSurface(lo, lo + size), options, &report);
  ASSERT_TRUE(body.ok()) << body.status().message();

  // A closed surface is snapped (issue 10): the body has the enclosed volume within 3%, where
  // the kept cells alone (num_kept_cells h³) hold 66% more here.
  const double exact = size.prod();
  EXPECT_NEAR(report.volume_m3, exact, 0.03 * exact);
  EXPECT_NEAR(report.mass_kg, options.material.density * report.volume_m3, 1e-12 * report.mass_kg);

  EXPECT_TRUE(report.surface.closed);
  EXPECT_EQ(report.num_rigid_modes, 6);
  EXPECT_EQ(report.num_tets, 6 * report.voxel.num_kept_cells);
  ASSERT_EQ(report.frequencies_hz.size(), options.modes.num_modes);
  EXPECT_GT(report.frequencies_hz(0), 0.0);
  for (int k = 1; k < report.frequencies_hz.size(); ++k) {
    EXPECT_GE(report.frequencies_hz(k), report.frequencies_hz(k - 1));
  }
  for (int k = 0; k < body.value().eigenvalues.size(); ++k) {  // λ = (2π f)².
    EXPECT_NEAR(body.value().eigenvalues(k), std::pow(2 * M_PI * report.frequencies_hz(k), 2),
                1e-9 * body.value().eigenvalues(k));
  }
}

TEST(Precompute, BodyHoldsTheBasesAndBothCubatureSets) {
  const PrecomputeOptions options = SmallOptions();
  PrecomputeReport report;
  const StatusOr<Body> body = PrecomputeFromSurface(
      MakeBoxSurface(Eigen::Vector3d::Zero(), Eigen::Vector3d(1.0, 0.4, 0.2)), options, &report);
  ASSERT_TRUE(body.ok()) << body.status().message();
  const Body& b = body.value();
  const int dofs = 3 * b.mesh.num_vertices(), r = options.modes.num_modes;
  EXPECT_EQ(b.modes.rows(), dofs);
  EXPECT_EQ(b.modes.cols(), r);
  EXPECT_EQ(b.extended_basis.rows(), dofs);
  EXPECT_EQ(b.extended_basis.cols(), r + options.extended_basis.max_derivatives);
  EXPECT_EQ(report.extended_basis_columns, b.extended_basis.cols());
  ASSERT_TRUE(b.embedding.has_value());
  EXPECT_EQ(b.embedding->surface.num_vertices(), 8);
  EXPECT_EQ(b.material.density, options.material.density);

  ASSERT_EQ(b.cubature.size(), 2u);
  ASSERT_EQ(report.cubature.size(), 2u);
  const int num_items[2] = {b.mesh.num_tets(), b.mesh.num_vertices()};
  const char* names[2] = {kReconstructionCubature, kKineticCubature};
  for (int s = 0; s < 2; ++s) {
    const StoredCubature& set = b.cubature[s];
    EXPECT_EQ(set.name, names[s]);
    EXPECT_EQ(report.cubature[s].num_items, num_items[s]);
    ASSERT_GT(set.indices.size(), 0);
    EXPECT_EQ(set.weights.size(), set.indices.size());
    EXPECT_GE(set.indices.minCoeff(), 0);
    EXPECT_LT(set.indices.maxCoeff(), num_items[s]);
    EXPECT_GT(set.weights.minCoeff(), 0.0);
    EXPECT_DOUBLE_EQ(set.fraction, static_cast<double>(set.indices.size()) / num_items[s]);
    EXPECT_TRUE(std::isfinite(set.heldout_error));
  }
  std::vector<std::string> stages;
  for (const StageTiming& t : report.timings) stages.push_back(t.stage);
  EXPECT_EQ(stages, (std::vector<std::string>{"tetrahedralize", "fem", "modes", "modal_derivatives",
                                              "extended_basis", "cubature"}));
}

TEST(Precompute, OptionalStagesCanBeTurnedOff) {
  PrecomputeOptions options = SmallOptions();
  options.modal_derivatives = false;
  options.cubature = false;
  PrecomputeReport report;
  const StatusOr<Body> body = PrecomputeFromSurface(
      MakeBoxSurface(Eigen::Vector3d::Zero(), Eigen::Vector3d(1.0, 0.4, 0.2)), options, &report);
  ASSERT_TRUE(body.ok()) << body.status().message();
  EXPECT_EQ(body.value().extended_basis.size(), 0);
  EXPECT_TRUE(body.value().cubature.empty());
  EXPECT_EQ(report.extended_basis_columns, options.modes.num_modes);
  ASSERT_EQ(report.timings.size(), 3u);
  EXPECT_EQ(report.timings.back().stage, "modes");
}

TEST(Precompute, InvalidOptionsNameTheFieldAndValue) {
  PrecomputeOptions options;
  options.material.poisson_ratio = 0.7;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("material"), std::string::npos) << why;
  EXPECT_NE(why.find("0.7"), std::string::npos) << why;
  options = PrecomputeOptions();
  options.cubature_training.pose_amplitude = 0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("pose_amplitude"), std::string::npos) << why;
  options.cubature = false;  // Options of a disabled stage are not checked.
  EXPECT_TRUE(options.IsValid(&why)) << why;

  const StatusOr<Body> body =
      PrecomputeFromFile("/nonexistent/mesh.obj", PrecomputeOptions(), nullptr);
  ASSERT_FALSE(body.ok());
  EXPECT_EQ(body.status().message().rfind("/nonexistent/mesh.obj", 0), 0u)
      << body.status().message();
}

TEST(Precompute, AFailedTetrahedralizationIsNamed) {
  PrecomputeOptions options = SmallOptions();
  options.tetrahedralize.voxel.max_cells = 100;  // The 6-cell grid of a cube needs more.
  PrecomputeReport report;
  const StatusOr<Body> body = PrecomputeFromSurface(
      MakeBoxSurface(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()), options, &report);
  ASSERT_FALSE(body.ok());
  EXPECT_EQ(body.status().message().rfind("tetrahedralize failed: ", 0), 0u)
      << body.status().message();
  EXPECT_TRUE(report.timings.empty());
}

TEST(Precompute, AFailedStageIsNamed) {
  // Too few degrees of freedom for the modes asked for: the modes stage fails.
  PrecomputeOptions options = SmallOptions();
  options.tetrahedralize.voxel.resolution = 1;
  options.modes.num_modes = 200;
  PrecomputeReport report;
  const StatusOr<Body> body = PrecomputeFromSurface(
      MakeBoxSurface(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()), options, &report);
  ASSERT_FALSE(body.ok());
  EXPECT_EQ(body.status().message().rfind("modes failed: ", 0), 0u) << body.status().message();
  EXPECT_EQ(report.timings.size(), 2u);  // tetrahedralize and fem finished.
}

TEST(Precompute, RefusesWithTheEstimateWhatExceedsTheMemoryLimit) {
  PrecomputeOptions options = SmallOptions();
  options.max_memory_bytes = 1e4;  // 10 kB: no body fits.
  PrecomputeReport report;
  const StatusOr<Body> body = PrecomputeFromSurface(
      MakeBoxSurface(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()), options, &report);
  ASSERT_FALSE(body.ok());
  EXPECT_NE(body.status().message().find("the precompute ("), std::string::npos);
  EXPECT_NE(
      body.status().message().find("GB, more than the 1e-05 GB memory limit (--max_memory_gb)"),
      std::string::npos)
      << body.status().message();
  EXPECT_EQ(report.timings.size(), 1u);  // Refused before FEM.
  // The case, voxel resolution 256 with 500 modes (about 1.3M vertices), is beyond a
  // 24 GB machine by the lower bound alone.
  options.modes.num_modes = 500;
  options.modal_derivatives = true;
  options.extended_basis.max_derivatives = 20;
  EXPECT_GT(EstimatePrecomputeBytes(1300000, options), 24e9);
  options.modes.num_modes = 12;
  EXPECT_LT(EstimatePrecomputeBytes(400, options), 1e8);
}

}  // namespace
}  // namespace deformplan

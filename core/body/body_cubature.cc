#include "core/body/body_cubature.h"

#include <glog/logging.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>
#include <utility>

#include "core/cubature/rs_cubature.h"
#include "core/model/rs_fast_path.h"
#include "core/model/rs_model.h"

namespace deformplan {
namespace {

constexpr uint64_t kHeldoutSeedOffset = 1000;

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

StoredCubature Store(const std::string& name, const CubatureResult& result) {
  StoredCubature stored;
  stored.name = name;
  stored.indices = Eigen::Map<const Eigen::VectorXi>(result.indices.data(),
                                                     static_cast<int>(result.indices.size()));
  stored.weights = result.weights;
  stored.fraction = result.fraction;
  stored.heldout_error = result.heldout_error;
  return stored;
}

CubatureSetReport Report(const std::string& name, int num_items, const CubatureResult& result,
                         double seconds) {
  CubatureSetReport report;
  report.name = name;
  report.num_items = num_items;
  report.num_selected = static_cast<int>(result.indices.size());
  report.fraction = result.fraction;
  report.train_error = result.train_error;
  report.heldout_error = result.heldout_error;
  report.reached_tolerance = result.reached_tolerance;
  report.method = result.method;
  report.seconds = seconds;
  return report;
}

}  // namespace

CubatureOptions DefaultBodyCubatureTrainer() {
  CubatureOptions options;
  options.method = CubatureMethod::kGreedyNnls;
  options.greedy_candidates = 1000;
  return options;
}

bool BodyCubatureOptions::IsValid(std::string* why) const {
  std::ostringstream error;
  std::string trainer_why;
  if (!trainer.IsValid(&trainer_why)) {
    error << "trainer: " << trainer_why;
  } else if (training_samples < 1) {
    error << "training_samples must be >= 1, got " << training_samples;
  } else if (heldout_samples < 1) {
    error << "heldout_samples must be >= 1, got " << heldout_samples;
  } else if (!(pose_amplitude > 0 && pose_amplitude <= 1)) {
    error << "pose_amplitude must be in (0, 1], got " << pose_amplitude;
  } else if (!(frame_step > 0 && frame_step <= 1)) {
    error << "frame_step must be in (0, 1], got " << frame_step;
  }
  if (why != nullptr) *why = error.str();
  return error.str().empty();
}

double TrainingModalScale(const Eigen::Matrix3Xd& rest, const Eigen::MatrixXd& modes,
                          double pose_amplitude) {
  CHECK_EQ(modes.rows(), 3 * rest.cols());
  CHECK_GT(modes.cols(), 0);
  const double diagonal = (rest.rowwise().maxCoeff() - rest.rowwise().minCoeff()).norm();
  const double peak = Eigen::Map<const Eigen::Matrix3Xd>(modes.col(0).data(), 3, rest.cols())
                          .colwise()
                          .norm()
                          .maxCoeff();
  CHECK_GT(peak, 0.0);
  return pose_amplitude * diagonal / peak;
}

KineticFrameSampling BodyKineticFrameSampling(const Eigen::Matrix3Xd& rest,
                                              const Eigen::MatrixXd& modes,
                                              const BodyCubatureOptions& options, bool heldout) {
  KineticFrameSampling sampling;
  sampling.num_samples = heldout ? options.heldout_samples : options.training_samples;
  sampling.modal_scale = TrainingModalScale(rest, modes, options.pose_amplitude);
  sampling.translation = (rest.rowwise().maxCoeff() - rest.rowwise().minCoeff()).norm();
  sampling.rotation = M_PI;
  sampling.step = options.frame_step;
  sampling.seed = heldout ? options.seed + kHeldoutSeedOffset : options.seed;
  return sampling;
}

StatusOr<std::vector<StoredCubature>> TrainBodyCubature(const FemModel& fem,
                                                        const Eigen::MatrixXd& modes,
                                                        const Eigen::VectorXd& eigenvalues,
                                                        const Eigen::MatrixXd& subspace,
                                                        const BodyCubatureOptions& options,
                                                        std::vector<CubatureSetReport>* reports) {
  std::string why;
  if (!options.IsValid(&why)) return Status::Error("BodyCubatureOptions: " + why);
  const int num_vertices = fem.num_vertices();
  CHECK_EQ(modes.rows(), 3 * num_vertices);
  CHECK_EQ(subspace.rows(), 3 * num_vertices);
  CHECK_EQ(modes.cols(), eigenvalues.size());
  CHECK_GT(modes.cols(), 0);
  CHECK_GT(eigenvalues.minCoeff(), 0.0);
  if (reports != nullptr) reports->clear();

  const double modal_scale =
      TrainingModalScale(fem.mesh.rest, modes, options.pose_amplitude);
  const Eigen::VectorXd frequencies = eigenvalues.cwiseSqrt();
  std::vector<StoredCubature> sets;

  // "reconstruction": the exact subspace sum over all elements, approximated on a subset.
  auto start = std::chrono::steady_clock::now();
  StatusOr<std::unique_ptr<RsFastPath>> full = RsFastPath::Create(fem, modes, subspace, {}, {});
  if (!full.ok()) return Status::Error("reconstruction cubature: " + full.status().message());
  StatusOr<Eigen::MatrixXd> train_poses =
      SampleModalCoordinates(frequencies, modal_scale, options.training_samples, options.seed);
  StatusOr<Eigen::MatrixXd> heldout_poses = SampleModalCoordinates(
      frequencies, modal_scale, options.heldout_samples, options.seed + kHeldoutSeedOffset);
  CHECK(train_poses.ok() && heldout_poses.ok());  // Inputs validated above.
  const ReconstructionCubatureSamples train_elements(*full.value(), train_poses.value());
  const ReconstructionCubatureSamples heldout_elements(*full.value(), heldout_poses.value());
  StatusOr<CubatureResult> reconstruction =
      TrainCubature(train_elements, &heldout_elements, options.trainer);
  if (!reconstruction.ok()) {
    return Status::Error("reconstruction cubature: " + reconstruction.status().message());
  }
  sets.push_back(Store(kReconstructionCubature, reconstruction.value()));
  if (reports != nullptr) {
    reports->push_back(Report(kReconstructionCubature, fem.num_tets(), reconstruction.value(),
                              SecondsSince(start)));
  }

  // "kinetic": through the model the optimizer will evaluate (fast path on the trained set).
  start = std::chrono::steady_clock::now();
  StatusOr<std::unique_ptr<RsModel>> model =
      RsModel::CreateFast(fem, modes, subspace, reconstruction.value().indices,
                          reconstruction.value().weights, RsModelOptions());
  if (!model.ok()) return Status::Error("kinetic cubature: " + model.status().message());
  StatusOr<std::vector<Eigen::MatrixXd>> train_frames = SampleKineticFrames(
      frequencies, BodyKineticFrameSampling(fem.mesh.rest, modes, options, /*heldout=*/false));
  StatusOr<std::vector<Eigen::MatrixXd>> heldout_frames = SampleKineticFrames(
      frequencies, BodyKineticFrameSampling(fem.mesh.rest, modes, options, /*heldout=*/true));
  CHECK(train_frames.ok() && heldout_frames.ok());
  const KineticCubatureSamples train_vertices(*model.value(), std::move(train_frames).value());
  const KineticCubatureSamples heldout_vertices(*model.value(), std::move(heldout_frames).value());
  CubatureOptions kinetic_trainer = options.trainer;
  if (options.balance_kinetic_blocks)
    kinetic_trainer.balance_blocks = FrameRowBlocks(static_cast<int>(modes.cols()));
  StatusOr<CubatureResult> kinetic =
      TrainCubature(train_vertices, &heldout_vertices, kinetic_trainer);
  if (!kinetic.ok()) return Status::Error("kinetic cubature: " + kinetic.status().message());
  sets.push_back(Store(kKineticCubature, kinetic.value()));
  if (reports != nullptr) {
    reports->push_back(
        Report(kKineticCubature, num_vertices, kinetic.value(), SecondsSince(start)));
  }
  return sets;
}

}  // namespace deformplan

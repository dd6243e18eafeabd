#include "core/cubature/drag_cubature.h"

#include <cmath>
#include <random>
#include <sstream>
#include <utility>
#include <vector>

namespace deformplan {

bool DragPosePairOptions::IsValid(std::string* why) const {
  std::ostringstream s;
  if (num_pairs < 1) {
    s << "DragPosePairOptions.num_pairs = " << num_pairs << " must be ≥ 1";
  } else if (!(modal_scale > 0) || !std::isfinite(modal_scale)) {
    s << "DragPosePairOptions.modal_scale = " << modal_scale << " must be positive";
  } else if (!(modal_rate > 0) || !std::isfinite(modal_rate)) {
    s << "DragPosePairOptions.modal_rate = " << modal_rate << " must be positive";
  } else if (!(rotation >= 0) || !std::isfinite(rotation)) {
    s << "DragPosePairOptions.rotation = " << rotation << " must be ≥ 0";
  } else if (!(linear_speed >= 0) || !std::isfinite(linear_speed)) {
    s << "DragPosePairOptions.linear_speed = " << linear_speed << " must be ≥ 0";
  } else if (!(angular_speed >= 0) || !std::isfinite(angular_speed)) {
    s << "DragPosePairOptions.angular_speed = " << angular_speed << " must be ≥ 0";
  } else {
    return true;
  }
  *why = s.str();
  return false;
}

StatusOr<DragPosePairs> SampleDragPosePairs(const FrameLayout& layout,
                                            const Eigen::VectorXd& frequencies, double time_step,
                                            const DragPosePairOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) return Status::Error(why);
  if (frequencies.size() != layout.r) {
    std::ostringstream s;
    s << "SampleDragPosePairs: " << frequencies.size() << " frequencies for " << layout.r
      << " modes";
    return Status::Error(s.str());
  }
  if (!(time_step > 0)) {
    std::ostringstream s;
    s << "SampleDragPosePairs: time_step = " << time_step << " must be positive";
    return Status::Error(s.str());
  }
  const int num = options.num_pairs;
  DragPosePairs pairs;
  pairs.now = Eigen::MatrixXd::Zero(layout.dof(), num);
  Eigen::MatrixXd rates = Eigen::MatrixXd::Zero(layout.dof(), num);
  if (layout.r > 0) {
    StatusOr<Eigen::MatrixXd> u =
        SampleModalCoordinates(frequencies, options.modal_scale, num, options.seed);
    if (!u.ok()) return u.status();
    StatusOr<Eigen::MatrixXd> u_rate =
        SampleModalCoordinates(frequencies, options.modal_rate, num, options.seed + 1);
    if (!u_rate.ok()) return u_rate.status();
    pairs.now.topRows(layout.r) = u.value();
    rates.topRows(layout.r) = u_rate.value();
  }
  std::mt19937_64 rng(options.seed + 2);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int s = 0; s < num; ++s) {
    for (int a = 0; a < 3; ++a) {
      pairs.now(layout.w() + a, s) = options.rotation * normal(rng);
      rates(layout.c() + a, s) = options.linear_speed * normal(rng);
      rates(layout.w() + a, s) = options.angular_speed * normal(rng);
    }
  }
  pairs.next = pairs.now + time_step * rates;
  return pairs;
}

DragCubatureSamples::DragCubatureSamples(const FluidDrag& drag, const DragPosePairs& pairs)
    : drag_(drag), pairs_(pairs) {}

void DragCubatureSamples::Contributions(int sample, Eigen::MatrixXd* contributions) const {
  *contributions = drag_.GeneralizedPatchForces(pairs_.next.col(sample), pairs_.now.col(sample));
}

StatusOr<DragCubature> TrainDragCubature(const FluidDrag& full, const DragPosePairs& training,
                                         const DragPosePairs& heldout,
                                         const CubatureOptions& options) {
  if (full.num_patches() == 0 || (full.weights().array() != 1.0).any())
    return Status::Error(
        "TrainDragCubature: the full drag must hold at least one patch, all with weight 1");
  const DragCubatureSamples training_samples(full, training), heldout_samples(full, heldout);
  StatusOr<CubatureResult> result = TrainCubature(training_samples, &heldout_samples, options);
  if (!result.ok()) return result.status();
  const std::vector<int>& indices = result.value().indices;
  Eigen::Matrix3Xi triangles(3, indices.size());
  for (size_t k = 0; k < indices.size(); ++k) triangles.col(k) = full.triangles().col(indices[k]);
  StatusOr<FluidDrag> drag = FluidDrag::Create(full.model(), triangles, result.value().weights,
                                               full.options(), full.time_step());
  if (!drag.ok()) return drag.status();
  return DragCubature{std::move(drag).value(), std::move(result).value()};
}

}  // namespace deformplan

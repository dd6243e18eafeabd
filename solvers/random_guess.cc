#include "solvers/random_guess.h"

#include <cmath>
#include <random>

#include <glog/logging.h>

#include "solvers/modal_scale.h"

namespace deformplan {

bool RandomGuessOptions::IsValid(std::string* why) const {
  auto check = [&](double value, const char* name) {
    if (value >= 0 && std::isfinite(value)) return true;
    if (why != nullptr)
      *why = std::string("RandomGuessOptions.") + name + " = " + std::to_string(value) +
             " must be finite and >= 0";
    return false;
  };
  return check(amplitude, "amplitude") && check(translation, "translation") &&
         check(rotation, "rotation");
}

Trajectory RandomGuess(const PlanProblem& plan, const RandomGuessOptions& options) {
  std::string why;
  CHECK(options.IsValid(&why)) << why;
  const FrameLayout layout = plan.model->layout();
  const int r = layout.r;
  const ModalScales scales = ComputeModalScales(*plan.model, plan.initial);
  const Eigen::VectorXd half_width =
      (std::sqrt(3.0) * options.amplitude * plan.body_size / std::sqrt(static_cast<double>(r))) *
      scales.displacement.cwiseInverse();
  std::mt19937 generator(options.seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Trajectory frames = plan.initial.replicate(1, plan.num_frames + 1);
  for (int i = 1; i <= plan.num_frames; ++i) {
    for (int k = 0; k < r; ++k) frames(layout.u() + k, i) += half_width[k] * unit(generator);
    for (int a = 0; a < 3; ++a) frames(layout.c() + a, i) += options.translation * unit(generator);
    for (int a = 0; a < 3; ++a) frames(layout.w() + a, i) += options.rotation * unit(generator);
  }
  if (plan.planar_normal)
    for (const int row : OutOfPlaneCoordinates(layout, *plan.planar_normal))
      frames.row(row).setConstant(plan.initial[row]);
  return frames;
}

}  // namespace deformplan

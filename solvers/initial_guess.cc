#include "solvers/initial_guess.h"

#include <algorithm>
#include <sstream>

#include "solvers/random_guess.h"
#include "solvers/wave_guess.h"

namespace deformplan {

Trajectory StaticGuess(const PlanProblem& plan) {
  return plan.initial.replicate(1, plan.num_frames + 1);
}

StatusOr<Trajectory> BallisticGuess(const PlanProblem& plan) {
  if (!plan.task.height) return Status::Error("a ballistic guess needs a height task");
  const double g = plan.gravity.norm();
  if (!(g > 0)) return Status::Error("a ballistic guess needs gravity");
  const Eigen::Vector3d up = -plan.gravity / g;
  const int c = plan.model->layout().c();
  const double rise = plan.task.height->height - up.dot(plan.initial.segment<3>(c));
  if (!(rise > 0)) {
    std::ostringstream message;
    message << "a ballistic guess needs the height task above the start: rise " << rise << " m";
    return Status::Error(message.str());
  }
  const double t_apex = plan.task.height->frame * plan.time_step;
  Trajectory frames = StaticGuess(plan);
  for (int i = 1; i <= plan.num_frames; ++i) {
    const double dt = i * plan.time_step - t_apex;
    frames.col(i).segment<3>(c) += up * std::max(0.0, rise - 0.5 * g * dt * dt);
  }
  return frames;
}

StatusOr<Trajectory> SceneGuess(const InitialPose& initial, const PlanProblem& plan) {
  switch (initial.guess) {
    case InitialGuess::kStatic:
      return StaticGuess(plan);
    case InitialGuess::kBallistic:
      return BallisticGuess(plan);
    case InitialGuess::kWave: {
      WaveGuessOptions options;
      options.frequency = initial.wave.frequency;
      options.amplitude = initial.wave.amplitude;
      options.wavelength = initial.wave.wavelength;
      options.ramp_time = initial.wave.ramp_time;
      return WaveGuess(plan, options);
    }
    case InitialGuess::kRandom: {
      RandomGuessOptions options;
      options.amplitude = initial.random.amplitude;
      options.translation = initial.random.translation;
      options.rotation = initial.random.rotation;
      options.seed = initial.seed;
      return RandomGuess(plan, options);
    }
  }
  return Status::Error("unknown initial guess");
}

}  // namespace deformplan

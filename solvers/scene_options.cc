#include "solvers/scene_options.h"

#include <algorithm>
#include <thread>

#include <glog/logging.h>


namespace deformplan {

int ResolveThreads(int threads) {
  CHECK_GE(threads, 0);
  if (threads > 0) return threads;
  return std::max(1u, std::thread::hardware_concurrency());
}

PrecomputeOptions PrecomputeOptionsFromScene(const BodySettings& body) {
  PrecomputeOptions options;
  options.import.units.mode = MeshScaleOptions::Mode::kUniformScale;
  options.import.units.uniform_scale = body.scale;
  const TetrahedralizationSettings& tets = body.tetrahedralization;
  options.tetrahedralize.method =
      tets.method == TetrahedralizationMethod::kTetGen ? TetMethod::kTetGen : TetMethod::kVoxel;
  options.tetrahedralize.voxel.resolution = tets.resolution;
  options.tetrahedralize.voxel.cell_split = tets.cell_split;
  options.tetrahedralize.tetgen.max_radius_edge_ratio = tets.tetgen_quality;
  options.tetrahedralize.tetgen.max_volume = tets.tetgen_max_volume;
  options.material = body.material;
  options.modes.num_modes = body.num_modes;
  options.modal_derivatives = body.modal_derivatives;
  return options;
}

HybridOptions HybridOptionsFromScene(const Scene& scene) {
  const SolverSettings& solver = scene.solver;
  const ControllerSettings& controller = scene.controller;
  HybridOptions options;
  options.outer_iterations = solver.outer_iterations;
  options.lm.max_iterations = solver.lm_iterations;
  options.lm.function_tolerance = solver.function_tolerance;
  options.lm.gradient_tolerance = solver.gradient_tolerance;
  options.lm.num_threads = ResolveThreads(solver.threads);
  options.continuation_factor = solver.continuation_factor;
  options.continuation_iterations = solver.continuation_iterations;
  options.touch.final_distance = scene.contact.final_touch_distance;
  options.touch.iterations = scene.contact.touch_iterations;
  options.controller.multistart.min_frequency = controller.min_frequency;
  options.controller.multistart.frequency_step = controller.frequency_step;
  options.controller.multistart.num_candidates = controller.period_candidates;
  options.controller.automatic_grid = controller.automatic_grid;
  options.controller.grid_to_resolution = controller.grid_to_resolution;
  options.controller.excitation = controller.excitation;
  options.controller.fit_start = controller.fit_start;
  options.controller.multistart.initial_position = controller.initial_period;
  options.controller.init.seed = scene.initial.seed;
  return options;
}

SeededMultiStartOptions SeededMultiStartOptionsFromScene(const Scene& scene) {
  SeededMultiStartOptions options;
  options.starts = scene.solver.starts;
  options.probe_iterations = scene.solver.start_iterations;
  options.spread_periods = scene.solver.spread_periods;
  return options;
}

LbfgsBaselineOptions LbfgsOptionsFromScene(const Scene& scene) {
  LbfgsBaselineOptions options;
  options.lbfgs.function_tolerance = scene.solver.function_tolerance;
  options.lbfgs.gradient_tolerance = scene.solver.gradient_tolerance;
  options.num_threads = ResolveThreads(scene.solver.threads);
  return options;
}

}  // namespace deformplan

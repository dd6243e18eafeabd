// deformplan_stroke: writes the controller.json of a hand-made asymmetric periodic stroke
// (solvers/stroke_controller.h) for a scene's body, and prints the body's modal scales, so that
// deformplan_simulate can answer "can this body swim at all in this model, and how far does a
// simple stroke take it?" before any optimization. A diagnostic: never a scene's start.

#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <gflags/gflags.h>
#include <glog/logging.h>

#include "core/base/atomic_file.h"
#include "core/scene/scene.h"
#include "solvers/controller_json.h"
#include "solvers/modal_scale.h"
#include "solvers/stroke_controller.h"
#include "tools/scene_flags.h"
#include "tools/tool_flags.h"

DEFINE_string(scene, "", "Scene file (JSON) whose body and DMP shape the stroke is for.");
DEFINE_string(out, "", "controller.json to write.");
DEFINE_double(period, deformplan::StrokeOptions().period, "Stroke period tau, s.");
DEFINE_double(power_fraction, deformplan::StrokeOptions().power_fraction,
              "Share of the period spent on the (fast) power stroke, in (0, 1).");
DEFINE_double(amplitude, deformplan::StrokeOptions().amplitude,
              "Half-amplitude of each driven mode: its RMS vertex displacement in body sizes.");
DEFINE_double(phase_step, deformplan::StrokeOptions().phase_step,
              "Phase lag of each driven mode behind the previous one, rad (a travelling wave).");
DEFINE_string(modes, "", "Driven modes, comma-separated indices into u; empty: all.");
DEFINE_string(signs, "", "Per driven mode +1 or -1 (the opposite stroke), comma-separated.");
DEFINE_double(alpha, deformplan::StrokeOptions().alpha, "alpha_n of every neuron.");
DEFINE_bool(inertial, deformplan::StrokeOptions().inertial,
            "Drive the modal inertia M_k u_k'' too (false: q = K u, quasi-static).");

namespace deformplan {
namespace {

template <typename T>
StatusOr<std::vector<T>> ParseList(const std::string& flag, const std::string& text) {
  std::vector<T> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    std::stringstream one(item);
    T value;
    if (!(one >> value) || !one.eof())
      return Status::Error("--" + flag + "=" + text + ": \"" + item + "\" is not a number");
    values.push_back(value);
  }
  return values;
}

int Run() {
  if (FLAGS_scene.empty()) return Fail("--scene is required");
  if (FLAGS_out.empty()) return Fail("--out is required");
  StrokeOptions options;
  options.period = FLAGS_period;
  options.power_fraction = FLAGS_power_fraction;
  options.amplitude = FLAGS_amplitude;
  options.phase_step = FLAGS_phase_step;
  options.alpha = FLAGS_alpha;
  options.inertial = FLAGS_inertial;
  StatusOr<std::vector<int>> modes = ParseList<int>("modes", FLAGS_modes);
  if (!modes.ok()) return Fail(modes.status().message());
  StatusOr<std::vector<double>> signs = ParseList<double>("signs", FLAGS_signs);
  if (!signs.ok()) return Fail(signs.status().message());
  options.modes = modes.value();
  options.signs = signs.value();

  StatusOr<Scene> scene = LoadScene(FLAGS_scene);
  if (!scene.ok()) return Fail(scene.status().message());
  StatusOr<std::unique_ptr<ScenePlanInputs>> loaded = LoadScenePlanFromFlags(scene.value());
  if (!loaded.ok()) return Fail(loaded.status().message());
  PrintScenePlan(*loaded.value());
  const PlanProblem& plan = loaded.value()->scene_plan->plan;
  if (plan.dmp.kind != DmpKind::kPeriodic) return Fail(FLAGS_scene + ": controller.periodic is false");
  std::string why;
  if (!options.IsValid(plan.model->num_modes(), &why)) return Fail(why);

  const ModalScales scales = ComputeModalScales(*plan.model, plan.initial);
  std::printf("body size %.4g m, mass %.4g kg\nmode  frequency (rad/s)  K_kk (N per unit u)  "
              "d_k (m per unit u)\n",
              plan.body_size, plan.model->total_mass());
  for (int k = 0; k < plan.model->num_modes(); ++k)
    std::printf("%4d  %18.4g  %19.4g  %18.4g\n", k, scales.frequency[k], scales.stiffness[k],
                scales.displacement[k]);
  const Dmp dmp(plan.dmp);
  const Eigen::VectorXd w = StrokeControllerParameters(dmp, scales, plan.body_size, options);
  const Status written =
      WriteFilesAtomically({{FLAGS_out, ControllerToJson(plan.dmp, options.period, w) + "\n"}});
  if (!written.ok()) return Fail(written.message());
  std::printf("%s: stroke of period %g s, power fraction %g, amplitude %g body sizes\n",
              FLAGS_out.c_str(), options.period, options.power_fraction, options.amplitude);
  return 0;
}

}  // namespace
}  // namespace deformplan

int main(int argc, char** argv) {
  deformplan::InitTool(
      "writes a hand-made asymmetric stroke controller for a scene's body (a diagnostic for "
      "deformplan_simulate): deformplan_stroke --scene=FILE --out=controller.json [--period=s] "
      "[--power_fraction=f] [--amplitude=a] [--phase_step=rad] [--modes=i,j] [--signs=1,-1]",
      __FILE__, &argc, &argv);
  return deformplan::Run();
}

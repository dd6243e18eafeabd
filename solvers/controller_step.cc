#include "solvers/controller_step.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glog/logging.h>

#include "solvers/dmp_fit.h"
#include "solvers/modal_scale.h"

namespace deformplan {
namespace {

// ControllerStepOptions::excitation: β_n of output k scaled from U(−b, b) (b = beta_scale, as
// Dmp::InitialParameters drew it) to U(−1, 1) · excitation · L · K_kk / (√r d_k).
void ScaleOutputWeights(const Dmp& dmp, const ModalScales& scales, double beta_scale,
                        double excitation, double body_size, Eigen::VectorXd* w) {
  const int r = dmp.num_outputs();
  const Eigen::VectorXd per_output = (excitation * body_size / std::sqrt(double(r))) *
                                     scales.stiffness.cwiseQuotient(scales.displacement) /
                                     beta_scale;
  for (int n = 0; n < dmp.num_neurons(); ++n)
    w->segment(dmp.beta_index(n), r).array() *= per_output.array();
}

// ControllerStepOptions::automatic_grid.
void SetAutomaticGrid(const PlanProblem& plan, const ModalScales& scales, bool to_resolution,
                      PeriodMultiStartOptions* multistart) {
  const double lowest = 4.0 * M_PI / plan.t_end();
  const double resolution = M_PI / (2.0 * plan.time_step);
  double highest = to_resolution ? resolution : std::min(scales.frequency.minCoeff(), resolution);
  // A body so soft that its first mode rings below two periods per horizon has no stroke in
  // the horizon that it follows quasi-statically; the grid would collapse onto `lowest`, so
  // the resolution is the only bound left.
  if (highest <= lowest) highest = resolution;
  const int n = multistart->num_candidates;
  multistart->min_frequency = lowest;
  // A horizon shorter than eight frames leaves the one frequency `lowest` n times over; the
  // first restart merges them.
  multistart->frequency_step =
      n > 1 && highest > lowest ? (highest - lowest) / (n - 1) : 1e-6 * lowest;
  LOG(INFO) << "period multi-start grid: " << n << " frequencies from " << lowest << " to "
            << multistart->min_frequency + (n - 1) * multistart->frequency_step
            << " rad/s (first modal frequency " << scales.frequency.minCoeff() << " rad/s)";
}

}  // namespace

bool ControllerStepOptions::IsValid(std::string* why) const {
  if (!(excitation >= 0) || !std::isfinite(excitation)) {
    *why = "ControllerStepOptions.excitation = " + std::to_string(excitation) +
           " must be finite and >= 0";
    return false;
  }
  if (first_fit_iterations < 1) {
    *why = "ControllerStepOptions.first_fit_iterations = " +
           std::to_string(first_fit_iterations) + " must be >= 1";
    return false;
  }
  return init.IsValid(why) && multistart.IsValid(why) && fit.IsValid(why);
}

ControllerStep::ControllerStep(const PlanProblem& plan, const ControllerStepOptions& options)
    : plan_(plan), options_(options), dmp_(plan.dmp) {
  std::string why;
  CHECK(options.IsValid(&why)) << why;
  const int t = plan.num_frames;
  times_ = Eigen::VectorXd::LinSpaced(t, 0.0, (t - 1) * plan.time_step);
  Eigen::VectorXd initial = dmp_.InitialParameters(options.init);
  PeriodMultiStartOptions multistart = options.multistart;
  const bool scaled = options.excitation > 0 && options.init.beta_scale > 0;
  if (scaled || (dmp_.periodic() && options.automatic_grid)) {
    const ModalScales scales = ComputeModalScales(*plan.model, plan.initial);
    if (scaled)
      ScaleOutputWeights(dmp_, scales, options.init.beta_scale, options.excitation,
                         plan.body_size, &initial);
    if (dmp_.periodic() && options.automatic_grid) SetAutomaticGrid(plan, scales, options.grid_to_resolution, &multistart);
  }
  if (dmp_.periodic())
    multistart_ = std::make_unique<PeriodMultiStart>(dmp_, multistart, initial);
  else
    w_ = initial;
  controls_ = Eigen::MatrixXd::Zero(plan.model->num_modes(), t);
  UpdateTargets();
}

const Eigen::VectorXd& ControllerStep::parameters() const {
  return multistart_ ? multistart_->best() : w_;
}

int ControllerStep::num_candidates() const {
  return multistart_ ? multistart_->num_candidates() : 1;
}

double ControllerStep::tau() const { return dmp_.periodic() ? dmp_.Tau(parameters()) : 0.0; }

double ControllerStep::dmp_cost() const { return (controls_ - targets_).squaredNorm(); }

ControllerStepState ControllerStep::SaveState() const {
  ControllerStepState state;
  if (multistart_) {
    state.candidates = multistart_->candidates();
    state.last_iteration = multistart_->last_iteration();
  } else {
    state.w = w_;
  }
  state.controls = controls_;
  state.stepped = stepped_;
  state.fitted = fitted_;
  return state;
}

Status ControllerStep::RestoreState(const ControllerStepState& state) {
  if (state.controls.rows() != controls_.rows() || state.controls.cols() != controls_.cols())
    return Status::Error("controls of " + std::to_string(state.controls.rows()) + " x " +
                         std::to_string(state.controls.cols()) + ", expected " +
                         std::to_string(controls_.rows()) + " x " +
                         std::to_string(controls_.cols()));
  if (multistart_) {
    if (Status s = multistart_->Restore(state.candidates, state.last_iteration); !s.ok())
      return s;
  } else {
    if (!state.candidates.empty() || state.w.size() != w_.size())
      return Status::Error("a controller of " + std::to_string(state.w.size()) +
                           " parameters, expected " + std::to_string(w_.size()) +
                           " (non-periodic)");
    w_ = state.w;
  }
  controls_ = state.controls;
  stepped_ = state.stepped;
  fitted_ = state.fitted;
  UpdateTargets();
  return Status::Ok();
}

void ControllerStep::UpdateTargets() {
  targets_.resize(plan_.model->num_modes(), plan_.num_frames);
  for (int i = 0; i < plan_.num_frames; ++i) targets_.col(i) = dmp_.Value(parameters(), times_[i]);
}

Status ControllerStep::Step(int outer_iteration, const Trajectory& frames,
                            const PlanState& state) {
  const int r = plan_.model->num_modes();
  const double le = plan_.eom.eom, ld = plan_.eom.dmp;
  // Q-step: each frame's unactuated force a_i, then q_i in closed form.
  for (int i = 0; i < plan_.num_frames; ++i) {
    const EomResidual equations(*plan_.model, plan_.eom,
                                MakeEomFrameData(plan_, state, i, Eigen::VectorXd::Zero(r)),
                                i == 0);
    const Eigen::VectorXd a = equations.Force(EquationBlocks(frames, i).data()).head(r);
    controls_.col(i) = a;
    // The initial W's D_i count as a controller unless the start's controls are to be fitted.
    if (stepped_ || !options_.fit_start)
      controls_.col(i) = (le * a + ld * targets_.col(i)) / (le + ld);
  }
  if (!stepped_ && !options_.fit_start) {
    stepped_ = true;
    VLOG(1) << "first Step keeps the initial controller: |D| = " << targets_.norm()
            << " N over " << plan_.num_frames << " frames";
    return Status::Ok();
  }
  // W-step: fit D(t; W) to the controls.
  const Eigen::MatrixXd rows = controls_.transpose();  // T × r, row i = q_iᵀ.
  if (multistart_) {
    if (Status s = multistart_->Step(outer_iteration, rows, times_); !s.ok()) return s;
  } else {
    LbfgsOptions fit_options = options_.fit;
    if (!fitted_) fit_options.max_iterations = options_.first_fit_iterations;
    StatusOr<MinimizerSummary> fit = FitDmp(dmp_, rows, times_, fit_options, &w_);
    if (!fit.ok()) return fit.status();
  }
  UpdateTargets();
  if (!fitted_) {
    VLOG(1) << "first W-step: |q| = " << controls_.norm() << " N, |q - D| = "
            << (controls_ - targets_).norm() << " N over " << plan_.num_frames << " frames";
  }
  stepped_ = true;
  fitted_ = true;
  return Status::Ok();
}

}  // namespace deformplan

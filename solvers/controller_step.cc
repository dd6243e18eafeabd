#include "solvers/controller_step.h"

#include <string>

#include <glog/logging.h>

#include "solvers/dmp_fit.h"

namespace deformplan {

bool ControllerStepOptions::IsValid(std::string* why) const {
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
  const Eigen::VectorXd initial = dmp_.InitialParameters(options.init);
  if (dmp_.periodic())
    multistart_ = std::make_unique<PeriodMultiStart>(dmp_, options.multistart, initial);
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
    if (fitted_) controls_.col(i) = (le * a + ld * targets_.col(i)) / (le + ld);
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
    VLOG(1) << "first W-step: |a| = " << controls_.norm() << " N, |a - D| = "
            << (controls_ - targets_).norm() << " N over " << plan_.num_frames << " frames";
  }
  fitted_ = true;
  return Status::Ok();
}

}  // namespace deformplan

#include "solvers/plan_objective.h"

#include <algorithm>

#include <cmath>
#include <limits>
#include <utility>

#include <ceres/manifold.h>
#include <ceres/problem.h>
#include <glog/logging.h>

#include "residuals/contact_env_residual.h"
#include "residuals/contact_shuffle_residual.h"
#include "residuals/angular_velocity_residual.h"
#include "residuals/linear_task_residual.h"
#include "residuals/modal_amplitude_residual.h"
#include "residuals/modal_velocity_residual.h"
#include "residuals/obstacle_collision_residual.h"
#include "residuals/orientation_residual.h"
#include "residuals/self_collision_residual.h"

namespace deformplan {
namespace {

// The unit "up" direction: against gravity, or +z without gravity.
Eigen::Vector3d Up(const Eigen::Vector3d& gravity) {
  return gravity.norm() > 0 ? Eigen::Vector3d(-gravity.normalized()) : Eigen::Vector3d::UnitZ();
}

}  // namespace

EomFrameData MakeEomFrameData(const PlanProblem& plan, const PlanState& state, int i,
                              const Eigen::VectorXd& dmp_target) {
  EomFrameData frame;
  frame.time_step = plan.time_step;
  frame.dmp_target = dmp_target;
  frame.external_force = plan.external_force;
  frame.contact_forces.resize(3, 0);
  if (state.forces.empty()) return frame;
  for (int c : state.contacts[i]) frame.contact_vertices.push_back(plan.contact_candidates[c]);
  frame.contact_forces.resize(3, frame.contact_vertices.size());
  for (size_t k = 0; k < state.contacts[i].size(); ++k)
    frame.contact_forces.col(k) = state.forces[i].col(state.contacts[i][k]);
  return frame;
}

std::unique_ptr<SelfContactSet> MakeSelfContactSet(const PlanProblem& plan) {
  if (plan.surface_triangles.cols() == 0 || !(plan.weights.self_collision > 0) ||
      !(plan.collision_margin > 0))
    return nullptr;
  SelfContactSetOptions options;
  options.search_radius = 2.0 * plan.collision_margin;
  return std::make_unique<SelfContactSet>(*plan.model, plan.surface_triangles, plan.num_frames,
                                          options);
}

std::array<const double*, 3> EquationBlocks(const Trajectory& frames, int i) {
  return {frames.col(i + 1).data(), frames.col(i).data(), frames.col(i == 0 ? 0 : i - 1).data()};
}

const std::array<PlanTerm, 14> kAllPlanTerms = {
    PlanTerm::kEom,           PlanTerm::kEnv,           PlanTerm::kShuffle,
    PlanTerm::kCollision,     PlanTerm::kSelfCollision, PlanTerm::kModalAmplitude,
    PlanTerm::kModalVelocity, PlanTerm::kComTarget,     PlanTerm::kComVelocity,
    PlanTerm::kHeight,        PlanTerm::kClearance,     PlanTerm::kOrientation,
    PlanTerm::kAngularVelocity, PlanTerm::kWaypoints};

const char* ToString(PlanTerm term) {
  switch (term) {
    case PlanTerm::kEom: return "eom";
    case PlanTerm::kEnv: return "env";
    case PlanTerm::kShuffle: return "shuffle";
    case PlanTerm::kCollision: return "collision";
    case PlanTerm::kSelfCollision: return "self_collision";
    case PlanTerm::kModalAmplitude: return "modal_amplitude";
    case PlanTerm::kModalVelocity: return "modal_velocity";
    case PlanTerm::kComTarget: return "com_target";
    case PlanTerm::kComVelocity: return "com_velocity";
    case PlanTerm::kHeight: return "height";
    case PlanTerm::kClearance: return "clearance";
    case PlanTerm::kOrientation: return "orientation";
    case PlanTerm::kAngularVelocity: return "angular_velocity";
    case PlanTerm::kWaypoints: return "waypoints";
  }
  LOG(FATAL) << "unknown PlanTerm " << static_cast<int>(term);
  return "";
}

PlanObjective::PlanObjective(const PlanProblem& problem, const PlanState& state,
                             Trajectory* frames, ModelEvaluation evaluation)
    : plan_(problem), frames_(frames), requests_(problem.num_frames + 1) {
  CHECK_EQ(frames->rows(), problem.dof());
  CHECK_EQ(frames->cols(), problem.num_frames + 1);
  CHECK_EQ(state.dmp_targets.cols(), problem.num_frames);
  ceres::Problem::Options options;
  if (evaluation == ModelEvaluation::kFrameCache) {
    cache_ = std::make_unique<FrameCache>(*problem.model);
    cached_model_ = std::make_unique<CachedReducedModel>(*cache_);
    callback_ = std::make_unique<FrameCacheCallback>(cache_.get(), frames);
    options.evaluation_callback = callback_.get();
    if (problem.external_force != nullptr)
      cached_force_ = problem.external_force->WithModel(*cached_model_);
  }
  problem_ = std::make_unique<ceres::Problem>(options);
  for (int i = 0; i <= problem.num_frames; ++i)
    problem_->AddParameterBlock(frames->col(i).data(), problem.dof());
  AddEquationsOfMotion(state);
  AddContactTerms(state);
  AddCollisionTerms();
  AddSelfCollisionTerms(state);
  AddRegularizerTerms();
  AddTaskTerms();
  if (callback_) callback_->set_requests(std::move(requests_));
  problem_->SetParameterBlockConstant(frames->col(0).data());
  if (problem.planar_normal) {
    const std::vector<int> fixed = OutOfPlaneCoordinates(problem.model->layout(), *problem.planar_normal);
    for (int i = 1; i <= problem.num_frames; ++i)
      problem_->SetManifold(frames->col(i).data(), new ceres::SubsetManifold(problem.dof(), fixed));
  }
}

PlanObjective::~PlanObjective() = default;

const ReducedModel& PlanObjective::model() const {
  return cached_model_ ? *cached_model_ : *plan_.model;
}

void PlanObjective::Add(PlanTerm term, std::unique_ptr<ceres::CostFunction> cost,
                        std::vector<int> frame_indices) {
  std::vector<double*> blocks;
  for (int i : frame_indices) blocks.push_back(frames_->col(i).data());
  blocks_[term].push_back(problem_->AddResidualBlock(cost.release(), nullptr, blocks));
}

void PlanObjective::AddEquationsOfMotion(const PlanState& state) {
  const std::vector<int>& kinetic = plan_.eom.kinetic_vertices;
  for (int i = 0; i < plan_.num_frames; ++i) {
    EomFrameData frame = MakeEomFrameData(plan_, state, i, state.dmp_targets.col(i));
    const bool first = i == 0;
    if (frame.external_force != nullptr) {
      if (cached_force_) frame.external_force = cached_force_.get();
      requests_[i + 1].NeedWithAndWithoutJacobians(frame.external_force->vertices(),
                                                   Derivatives::kFirst);
      requests_[i].Need(frame.external_force->vertices(), Derivatives::kFirst);
    }
    // Orders read: first derivatives at p_{i+1} with and without Jacobians (the curvature is
    // contracted by the model), velocities' Jacobians at p_i, p_{i−1}.
    requests_[i + 1].NeedWithAndWithoutJacobians(kinetic, Derivatives::kFirst);
    requests_[i + 1].NeedWithAndWithoutJacobians(frame.contact_vertices, Derivatives::kFirst);
    requests_[i + 1].NeedPotential(Derivatives::kFirstAndSecond);
    requests_[i].Need(kinetic, Derivatives::kFirst);
    if (!first) requests_[i - 1].Need(kinetic, Derivatives::kFirst);
    Add(PlanTerm::kEom, std::make_unique<EomResidual>(model(), plan_.eom, std::move(frame), first),
        first ? std::vector<int>{1, 0} : std::vector<int>{i + 1, i, i - 1});
  }
}

void PlanObjective::AddContactTerms(const PlanState& state) {
  if (plan_.environment == nullptr || state.forces.empty()) return;
  for (int i = 0; i < plan_.num_frames; ++i) {
    for (int c : state.contacts[i]) {
      const double magnitude = state.forces[i].col(c).norm();
      if (magnitude == 0) continue;
      const int vertex = plan_.contact_candidates[c];
      if (plan_.weights.env > 0) {
        requests_[i + 1].Need(vertex, Derivatives::kFirst);
        Add(PlanTerm::kEnv,
            std::make_unique<ContactEnvResidual>(model(), *plan_.environment, vertex, magnitude,
                                                 EnvCoefficient(plan_)),
            {i + 1});
      }
      if (plan_.weights.shuffle > 0) {
        // The tangent plane at the contact's current closest point, held fixed in this step.
        VertexEvaluation eval;
        plan_.model->EvaluateVertices(frames_->col(i + 1), {vertex}, Derivatives::kNone, &eval);
        const std::optional<EnvironmentPoint> nearest = plan_.environment->Query(eval.positions.col(0));
        if (!nearest) continue;
        requests_[i + 1].Need(vertex, Derivatives::kFirst);
        requests_[i].Need(vertex, Derivatives::kFirst);
        Add(PlanTerm::kShuffle,
            std::make_unique<ContactShuffleResidual>(model(), vertex, nearest->normal,
                                                     magnitude, plan_.time_step,
                                                     ShuffleCoefficient(plan_)),
            {i + 1, i});
      }
    }
  }
}

void PlanObjective::AddCollisionTerms() {
  if (plan_.environment == nullptr || plan_.weights.collision <= 0) return;
  // The hinge is zero away from the world, and LM may move any vertex into it during the step;
  // candidates farther than margin + slack from every obstacle in the current frame are left
  // out of this P-step (the next one re-decides).
  // The hinge's margin is at most the touch distance (solvers/touch_continuation.h): a vertex
  // within the margin is pushed away and one beyond the touch distance carries no force, so a
  // wider margin would leave a supporting vertex no height at which it is loaded and unpushed.
  const double margin = std::min(plan_.collision_margin, plan_.touch_distance);
  const double reach = margin + plan_.collision_slack;
  for (int i = 1; i <= plan_.num_frames; ++i) {
    VertexEvaluation now;
    plan_.model->EvaluateVertices(frames_->col(i), plan_.contact_candidates, Derivatives::kNone,
                                  &now);
    for (size_t k = 0; k < plan_.contact_candidates.size(); ++k) {
      if (!plan_.environment->Query(now.positions.col(k), reach)) continue;
      const int vertex = plan_.contact_candidates[k];
      requests_[i].Need(vertex, Derivatives::kFirst);
      Add(PlanTerm::kCollision,
          std::make_unique<ObstacleCollisionResidual>(model(), *plan_.environment, vertex, margin,
                                                      plan_.weights.collision),
          {i});
    }
  }
}

void PlanObjective::AddSelfCollisionTerms(const PlanState& state) {
  if (state.self_contacts.empty() || !(plan_.weights.self_collision > 0)) return;
  CHECK_EQ(static_cast<int>(state.self_contacts.size()), plan_.num_frames + 1);
  // Frame 0 is fixed: a penalty there could not be lowered.
  for (int i = 1; i <= plan_.num_frames; ++i)
    for (const SelfContactPair& pair : state.self_contacts[i]) {
      requests_[i].Need(pair.vertex, Derivatives::kFirst);
      for (int corner : pair.corners) requests_[i].Need(corner, Derivatives::kFirst);
      Add(PlanTerm::kSelfCollision,
          std::make_unique<SelfCollisionResidual>(model(), pair.vertex, pair.corners,
                                                  pair.barycentric, plan_.collision_margin,
                                                  plan_.weights.self_collision),
          {i});
    }
}

void PlanObjective::AddRegularizerTerms() {
  const FrameLayout layout = plan_.model->layout();
  const RegularizerWeights& weights = plan_.regularizers;
  if (!(weights.modal_amplitude > 0) && !(weights.modal_velocity > 0)) return;
  const double scale = ModalScale(plan_.model->total_mass(), plan_.body_size);
  for (int i = 1; i <= plan_.num_frames; ++i) {
    if (weights.modal_amplitude > 0)
      Add(PlanTerm::kModalAmplitude,
          MakeModalAmplitudeResidual(layout, scale, weights.modal_amplitude), {i});
    if (weights.modal_velocity > 0)
      Add(PlanTerm::kModalVelocity,
          MakeModalVelocityResidual(layout, plan_.time_step, scale, weights.modal_velocity),
          {i, i - 1});
  }
}

void PlanObjective::AddTaskTerms() {
  const FrameLayout layout = plan_.model->layout();
  const TaskSettings& task = plan_.task;
  if (task.com_target)
    Add(PlanTerm::kComTarget,
        MakeComTargetResidual(layout, task.com_target->point, task.com_target->weight),
        {task.com_target->frame});
  if (task.com_velocity)
    for (int i = task.com_velocity->frames.first; i <= task.com_velocity->frames.last; ++i)
      Add(PlanTerm::kComVelocity,
          MakeComVelocityResidual(layout, task.com_velocity->velocity, plan_.time_step,
                                  task.com_velocity->weight),
          {i, i - 1});
  if (task.height)
    Add(PlanTerm::kHeight,
        MakeHeightResidual(layout, Up(plan_.gravity), task.height->height, task.height->weight),
        {task.height->frame});
  if (task.clearance && plan_.environment != nullptr) {
    // The collision hinge with the clearance as its margin, on every candidate of each frame.
    // Its Jacobian is read only within the margin (VertexSignedDistance): the cache holds
    // first derivatives for the candidates within margin + slack now and positions for the
    // rest, which LM's step rarely brings within reach (a read there falls back to the model).
    const double reach = task.clearance->clearance + plan_.collision_slack;
    for (int i = task.clearance->frames.first; i <= task.clearance->frames.last; ++i) {
      VertexEvaluation now;
      plan_.model->EvaluateVertices(frames_->col(i), plan_.contact_candidates,
                                    Derivatives::kNone, &now);
      for (size_t k = 0; k < plan_.contact_candidates.size(); ++k) {
        const int vertex = plan_.contact_candidates[k];
        const bool within_reach = plan_.environment->Query(now.positions.col(k), reach).has_value();
        requests_[i].Need(vertex, within_reach ? Derivatives::kFirst : Derivatives::kNone);
        Add(PlanTerm::kClearance,
            std::make_unique<ObstacleCollisionResidual>(model(), *plan_.environment, vertex,
                                                        task.clearance->clearance,
                                                        task.clearance->weight),
            {i});
      }
    }
  }
  if (task.orientation)
    for (int i = std::max(1, task.orientation->frames.first); i <= task.orientation->frames.last; ++i)
      Add(PlanTerm::kOrientation,
          std::make_unique<OrientationResidual>(layout, task.orientation->target,
                                                task.orientation->weight),
          {i});
  if (task.angular_velocity)
    for (int i = task.angular_velocity->frames.first; i <= task.angular_velocity->frames.last; ++i)
      Add(PlanTerm::kAngularVelocity,
          std::make_unique<AngularVelocityResidual>(layout, task.angular_velocity->angular_velocity,
                                                    plan_.time_step, task.angular_velocity->weight),
          {i, i - 1});
  if (task.waypoints)
    for (const Waypoint& waypoint : task.waypoints->points)
      Add(PlanTerm::kWaypoints,
          MakeComTargetResidual(layout, waypoint.point, task.waypoints->weight),
          {waypoint.frame});
}

std::map<PlanTerm, double> PlanObjective::TermCosts() {
  std::map<PlanTerm, double> costs;
  for (const auto& [term, blocks] : blocks_) {
    ceres::Problem::EvaluateOptions options;
    options.residual_blocks = blocks;
    options.apply_loss_function = false;
    double cost = 0;
    const bool evaluated = problem_->Evaluate(options, &cost, nullptr, nullptr, nullptr);
    costs[term] = evaluated && std::isfinite(cost) ? 2.0 * cost
                                                   : std::numeric_limits<double>::quiet_NaN();
  }
  return costs;
}

std::optional<PlanTerm> FirstNonFiniteTerm(const std::map<PlanTerm, double>& costs) {
  for (PlanTerm term : kAllPlanTerms) {
    const auto it = costs.find(term);
    if (it != costs.end() && !std::isfinite(it->second)) return term;
  }
  return std::nullopt;
}

Status CheckStartIsFinite(const PlanProblem& plan, const Trajectory& initial) {
  for (Eigen::Index i = 0; i < initial.cols(); ++i)
    for (Eigen::Index a = 0; a < initial.rows(); ++a)
      if (!std::isfinite(initial(a, i)))
        return Status::Error("the starting trajectory's frame " + std::to_string(i) +
                             ", coordinate " + std::to_string(a) + " is not finite");
  PlanState state;
  state.dmp_targets = Eigen::MatrixXd::Zero(plan.model->num_modes(), plan.num_frames);
  state.contacts.assign(plan.num_frames, {});
  const auto candidates = static_cast<Eigen::Index>(plan.contact_candidates.size());
  state.forces.assign(plan.num_frames, Eigen::Matrix3Xd::Zero(3, candidates));
  Trajectory frames = initial;
  PlanObjective objective(plan, state, &frames);
  const std::map<PlanTerm, double> costs = objective.TermCosts();
  if (const std::optional<PlanTerm> term = FirstNonFiniteTerm(costs))
    return Status::Error(std::string("the starting trajectory's ") + ToString(*term) +
                         " cost is not finite: the scene's scales (positions, time step, "
                         "gravity, material, weights) are beyond double precision");
  return Status::Ok();
}

double PlanObjective::TotalCost() {
  double total = 0;
  for (const auto& [term, cost] : TermCosts()) total += cost;
  return total;
}

}  // namespace deformplan

#include "core/world/fluid_drag.h"

#include <glog/logging.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace deformplan {
namespace {

Eigen::Matrix3d Skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d m;
  m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return m;
}

}  // namespace

bool FluidDragOptions::IsValid(std::string* why) const {
  std::ostringstream s;
  if (!(density > 0) || !std::isfinite(density)) {
    s << "FluidDragOptions.density = " << density << " must be positive and finite";
  } else if (!fluid_velocity.allFinite()) {
    s << "FluidDragOptions.fluid_velocity = (" << fluid_velocity.transpose() << ") is not finite";
  } else if (!(smoothing_velocity > 0) || !std::isfinite(smoothing_velocity)) {
    s << "FluidDragOptions.smoothing_velocity = " << smoothing_velocity
      << " must be positive and finite";
  } else {
    return true;
  }
  *why = s.str();
  return false;
}

double DragMagnitude(double normal_speed, double epsilon, double* derivative) {
  const double s = normal_speed;
  double value = 0.0, slope = 0.0;
  if (s >= epsilon) {
    value = s * s;
    slope = 2.0 * s;
  } else if (s > 0.0) {
    // φ = s² σ(t), t = s/ε, σ the quintic smoothstep with σ' = 30 t² (1 − t)².
    const double t = s / epsilon;
    const double sigma = t * t * t * (10.0 + t * (-15.0 + 6.0 * t));
    const double sigma_slope = 30.0 * t * t * (1.0 - t) * (1.0 - t) / epsilon;
    value = s * s * sigma;
    slope = 2.0 * s * sigma + s * s * sigma_slope;
  }
  if (derivative != nullptr) *derivative = slope;
  return value;
}

PatchDrag EvaluatePatchDrag(const Eigen::Matrix3d& next, const Eigen::Matrix3d& now,
                            double time_step, const FluidDragOptions& options) {
  PatchDrag drag;
  drag.d_next.setZero();
  drag.d_now.setZero();
  const Eigen::Vector3d area_vector =
      0.5 * (next.col(1) - next.col(0)).cross(next.col(2) - next.col(0));  // N
  const double area = area_vector.norm();
  if (area == 0.0) return drag;
  const Eigen::Vector3d normal = area_vector / area;
  const Eigen::Vector3d velocity =
      (next.rowwise().sum() - now.rowwise().sum()) / (3.0 * time_step) - options.fluid_velocity;
  const double s = normal.dot(velocity);
  double slope = 0.0;
  const double magnitude = DragMagnitude(s, options.smoothing_velocity, &slope);
  if (magnitude == 0.0 && slope == 0.0) return drag;
  const double rho = options.density;
  drag.force = -rho * magnitude * area_vector;
  // f = −ρ φ(s) N with s = Nᵀv / |N|: ∂s/∂N = (v − s n) / A, ∂s/∂v = n.
  const Eigen::Matrix3d d_area_vector =
      -rho * (slope * normal * (velocity - s * normal).transpose() +
              magnitude * Eigen::Matrix3d::Identity());
  const Eigen::Matrix3d d_velocity = -rho * slope * area_vector * normal.transpose();
  const Eigen::Matrix3d d_centroid = d_velocity / (3.0 * time_step);
  for (int i = 0; i < 3; ++i) {
    // ∂N/∂x_i = ½ [x_{i+2} − x_{i+1}]× (indices mod 3); the three sum to zero.
    const Eigen::Matrix3d d_corner = 0.5 * Skew(next.col((i + 2) % 3) - next.col((i + 1) % 3));
    drag.d_next.middleCols<3>(3 * i) = d_area_vector * d_corner + d_centroid;
    drag.d_now.middleCols<3>(3 * i) = -d_centroid;
  }
  return drag;
}

StatusOr<FluidDrag> FluidDrag::Create(const ReducedModel& model, const Eigen::Matrix3Xi& triangles,
                                      const Eigen::VectorXd& weights,
                                      const FluidDragOptions& options, double time_step) {
  std::string why;
  if (!options.IsValid(&why)) return Status::Error(why);
  std::ostringstream s;
  if (!(time_step > 0) || !std::isfinite(time_step)) {
    s << "FluidDrag: time_step = " << time_step << " must be positive";
  } else if (weights.size() != triangles.cols()) {
    s << "FluidDrag: " << weights.size() << " weights for " << triangles.cols() << " patches";
  } else if (triangles.size() > 0 &&
             (triangles.minCoeff() < 0 || triangles.maxCoeff() >= model.num_vertices())) {
    s << "FluidDrag: patch vertex indices span [" << triangles.minCoeff() << ", "
      << triangles.maxCoeff() << "], the model has " << model.num_vertices() << " vertices";
  } else if (weights.size() > 0 && (!(weights.minCoeff() >= 0) || !weights.allFinite())) {
    s << "FluidDrag: weights must be finite and ≥ 0 (min " << weights.minCoeff() << ")";
  }
  if (!s.str().empty()) return Status::Error(s.str());
  return FluidDrag(model, triangles, weights, options, time_step);
}

FluidDrag::FluidDrag(const ReducedModel& model, Eigen::Matrix3Xi triangles, Eigen::VectorXd weights,
                     const FluidDragOptions& options, double time_step)
    : model_(&model),
      triangles_(std::move(triangles)),
      weights_(std::move(weights)),
      options_(options),
      time_step_(time_step) {
  vertices_.assign(triangles_.data(), triangles_.data() + triangles_.size());
  std::sort(vertices_.begin(), vertices_.end());
  vertices_.erase(std::unique(vertices_.begin(), vertices_.end()), vertices_.end());
  slots_.resize(3, triangles_.cols());
  for (int k = 0; k < triangles_.cols(); ++k)
    for (int a = 0; a < 3; ++a)
      slots_(a, k) =
          static_cast<int>(std::lower_bound(vertices_.begin(), vertices_.end(), triangles_(a, k)) -
                           vertices_.begin());
}

std::unique_ptr<GeneralizedForce> FluidDrag::WithModel(const ReducedModel& model) const {
  CHECK_EQ(model.dof(), model_->dof());
  CHECK_EQ(model.num_vertices(), model_->num_vertices());
  auto copy = std::make_unique<FluidDrag>(*this);
  copy->model_ = &model;
  return copy;
}

std::unique_ptr<GeneralizedForce> FluidDrag::WithTimeStep(double time_step) const {
  CHECK_GT(time_step, 0.0);
  auto copy = std::make_unique<FluidDrag>(*this);
  copy->time_step_ = time_step;
  return copy;
}

Eigen::Matrix3d FluidDrag::Corners(const Eigen::Ref<const Eigen::Matrix3Xd>& positions,
                                   int k) const {
  Eigen::Matrix3d corners;
  for (int a = 0; a < 3; ++a) corners.col(a) = positions.col(slots_(a, k));
  return corners;
}

void FluidDrag::Evaluate(const Eigen::VectorXd& p_next, const Eigen::VectorXd& p_now,
                         Eigen::VectorXd* force, Eigen::MatrixXd* d_next,
                         Eigen::MatrixXd* d_now) const {
  // Per-thread scratch that keeps its storage from one call to the next: the vertex
  // evaluations hold one matrix per vertex, and the objective calls this for every frame of
  // every Levenberg–Marquardt iteration, from several threads.
  thread_local VertexEvaluation next, now;
  thread_local Eigen::Matrix3Xd vertex_forces;
  thread_local Eigen::MatrixXd curvature;
  model_->EvaluateVertices(p_next, vertices_, Derivatives::kFirst, &next);
  model_->EvaluateVertices(p_now, vertices_,
                           d_now != nullptr ? Derivatives::kFirst : Derivatives::kNone, &now);
  Accumulate(next, 0, now.positions, d_now != nullptr ? &now.jacobians : nullptr, force, d_next,
             d_now, &vertex_forces);
  if (d_next == nullptr || vertices_.empty()) return;
  // The curvature part Σ_j Σ_axis F_j,axis ∂²v_j,axis/∂p², one contraction.
  model_->ContractVertexHessians(p_next, vertices_, vertex_forces, &curvature, &next);
  *d_next += curvature;
}

void FluidDrag::EvaluateAtVertices(const VertexEvaluation& next, int offset,
                                   const Eigen::Matrix3Xd& now_positions, Eigen::VectorXd* force,
                                   Eigen::MatrixXd* first_order,
                                   Eigen::Matrix3Xd* vertex_forces) const {
  Accumulate(next, offset, now_positions, nullptr, force, first_order, nullptr, vertex_forces);
}

void FluidDrag::Accumulate(const VertexEvaluation& next, int offset,
                           const Eigen::Matrix3Xd& now_positions,
                           const std::vector<Eigen::Matrix3Xd>* now_jacobians,
                           Eigen::VectorXd* force, Eigen::MatrixXd* d_next,
                           Eigen::MatrixXd* d_now, Eigen::Matrix3Xd* vertex_forces) const {
  const int n = model_->dof();
  const int num_vertices = static_cast<int>(vertices_.size());
  CHECK_GE(offset, 0);
  CHECK_LE(offset + num_vertices, next.positions.cols());
  CHECK_EQ(next.jacobians.size(), static_cast<size_t>(next.positions.cols()))
      << "FluidDrag: `next` lacks first derivatives";
  CHECK_EQ(now_positions.cols(), num_vertices);
  CHECK(d_now == nullptr || now_jacobians != nullptr);
  const auto next_positions = next.positions.middleCols(offset, num_vertices);
  const auto next_jacobian = [&](int slot) -> const Eigen::Matrix3Xd& {
    return next.jacobians[offset + slot];
  };
  // The weighted drag of each patch, a third on each corner: Q = Σ_j (∂v_j/∂p)ᵀ F_j. The
  // Gauss–Newton-like part of its Jacobians, Σ_k w_k J̄_kᵀ (∂f_k/∂x) J with J̄_k = Σ_c J_c / 3
  // over the corners c, is gathered per corner vertex into 3 rows of `next_rows` / `now_rows`
  // (3 |vertices| × n) and ends as one product Jᵀ rows: one per patch cost a small matrix
  // product each, most of the drag's time in a replay step.
  vertex_forces->setZero(3, num_vertices);
  thread_local Eigen::MatrixXd next_rows, now_rows, jacobian;  // Storage kept between calls.
  thread_local Eigen::Matrix3Xd d_force;
  if (d_next != nullptr) next_rows.setZero(3 * num_vertices, n);
  if (d_now != nullptr) now_rows.setZero(3 * num_vertices, n);
  d_force.resize(3, n);
  // rows of patch k's corners += weight ∂f_k/∂p, from ∂f_k/∂(corners) and the corners' J.
  const auto gather = [&](int k, const Eigen::Matrix<double, 3, 9>& d_corners,
                          const auto& jacobian_of, double weight, Eigen::MatrixXd* rows) {
    d_force.setZero();
    for (int a = 0; a < 3; ++a)
      d_force.noalias() += d_corners.middleCols<3>(3 * a) * jacobian_of(slots_(a, k));
    for (int c = 0; c < 3; ++c) rows->middleRows<3>(3 * slots_(c, k)) += weight * d_force;
  };
  const auto now_jacobian = [&](int slot) -> const Eigen::Matrix3Xd& {
    return (*now_jacobians)[slot];
  };
  for (int k = 0; k < num_patches(); ++k) {
    if (weights_[k] == 0.0) continue;
    const PatchDrag drag = EvaluatePatchDrag(Corners(next_positions, k),
                                             Corners(now_positions, k), time_step_, options_);
    for (int a = 0; a < 3; ++a) vertex_forces->col(slots_(a, k)) += weights_[k] / 3.0 * drag.force;
    if (d_next != nullptr) gather(k, drag.d_next, next_jacobian, weights_[k] / 3.0, &next_rows);
    if (d_now != nullptr) gather(k, drag.d_now, now_jacobian, weights_[k] / 3.0, &now_rows);
  }
  force->setZero(n);
  if (num_vertices > 0 && (d_next != nullptr || d_now != nullptr)) {
    jacobian.resize(3 * num_vertices, n);  // J of every vertex, stacked
    for (int j = 0; j < num_vertices; ++j) jacobian.middleRows<3>(3 * j) = next_jacobian(j);
    if (d_next != nullptr) d_next->noalias() = jacobian.transpose() * next_rows;
    if (d_now != nullptr) d_now->noalias() = jacobian.transpose() * now_rows;
  } else {
    if (d_next != nullptr) d_next->setZero(n, n);
    if (d_now != nullptr) d_now->setZero(n, n);
  }
  for (int j = 0; j < num_vertices; ++j)
    force->noalias() += next_jacobian(j).transpose() * vertex_forces->col(j);
}

Eigen::Matrix3Xd FluidDrag::PatchForces(const Eigen::VectorXd& p_next,
                                        const Eigen::VectorXd& p_now) const {
  VertexEvaluation next, now;
  model_->EvaluateVertices(p_next, vertices_, Derivatives::kNone, &next);
  model_->EvaluateVertices(p_now, vertices_, Derivatives::kNone, &now);
  Eigen::Matrix3Xd forces(3, num_patches());
  for (int k = 0; k < num_patches(); ++k)
    forces.col(k) = EvaluatePatchDrag(Corners(next.positions, k), Corners(now.positions, k),
                                      time_step_, options_)
                        .force;
  return forces;
}

Eigen::MatrixXd FluidDrag::GeneralizedPatchForces(const Eigen::VectorXd& p_next,
                                                  const Eigen::VectorXd& p_now) const {
  VertexEvaluation next, now;
  model_->EvaluateVertices(p_next, vertices_, Derivatives::kFirst, &next);
  model_->EvaluateVertices(p_now, vertices_, Derivatives::kNone, &now);
  Eigen::MatrixXd forces(model_->dof(), num_patches());
  for (int k = 0; k < num_patches(); ++k) {
    const Eigen::Vector3d f = EvaluatePatchDrag(Corners(next.positions, k),
                                                Corners(now.positions, k), time_step_, options_)
                                  .force;
    forces.col(k).setZero();
    for (int a = 0; a < 3; ++a)
      forces.col(k).noalias() += next.jacobians[slots_(a, k)].transpose() * f / 3.0;
  }
  return forces;
}

}  // namespace deformplan

#include "solvers/step_potential.h"

#include <cmath>
#include <limits>
#include <utility>

#include <glog/logging.h>

namespace deformplan {
namespace {

// Kinetic vertices followed by the held contact vertices (and the external force's): one
// model evaluation for every sum.
std::vector<int> Joined(const std::vector<int>& kinetic, const std::vector<int>& contacts,
                        const std::vector<int>& external = {}) {
  std::vector<int> vertices = kinetic;
  vertices.insert(vertices.end(), contacts.begin(), contacts.end());
  vertices.insert(vertices.end(), external.begin(), external.end());
  return vertices;
}

}  // namespace

StepPotential::StepPotential(const ReducedModel& model, const KineticSum& kinetic,
                             double time_step, const Eigen::VectorXd& control,
                             const Eigen::VectorXd& current, const Eigen::VectorXd& previous,
                             const GeneralizedForce* external_force)
    : model_(model),
      kinetic_(kinetic),
      inv_h2_(1.0 / (time_step * time_step)),
      control_(control),
      current_(current),
      external_force_(external_force) {
  CHECK_GT(time_step, 0.0);
  CHECK_EQ(kinetic.weights.size(), static_cast<int>(kinetic.vertices.size()));
  CHECK_EQ(control.size(), model.num_modes());
  CHECK_EQ(current.size(), model.dof());
  CHECK_EQ(previous.size(), model.dof());
  VertexEvaluation now, before;
  model.EvaluateVertices(current, kinetic.vertices, Derivatives::kNone, &now);
  model.EvaluateVertices(previous, kinetic.vertices, Derivatives::kNone, &before);
  const int c = model.layout().c();
  predicted_ = 2.0 * (now.positions.colwise() - current.segment<3>(c)) -
               (before.positions.colwise() - previous.segment<3>(c));
  predicted_centre_ = 2.0 * current.segment<3>(c) - previous.segment<3>(c);
  const Eigen::VectorXd& masses = model.vertex_masses();
  for (size_t k = 0; k < kinetic.vertices.size(); ++k)
    rounding_force_ += kinetic.weights[k] * masses[kinetic.vertices[k]] * predicted_.col(k).norm();
  rounding_force_ += model.total_mass() * predicted_centre_.norm();
  rounding_force_ *= std::numeric_limits<double>::epsilon() * inv_h2_;
  if (external_force != nullptr) {
    VertexEvaluation at_current;
    model.EvaluateVertices(current, external_force->vertices(), Derivatives::kNone, &at_current);
    external_now_ = std::move(at_current.positions);
  }
}

double StepPotential::Energy(const Eigen::VectorXd& p, const HeldForces& held,
                             double* magnitude) const {
  const int num_kinetic = static_cast<int>(kinetic_.vertices.size());
  VertexEvaluation eval;
  model_.EvaluateVertices(p, Joined(kinetic_.vertices, held.vertices), Derivatives::kNone, &eval);
  const Eigen::VectorXd& masses = model_.vertex_masses();
  // The rounding error of |v − ṽ|² is 2 |v − ṽ| ε (|v| + |ṽ|): near the solution it is far
  // larger than ε |v − ṽ|², so `magnitude` carries it instead.
  const Eigen::Vector3d centre = p.segment<3>(model_.layout().c());
  const Eigen::Vector3d a_centre = centre - predicted_centre_;
  double kinetic = model_.total_mass() * a_centre.squaredNorm();
  double kinetic_magnitude =
      model_.total_mass() * a_centre.norm() * (centre.norm() + predicted_centre_.norm());
  for (int k = 0; k < num_kinetic; ++k) {
    const double wm = kinetic_.weights[k] * masses[kinetic_.vertices[k]];
    const Eigen::Vector3d y = eval.positions.col(k) - centre;
    const Eigen::Vector3d a = y - predicted_.col(k);
    kinetic += wm * a.squaredNorm();
    kinetic_magnitude += wm * a.norm() * (y.norm() + predicted_.col(k).norm());
  }
  kinetic *= 0.5 * inv_h2_;
  kinetic_magnitude *= inv_h2_;
  const double potential = model_.Potential(p, nullptr, nullptr);
  const double control = control_.dot(p.head(model_.num_modes()));
  double contact = 0, contact_magnitude = 0;
  for (size_t j = 0; j < held.vertices.size(); ++j) {
    const double work = held.forces.col(j).dot(eval.positions.col(num_kinetic + j));
    contact += work;
    contact_magnitude += std::abs(work);
  }
  if (magnitude != nullptr)
    *magnitude = kinetic_magnitude + std::abs(potential) + std::abs(control) + contact_magnitude;
  return kinetic + potential - control - contact;
}

void StepPotential::Gradient(const Eigen::VectorXd& p, const HeldForces& held,
                             Eigen::VectorXd* gradient, Eigen::MatrixXd* hessian,
                             Eigen::VectorXd* external) const {
  const int num_kinetic = static_cast<int>(kinetic_.vertices.size());
  const int num_held = static_cast<int>(held.vertices.size());
  const std::vector<int> vertices =
      Joined(kinetic_.vertices, held.vertices,
             external_force_ != nullptr ? external_force_->vertices() : std::vector<int>());
  VertexEvaluation eval;
  model_.EvaluateVertices(p, vertices, Derivatives::kFirst, &eval);
  Eigen::VectorXd& g = *gradient;
  model_.Potential(p, &g, hessian);
  g.head(model_.num_modes()) -= control_;

  // The centre of mass: M (c − c̃) / h², curvature M / h² I.
  const int c = model_.layout().c();
  const Eigen::Vector3d centre = p.segment<3>(c);
  const double m_h2 = model_.total_mass() * inv_h2_;
  g.segment<3>(c) += m_h2 * (centre - predicted_centre_);
  if (hessian != nullptr) hessian->block<3, 3>(c, c).diagonal().array() += m_h2;
  // The relative motion y_k = v_k − c (∂y_k/∂c = 0) and the curvature Σ_k Σ_a W_ka ∂²v_ka/∂p²
  // of every vertex sum (c enters v linearly; the external force's weights are −F, since g
  // subtracts Q), in one contraction: its cost is the model's element sum, not the vertices.
  Eigen::Matrix3Xd curvature_weights(3, vertices.size());
  const Eigen::VectorXd& masses = model_.vertex_masses();
  for (int k = 0; k < num_kinetic; ++k) {
    const double wm = kinetic_.weights[k] * masses[kinetic_.vertices[k]] * inv_h2_;
    const Eigen::Vector3d a = eval.positions.col(k) - centre - predicted_.col(k);
    Eigen::Matrix3Xd jacobian = eval.jacobians[k];
    jacobian.middleCols<3>(c).setZero();
    g.noalias() += wm * jacobian.transpose() * a;
    if (hessian == nullptr) continue;
    curvature_weights.col(k) = wm * a;
    hessian->noalias() += wm * jacobian.transpose() * jacobian;
  }
  for (int j = 0; j < num_held; ++j) {
    const Eigen::Vector3d f = held.forces.col(j);
    g.noalias() -= eval.jacobians[num_kinetic + j].transpose() * f;
    curvature_weights.col(num_kinetic + j) = -f;
  }
  Eigen::VectorXd q;
  Eigen::MatrixXd q_first_order;  // ∂Q/∂p without its curvature
  if (external_force_ != nullptr) {
    Eigen::Matrix3Xd vertex_forces;
    external_force_->EvaluateAtVertices(eval, num_kinetic + num_held, external_now_, &q,
                                        hessian != nullptr ? &q_first_order : nullptr,
                                        &vertex_forces);
    curvature_weights.rightCols(vertex_forces.cols()) = -vertex_forces;
  }
  if (hessian != nullptr && !vertices.empty()) {
    Eigen::MatrixXd curvature;
    model_.ContractVertexHessians(p, vertices, curvature_weights, &curvature, &eval);
    *hessian += curvature;
  }

  if (external_force_ == nullptr) {
    if (external != nullptr) *external = Eigen::VectorXd::Zero(p.size());
    return;
  }
  g -= q;
  if (hessian != nullptr) *hessian -= q_first_order;
  if (external != nullptr) *external = std::move(q);
}

Eigen::VectorXd StepPotential::ExternalForce(const Eigen::VectorXd& p) const {
  if (external_force_ == nullptr) return Eigen::VectorXd::Zero(model_.dof());
  VertexEvaluation eval;
  model_.EvaluateVertices(p, external_force_->vertices(), Derivatives::kFirst, &eval);
  Eigen::VectorXd q;
  Eigen::Matrix3Xd vertex_forces;
  external_force_->EvaluateAtVertices(eval, 0, external_now_, &q, nullptr, &vertex_forces);
  return q;
}

}  // namespace deformplan

#include "residuals/eom_residual.h"

#include <cmath>

#include <glog/logging.h>

namespace deformplan {

EomResidual::EomResidual(const ReducedModel& model, const EomWeights& weights,
                         EomFrameData frame, bool first_frame)
    : coefficients_(first_frame ? std::vector<double>{1.0, -1.0}
                                : std::vector<double>{1.0, -2.0, 1.0}),
      model_(model),
      weights_(weights),
      frame_(std::move(frame)) {
  const int n = model.dof(), r = model.num_modes();
  CHECK_GT(frame_.time_step, 0.0);
  CHECK_EQ(frame_.dmp_target.size(), r);
  CHECK_EQ(frame_.contact_forces.cols(), static_cast<int>(frame_.contact_vertices.size()));
  CHECK_EQ(weights.kinetic_weights.size(), static_cast<int>(weights.kinetic_vertices.size()));
  CHECK(weights.eom > 0 && weights.dmp > 0);
  CHECK_GT(weights.force_scale, 0.0);
  set_num_residuals(n);
  for (size_t b = 0; b < coefficients_.size(); ++b) mutable_parameter_block_sizes()->push_back(n);
  scale_.resize(n);
  scale_.head(r).setConstant(std::sqrt(weights.eom * weights.dmp / (weights.eom + weights.dmp)));
  scale_.tail(6).setConstant(std::sqrt(weights.eom));
  scale_ /= weights.force_scale;
  vertices_ = weights.kinetic_vertices;
  vertices_.insert(vertices_.end(), frame_.contact_vertices.begin(),
                   frame_.contact_vertices.end());
}

Eigen::VectorXd EomResidual::Force(double const* const* parameters) const {
  Eigen::VectorXd g(model_.dof());
  CHECK(Evaluate(parameters, g.data(), nullptr));
  g = g.cwiseQuotient(scale_);
  g.head(model_.num_modes()) += frame_.dmp_target;
  return g;
}

bool EomResidual::Evaluate(double const* const* parameters, double* residuals,
                           double** jacobians) const {
  const int n = model_.dof();
  const int num_kinetic = static_cast<int>(weights_.kinetic_vertices.size());
  const int num_blocks = static_cast<int>(coefficients_.size());
  const bool want_jacobians = jacobians != nullptr;
  const double inv_h2 = 1.0 / (frame_.time_step * frame_.time_step);

  // Per-thread scratch: its matrices keep their storage from one evaluation to the next, so
  // an evaluation allocates (almost) nothing; Ceres calls this from many threads at once.
  struct Scratch {
    std::vector<Eigen::VectorXd> points;
    std::vector<VertexEvaluation> eval;
    std::vector<Eigen::MatrixXd> d;  // ∂g/∂block.
    Eigen::MatrixXd weighted_next, stacked;  // 3K × n stacked kinetic Jacobians.
  };
  thread_local Scratch scratch;
  scratch.points.resize(num_blocks);
  scratch.eval.resize(num_blocks);
  scratch.d.resize(num_blocks);
  for (int b = 0; b < num_blocks; ++b)
    scratch.points[b] = Eigen::Map<const Eigen::VectorXd>(parameters[b], n);
  std::vector<VertexEvaluation>& eval = scratch.eval;
  std::vector<Eigen::MatrixXd>& d = scratch.d;
  const Eigen::VectorXd& next = scratch.points[0];

  // Frame i+1: kinetic and contact vertices (their curvature is contracted below).
  model_.EvaluateVertices(next, vertices_, Derivatives::kFirst, &eval[0]);
  for (int b = 1; b < num_blocks; ++b)
    model_.EvaluateVertices(scratch.points[b], weights_.kinetic_vertices,
                            want_jacobians ? Derivatives::kFirst : Derivatives::kNone, &eval[b]);

  Eigen::VectorXd potential_gradient;
  Eigen::MatrixXd potential_hessian;
  model_.Potential(next, &potential_gradient,
                   want_jacobians ? &potential_hessian : nullptr);

  Eigen::VectorXd g = potential_gradient;
  g.head(model_.num_modes()) -= frame_.dmp_target;
  if (want_jacobians) {
    d[0] = potential_hessian;
    for (int b = 1; b < num_blocks; ++b) d[b].setZero(n, n);
  }

  // The kinetic term split as docs/method.md §2 states it: the c-rows are M Δ²c / h² exactly,
  // and the u- and w-rows sum over the kinetic set with the relative positions y_k = v_k − c,
  // A_k − Δ²c = Δ²y_k, and ∂y_k/∂p (∂v_k/∂p with its c-columns zero). For the full sum with
  // Σ_j m_j x̂_j = 0 this is the same g; for a cubature subset it keeps the translational rows
  // exact, so no shape change can move the centre of mass without an external force.
  const int c0 = model_.layout().c();
  Eigen::Vector3d com_acceleration = Eigen::Vector3d::Zero();
  for (int b = 0; b < num_blocks; ++b)
    com_acceleration += coefficients_[b] * scratch.points[b].segment<3>(c0);
  const double mass_h2 = model_.total_mass() * inv_h2;
  g.segment<3>(c0) += mass_h2 * com_acceleration;
  if (want_jacobians)
    for (int b = 0; b < num_blocks; ++b)
      d[b].block<3, 3>(c0, c0).diagonal().array() += mass_h2 * coefficients_[b];

  // ∂/∂p_{i+1} of Σ_k J_kᵀ W_k with W_k held: Σ_k Σ_a W_ka ∂²v_ka/∂p², one contraction
  // (∂²y_k/∂p² = ∂²v_k/∂p², v being linear in c).
  Eigen::Matrix3Xd curvature_weights(3, vertices_.size());
  const Eigen::VectorXd& masses = model_.vertex_masses();
  // Σ_k w_k m_k (∂v_k/∂p)ᵀ Δ²y_k / h², whose c-rows are dropped below (∂y_k/∂c = 0).
  Eigen::VectorXd kinetic_force = Eigen::VectorXd::Zero(n);
  if (want_jacobians) scratch.weighted_next.resize(3 * num_kinetic, n);
  for (int k = 0; k < num_kinetic; ++k) {
    const double wm = weights_.kinetic_weights[k] * masses[weights_.kinetic_vertices[k]] * inv_h2;
    Eigen::Vector3d a = -com_acceleration;
    for (int b = 0; b < num_blocks; ++b) a += coefficients_[b] * eval[b].positions.col(k);
    const Eigen::Vector3d weighted = wm * a;
    kinetic_force.noalias() += eval[0].jacobians[k].transpose() * weighted;
    if (!want_jacobians) continue;
    // The curvature Σ_a (Δ²y_k)_a ∂²v_ka/∂p² (contracted below).
    curvature_weights.col(k) = weighted;
    scratch.weighted_next.middleRows<3>(3 * k) = wm * eval[0].jacobians[k];
  }
  kinetic_force.segment<3>(c0).setZero();
  g += kinetic_force;
  if (want_jacobians && num_kinetic > 0) {
    // ∂/∂p_b of Σ_k w_k m_k (∂y_k/∂p_{i+1})ᵀ Δ²y_k / h² through Δ²y_k: the Gauss–Newton part,
    // coefficient_b Σ_k w_k m_k (∂y_k/∂p_{i+1})ᵀ ∂y_k/∂p_b / h², one product of the stacked
    // 3K × n Jacobians per block.
    scratch.weighted_next.middleCols<3>(c0).setZero();
    for (int b = 0; b < num_blocks; ++b) {
      scratch.stacked.resize(3 * num_kinetic, n);
      for (int k = 0; k < num_kinetic; ++k)
        scratch.stacked.middleRows<3>(3 * k) = eval[b].jacobians[k];
      scratch.stacked.middleCols<3>(c0).setZero();
      d[b].noalias() += coefficients_[b] * scratch.weighted_next.transpose() * scratch.stacked;
    }
  }
  for (int c = 0; c < static_cast<int>(frame_.contact_vertices.size()); ++c) {
    const int e = num_kinetic + c;
    const Eigen::Vector3d f = frame_.contact_forces.col(c);
    g.noalias() -= eval[0].jacobians[e].transpose() * f;
    curvature_weights.col(e) = -f;
  }
  if (want_jacobians && !vertices_.empty()) {
    Eigen::MatrixXd curvature;
    model_.ContractVertexHessians(next, vertices_, curvature_weights, &curvature, &eval[0]);
    d[0] += curvature;
  }

  if (frame_.external_force != nullptr) {
    Eigen::VectorXd q;
    Eigen::MatrixXd d_next, d_now;
    frame_.external_force->Evaluate(next, scratch.points[1], &q,
                                    want_jacobians ? &d_next : nullptr,
                                    want_jacobians ? &d_now : nullptr);
    g -= q;
    if (want_jacobians) {
      d[0] -= d_next;
      d[1] -= d_now;
    }
  }

  Eigen::Map<Eigen::VectorXd>(residuals, n) = scale_.cwiseProduct(g);
  if (want_jacobians)
    for (int b = 0; b < num_blocks; ++b)
      if (jacobians[b] != nullptr)  // Ceres Jacobians are row-major residuals × block size.
        Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
            jacobians[b], n, n) = scale_.asDiagonal() * d[b];
  return true;
}

}  // namespace deformplan

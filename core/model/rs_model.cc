#include "core/model/rs_model.h"

#include <sstream>
#include <utility>

#include <glog/logging.h>

#include "core/math/rotation.h"
#include "core/model/modal_potential.h"
#include "core/model/rigid_motion.h"
#include "core/model/rs_coordinates.h"
#include "core/model/rs_exact_reconstruction.h"
#include "core/model/rs_fast_path.h"

namespace deformplan {

bool RsModelOptions::IsValid(std::string* why) const {
  if (!gravity.allFinite()) {
    std::ostringstream s;
    s << "RsModelOptions.gravity = (" << gravity.transpose() << ") is not finite";
    *why = s.str();
    return false;
  }
  return true;
}

StatusOr<std::unique_ptr<RsModel>> RsModel::Create(
    const FemModel& fem, const Eigen::MatrixXd& basis,
    std::unique_ptr<const RsReconstruction> reconstruction, const RsModelOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) return Status::Error(why);
  CHECK(reconstruction != nullptr);
  if (basis.rows() != 3 * fem.num_vertices() || basis.cols() != reconstruction->num_modes() ||
      reconstruction->num_vertices() != fem.num_vertices()) {
    std::ostringstream s;
    s << "RsModel: basis is " << basis.rows() << " × " << basis.cols() << " and the "
      << "reconstruction has r = " << reconstruction->num_modes() << ", V = "
      << reconstruction->num_vertices() << "; expected 3V × r with V = " << fem.num_vertices();
    return Status::Error(s.str());
  }
  std::unique_ptr<RsModel> model(new RsModel());
  model->reconstruction_ = std::move(reconstruction);
  model->masses_ = fem.vertex_masses;
  model->total_mass_ = fem.total_mass();
  model->stiffness_ = RsStiffness(fem, basis);
  model->options_ = options;
  return model;
}

StatusOr<std::unique_ptr<RsModel>> RsModel::CreateExact(const FemModel& fem,
                                                        const Eigen::MatrixXd& basis,
                                                        const RsModelOptions& options) {
  auto reconstruction = RsExactReconstruction::Create(fem, basis);
  if (!reconstruction.ok()) return reconstruction.status();
  return Create(fem, basis, std::move(reconstruction).value(), options);
}

StatusOr<std::unique_ptr<RsModel>> RsModel::CreateFast(const FemModel& fem,
                                                       const Eigen::MatrixXd& basis,
                                                       const Eigen::MatrixXd& subspace_basis,
                                                       const std::vector<int>& elements,
                                                       const Eigen::VectorXd& weights,
                                                       const RsModelOptions& options) {
  auto reconstruction = RsFastPath::Create(fem, basis, subspace_basis, elements, weights);
  if (!reconstruction.ok()) return reconstruction.status();
  return Create(fem, basis, std::move(reconstruction).value(), options);
}

void RsModel::EvaluateVertices(const Eigen::VectorXd& p, const std::vector<int>& vertices,
                               Derivatives derivatives, VertexEvaluation* out) const {
  CHECK_EQ(p.size(), dof());
  BodyShape shape;
  reconstruction_->EvaluateShape(p.head(num_modes()), vertices, derivatives, &shape);
  ApplyRigidMotion(shape, p, derivatives, out);
}

void RsModel::ContractVertexHessians(const Eigen::VectorXd& p, const std::vector<int>& vertices,
                                     const Eigen::Matrix3Xd& weights, Eigen::MatrixXd* out) const {
  CHECK_EQ(p.size(), dof());
  CHECK_EQ(weights.cols(), static_cast<Eigen::Index>(vertices.size()));
  const FrameLayout layout = this->layout();
  const int r = layout.r;
  RotationJet rotation;
  EvaluateRotation(p.segment<3>(layout.w()), 2, &rotation);
  BodyShape shape;
  reconstruction_->EvaluateShape(p.head(r), vertices, Derivatives::kFirst, &shape);
  out->setZero(dof(), dof());
  out->topLeftCorner(r, r) = reconstruction_->ContractShapeHessians(
      p.head(r), vertices, rotation.rotation.transpose() * weights);
  // ∂²v/∂u∂w_l = ∂R/∂w_l ∂x̂/∂u; ∂²v/∂w_l∂w_m = ∂²R/∂w_l∂w_m x̂, contracted through
  // M = Σ_k W_k x̂_kᵀ.
  Eigen::Matrix3d moment = Eigen::Matrix3d::Zero();
  for (size_t k = 0; k < vertices.size(); ++k) {
    moment.noalias() += weights.col(k) * shape.positions.col(k).transpose();
    for (int l = 0; l < 3; ++l)
      out->block(0, layout.w() + l, r, 1).noalias() +=
          shape.jacobians[k].transpose() * (rotation.first[l].transpose() * weights.col(k));
  }
  out->block(layout.w(), 0, 3, r) = out->block(0, layout.w(), r, 3).transpose();
  for (int l = 0; l < 3; ++l)
    for (int m = 0; m < 3; ++m)
      (*out)(layout.w() + l, layout.w() + m) = rotation.second[l][m].cwiseProduct(moment).sum();
}

double RsModel::Potential(const Eigen::VectorXd& p, Eigen::VectorXd* gradient,
                          Eigen::MatrixXd* hessian) const {
  return QuadraticModalPotential(stiffness_, total_mass_, options_.gravity, p, gradient, hessian);
}

}  // namespace deformplan

#include "core/model/rs_model.h"

#include <sstream>
#include <utility>

#include <glog/logging.h>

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
  // Per-thread scratch: the shape's per-vertex matrices keep their storage between calls.
  thread_local BodyShape shape;
  reconstruction_->EvaluateShape(p.head(num_modes()), vertices, derivatives, &shape);
  ApplyRigidMotion(shape, p, derivatives, out);
}

double RsModel::Potential(const Eigen::VectorXd& p, Eigen::VectorXd* gradient,
                          Eigen::MatrixXd* hessian) const {
  return QuadraticModalPotential(stiffness_, total_mass_, options_.gravity, p, gradient, hessian);
}

}  // namespace deformplan

#include "core/model/linear_modal_model.h"

#include <sstream>
#include <utility>

#include <glog/logging.h>

#include "core/math/centre_of_mass.h"
#include "core/model/modal_potential.h"
#include "core/model/rigid_motion.h"

namespace deformplan {

bool LinearModalModelOptions::IsValid(std::string* why) const {
  if (!gravity.allFinite()) {
    std::ostringstream s;
    s << "LinearModalModelOptions.gravity = (" << gravity.transpose() << ") is not finite";
    *why = s.str();
    return false;
  }
  return true;
}

StatusOr<std::unique_ptr<LinearModalModel>> LinearModalModel::Create(
    const Eigen::Matrix3Xd& rest, const Eigen::VectorXd& masses, const Eigen::MatrixXd& basis,
    const Eigen::VectorXd& stiffness, const LinearModalModelOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) return Status::Error(why);
  std::ostringstream s;
  if (rest.cols() == 0 || masses.size() != rest.cols()) {
    s << "LinearModalModel: masses has " << masses.size() << " entries for " << rest.cols()
      << " rest vertices";
  } else if ((masses.array() <= 0).any() || !masses.allFinite()) {
    s << "LinearModalModel: masses must be positive and finite (min " << masses.minCoeff() << ")";
  } else if (basis.rows() != 3 * rest.cols() || basis.cols() != stiffness.size()) {
    s << "LinearModalModel: basis is " << basis.rows() << " × " << basis.cols() << ", expected "
      << 3 * rest.cols() << " × " << stiffness.size() << " (3V × r)";
  } else if ((stiffness.array() < 0).any() || !stiffness.allFinite() || !basis.allFinite()) {
    s << "LinearModalModel: stiffness must be finite and ≥ 0 (min "
      << (stiffness.size() ? stiffness.minCoeff() : 0.0) << "), basis finite";
  }
  if (!s.str().empty()) return Status::Error(s.str());

  Eigen::Matrix3Xd centred = rest.colwise() - CentreOfMass(rest, masses);
  Eigen::MatrixXd centred_basis = basis;
  RemoveMassWeightedMean(masses, &centred_basis);
  return std::unique_ptr<LinearModalModel>(new LinearModalModel(
      std::move(centred), masses, std::move(centred_basis), stiffness, options));
}

LinearModalModel::LinearModalModel(Eigen::Matrix3Xd rest, Eigen::VectorXd masses,
                                   Eigen::MatrixXd basis, const Eigen::VectorXd& stiffness,
                                   const LinearModalModelOptions& options)
    : rest_(std::move(rest)),
      masses_(std::move(masses)),
      total_mass_(masses_.sum()),
      basis_(std::move(basis)),
      stiffness_(stiffness.asDiagonal()),
      options_(options) {}

void LinearModalModel::EvaluateVertices(const Eigen::VectorXd& p,
                                        const std::vector<int>& vertices,
                                        Derivatives derivatives, VertexEvaluation* out) const {
  const int r = num_modes();
  CHECK_EQ(p.size(), dof());
  const Eigen::VectorXd u = p.head(r);
  const int k = static_cast<int>(vertices.size());
  BodyShape shape;
  shape.positions.resize(3, k);
  if (derivatives != Derivatives::kNone) shape.jacobians.resize(k);
  for (int a = 0; a < k; ++a) {
    const int j = vertices[a];
    CHECK(j >= 0 && j < num_vertices()) << "vertex " << j;
    // A body without modes (r = 0) has an empty basis whose rows must not be addressed: an
    // offset into its null data is undefined behaviour (UBSan).
    if (r == 0) {
      shape.positions.col(a) = rest_.col(j);
      if (derivatives != Derivatives::kNone) shape.jacobians[a].resize(3, 0);
      continue;
    }
    const auto phi = basis_.middleRows(3 * j, 3);  // 3 × r
    shape.positions.col(a) = rest_.col(j) + phi * u;
    if (derivatives != Derivatives::kNone) shape.jacobians[a] = phi;
  }
  // The shape is linear in u: BodyShape::hessians stays empty.
  ApplyRigidMotion(shape, p, derivatives, out);
}

double LinearModalModel::Potential(const Eigen::VectorXd& p, Eigen::VectorXd* gradient,
                                   Eigen::MatrixXd* hessian) const {
  return QuadraticModalPotential(stiffness_, total_mass_, options_.gravity, p, gradient, hessian);
}

}  // namespace deformplan

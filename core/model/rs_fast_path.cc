#include "core/model/rs_fast_path.h"

#include <atomic>

#include <cmath>
#include <sstream>
#include <utility>

#include <glog/logging.h>

#include "core/math/centre_of_mass.h"

namespace deformplan {
namespace {

Status ValidateInput(const FemModel& fem, const Eigen::MatrixXd& rs_basis,
                     const Eigen::MatrixXd& subspace_basis, const std::vector<int>& elements,
                     const Eigen::VectorXd& weights) {
  std::ostringstream s;
  const int v = fem.num_vertices();
  if (rs_basis.rows() != 3 * v || !rs_basis.allFinite()) {
    s << "RsFastPath: rs_basis has " << rs_basis.rows() << " rows, expected 3V = " << 3 * v
      << " finite rows";
  } else if (subspace_basis.rows() != 3 * v || subspace_basis.cols() == 0 ||
             !subspace_basis.allFinite()) {
    s << "RsFastPath: subspace_basis is " << subspace_basis.rows() << " × "
      << subspace_basis.cols() << ", expected 3V = " << 3 * v << " finite rows, ≥ 1 column";
  } else if (static_cast<Eigen::Index>(elements.size()) != weights.size()) {
    s << "RsFastPath: " << elements.size() << " elements but " << weights.size() << " weights";
  } else {
    for (size_t k = 0; k < elements.size(); ++k) {
      if (elements[k] < 0 || elements[k] >= fem.num_tets()) {
        s << "RsFastPath: elements[" << k << "] = " << elements[k] << " is not in [0, "
          << fem.num_tets() << ")";
        break;
      }
      if (!(weights[k] > 0) || !std::isfinite(weights[k])) {
        s << "RsFastPath: weights[" << k << "] = " << weights[k] << " must be positive";
        break;
      }
    }
  }
  return s.str().empty() ? Status::Ok() : Status::Error(s.str());
}

// vec F ↦ vec(F − I).
void SubtractVecIdentity(Eigen::Matrix<double, 9, 1>* vec_f) {
  (*vec_f)[0] -= 1.0;
  (*vec_f)[4] -= 1.0;
  (*vec_f)[8] -= 1.0;
}

}  // namespace

StatusOr<std::unique_ptr<RsFastPath>> RsFastPath::Create(const FemModel& fem,
                                                         const Eigen::MatrixXd& rs_basis,
                                                         const Eigen::MatrixXd& subspace_basis,
                                                         const std::vector<int>& elements,
                                                         const Eigen::VectorXd& weights) {
  if (Status status = ValidateInput(fem, rs_basis, subspace_basis, elements, weights);
      !status.ok()) {
    return status;
  }
  std::unique_ptr<RsFastPath> out(new RsFastPath());
  out->num_modes_ = static_cast<int>(rs_basis.cols());
  out->rest_ = fem.mesh.rest.colwise() - CentreOfMass(fem.mesh.rest, fem.vertex_masses);
  Eigen::MatrixXd u = subspace_basis;
  RemoveMassWeightedMean(fem.vertex_masses, &u);
  const int m = static_cast<int>(u.cols());

  // Uᵀ L U = Σ_e V_e (G_e U_e)ᵀ (G_e U_e) over every element: the left side is exact, only the
  // right-hand element sum is approximated.
  Eigen::MatrixXd subspace_laplacian = Eigen::MatrixXd::Zero(m, m);
  for (int e = 0; e < fem.num_tets(); ++e) {
    const Eigen::Matrix<double, 9, Eigen::Dynamic> gu =
        fem.gradient_operators[e] * ElementBasis(fem.mesh, e, u);
    subspace_laplacian.noalias() += fem.element_volumes[e] * gu.transpose() * gu;
  }
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(subspace_laplacian);
  const Eigen::VectorXd pivots = ldlt.vectorD();
  if (ldlt.info() != Eigen::Success ||
      pivots.minCoeff() <= 1e-12 * pivots.cwiseAbs().maxCoeff()) {
    return Status::Error(
        "RsFastPath: Uᵀ L U is singular; subspace_basis has dependent columns or columns that "
        "are translations");
  }
  const Eigen::MatrixXd inverse_subspace_laplacian = ldlt.solve(Eigen::MatrixXd::Identity(m, m));

  if (elements.empty()) {
    out->elements_.resize(fem.num_tets());
    for (int e = 0; e < fem.num_tets(); ++e) out->elements_[e] = e;
    out->weights_ = Eigen::VectorXd::Ones(fem.num_tets());
  } else {
    out->elements_ = elements;
    out->weights_ = weights;
  }
  out->maps_.reserve(out->elements_.size());
  out->projections_.reserve(out->elements_.size());
  for (int e : out->elements_) {
    const ElementGradientOperator& g = fem.gradient_operators[e];
    out->maps_.push_back(MakeRsElementMap(g, ElementBasis(fem.mesh, e, rs_basis)));
    out->projections_.push_back(fem.element_volumes[e] * g * ElementBasis(fem.mesh, e, u));
  }
  out->stacked_maps_.resize(9 * static_cast<Eigen::Index>(out->elements_.size()), out->num_modes_);
  for (size_t k = 0; k < out->elements_.size(); ++k)
    out->stacked_maps_.middleRows<9>(9 * k) = out->maps_[k];
  out->stacked_projection_.resize(m, 9 * static_cast<Eigen::Index>(out->elements_.size()));
  for (size_t k = 0; k < out->elements_.size(); ++k)
    out->stacked_projection_.middleCols<9>(9 * k) =
        out->weights_[k] * inverse_subspace_laplacian * out->projections_[k].transpose();
  out->subspace_basis_ = std::move(u);
  return out;
}

void RsFastPath::ElementContributions(const Eigen::VectorXd& u,
                                      Eigen::MatrixXd* contributions) const {
  CHECK_EQ(u.size(), num_modes_);
  contributions->resize(subspace_dimension(), static_cast<Eigen::Index>(elements_.size()));
  RsElementJet jet;
  for (size_t k = 0; k < elements_.size(); ++k) {
    EvaluateRsElement(maps_[k], u, Derivatives::kNone, &jet);
    SubtractVecIdentity(&jet.deformation);
    contributions->col(k).noalias() = projections_[k].transpose() * jet.deformation;
  }
}

void RsFastPath::EvaluateSubspaceCoordinates(const Eigen::VectorXd& u, Derivatives derivatives,
                                             SubspaceJet* jet) const {
  const int r = num_modes_;
  CHECK_EQ(u.size(), r);
  const bool first = derivatives != Derivatives::kNone;
  const bool second = derivatives == Derivatives::kFirstAndSecond;
  const Eigen::Index rows = 9 * static_cast<Eigen::Index>(elements_.size());
  Eigen::VectorXd deformation(rows);
  Eigen::MatrixXd stacked_first(rows, first ? r : 0);
  Eigen::MatrixXd stacked_second(rows, second ? PackedSymmetricSize(r) : 0);
  RsElementJet element;
  for (size_t k = 0; k < elements_.size(); ++k) {
    EvaluateRsElement(maps_[k], u, derivatives, &element);
    SubtractVecIdentity(&element.deformation);
    deformation.segment<9>(9 * k) = element.deformation;
    if (first) stacked_first.middleRows<9>(9 * k) = element.first;
    if (second) stacked_second.middleRows<9>(9 * k) = element.second;
  }
  jet->z.noalias() = stacked_projection_ * deformation;
  if (first) jet->first.noalias() = stacked_projection_ * stacked_first;
  if (second) jet->second.noalias() = stacked_projection_ * stacked_second;
}

void RsFastPath::EvaluateShape(const Eigen::VectorXd& u, const std::vector<int>& vertices,
                               Derivatives derivatives, BodyShape* shape) const {
  // The residuals of one frame ask for a few vertices each at the same u, one after another;
  // the subspace jet dominates their cost and does not depend on the vertex, so each thread
  // keeps its last jet (keyed by this object's id, u and the derivative level).
  struct JetMemo {
    uint64_t owner = 0;
    Eigen::VectorXd u;
    Derivatives level = Derivatives::kNone;
    SubspaceJet jet;
  };
  thread_local JetMemo memo;
  if (memo.owner != id_ || static_cast<int>(memo.level) < static_cast<int>(derivatives) ||
      memo.u.size() != u.size() || memo.u != u) {
    EvaluateSubspaceCoordinates(u, derivatives, &memo.jet);
    memo.owner = id_;
    memo.u = u;
    memo.level = derivatives;
  }
  const SubspaceJet& jet = memo.jet;
  const int r = num_modes_;
  const bool first = derivatives != Derivatives::kNone;
  const bool second = derivatives == Derivatives::kFirstAndSecond;
  const int k = static_cast<int>(vertices.size());
  shape->positions.resize(3, k);
  // resize, not assign: a caller that reuses `shape` keeps its per-vertex storage.
  shape->jacobians.resize(first ? k : 0);
  shape->hessians.resize(second ? k : 0);
  // Vertex by vertex, so that a vertex's values do not depend on the others in the call (the
  // frame cache answers bit for bit as the model would); the 3 × m × r Jacobian product is
  // coefficient-wise, since the blocked GEMM repacked the jet for every vertex.
  for (int a = 0; a < k; ++a) {
    const int j = vertices[a];
    CHECK(j >= 0 && j < num_vertices()) << "vertex " << j;
    const auto basis_rows = subspace_basis_.middleRows<3>(3 * j);  // 3 × m
    // Coefficient-wise products: a general matrix product's set-up cost more than its
    // 3 × m × r arithmetic (half of a replay step's time), and each vertex's answer stays
    // independent of the others asked with it (a frame cache's answers equal the model's).
    shape->positions.col(a) = rest_.col(j) + basis_rows.lazyProduct(jet.z);
    if (first) shape->jacobians[a] = basis_rows.lazyProduct(jet.first);
    if (second) UnpackVertexHessian(basis_rows * jet.second, r, &shape->hessians[a]);
  }
}

Eigen::MatrixXd RsFastPath::ContractShapeHessians(const Eigen::VectorXd& u,
                                                  const std::vector<int>& vertices,
                                                  const Eigen::Matrix3Xd& weights) const {
  const int r = num_modes_;
  CHECK_EQ(u.size(), r);
  CHECK_EQ(weights.cols(), static_cast<Eigen::Index>(vertices.size()));
  Eigen::VectorXd nu = Eigen::VectorXd::Zero(subspace_dimension());
  for (size_t k = 0; k < vertices.size(); ++k) {
    const int j = vertices[k];
    CHECK(j >= 0 && j < num_vertices()) << "vertex " << j;
    nu.noalias() += subspace_basis_.middleRows<3>(3 * j).transpose() * weights.col(k);
  }
  // The coefficients of element k: (w_k (UᵀLU)⁻¹ P_kᵀ)ᵀ ν, all at once; then Σ_k B_kᵀ H_k as
  // one product of the stacked maps and factors (one GEMM instead of |T| small ones).
  const Eigen::VectorXd coefficients = stacked_projection_.transpose() * nu;
  Eigen::MatrixXd factors(stacked_maps_.rows(), r);
  for (size_t k = 0; k < elements_.size(); ++k)
    ContractedRsElementHessianFactor(maps_[k], u, coefficients.segment<9>(9 * k),
                                     factors.middleRows<9>(9 * k));
  Eigen::MatrixXd out(r, r);
  out.noalias() = stacked_maps_.transpose() * factors;
  return out;
}

uint64_t RsFastPath::NextId() {
  static std::atomic<uint64_t> next{1};
  return next++;
}

}  // namespace deformplan

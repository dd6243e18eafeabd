#include "core/fem/fem.h"

#include <cmath>
#include <sstream>

#include <Eigen/Dense>
#include <tbb/parallel_for.h>

namespace deformplan {
namespace {

// An element is degenerate when its volume is below this fraction of (longest edge)³; a
// regular tetrahedron has V ≈ 0.118 L³, so this only rejects numerically flat elements.
constexpr double kDegenerateRelativeVolume = 1e-10;

// G_e from Dm⁻¹: F_ij = Σ_k (x_{k+1} − x_0)_i Dm⁻¹_kj, with vec(F) index i + 3j and x_e index
// 3a + i for coordinate i of corner a.
ElementGradientOperator GradientOperator(const Eigen::Matrix3d& dm_inverse) {
  ElementGradientOperator g = ElementGradientOperator::Zero();
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      double corner0 = 0;
      for (int k = 0; k < 3; ++k) {
        g(i + 3 * j, 3 * (k + 1) + i) = dm_inverse(k, j);
        corner0 -= dm_inverse(k, j);
      }
      g(i + 3 * j, i) = corner0;
    }
  }
  return g;
}

// Checks the corner indices of every element; an error names the element and the index.
Status ValidateConnectivity(const TetMesh& mesh) {
  if (mesh.num_vertices() == 0 || mesh.num_tets() == 0) {
    std::ostringstream why;
    why << "fem: mesh has " << mesh.num_vertices() << " vertices and " << mesh.num_tets()
        << " tets; both must be positive";
    return Status::Error(why.str());
  }
  if (!mesh.rest.allFinite()) return Status::Error("fem: mesh.rest has non-finite coordinates");
  for (int t = 0; t < mesh.num_tets(); ++t) {
    for (int c = 0; c < 4; ++c) {
      const int v = mesh.tets(c, t);
      if (v < 0 || v >= mesh.num_vertices()) {
        std::ostringstream why;
        why << "fem: mesh.tets(" << c << ", " << t << ") = " << v << " is not a vertex index in [0, "
            << mesh.num_vertices() << ")";
        return Status::Error(why.str());
      }
    }
  }
  return Status::Ok();
}

}  // namespace

bool Material::IsValid(std::string* why) const {
  std::ostringstream message;
  if (!(youngs_modulus > 0) || !std::isfinite(youngs_modulus)) {
    message << "Material.youngs_modulus = " << youngs_modulus << " must be positive and finite";
  } else if (!(poisson_ratio > -1.0 && poisson_ratio < 0.5)) {
    message << "Material.poisson_ratio = " << poisson_ratio << " must lie in (-1, 0.5)";
  } else if (!(density > 0) || !std::isfinite(density)) {
    message << "Material.density = " << density << " must be positive and finite";
  } else {
    return true;
  }
  if (why != nullptr) *why = message.str();
  return false;
}

Eigen::Matrix<double, 9, 9> LinearElasticityMatrix(const Material& material) {
  // 2μ|sym H|² = μ (H:H + H:Hᵀ): identity plus the transposition permutation on vec(H).
  Eigen::Matrix<double, 9, 9> c = material.mu() * Eigen::Matrix<double, 9, 9>::Identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c(i + 3 * j, j + 3 * i) += material.mu();
  Eigen::Matrix<double, 9, 1> vec_identity = Eigen::Matrix<double, 9, 1>::Zero();
  vec_identity(0) = vec_identity(4) = vec_identity(8) = 1.0;
  c += material.lambda() * vec_identity * vec_identity.transpose();
  return c;
}

Eigen::Matrix<double, 12, 1> GatherElement(const TetMesh& mesh, int tet, const Eigen::VectorXd& field) {
  DCHECK_EQ(field.size(), 3 * mesh.num_vertices());
  Eigen::Matrix<double, 12, 1> element;
  for (int c = 0; c < 4; ++c) element.segment<3>(3 * c) = field.segment<3>(3 * mesh.tets(c, tet));
  return element;
}

Eigen::SparseMatrix<double> AssembleElementMatrices(const TetMesh& mesh,
                                                    const std::vector<ElementMatrix>& element_matrices) {
  CHECK_EQ(static_cast<int>(element_matrices.size()), mesh.num_tets());
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(element_matrices.size() * 144);
  for (int t = 0; t < mesh.num_tets(); ++t)
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            triplets.emplace_back(3 * mesh.tets(a, t) + i, 3 * mesh.tets(b, t) + j,
                                  element_matrices[t](3 * a + i, 3 * b + j));
  Eigen::SparseMatrix<double> assembled(3 * mesh.num_vertices(), 3 * mesh.num_vertices());
  assembled.setFromTriplets(triplets.begin(), triplets.end());
  return assembled;
}

StatusOr<FemModel> BuildFemModel(const TetMesh& mesh, const Material& material) {
  std::string why;
  if (!material.IsValid(&why)) return Status::Error("fem: " + why);
  if (Status status = ValidateConnectivity(mesh); !status.ok()) return status;

  FemModel model;
  model.mesh = mesh;
  model.material = material;
  const int num_tets = mesh.num_tets();
  const int num_vertices = mesh.num_vertices();
  model.element_volumes.resize(num_tets);
  model.gradient_operators.resize(num_tets);

  // Element geometry in parallel; the first bad element (lowest index) is reported.
  Eigen::VectorXd relative_volumes(num_tets);
  tbb::parallel_for(0, num_tets, [&](int t) {
    Eigen::Matrix3d dm;
    double longest_edge = 0;
    for (int k = 0; k < 3; ++k) {
      dm.col(k) = mesh.rest.col(mesh.tets(k + 1, t)) - mesh.rest.col(mesh.tets(0, t));
      for (int l = k + 1; l < 4; ++l)
        longest_edge = std::max(longest_edge,
                                (mesh.rest.col(mesh.tets(l, t)) - mesh.rest.col(mesh.tets(k, t))).norm());
    }
    const double volume = dm.determinant() / 6.0;
    model.element_volumes(t) = volume;
    relative_volumes(t) = longest_edge > 0 ? volume / std::pow(longest_edge, 3) : 0.0;
    if (relative_volumes(t) > kDegenerateRelativeVolume)
      model.gradient_operators[t] = GradientOperator(dm.inverse());
  });
  for (int t = 0; t < num_tets; ++t) {
    if (relative_volumes(t) <= kDegenerateRelativeVolume) {
      std::ostringstream message;
      message << "fem: tet " << t << " is " << (relative_volumes(t) < 0 ? "inverted" : "degenerate")
              << ": signed rest volume " << model.element_volumes(t) << " m³ ("
              << relative_volumes(t) << " × longest edge³, need > " << kDegenerateRelativeVolume
              << ")";
      return Status::Error(message.str());
    }
  }

  model.vertex_masses = Eigen::VectorXd::Zero(num_vertices);
  for (int t = 0; t < num_tets; ++t)
    for (int c = 0; c < 4; ++c)
      model.vertex_masses(mesh.tets(c, t)) += material.density * model.element_volumes(t) / 4.0;

  const Eigen::Matrix<double, 9, 9> elasticity = LinearElasticityMatrix(material);
  std::vector<ElementMatrix> element_stiffness(num_tets);
  tbb::parallel_for(0, num_tets, [&](int t) {
    const ElementGradientOperator& g = model.gradient_operators[t];
    element_stiffness[t] = model.element_volumes(t) * g.transpose() * elasticity * g;
  });
  model.stiffness = AssembleElementMatrices(mesh, element_stiffness);

  model.mass.resize(3 * num_vertices, 3 * num_vertices);
  model.mass.reserve(Eigen::VectorXi::Constant(3 * num_vertices, 1));
  for (int v = 0; v < num_vertices; ++v)
    for (int i = 0; i < 3; ++i) model.mass.insert(3 * v + i, 3 * v + i) = model.vertex_masses(v);
  model.mass.makeCompressed();
  return model;
}

}  // namespace deformplan

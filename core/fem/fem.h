// Linear-tetrahedron FEM of a body at rest: element operators, lumped masses, linear stiffness.
#ifndef DEFORMPLAN_CORE_FEM_FEM_H_
#define DEFORMPLAN_CORE_FEM_FEM_H_

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "core/base/status.h"
#include "core/mesh/tet_mesh.h"

namespace deformplan {

struct Material {
  double youngs_modulus = 1e5;  // E, Pa; > 0.
  double poisson_ratio = 0.4;   // ν, in (-1, 0.5).
  double density = 1000.0;      // ρ, kg/m³; > 0.

  // Lamé parameters.
  double mu() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
  double lambda() const {
    return youngs_modulus * poisson_ratio / ((1.0 + poisson_ratio) * (1.0 - 2.0 * poisson_ratio));
  }
  // False, with the offending field and value in *why, if a field is out of range.
  bool IsValid(std::string* why) const;
};

// Per-element deformation-gradient operator: vec(F_e) = G_e x_e, where x_e ∈ R^12 stacks the
// element's four corner positions (x0, x1, x2, x3) and vec is column-major, so
// F = [x1-x0, x2-x0, x3-x0] · Dm⁻¹ with Dm the same matrix at rest.
using ElementGradientOperator = Eigen::Matrix<double, 9, 12>;

// The 9 × 9 linear-elastic material matrix C acting on vec(H), H = F − I (column-major):
// ½ vec(H)ᵀ C vec(H) = μ |sym H|² + λ/2 tr(H)², the small-strain energy density.
Eigen::Matrix<double, 9, 9> LinearElasticityMatrix(const Material& material);

// 12 × 12 element matrix acting on the element's stacked corner vectors (see G_e).
using ElementMatrix = Eigen::Matrix<double, 12, 12>;

// The 12-vector of element `tet`'s four corner entries of a 3V field (xyz interleaved).
Eigen::Matrix<double, 12, 1> GatherElement(const TetMesh& mesh, int tet, const Eigen::VectorXd& field);

// Sums E element matrices into a 3V × 3V sparse matrix (xyz interleaved per vertex).
Eigen::SparseMatrix<double> AssembleElementMatrices(const TetMesh& mesh,
                                                    const std::vector<ElementMatrix>& element_matrices);

// The FEM discretization of one body. Immutable after BuildFemModel.
struct FemModel {
  TetMesh mesh;
  Material material;
  Eigen::VectorXd element_volumes;                        // E rest volumes, m³ (all > 0).
  Eigen::VectorXd vertex_masses;                          // V lumped masses (ρ V_e / 4 per corner), kg.
  std::vector<ElementGradientOperator> gradient_operators;  // E operators G_e.
  Eigen::SparseMatrix<double> stiffness;                  // 3V × 3V linear-elastic K (x, y, z interleaved per vertex).
  Eigen::SparseMatrix<double> mass;                       // 3V × 3V diagonal lumped M.

  int num_vertices() const { return mesh.num_vertices(); }
  int num_tets() const { return mesh.num_tets(); }
  double total_mass() const { return vertex_masses.sum(); }
  double total_volume() const { return element_volumes.sum(); }
};

// Builds the FEM model; fails (naming the element index and its signed volume) on a degenerate
// or inverted element, and on an invalid material.
StatusOr<FemModel> BuildFemModel(const TetMesh& mesh, const Material& material);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_FEM_FEM_H_

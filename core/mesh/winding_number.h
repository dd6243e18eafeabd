// Generalized winding number of a triangle surface: an inside test that tolerates holes,
// overlapping parts and self-intersections (Jacobson et al. 2013), evaluated hierarchically.
#ifndef DEFORMPLAN_CORE_MESH_WINDING_NUMBER_H_
#define DEFORMPLAN_CORE_MESH_WINDING_NUMBER_H_

#include <vector>

#include <Eigen/Core>

#include "core/mesh/surface_mesh.h"

namespace deformplan {

// w(q) = (1 / 4π) Σ_f Ω_f(q), Ω_f the signed solid angle of triangle f seen from q. It is 1
// inside a closed, outward-oriented surface, 0 outside, and varies smoothly (≈ the fraction
// of the view covered by the surface) near holes. Triangle clusters far from q are replaced
// by their dipole term Ω ≈ N·(p − q) / |p − q|³ (N = Σ area · unit normal, p the
// area-weighted centroid), as in Barill et al. 2018. A cluster of radius r counts as far when
// |p − q| > far_field_ratio · r. The error falls like ratio⁻²: on a sphere plus an open box,
// ratios 2, 3, 4, 6 gave max errors 0.035, 0.009, 0.004, 0.001 at 1, 2, 3, 5.5 times the cost
// of ratio 2. (Adding the next Taylor term, Σ a_f (c_f − p)ᵀ, made curved surfaces worse.)
class WindingNumber {
 public:
  // Copies what it needs from `surface`; far_field_ratio must exceed 1.
  explicit WindingNumber(const SurfaceMesh& surface, double far_field_ratio = 3.0);

  double Evaluate(const Eigen::Vector3d& q) const;
  // Winding numbers at the columns of `points` (3 × N), in parallel.
  Eigen::VectorXd Evaluate(const Eigen::Matrix3Xd& points) const;
  // The exact sum over all triangles, O(F) per query: the reference for tests.
  double EvaluateExact(const Eigen::Vector3d& q) const;

 private:
  struct Node {
    Eigen::Vector3d centroid;     // Area-weighted centroid of the node's triangles.
    Eigen::Vector3d area_vector;  // N = Σ area · unit normal = ½ Σ (b − a) × (c − a).
    double radius = 0;            // Max distance from centroid to a corner of its triangles.
    int begin = 0, end = 0;       // Range in triangles_.
    int left = -1, right = -1;    // Children, -1 for a leaf.
  };

  // Builds the subtree over triangles_[begin, end) and returns its node index.
  int Build(int begin, int end, Eigen::Matrix3Xd* centers);
  double SolidAngle(int triangle, const Eigen::Vector3d& q) const;

  double far_field_ratio_;
  std::vector<Eigen::Matrix3d> triangles_;  // Corners as columns, reordered by the tree.
  std::vector<Node> nodes_;                 // nodes_[0] is the root.
};

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MESH_WINDING_NUMBER_H_

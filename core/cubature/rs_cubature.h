// The RS fast path's element sum (core/model/rs_fast_path.h) as cubature training data: item k is
// element path.elements()[k], sample s a pose u_s, contribution g_k(u_s) ∈ R^m.
#ifndef DEFORMPLAN_CORE_CUBATURE_RS_CUBATURE_H_
#define DEFORMPLAN_CORE_CUBATURE_RS_CUBATURE_H_

#include <Eigen/Core>

#include "core/cubature/cubature.h"
#include "core/model/rs_fast_path.h"

namespace deformplan {

class ReconstructionCubatureSamples final : public CubatureSamples {
 public:
  // path: usually built with every element at weight 1, so the trained set approximates the
  // exact subspace sum; it must outlive this object. poses: r × S RS coordinates, one per column.
  ReconstructionCubatureSamples(const RsFastPath& path, Eigen::MatrixXd poses);

  int num_items() const override { return static_cast<int>(path_.elements().size()); }
  int num_samples() const override { return static_cast<int>(poses_.cols()); }
  int dimension() const override { return path_.subspace_dimension(); }
  void Contributions(int sample, Eigen::MatrixXd* contributions) const override;

 private:
  const RsFastPath& path_;
  Eigen::MatrixXd poses_;  // r × S
};

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_CUBATURE_RS_CUBATURE_H_

// The kinetic term of C_EOM as a cubature over vertices (docs/method.md §2, §6): item j is
// vertex j, a sample is a frame triple (p_{i−1}, p_i, p_{i+1}) of a reduced model, and
//   g_j = m_j (∂v_j/∂p_{i+1})ᵀ A_j,   A_j = v_j(p_{i+1}) − 2 v_j(p_i) + v_j(p_{i−1}) ∈ R^3,
// so Σ_j g_j ∈ R^n (n = r + 6) is the kinetic part of the frame's residual (times h²).
#ifndef DEFORMPLAN_CORE_CUBATURE_KINETIC_CUBATURE_H_
#define DEFORMPLAN_CORE_CUBATURE_KINETIC_CUBATURE_H_

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/cubature/cubature.h"
#include "core/model/reduced_model.h"
#include "core/base/status.h"

namespace deformplan {

class KineticCubatureSamples final : public CubatureSamples {
 public:
  // model: must outlive this object. triples: each n × 3, columns p_{i−1}, p_i, p_{i+1}.
  KineticCubatureSamples(const ReducedModel& model, std::vector<Eigen::MatrixXd> triples);

  int num_items() const override { return model_.num_vertices(); }
  int num_samples() const override { return static_cast<int>(triples_.size()); }
  int dimension() const override { return model_.dof(); }
  void Contributions(int sample, Eigen::MatrixXd* contributions) const override;

 private:
  const ReducedModel& model_;
  std::vector<Eigen::MatrixXd> triples_;
  std::vector<int> vertices_;  // 0, 1, …, V − 1.
};

// How training frames are drawn, as consecutive frames of a trajectory would be.
struct KineticFrameSampling {
  int num_samples = 40;      // S frame triples; ≥ 1.
  double modal_scale = 1.0;  // u ~ SampleModalCoordinates(frequencies, modal_scale); > 0.
  double translation = 1.0;  // c uniform in [−translation, translation]³, m; ≥ 0.
  double rotation = 1.0;     // w uniform in [−rotation, rotation]³, rad; ≥ 0.
  // Neighbours p_{i±1} = p_i ± δ with independent δ: step × (a fresh modal sample for u, a
  // fresh uniform draw for c and w). In (0, 1].
  double step = 0.1;
  uint64_t seed = 1;

  bool IsValid(std::string* why) const;
};

// S frame triples (n × 3 each) for a model with r = frequencies.size() modes; `frequencies`
// (r, positive) weight the modal amplitudes as in SampleModalCoordinates. Deterministic for a
// given seed.
StatusOr<std::vector<Eigen::MatrixXd>> SampleKineticFrames(const Eigen::VectorXd& frequencies,
                                                           const KineticFrameSampling& sampling);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_CUBATURE_KINETIC_CUBATURE_H_

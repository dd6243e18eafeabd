// The cubature sets a precomputed body stores (docs/method.md §6), trained with the one generic
// trainer (core/cubature/cubature.h) on poses from the modal-frequency Gaussian sampler:
//   "reconstruction"  elements; the RS fast path's sum Σ_e g_e(u) (core/cubature/rs_cubature.h),
//   "kinetic"         vertices; the mass-weighted sum of C_EOM, Σ_j m_j (∂v_j/∂p)ᵀ A_j
//                     (core/cubature/kinetic_cubature.h), through the fast RS model that uses the
//                     trained reconstruction set, as the optimizer will.
// The elastic RS potential needs no set: it is exactly ½ uᵀ K_RS u with a precomputed r × r
// K_RS, so its cost does not depend on the mesh.
#ifndef DEFORMPLAN_CORE_BODY_BODY_CUBATURE_H_
#define DEFORMPLAN_CORE_BODY_BODY_CUBATURE_H_

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/body/body.h"
#include "core/cubature/cubature.h"
#include "core/fem/fem.h"
#include "core/cubature/kinetic_cubature.h"
#include "core/base/status.h"

namespace deformplan {

inline constexpr char kReconstructionCubature[] = "reconstruction";
inline constexpr char kKineticCubature[] = "kinetic";

// Greedy NNLS scoring a random subset of candidates per step: much faster than the Lasso on
// 10⁴–10⁵ elements for a slightly larger set (measurements in core/cubature/cubature.h).
CubatureOptions DefaultBodyCubatureTrainer();

struct BodyCubatureOptions {
  // Tolerance, method and support bound, shared by both sets.
  CubatureOptions trainer = DefaultBodyCubatureTrainer();
  int training_samples = 40;  // Poses (frame triples for "kinetic") trained on; ≥ 1.
  int heldout_samples = 10;   // Poses the reported held-out error is measured on; ≥ 1.
  // Training pose amplitude: one σ of the softest mode moves its largest vertex by this
  // fraction of the bounding-box diagonal (stiffer modes get σ scaled by ω_1/ω_k). In (0, 1].
  double pose_amplitude = 0.1;
  // "kinetic" frames: p_{i±1} = p_i ± this fraction of a fresh pose (u), of the diagonal (c)
  // and of π (w); the rotations w themselves are uniform in [−π, π]³. In (0, 1].
  double frame_step = 0.1;
  // "kinetic": train on the u, c and w rows balanced (CubatureOptions::balance_blocks). Off,
  // the translation rows (Σ_j m_j A_j, the largest) dominate and a set of a dozen vertices
  // fits them while missing the deformation rows (test/benchmarks/cubature_sizes_benchmark.cc).
  bool balance_kinetic_blocks = true;
  uint64_t seed = 1;  // Held-out draws use seed + 1000.

  bool IsValid(std::string* why) const;
};

// What training one set gave, for summaries.
struct CubatureSetReport {
  std::string name;
  int num_items = 0;  // K candidates (elements or vertices).
  int num_selected = 0;
  double fraction = 0.0;
  double train_error = 0.0;
  double heldout_error = 0.0;
  bool reached_tolerance = false;
  CubatureMethod method = CubatureMethod::kGreedyNnls;
  double seconds = 0.0;  // Wall time of sampling and training.
};

// σ of the softest mode's training amplitude: its largest vertex moves pose_amplitude × the
// bounding-box diagonal of `rest` (3 × V). `modes`: 3V × r, column 0 the softest.
double TrainingModalScale(const Eigen::Matrix3Xd& rest, const Eigen::MatrixXd& modes,
                          double pose_amplitude);

// The "kinetic" frame sampling TrainBodyCubature uses: its training draws, or (heldout) its
// held-out draws. `options` must be valid.
KineticFrameSampling BodyKineticFrameSampling(const Eigen::Matrix3Xd& rest,
                                              const Eigen::MatrixXd& modes,
                                              const BodyCubatureOptions& options, bool heldout);

// Trains "reconstruction" then "kinetic" for a body with the 3V × r mass-orthonormal `modes`
// (eigenvalues: r, ascending, positive) and the 3V × m Euclidean `subspace` of the fast path.
// Errors: invalid options, a failed fast-path build, a failed training (messages name the set).
// `reports` (may be null) receives one entry per set, in the same order as the result.
StatusOr<std::vector<StoredCubature>> TrainBodyCubature(const FemModel& fem,
                                                        const Eigen::MatrixXd& modes,
                                                        const Eigen::VectorXd& eigenvalues,
                                                        const Eigen::MatrixXd& subspace,
                                                        const BodyCubatureOptions& options,
                                                        std::vector<CubatureSetReport>* reports);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_BODY_BODY_CUBATURE_H_

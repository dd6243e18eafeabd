// Cubature training (Eq. 4.15; docs/method.md §6): approximate a sum over K items (elements,
// vertices, surface patches) by a non-negative weighted sum over a small selected subset T,
//   Σ_{k=1..K} g_k(s) ≈ Σ_{k∈T} w_k g_k(s),  w_k > 0,  for every training sample s.
// One trainer serves every such sum (RS reconstruction, elastic force, kinetic term of C_EOM,
// fluid drag patches): the caller supplies the per-item contributions through CubatureSamples.
#ifndef DEFORMPLAN_CORE_CUBATURE_CUBATURE_H_
#define DEFORMPLAN_CORE_CUBATURE_CUBATURE_H_

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/base/status.h"

namespace deformplan {

// The training data: S samples; in sample s item k contributes g_k(s) ∈ R^d.
class CubatureSamples {
 public:
  virtual ~CubatureSamples() = default;
  virtual int num_items() const = 0;    // K
  virtual int num_samples() const = 0;  // S
  virtual int dimension() const = 0;    // d
  // Fills `contributions` (d × K; column k is g_k(s)) for sample s ∈ [0, S). The trainer
  // calls this from several threads at once with distinct outputs, so it must be thread-safe.
  virtual void Contributions(int sample, Eigen::MatrixXd* contributions) const = 0;
};

// Samples held in memory: one d × K matrix per sample. Handy for tests and small problems.
class DenseCubatureSamples : public CubatureSamples {
 public:
  // All matrices must have the same, non-empty shape (CHECKed).
  explicit DenseCubatureSamples(std::vector<Eigen::MatrixXd> samples);
  int num_items() const override { return static_cast<int>(samples_.front().cols()); }
  int num_samples() const override { return static_cast<int>(samples_.size()); }
  int dimension() const override { return static_cast<int>(samples_.front().rows()); }
  void Contributions(int sample, Eigen::MatrixXd* contributions) const override;

 private:
  std::vector<Eigen::MatrixXd> samples_;
};

// Another sample set with row i of every contribution multiplied by row_scales(i) (d), so
// that training on it weights the rows' errors. `samples` must outlive this object.
class RowScaledSamples final : public CubatureSamples {
 public:
  RowScaledSamples(const CubatureSamples& samples, Eigen::VectorXd row_scales);
  int num_items() const override { return samples_.num_items(); }
  int num_samples() const override { return samples_.num_samples(); }
  int dimension() const override { return samples_.dimension(); }
  void Contributions(int sample, Eigen::MatrixXd* contributions) const override;

 private:
  const CubatureSamples& samples_;
  Eigen::VectorXd row_scales_;
};

// A block of rows [begin, begin + size) of the contributions, e.g. the u, c or w rows of a
// generalized force p = [u; c; w].
struct RowBlock {
  int begin = 0;
  int size = 0;
};

// Row scales giving every block the same weight: the rows of block b get 1 / RMS_s |b_s|_b,
// the RMS over the samples of that block of the full sum b_s = Σ_k g_k(s). Without them the
// largest block (e.g. the translation rows of a kinetic or drag force, which sum masses or
// areas over the whole body) dominates the relative error the trainer fits, and a set that
// matches it can miss the other rows entirely. Rows outside every block keep scale 1. Errors
// on a block outside [0, d) and on a block whose full sums are all zero.
StatusOr<Eigen::VectorXd> BalancedRowScales(const CubatureSamples& samples,
                                            const std::vector<RowBlock>& blocks);

// The u, c and w rows of a generalized force on p = [u; c; w] (FrameLayout of
// core/model/reduced_model.h) with r modes; no u block when r = 0.
std::vector<RowBlock> FrameRowBlocks(int r);

// How the sparse support is searched for.
enum class CubatureMethod {
  // Iteratively reweighted non-negative Lasso along a decreasing λ path, NNLS refit on each
  // support; stops at the first (largest) λ whose refit meets the tolerance.
  kReweightedLasso,
  // Greedy NNLS (An, Kim, James 2008): add the item most correlated with the residual, refit
  // all weights by NNLS, repeat until the tolerance is met.
  kGreedyNnls,
  // Run both and keep the smaller support that meets the tolerance (else the lower error).
  kBestOfBoth,
};
// Choosing (test/benchmarks/cubature_benchmark.cc: 30 720 elements, d = 20, 100 training and
// 50 held-out poses, 2 shared cores): at tolerance 1e-2 the Lasso kept 153 elements (held-out
// error 1.00e-2) in 46 s, greedy NNLS 170 (1.40e-2) in 8 s; at 1e-3, 290 (1.36e-3) in 237 s
// versus 309 (1.93e-3) in 13 s. The Lasso spends its time in full correlation passes along the
// λ path: prefer kGreedyNnls (with greedy_candidates on huge K) when training time matters.

// "ReweightedLasso", "GreedyNnls" or "BestOfBoth".
const char* CubatureMethodName(CubatureMethod method);

struct CubatureOptions {
  CubatureMethod method = CubatureMethod::kBestOfBoth;
  // Target training error: RMS over samples of |Σ_all g − Σ_T w g| / |Σ_all g|. In (0, 1).
  double tolerance = 1e-2;
  // Upper bound on |T|; the search stops there even if the tolerance is not met. ≥ 1.
  int max_support = 1000;
  // Lasso: number of λ values tried, λ_t = λ_max · lambda_decay^t. ≥ 1.
  int max_lambda_steps = 40;
  // Lasso: ratio of consecutive λ values; closer to 1 finds sparser supports, slower. In (0, 1).
  double lambda_decay = 0.7;
  // Lasso: weighted solves per λ; the first is plain, later ones reweight the penalty of item k
  // to ε/(v_k + ε) (Candès, Wakin, Boyd 2008), v_k its column-normalized weight. ≥ 1.
  int reweighting_rounds = 3;
  // Lasso: ε of the reweighting, as a fraction of the mean non-zero v_k. > 0.
  double reweight_epsilon = 0.1;
  // Lasso: coordinate-descent sweeps per weighted solve. ≥ 1.
  int max_sweeps = 300;
  // Greedy: items scored per step, drawn at random without replacement (0 = all K, exact
  // greedy). Fewer is faster on very large K. ≥ 0.
  int greedy_candidates = 0;
  // Seeds the greedy candidate draws.
  uint64_t seed = 1;
  // Empty: fit the relative error of the whole vector Σ_k g_k. Else train (and measure the
  // held-out error) on the rows scaled by BalancedRowScales of the training samples, so each
  // block counts equally; e.g. FrameRowBlocks(r) for a generalized force on p = [u; c; w].
  std::vector<RowBlock> balance_blocks;

  bool IsValid(std::string* why) const;
};

struct CubatureResult {
  std::vector<int> indices;        // T, ascending item indices.
  Eigen::VectorXd weights;         // |T| weights, each > 0, in the order of `indices`.
  double fraction = 0.0;           // |T| / K.
  double train_error = 0.0;        // RMS relative error on the training samples.
  double heldout_error = 0.0;      // Same on the held-out samples (NaN when none were given).
  int iterations = 0;              // Outer iterations: λ steps × reweightings, or greedy steps.
  bool reached_tolerance = false;  // train_error ≤ options.tolerance.
  CubatureMethod method = CubatureMethod::kGreedyNnls;  // The method that produced T.
};

// Trains a cubature on `training`, then evaluates it on `heldout` (may be null; must have the
// same K and d). Errors: invalid options, mismatched sizes, a sample whose full sum is zero
// (its relative error is undefined; drop it). Memory: the training contributions are stored,
// 8·d·S·K bytes.
StatusOr<CubatureResult> TrainCubature(const CubatureSamples& training,
                                       const CubatureSamples* heldout,
                                       const CubatureOptions& options);

// RMS over the samples of |Σ_all g_k(s) − Σ_{k∈T} w_k g_k(s)| / |Σ_all g_k(s)|; `indices` and
// `weights` as in CubatureResult. Errors on a zero full sum or an index out of range.
StatusOr<double> CubatureRelativeError(const CubatureSamples& samples,
                                       const std::vector<int>& indices,
                                       const Eigen::VectorXd& weights);

// Training poses (An, Kim, James 2008): S reduced coordinate vectors u ~ N(0, diag(σ²)) with
// σ_k = scale · ω_min / ω_k, so the stiffest modes get the smallest amplitudes and the softest
// (ω_min; ω_1 when sorted) gets `scale`. `frequencies` (r) must be positive; scale > 0, S ≥ 1.
// Returns r × S, one pose per column; deterministic for a given seed.
StatusOr<Eigen::MatrixXd> SampleModalCoordinates(const Eigen::VectorXd& frequencies, double scale,
                                                 int num_samples, uint64_t seed);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_CUBATURE_CUBATURE_H_

// The DMP controller D(t; W) (Eq. 4.9, 4.10; docs/method.md §4): N neurons whose output is the
// control force q(t) ∈ R^r. After the spacetime optimization it drives forward simulation
// open-loop.
#ifndef DEFORMPLAN_CORE_CONTROL_DMP_H_
#define DEFORMPLAN_CORE_CONTROL_DMP_H_

#include <cstdint>
#include <string>

#include <Eigen/Core>

namespace deformplan {

enum class DmpKind {
  // D(t) = Σ_n β_n exp(α_n (cos(2π t/τ − μ_n) − 1)): τ-periodic gaits (swimming, crawling).
  kPeriodic,
  // D(t) = Σ_n β_n exp(−α_n (t/t_end − μ_n)²): one-shot motions (a jump) over [0, t_end].
  kNonPeriodic,
};

// The size and kind of a DMP; what is optimized lives in the flat parameter vector W.
struct DmpShape {
  DmpKind kind = DmpKind::kPeriodic;
  int num_neurons = 8;  // N ≥ 1.
  int num_outputs = 1;  // r ≥ 1, the number of deformation coordinates u driven by q.
  double t_end = 1.0;   // Non-periodic only: the time (s) that maps to the unit interval; > 0.

  // False, with the offending field and value in *why, if a field is out of range.
  bool IsValid(std::string* why) const;
};

// How Dmp::InitialParameters draws W (paper §4.3.3: uniform phases, small random α and β).
struct DmpInitOptions {
  double tau = 1.0;    // Periodic only: the initial period τ (s); > 0.
  double alpha = 1.0;  // Centre of the α_n draw; > 0. α ≈ 1 makes each neuron a broad bump.
  double alpha_spread = 0.1;  // α_n = alpha · exp(U(−spread, spread)); ≥ 0.
  double beta_scale = 1e-2;   // β_n entries ~ U(−scale, scale); ≥ 0.
  std::uint32_t seed = 0;     // Seed of the std::mt19937 that draws α and β.

  bool IsValid(std::string* why) const;
};

// Per-neuron values at one time t, and their derivatives, all N-vectors. dphi_dlog_tau is zero
// for a non-periodic DMP.
struct DmpBasis {
  Eigen::VectorXd phi;              // φ_n(t), so that D(t) = Σ_n β_n φ_n(t).
  Eigen::VectorXd dphi_dlog_alpha;  // ∂φ_n/∂(log α_n).
  Eigen::VectorXd dphi_dmu;         // ∂φ_n/∂μ_n.
  Eigen::VectorXd dphi_dlog_tau;    // ∂φ_n/∂(log τ).
  Eigen::VectorXd dphi_dt;          // ∂φ_n/∂t.
};

// Evaluates D(t; W) and its derivatives. Immutable, cheap to copy.
//
// Layout of W (num_parameters() = N (r + 2) + [1 if periodic]):
//   W[0, N)          a_n = log α_n   (α_n = exp(a_n) > 0 whatever L-BFGS does);
//   W[N, 2N)         μ_n             (periodic: phase, rad; non-periodic: centre in t/t_end);
//   W[2N, 2N + N r)  β, neuron-major: β_n = W[2N + n r, 2N + (n + 1) r) ∈ R^r, i.e. the
//                    r × N column-major matrix [β_0 … β_{N−1}];
//   W[2N + N r]      s = log τ       (periodic only; τ = exp(s) > 0).
// Derivatives are taken with respect to these packed entries; the chain rule to the natural
// parameters is ∂/∂α_n = (1/α_n) ∂/∂a_n and ∂/∂τ = (1/τ) ∂/∂s.
class Dmp {
 public:
  explicit Dmp(const DmpShape& shape);  // CHECKs shape.IsValid.

  const DmpShape& shape() const { return shape_; }
  DmpKind kind() const { return shape_.kind; }
  bool periodic() const { return shape_.kind == DmpKind::kPeriodic; }
  int num_neurons() const { return shape_.num_neurons; }
  int num_outputs() const { return shape_.num_outputs; }
  int num_parameters() const;

  // Offsets into W (see the layout above).
  int log_alpha_index(int n) const { return n; }
  int mu_index(int n) const { return num_neurons() + n; }
  int beta_index(int n) const { return 2 * num_neurons() + n * num_outputs(); }
  int log_tau_index() const;  // CHECKs periodic().

  double Tau(const Eigen::Ref<const Eigen::VectorXd>& w) const;  // CHECKs periodic().
  void SetTau(double tau, Eigen::VectorXd* w) const;             // CHECKs periodic(), tau > 0.

  // W with μ_n uniform in phase (periodic: 2πn/N; non-periodic: (n + ½)/N, uniform over
  // [0, t_end]) and α_n, β_n small random. CHECKs options.IsValid.
  Eigen::VectorXd InitialParameters(const DmpInitOptions& options) const;

  // φ_n(t) and its derivatives for every neuron.
  void EvaluateBasis(const Eigen::Ref<const Eigen::VectorXd>& w, double t, DmpBasis* basis) const;

  // D(t; W) ∈ R^r.
  Eigen::VectorXd Value(const Eigen::Ref<const Eigen::VectorXd>& w, double t) const;
  // ∂D/∂W: r × num_parameters().
  Eigen::MatrixXd Jacobian(const Eigen::Ref<const Eigen::VectorXd>& w, double t) const;
  // ∂D/∂t ∈ R^r.
  Eigen::VectorXd TimeDerivative(const Eigen::Ref<const Eigen::VectorXd>& w, double t) const;
  // gradient += (∂D/∂W)ᵀ v for v ∈ R^r, without forming the Jacobian: O(N r) per call, which is
  // what the W-step's gradient Σ_i −2 (∂D_i/∂W)ᵀ (q_i − D_i) needs.
  void AddJacobianTransposeProduct(const Eigen::Ref<const Eigen::VectorXd>& w, double t,
                                   const Eigen::Ref<const Eigen::VectorXd>& v,
                                   Eigen::Ref<Eigen::VectorXd> gradient) const;

  // The same two from a basis EvaluateBasis(w, t) already computed, for loops over frames that
  // need both (one basis evaluation per frame, and the basis buffers reused across frames).
  Eigen::VectorXd ValueFromBasis(const Eigen::Ref<const Eigen::VectorXd>& w,
                                 const DmpBasis& basis) const;
  void AddJacobianTransposeProduct(const Eigen::Ref<const Eigen::VectorXd>& w,
                                   const DmpBasis& basis,
                                   const Eigen::Ref<const Eigen::VectorXd>& v,
                                   Eigen::Ref<Eigen::VectorXd> gradient) const;

 private:
  // β as the r × N matrix [β_0 … β_{N−1}] viewed in place inside W.
  Eigen::Map<const Eigen::MatrixXd> Beta(const Eigen::Ref<const Eigen::VectorXd>& w) const;
  void CheckSize(const Eigen::Ref<const Eigen::VectorXd>& w) const;

  DmpShape shape_;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_CONTROL_DMP_H_

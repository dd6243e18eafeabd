#include "solvers/qcqp_solver.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "solvers/qcqp_cones.h"
#include "solvers/qcqp_kkt.h"

namespace deformplan {
namespace {

double InfNorm(const Eigen::VectorXd& v) { return v.size() > 0 ? v.cwiseAbs().maxCoeff() : 0.0; }

// A point of the homogeneous self-dual embedding: (x, s, z) / τ is the candidate solution;
// τ → 0 with κ > 0 means (x, s, z) tends to an infeasibility certificate.
struct Iterate {
  Eigen::VectorXd x, s, z;
  double tau = 1, kappa = 1;
};

// Residuals of the embedding (zero at a solution):
//   r_x = P x + Gᵀ z + q τ,  r_z = G x + s − h τ,  r_τ = xᵀPx / τ + qᵀx + hᵀz + κ.
struct Residuals {
  Eigen::VectorXd r_x, r_z, px, gtz, gx;
  double r_tau = 0, xpx = 0;
};

struct Direction {
  Eigen::VectorXd dx, ds, dz;
  double dtau = 0, dkappa = 0;
};

// Complementarity targets of one Newton step: s ∘ z → σμ e and τκ → σμ, with Mehrotra's
// second-order correction from the affine (σ = 0) direction when it is given.
struct CentralityTarget {
  double sigma = 0;
  const Direction* affine = nullptr;
};

class InteriorPointMethod {
 public:
  InteriorPointMethod(const ConeProgram& program, const QcqpSettings& settings)
      : program_(program),
        problem_(program.problem()),
        cone_(program.cone()),
        settings_(settings),
        scaling_(cone_),
        kkt_(program, settings.static_regularization) {}

  QcqpResult Solve(const QcqpWarmStart* warm_start) {
    std::optional<QcqpStatus> status = warm_start != nullptr ? WarmStart(*warm_start) : ColdStart();
    int iterations = 0;
    while (!status) {
      const Residuals r = ComputeResiduals();
      const double mu = BarrierParameter();
      VLOG(1) << "iteration " << iterations << ": |r_x| " << InfNorm(r.r_x) / it_.tau << ", |r_z| "
              << InfNorm(r.r_z) / it_.tau << ", mu " << mu << ", tau " << it_.tau << ", kappa "
              << it_.kappa << ", r_tau " << r.r_tau;
      status = CheckTermination(r);
      if (status) break;
      if (iterations == settings_.max_iterations) {
        status = QcqpStatus::kMaxIterations;
        break;
      }
      Direction direction;
      status = NewtonStep(r, mu, &direction);
      if (status) break;
      status = LineSearch(direction);
      ++iterations;
    }
    return MakeResult(*status, iterations);
  }

 private:
  // Starts from the least-squares point of the KKT system with W = I (its multiplier estimate
  // is −s̃), both moved into the cone's interior along e.
  std::optional<QcqpStatus> ColdStart() {
    const Eigen::VectorXd e = cone_.Identity();
    scaling_.Update(e, e);
    if (!kkt_.Factor(scaling_)) return QcqpStatus::kNumericalError;
    Eigen::VectorXd z_tilde;
    kkt_.Solve(scaling_, -problem_.gradient(), program_.h(), &it_.x, &z_tilde);
    it_.s = MoveInside(-z_tilde, 1.0);
    it_.z = MoveInside(z_tilde, 1.0);
    it_.tau = it_.kappa = 1;
    return std::nullopt;
  }

  // Starts from the previous forces and multipliers, moved warm_start_shift (relative) inside.
  std::optional<QcqpStatus> WarmStart(const QcqpWarmStart& warm) {
    it_.x = warm.forces;
    it_.s = MoveInside(program_.h() - program_.ApplyG(it_.x), settings_.warm_start_shift);
    it_.z = MoveInside(warm.conic_duals, settings_.warm_start_shift);
    it_.tau = 1;
    it_.kappa = std::max(it_.s.dot(it_.z) / cone_.degree(), 1e-12);
    return std::nullopt;
  }

  // u + t e with t the least shift that puts u on the cone, plus margin × max(1, |u|∞).
  Eigen::VectorXd MoveInside(const Eigen::VectorXd& u, double margin) const {
    if (cone_.dimension() == 0) return u;
    const double shift = std::max(0.0, cone_.BoundaryShift(u)) + margin * std::max(1.0, InfNorm(u));
    return u + shift * cone_.Identity();
  }

  Residuals ComputeResiduals() const {
    Residuals r;
    r.px = problem_.hessian().Times(it_.x);
    r.gtz = program_.ApplyGTranspose(it_.z);
    r.gx = program_.ApplyG(it_.x);
    r.xpx = it_.x.dot(r.px);
    r.r_x = r.px + r.gtz + it_.tau * problem_.gradient();
    r.r_z = r.gx + it_.s - it_.tau * program_.h();
    r.r_tau =
        r.xpx / it_.tau + problem_.gradient().dot(it_.x) + program_.h().dot(it_.z) + it_.kappa;
    return r;
  }

  // μ = (sᵀz + τκ) / (ν + 1): the average complementarity over the cone and the (τ, κ) pair.
  double BarrierParameter() const {
    return (it_.s.dot(it_.z) + it_.tau * it_.kappa) / (cone_.degree() + 1);
  }

  std::optional<QcqpStatus> CheckTermination(const Residuals& r) const {
    if (IsSolved(r)) return QcqpStatus::kSolved;
    if (IsPrimalInfeasible(r)) return QcqpStatus::kPrimalInfeasible;
    if (IsDualInfeasible(r)) return QcqpStatus::kDualInfeasible;
    return std::nullopt;
  }

  // Relative KKT residuals of (x, s, z) / τ.
  bool IsSolved(const Residuals& r) const {
    const double t = it_.tau;
    const double primal_scale =
        std::max({1.0, InfNorm(program_.h()), InfNorm(r.gx) / t, InfNorm(it_.s) / t});
    const double dual_scale =
        std::max({1.0, InfNorm(problem_.gradient()), InfNorm(r.px) / t, InfNorm(r.gtz) / t});
    const double primal_objective = 0.5 * r.xpx / (t * t) + problem_.gradient().dot(it_.x) / t;
    const double dual_objective = -0.5 * r.xpx / (t * t) - program_.h().dot(it_.z) / t;
    const double gap = std::abs(primal_objective - dual_objective);
    const double objective_scale =
        std::max(1.0, std::min(std::abs(primal_objective), std::abs(dual_objective)));
    return InfNorm(r.r_z) / t <= settings_.feasibility_tolerance * primal_scale &&
           InfNorm(r.r_x) / t <= settings_.feasibility_tolerance * dual_scale &&
           gap <= settings_.gap_tolerance * objective_scale;
  }

  // Farkas: z ∈ K with Gᵀz ≈ 0 and hᵀz < 0 means zᵀ(h − G x) ≥ 0 cannot hold for a small x.
  bool IsPrimalInfeasible(const Residuals& r) const {
    const double htz = program_.h().dot(it_.z);
    return htz < 0 && InfNorm(r.gtz) <= settings_.infeasibility_tolerance * -htz;
  }

  // A ray x with P x ≈ 0, G x + s ≈ 0 (s ∈ K: x is feasible direction) and qᵀx < 0.
  bool IsDualInfeasible(const Residuals& r) const {
    const double qtx = problem_.gradient().dot(it_.x);
    const double bound = settings_.infeasibility_tolerance * -qtx;
    return qtx < 0 && InfNorm(r.px) <= bound && InfNorm(r.gx + it_.s) <= bound;
  }

  // Mehrotra predictor-corrector: an affine direction, then the centered and corrected one.
  std::optional<QcqpStatus> NewtonStep(const Residuals& r, double mu, Direction* direction) {
    scaling_.Update(it_.s, it_.z);
    if (!kkt_.Factor(scaling_)) return QcqpStatus::kNumericalError;
    // The τ-column of the embedding: the KKT solution for right-hand side (−q, h).
    kkt_.Solve(scaling_, -problem_.gradient(), program_.h(), &dx_tau_, &dz_tau_);
    const Direction affine = SolveDirection(r, mu, CentralityTarget{});
    const double affine_step = std::min(1.0, MaxStep(affine));
    const double sigma = std::pow(1 - affine_step, 3);
    *direction = SolveDirection(r, mu, CentralityTarget{sigma, &affine});
    return std::nullopt;
  }

  // One Newton direction of the embedding for the current scaling and factorization:
  //   P dx + Gᵀdz + q dτ = −(1 − σ) r_x,   G dx + ds − h dτ = −(1 − σ) r_z,
  //   (2Px/τ + q)ᵀdx + hᵀdz − (xᵀPx/τ²) dτ + dκ = −(1 − σ) r_τ,
  //   λ ∘ (W dz + W⁻¹ ds) = −ξ,  κ dτ + τ dκ = −ξ_τ,
  // ξ = λ∘λ − σμe (+ (W⁻¹ds_a)∘(W dz_a)), ξ_τ = τκ − σμ (+ dτ_a dκ_a). Eliminating ds and dκ
  // leaves the KKT system, solved once more and combined with the τ-column.
  Direction SolveDirection(const Residuals& r, double mu, const CentralityTarget& target) const {
    const double keep = 1 - target.sigma;
    const Eigen::VectorXd& lambda = scaling_.lambda();
    Eigen::VectorXd xi = cone_.Product(lambda, lambda) - target.sigma * mu * cone_.Identity();
    double xi_tau = it_.tau * it_.kappa - target.sigma * mu;
    if (target.affine != nullptr) {
      const Direction& a = *target.affine;
      xi += cone_.Product(scaling_.ApplyWInverse(a.ds), scaling_.ApplyW(a.dz));
      xi_tau += a.dtau * a.dkappa;
    }
    const Eigen::VectorXd w_zeta = scaling_.ApplyW(cone_.SolveProduct(lambda, xi));

    Direction d;
    Eigen::VectorXd dx1, dz1;
    kkt_.Solve(scaling_, -keep * r.r_x, -keep * r.r_z + w_zeta, &dx1, &dz1);
    const Eigen::VectorXd tau_row = 2 * r.px / it_.tau + problem_.gradient();
    const Eigen::VectorXd& h = program_.h();
    // The τ-equation's coefficient is −|dx_τ − x/τ|²_P − |W dz_τ|² − κ/τ < 0: never singular.
    const double coefficient =
        tau_row.dot(dx_tau_) + h.dot(dz_tau_) - r.xpx / (it_.tau * it_.tau) - it_.kappa / it_.tau;
    d.dtau = (-keep * r.r_tau + xi_tau / it_.tau - tau_row.dot(dx1) - h.dot(dz1)) / coefficient;
    d.dx = dx1 + d.dtau * dx_tau_;
    d.dz = dz1 + d.dtau * dz_tau_;
    // From the primal residual equation rather than ds = −Wζ − W²dz (equal in exact
    // arithmetic): W is ill-conditioned near the solution and the latter loses feasibility.
    d.ds = -keep * r.r_z + d.dtau * h - program_.ApplyG(d.dx);
    d.dkappa = -(xi_tau + it_.kappa * d.dtau) / it_.tau;
    return d;
  }

  // The largest step keeping s, z in the cone and τ, κ positive.
  double MaxStep(const Direction& d) const {
    double step = std::min(cone_.MaxStep(it_.s, d.ds), cone_.MaxStep(it_.z, d.dz));
    if (d.dtau < 0) step = std::min(step, -it_.tau / d.dtau);
    if (d.dkappa < 0) step = std::min(step, -it_.kappa / d.dkappa);
    return step;
  }

  // Fraction-to-the-boundary step along the direction, kept strictly interior.
  std::optional<QcqpStatus> LineSearch(const Direction& d) {
    // Rounding can put a slack on (or past) the boundary once the precision is nearly
    // exhausted: then halve the step until the iterate is strictly interior again.
    for (double step = std::min(1.0, settings_.step_fraction * MaxStep(d));
         step >= settings_.min_step_length; step /= 2) {
      Iterate next = it_;
      next.x += step * d.dx;
      next.s += step * d.ds;
      next.z += step * d.dz;
      next.tau += step * d.dtau;
      next.kappa += step * d.dkappa;
      if (IsStrictlyInterior(next)) {
        it_ = std::move(next);
        return std::nullopt;
      }
    }
    return QcqpStatus::kNumericalError;
  }

  bool IsStrictlyInterior(const Iterate& it) const {
    const bool finite = it.x.allFinite() && it.s.allFinite() && it.z.allFinite() &&
                        std::isfinite(it.tau) && std::isfinite(it.kappa);
    return finite && it.tau > 0 && it.kappa > 0 &&
           (cone_.dimension() == 0 ||
            (cone_.BoundaryShift(it.s) < 0 && cone_.BoundaryShift(it.z) < 0));
  }

  QcqpResult MakeResult(QcqpStatus status, int iterations) const {
    QcqpResult result;
    result.status = status;
    result.iterations = iterations;
    const double t = it_.tau;
    result.forces = it_.x / t;
    result.conic_duals = it_.z / t;
    const int k = program_.num_contacts(), r = program_.rows_per_contact();
    const int m = problem_.num_linear_constraints();
    result.contact_duals.resize(3, k);
    for (int j = 0; j < k; ++j)
      result.contact_duals.col(j) =
          program_.contact_rows(j).transpose() * result.conic_duals.segment(r * j, r);
    result.linear_duals = result.conic_duals.tail(m);
    result.objective = problem_.Objective(result.forces);
    const Eigen::VectorXd slack = it_.s / t;
    result.primal_residual = InfNorm(program_.ApplyG(result.forces) + slack - program_.h());
    result.dual_residual = InfNorm(problem_.hessian().Times(result.forces) + problem_.gradient() +
                                   program_.ApplyGTranspose(result.conic_duals));
    const double dual_objective = -0.5 * result.forces.dot(problem_.hessian().Times(result.forces)) -
                                  program_.h().dot(result.conic_duals);
    result.duality_gap = std::abs(result.objective - dual_objective);
    return result;
  }

  const ConeProgram& program_;
  const QcqpProblem& problem_;
  const ProductCone& cone_;
  const QcqpSettings& settings_;
  NesterovToddScaling scaling_;
  KktSystem kkt_;
  Iterate it_;
  Eigen::VectorXd dx_tau_, dz_tau_;
};

std::vector<ContactRows> SecondOrderConeRows(const QcqpProblem& problem) {
  std::vector<ContactRows> rows(problem.num_contacts());
  for (int j = 0; j < problem.num_contacts(); ++j) {
    rows[j] = problem.ContactFrame(j);
    rows[j].row(0) *= problem.friction()[j];  // (μ n_jᵀ f_j, t_j1ᵀ f_j, t_j2ᵀ f_j) ∈ Q
  }
  return rows;
}

}  // namespace

const char* ToString(QcqpStatus status) {
  switch (status) {
    case QcqpStatus::kSolved:
      return "solved";
    case QcqpStatus::kMaxIterations:
      return "max iterations";
    case QcqpStatus::kPrimalInfeasible:
      return "primal infeasible";
    case QcqpStatus::kDualInfeasible:
      return "dual infeasible (unbounded)";
    case QcqpStatus::kNumericalError:
      return "numerical error";
  }
  LOG(FATAL) << "unknown QcqpStatus " << static_cast<int>(status);
  return "";
}

std::string QcqpResult::BriefReport() const {
  std::ostringstream s;
  s << "QCQP: " << ToString(status) << " after " << iterations << " iterations, objective "
    << objective << ", primal residual " << primal_residual << ", dual residual " << dual_residual
    << ", gap " << duality_gap;
  return s.str();
}

QcqpWarmStart QcqpWarmStart::FromResult(const QcqpResult& result) {
  return QcqpWarmStart{result.forces, result.conic_duals};
}

StatusOr<QcqpResult> SolveConeProgram(const ConeProgram& program, const QcqpSettings& settings,
                                      const QcqpWarmStart* warm_start) {
  if (std::string why; !settings.IsValid(&why)) return Status::Error(why);
  if (warm_start != nullptr) {
    const int n = program.problem().num_variables(), d = program.cone().dimension();
    if (warm_start->forces.size() != n || warm_start->conic_duals.size() != d ||
        !warm_start->forces.allFinite() || !warm_start->conic_duals.allFinite())
      return Status::Error("QcqpWarmStart: forces has " +
                           std::to_string(warm_start->forces.size()) + " entries and conic_duals " +
                           std::to_string(warm_start->conic_duals.size()) + ", expected " +
                           std::to_string(n) + " and " + std::to_string(d) + ", all finite");
  }
  return InteriorPointMethod(program, settings).Solve(warm_start);
}

StatusOr<QcqpResult> SolveQcqp(const QcqpProblem& problem, const QcqpSettings& settings,
                               const QcqpWarmStart* warm_start) {
  const ConeProgram program(problem, SecondOrderConeRows(problem), /*second_order=*/true);
  return SolveConeProgram(program, settings, warm_start);
}

}  // namespace deformplan

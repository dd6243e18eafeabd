#include "solvers/step_contacts.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <glog/logging.h>

#include "solvers/anderson_acceleration.h"
#include "solvers/contact_dual_newton.h"
#include "solvers/qcqp_problem.h"

namespace deformplan {
namespace {

// The dual's continuation (SolveContactDualByContinuation) for a contact solve's first
// problem: from this compliance (relative to the Delassus matrix's mean diagonal, like the
// regularization) down by this ratio per level.
constexpr double kFirstCompliance = 1e-3;
constexpr double kComplianceRatio = 10;

// Π_t x = x − n nᵀ x.
Eigen::Vector3d Tangential(const Eigen::Vector3d& x, const Eigen::Vector3d& n) {
  return x - n * n.dot(x);
}

}  // namespace

void GrowContacts(const ContactModel& world, const Eigen::VectorXd& p,
                  const Eigen::VectorXd& current, StepContactState* state) {
  VertexEvaluation at_p;
  world.model->EvaluateVertices(p, world.candidates, Derivatives::kNone, &at_p);
  std::vector<int>& vertices = state->held.vertices;
  const size_t before = vertices.size();
  for (size_t k = 0; k < world.candidates.size(); ++k) {
    const int v = world.candidates[k];
    if (std::find(vertices.begin(), vertices.end(), v) != vertices.end()) continue;
    if (world.environment->Query(at_p.positions.col(k), world.distance)) vertices.push_back(v);
  }
  if (vertices.size() == before) return;
  state->held.forces.conservativeResize(3, static_cast<Eigen::Index>(vertices.size()));
  state->held.forces.rightCols(vertices.size() - before).setZero();
  const std::vector<int> joined(vertices.begin() + static_cast<std::ptrdiff_t>(before),
                                vertices.end());
  VertexEvaluation at_current;
  world.model->EvaluateVertices(current, joined, Derivatives::kNone, &at_current);
  state->start_positions.conservativeResize(3, static_cast<Eigen::Index>(vertices.size()));
  state->start_positions.rightCols(joined.size()) = at_current.positions;
  state->slip.resize(vertices.size(), Eigen::Vector3d::Zero());
  state->warm_start.reset();
}

QcqpStatus SolveStepContacts(const ContactModel& world, const Eigen::VectorXd& p_bar,
                             const std::vector<int>& free,
                             const Eigen::VectorXd& gradient, const ModifiedHessian& hessian,
                             double force_tolerance, StepContactState* state,
                             Eigen::VectorXd* force_change) {
  const std::vector<int>& vertices = state->held.vertices;
  const int k = static_cast<int>(vertices.size());
  const int nf = static_cast<int>(free.size());
  CHECK_GT(k, 0);
  CHECK_EQ(state->start_positions.cols(), k);
  VertexEvaluation at_bar;
  world.model->EvaluateVertices(p_bar, vertices, Derivatives::kFirst, &at_bar);
  Eigen::MatrixXd b(3 * k, nf);   // B on the free coordinates.
  Eigen::VectorXd y_bar(3 * k);   // y at p̄.
  Eigen::Matrix3Xd normals(3, k);
  for (int j = 0; j < k; ++j) {
    const Eigen::Vector3d x = at_bar.positions.col(j);
    const std::optional<EnvironmentPoint> point = world.environment->Query(x);
    CHECK(point.has_value()) << "a contact without an environment";
    normals.col(j) = point->normal;
    for (int c = 0; c < nf; ++c) b.block<3, 1>(3 * j, c) = at_bar.jacobians[j].col(free[c]);
    y_bar.segment<3>(3 * j) =
        Tangential(x - state->start_positions.col(j), point->normal) +
        point->normal * point->signed_distance;
  }
  // A = B H̃⁻¹ Bᵀ = U Uᵀ with U = (L⁻¹ Bᵀ)ᵀ (3K × |free|, H̃ = L Lᵀ), plus the compliance:
  // symmetric by construction, and A f costs O(K |free|) through U. The QCQP still gets A
  // dense: its low-rank KKT path (Woodbury on the cone blocks, solvers/qcqp_kkt.h) was tried
  // here and loses digits, since with the tiny compliance the blocks of active contacts are
  // near singular; the letter T's replay then left one step NotConverged.
  const Eigen::MatrixXd u = hessian.HalfSolve(b.transpose()).transpose();
  const double mean_diagonal = u.squaredNorm() / (3 * k);  // of A without the compliance
  CHECK_GT(mean_diagonal, 0.0);
  const double compliance = world.regularization * mean_diagonal;
  const auto delassus_times = [&](const Eigen::VectorXd& f) -> Eigen::VectorXd {
    return u * (u.transpose() * f) + compliance * f;
  };
  // A ~ h²/M is tiny in SI units, while the QCQP's tolerances are relative to max(1, ·):
  // dividing the objective by A's mean diagonal (same minimizer) makes them bite on y.
  // Formed once, when the QCQP first needs it (the dual works on U).
  std::optional<Eigen::MatrixXd> delassus_cache;
  const auto scaled_delassus = [&]() -> const Eigen::MatrixXd& {
    if (!delassus_cache) {
      delassus_cache = u * u.transpose() / mean_diagonal;
      delassus_cache->diagonal().array() += world.regularization;
    }
    return *delassus_cache;
  };
  const Eigen::Map<const Eigen::VectorXd> f_bar(state->held.forces.data(), 3 * k);
  // B H̃⁻¹ g = U L⁻¹ g.
  const Eigen::VectorXd offset =
      y_bar - delassus_times(f_bar) - u * hessian.HalfSolve(gradient);

  // The De Saxcé shift σ_j = μ |y_t,j| on this linearization, a fixed point σ = G(σ) of
  // "solve the QCQP with shift σ, measure the slip": the plain iteration contracts only by a
  // constant factor per solve (≈ 0.86 on a sliding letter-T landing, so 40 Newton iterations
  // left the forces 1e-4 F from the fixed point), Anderson acceleration solves the sliding
  // (affine) regime in about K + 1 solves. It starts from the last iteration's slip and stops
  // when a solve moves Bᵀ f by at most `force_tolerance`.
  Eigen::VectorXd shift(k);
  for (int j = 0; j < k; ++j) shift[j] = world.friction * state->slip[j].norm();
  AndersonAcceleration anderson(world.shift_memory);
  std::optional<Eigen::VectorXd> last;  // The last solve's forces.
  Eigen::VectorXd next_shift(k);

  // The same scaled problem in its dual (solvers/contact_dual_newton.h): Ã = Ũ Ũᵀ + ε I
  // with Ũ = U / √d, ε = the regularization. Its stationarity residual x + Ũᵀf is the
  // generalized force error (Bᵀ = L Uᵀ) L √d (x + Ũᵀf), measured with W = √d L.
  bool use_dual = world.dual_iterations > 0 && world.regularization > 0;
  ContactDualProblem dual;
  Eigen::MatrixXd residual_weight;
  ContactDualPoint dual_point;
  if (use_dual) {
    const double root = std::sqrt(mean_diagonal);
    dual.factor = u / root;
    dual.normals = normals;
    dual.friction = world.friction;
    dual.compliance = world.regularization;
    residual_weight = root * hessian.HalfMultiply(Eigen::MatrixXd::Identity(nf, nf));
    // Exact stationarity for the held forces. (Least squares for U x − c ≈ ε f̄ instead,
    // tried: more solves failed, 295 against 67 on the letter T.)
    dual_point = (-dual.factor.transpose() * f_bar).cast<long double>();
  }
  for (int iteration = 0; iteration < world.max_shift_iterations; ++iteration) {
    Eigen::VectorXd shifted = offset;
    for (int j = 0; j < k; ++j) shifted.segment<3>(3 * j) += shift[j] * normals.col(j);
    std::optional<Eigen::VectorXd> forces;
    if (use_dual) {
      dual.offset = shifted / mean_diagonal;
      // The first solve starts from −Ũᵀf̄, far from its solution in the cones' arguments
      // (they are ~ε f̄ there): it follows the compliance down from kFirstCompliance. The
      // next ones start at the last shift's solution, where Newton converges directly.
      ContactDualResult solved =
          iteration == 0
              ? SolveContactDualByContinuation(dual, dual_point, residual_weight,
                                               world.dual_tolerance * force_tolerance,
                                               world.dual_iterations, kFirstCompliance,
                                               kComplianceRatio)
              : SolveContactDual(dual, dual_point, residual_weight,
                                 world.dual_tolerance * force_tolerance, world.dual_iterations);
      if (solved.converged) {
        ++state->solves;
        dual_point = std::move(solved.dual);
        forces = std::move(solved.forces);
      } else {
        use_dual = false;  // The QCQP takes this and the remaining solves.
      }
    }
    if (!forces) {
      StatusOr<QcqpProblem> problem =
          QcqpProblem::Create(QcqpHessian::Dense(scaled_delassus()), shifted / mean_diagonal,
                              normals, Eigen::VectorXd::Constant(k, world.friction));
      CHECK(problem.ok()) << problem.status().message();
      StatusOr<QcqpResult> solved = SolveQcqp(
          problem.value(), world.qcqp, state->warm_start ? &*state->warm_start : nullptr);
      CHECK(solved.ok()) << solved.status().message();
      ++state->solves;
      ++state->qcqp_solves;
      if (solved.value().status != QcqpStatus::kSolved) {
        if (!last) return solved.value().status;
        break;  // Keep the last solved shift; the Newton iterations go on from there.
      }
      state->warm_start = QcqpWarmStart::FromResult(solved.value());
      forces = std::move(solved.value().forces);
    }
    const double moved = last ? (b.transpose() * (*forces - *last)).lpNorm<Eigen::Infinity>()
                              : std::numeric_limits<double>::infinity();
    last = std::move(forces);
    if (moved <= force_tolerance) break;
    const Eigen::VectorXd y = delassus_times(*last) + offset;
    for (int j = 0; j < k; ++j)
      next_shift[j] = world.friction * Tangential(y.segment<3>(3 * j), normals.col(j)).norm();
    shift = anderson.Next(shift, next_shift).cwiseMax(0.0);  // A shift is a length, ≥ 0.
  }

  const Eigen::VectorXd& f = *last;
  *force_change = b.transpose() * (f - f_bar);
  const Eigen::VectorXd y = delassus_times(f) + offset;
  for (int j = 0; j < k; ++j) state->slip[j] = Tangential(y.segment<3>(3 * j), normals.col(j));
  state->held.forces = Eigen::Map<const Eigen::Matrix3Xd>(f.data(), 3, k);
  return QcqpStatus::kSolved;
}

}  // namespace deformplan

// Compares the interior-point QCQP solver with Ipopt, an independent solver, on random frames.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <cmath>
#include <random>

#include "solvers/qcqp_problem.h"
#include "solvers/qcqp_solver.h"
#include "test/testing/contact_test_problems.h"

namespace deformplan {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// The frame problem for Ipopt, with each cone in a smooth form: per contact j the constraints
// n_jᵀ f_j ≥ 0 and μ_j² (n_jᵀ f_j)² − |f_j − (n_jᵀ f_j) n_j|² = f_jᵀ Q_j f_j ≥ 0 with
// Q_j = (1 + μ_j²) n_j n_jᵀ − I; then the rows A f ≤ b. The Hessian is dense (lower triangle).
class FrictionConeNlp : public Ipopt::TNLP {
 public:
  explicit FrictionConeNlp(const QcqpProblem& problem) : problem_(problem) {}

  const Eigen::VectorXd& solution() const { return solution_; }
  bool succeeded() const { return succeeded_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = problem_.num_variables();
    m = 2 * problem_.num_contacts() + problem_.num_linear_constraints();
    nnz_jac_g = 6 * problem_.num_contacts() + problem_.num_linear_constraints() * n;
    nnz_h_lag = n * (n + 1) / 2;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = -kNoBound;
      x_u[i] = kNoBound;
    }
    const int k = problem_.num_contacts();
    for (Index i = 0; i < 2 * k; ++i) {
      g_l[i] = 0;
      g_u[i] = kNoBound;
    }
    for (Index i = 2 * k; i < m; ++i) {
      g_l[i] = -kNoBound;
      g_u[i] = problem_.linear_bounds()[i - 2 * k];
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    CHECK(init_x);
    Eigen::Map<Eigen::VectorXd> f(x, n);
    for (int j = 0; j < problem_.num_contacts(); ++j)
      f.segment<3>(3 * j) = problem_.normals().col(j);  // strictly inside every cone
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& obj_value) override {
    obj_value = problem_.Objective(Eigen::Map<const Eigen::VectorXd>(x, n));
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad_f) override {
    Eigen::Map<Eigen::VectorXd>(grad_f, n) =
        problem_.hessian().Times(Eigen::Map<const Eigen::VectorXd>(x, n)) + problem_.gradient();
    return true;
  }

  bool eval_g(Index n, const Number* x, bool, Index, Number* g) override {
    const Eigen::Map<const Eigen::VectorXd> f(x, n);
    const int k = problem_.num_contacts();
    for (int j = 0; j < k; ++j) {
      const Eigen::Vector3d fj = f.segment<3>(3 * j);
      g[2 * j] = problem_.normals().col(j).dot(fj);
      g[2 * j + 1] = fj.dot(ConeQuadric(j) * fj);
    }
    Eigen::Map<Eigen::VectorXd>(g + 2 * k, problem_.num_linear_constraints()) =
        problem_.linear_rows() * f;
    return true;
  }

  bool eval_jac_g(Index n, const Number* x, bool, Index, Index, Index* i_row, Index* j_col,
                  Number* values) override {
    const int k = problem_.num_contacts();
    Index entry = 0;
    for (int j = 0; j < k; ++j) {
      Eigen::Vector3d normal_row = problem_.normals().col(j), quadric_row;
      if (values != nullptr)
        quadric_row =
            2 * ConeQuadric(j) * Eigen::Map<const Eigen::VectorXd>(x, n).segment<3>(3 * j);
      for (int row = 0; row < 2; ++row)
        for (int c = 0; c < 3; ++c, ++entry) {
          if (values == nullptr) {
            i_row[entry] = 2 * j + row;
            j_col[entry] = 3 * j + c;
          } else {
            values[entry] = row == 0 ? normal_row[c] : quadric_row[c];
          }
        }
    }
    for (int i = 0; i < problem_.num_linear_constraints(); ++i)
      for (Index c = 0; c < n; ++c, ++entry) {
        if (values == nullptr) {
          i_row[entry] = 2 * k + i;
          j_col[entry] = c;
        } else {
          values[entry] = problem_.linear_rows()(i, c);
        }
      }
    return true;
  }

  bool eval_h(Index n, const Number*, bool, Number obj_factor, Index, const Number* lambda, bool,
              Index, Index* i_row, Index* j_col, Number* values) override {
    Eigen::MatrixXd hessian;
    if (values != nullptr) {
      hessian = obj_factor * problem_.hessian().ToDense();
      for (int j = 0; j < problem_.num_contacts(); ++j)
        hessian.block<3, 3>(3 * j, 3 * j) += 2 * lambda[2 * j + 1] * ConeQuadric(j);
    }
    Index entry = 0;
    for (Index r = 0; r < n; ++r)
      for (Index c = 0; c <= r; ++c, ++entry) {
        if (values == nullptr) {
          i_row[entry] = r;
          j_col[entry] = c;
        } else {
          values[entry] = hessian(r, c);
        }
      }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    succeeded_ = status == Ipopt::SUCCESS;
    solution_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  }

 private:
  static constexpr double kNoBound = 2e19;  // Ipopt's default infinity is 1e19

  Eigen::Matrix3d ConeQuadric(int j) const {
    const Eigen::Vector3d n = problem_.normals().col(j);
    const double mu = problem_.friction()[j];
    return (1 + mu * mu) * n * n.transpose() - Eigen::Matrix3d::Identity();
  }

  const QcqpProblem& problem_;
  Eigen::VectorXd solution_;
  bool succeeded_ = false;
};

Eigen::VectorXd SolveWithIpopt(const QcqpProblem& problem) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetNumericValue("tol", 1e-12);
  // Ipopt relaxes every bound by 1e-8 by default, which would move the solution by ~1e-6.
  app->Options()->SetNumericValue("bound_relax_factor", 0);
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("max_iter", 1000);
  CHECK_EQ(app->Initialize(), Ipopt::Solve_Succeeded);
  Ipopt::SmartPtr<FrictionConeNlp> nlp = new FrictionConeNlp(problem);
  app->OptimizeTNLP(nlp);
  CHECK(nlp->succeeded()) << "Ipopt did not converge";
  return nlp->solution();
}

void ExpectAgreementWithIpopt(bool bounded) {
  std::mt19937 rng(bounded ? 23 : 17);
  QcqpSettings settings;
  // Weakly active cones make f converge like gap / (smallest multiplier): tight tolerances.
  settings.feasibility_tolerance = 1e-12;
  settings.gap_tolerance = 1e-12;
  for (int trial = 0; trial < 6; ++trial) {
    const QcqpProblem problem = RandomContactFrame(2 + trial, bounded, &rng);
    const StatusOr<QcqpResult> ours = SolveQcqp(problem, settings);
    ASSERT_TRUE(ours.ok()) << ours.status().message();
    ASSERT_EQ(ours.value().status, QcqpStatus::kSolved) << ours.value().BriefReport();
    const Eigen::VectorXd reference = SolveWithIpopt(problem);
    const double scale = std::max(1.0, reference.cwiseAbs().maxCoeff());
    EXPECT_LE((ours.value().forces - reference).cwiseAbs().maxCoeff(), 1e-6 * scale)
        << "trial " << trial << "\nours   " << ours.value().forces.transpose() << "\nipopt  "
        << reference.transpose();
  }
}

TEST(QcqpIpopt, AgreesOnRandomFrames) { ExpectAgreementWithIpopt(/*bounded=*/false); }

TEST(QcqpIpopt, AgreesOnRandomFramesWithNormalForceBounds) {
  ExpectAgreementWithIpopt(/*bounded=*/true);
}

}  // namespace
}  // namespace deformplan

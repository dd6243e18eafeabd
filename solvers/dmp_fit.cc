#include "solvers/dmp_fit.h"

#include <sstream>

#include <ceres/first_order_function.h>
#include <Eigen/QR>
#include <glog/logging.h>

namespace deformplan {
namespace {

class DmpFitFunction final : public ceres::FirstOrderFunction {
 public:
  DmpFitFunction(const Dmp& dmp, const Eigen::MatrixXd& targets, const Eigen::VectorXd& times)
      : dmp_(dmp), targets_(targets), times_(times) {}

  bool Evaluate(const double* parameters, double* cost, double* gradient) const override {
    const Eigen::Map<const Eigen::VectorXd> w(parameters, dmp_.num_parameters());
    if (gradient == nullptr) {
      *cost = DmpFitCost(dmp_, targets_, times_, w, nullptr);
      return true;
    }
    Eigen::VectorXd g;
    *cost = DmpFitCost(dmp_, targets_, times_, w, &g);
    Eigen::Map<Eigen::VectorXd>(gradient, dmp_.num_parameters()) = g;
    return true;
  }
  int NumParameters() const override { return dmp_.num_parameters(); }

 private:
  const Dmp& dmp_;
  const Eigen::MatrixXd& targets_;
  const Eigen::VectorXd& times_;
};

}  // namespace

double DmpFitCost(const Dmp& dmp, const Eigen::MatrixXd& targets, const Eigen::VectorXd& times,
                  const Eigen::Ref<const Eigen::VectorXd>& w, Eigen::VectorXd* gradient) {
  CHECK_EQ(targets.rows(), times.size());
  CHECK_EQ(targets.cols(), dmp.num_outputs());
  if (gradient != nullptr) gradient->setZero(dmp.num_parameters());
  double cost = 0.0;
  DmpBasis basis;  // Reused across frames.
  Eigen::VectorXd residual(dmp.num_outputs());
  for (int i = 0; i < times.size(); ++i) {
    dmp.EvaluateBasis(w, times[i], &basis);
    residual = targets.row(i).transpose() - dmp.ValueFromBasis(w, basis);
    cost += residual.squaredNorm();
    // ∂|q_i − D_i|²/∂W = −2 (∂D_i/∂W)ᵀ (q_i − D_i).
    if (gradient != nullptr) dmp.AddJacobianTransposeProduct(w, basis, -2.0 * residual, *gradient);
  }
  return cost;
}

void SolveDmpOutputWeights(const Dmp& dmp, const Eigen::MatrixXd& targets,
                           const Eigen::VectorXd& times, Eigen::VectorXd* w) {
  CHECK_EQ(targets.rows(), times.size());
  CHECK_EQ(targets.cols(), dmp.num_outputs());
  CHECK_EQ(w->size(), dmp.num_parameters());
  const int n = dmp.num_neurons(), r = dmp.num_outputs();
  Eigen::MatrixXd basis_matrix(times.size(), n);  // Φ, T × N.
  DmpBasis basis;
  for (int i = 0; i < times.size(); ++i) {
    dmp.EvaluateBasis(*w, times[i], &basis);
    basis_matrix.row(i) = basis.phi.transpose();
  }
  const Eigen::MatrixXd beta_transpose =  // N × r.
      basis_matrix.completeOrthogonalDecomposition().solve(targets);
  for (int k = 0; k < n; ++k) w->segment(dmp.beta_index(k), r) = beta_transpose.row(k).transpose();
}

StatusOr<MinimizerSummary> FitDmp(const Dmp& dmp, const Eigen::MatrixXd& targets,
                                  const Eigen::VectorXd& times, const LbfgsOptions& options,
                                  Eigen::VectorXd* w) {
  CHECK(w != nullptr);
  std::ostringstream s;
  if (times.size() == 0) {
    s << "FitDmp: times is empty (need at least one target)";
  } else if (targets.rows() != times.size() || targets.cols() != dmp.num_outputs()) {
    s << "FitDmp: targets is " << targets.rows() << " x " << targets.cols() << ", expected "
      << times.size() << " x " << dmp.num_outputs() << " (times x DMP outputs)";
  } else if (w->size() != dmp.num_parameters()) {
    s << "FitDmp: w has " << w->size() << " entries, the DMP has " << dmp.num_parameters()
      << " parameters";
  } else {
    SolveDmpOutputWeights(dmp, targets, times, w);
    StatusOr<MinimizerSummary> summary =
        MinimizeLbfgs(DmpFitFunction(dmp, targets, times), options, w);
    if (summary.ok()) {
      SolveDmpOutputWeights(dmp, targets, times, w);
      summary.value().final_cost = DmpFitCost(dmp, targets, times, *w, nullptr);
    }
    return summary;
  }
  return Status::Error(s.str());
}

}  // namespace deformplan

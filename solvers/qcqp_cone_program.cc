#include "solvers/qcqp_cone_program.h"

#include <glog/logging.h>

#include <utility>

namespace deformplan {
namespace {

int RowsPerContact(const std::vector<ContactRows>& contact_rows) {
  return contact_rows.empty() ? 0 : static_cast<int>(contact_rows.front().rows());
}

}  // namespace

ConeProgram::ConeProgram(const QcqpProblem& problem, std::vector<ContactRows> contact_rows,
                         bool second_order)
    : problem_(problem),
      contact_rows_(std::move(contact_rows)),
      second_order_(second_order),
      rows_per_contact_(RowsPerContact(contact_rows_)),
      cone_(second_order ? num_contacts() : 0,
            (second_order ? 0 : num_contacts() * rows_per_contact_) +
                problem.num_linear_constraints()) {
  CHECK_EQ(num_contacts(), problem.num_contacts());
  for (const ContactRows& rows : contact_rows_) CHECK_EQ(rows.rows(), rows_per_contact_);
  if (second_order) CHECK(num_contacts() == 0 || rows_per_contact_ == 3);
  h_ = Eigen::VectorXd::Zero(cone_.dimension());
  h_.tail(problem.num_linear_constraints()) = problem.linear_bounds();
}

Eigen::VectorXd ConeProgram::ApplyG(const Eigen::VectorXd& x) const {
  Eigen::VectorXd out(cone_.dimension());
  const int r = rows_per_contact_;
  for (int j = 0; j < num_contacts(); ++j)
    out.segment(r * j, r).noalias() = -contact_rows_[j] * x.segment<3>(3 * j);
  out.tail(problem_.num_linear_constraints()).noalias() = problem_.linear_rows() * x;
  return out;
}

Eigen::VectorXd ConeProgram::ApplyGTranspose(const Eigen::VectorXd& z) const {
  Eigen::VectorXd out(problem_.num_variables());
  const int r = rows_per_contact_;
  for (int j = 0; j < num_contacts(); ++j)
    out.segment<3>(3 * j).noalias() = -contact_rows_[j].transpose() * z.segment(r * j, r);
  out.noalias() += problem_.linear_rows().transpose() * z.tail(problem_.num_linear_constraints());
  return out;
}

}  // namespace deformplan

#include "solvers/pyramid_qp_solver.h"

#include <cmath>
#include <vector>

#include "solvers/qcqp_cone_program.h"

namespace deformplan {
namespace {

// Row i of contact j: (μ cos(π/m) n − d_i)ᵀ f_j ≥ 0.
std::vector<ContactRows> PyramidRows(const QcqpProblem& problem, int num_sides) {
  std::vector<ContactRows> rows(problem.num_contacts());
  for (int j = 0; j < problem.num_contacts(); ++j) {
    const Eigen::Matrix3d frame = problem.ContactFrame(j);
    const double inscribed = problem.friction()[j] * std::cos(EIGEN_PI / num_sides);
    rows[j].resize(num_sides, 3);
    for (int i = 0; i < num_sides; ++i) {
      const double angle = (2 * i + 1) * EIGEN_PI / num_sides;
      rows[j].row(i) = inscribed * frame.row(0) - std::cos(angle) * frame.row(1) -
                       std::sin(angle) * frame.row(2);
    }
  }
  return rows;
}

}  // namespace

bool PyramidQpSettings::IsValid(std::string* why) const {
  if (num_sides < 3) {
    if (why != nullptr)
      *why = "PyramidQpSettings.num_sides = " + std::to_string(num_sides) + " must be >= 3";
    return false;
  }
  return interior_point.IsValid(why);
}

StatusOr<QcqpResult> SolvePyramidQp(const QcqpProblem& problem, const PyramidQpSettings& settings,
                                    const QcqpWarmStart* warm_start) {
  if (std::string why; !settings.IsValid(&why)) return Status::Error(why);
  const ConeProgram program(problem, PyramidRows(problem, settings.num_sides),
                            /*second_order=*/false);
  return SolveConeProgram(program, settings.interior_point, warm_start);
}

}  // namespace deformplan

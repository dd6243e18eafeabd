#include "solvers/slip_ratio.h"

#include <glog/logging.h>

namespace deformplan {

SlipFigures ComputeSlip(const std::vector<std::vector<LoadedContactStep>>& steps,
                        const std::vector<Eigen::Vector3d>& com) {
  SlipFigures figures;
  for (const std::vector<LoadedContactStep>& frame : steps) {
    double weighted = 0, total_force = 0;
    for (const LoadedContactStep& contact : frame) {
      const Eigen::Vector3d move = contact.after - contact.before;
      weighted += contact.force * (move - contact.normal.dot(move) * contact.normal).norm();
      total_force += contact.force;
    }
    if (total_force > 0) figures.slip_travel += weighted / total_force;
  }
  for (size_t i = 1; i < com.size(); ++i) figures.com_path += (com[i] - com[i - 1]).norm();
  if (figures.com_path > 0) figures.slip_ratio = figures.slip_travel / figures.com_path;
  return figures;
}

SlipFigures ComputeSlip(const PlanProblem& plan, const Trajectory& frames, const PlanState& state,
                        double loaded_force) {
  CHECK(plan.environment != nullptr);
  std::vector<std::vector<LoadedContactStep>> steps(state.contacts.size());
  for (size_t i = 0; i < state.contacts.size() && i < state.forces.size(); ++i) {
    std::vector<int> vertices, members;
    for (int c : state.contacts[i]) {
      if (state.forces[i].col(c).norm() <= loaded_force) continue;
      vertices.push_back(plan.contact_candidates[c]);
      members.push_back(c);
    }
    if (vertices.empty()) continue;
    VertexEvaluation before, after;
    plan.model->EvaluateVertices(frames.col(i), vertices, Derivatives::kNone, &before);
    plan.model->EvaluateVertices(frames.col(i + 1), vertices, Derivatives::kNone, &after);
    for (size_t k = 0; k < vertices.size(); ++k) {
      const std::optional<EnvironmentPoint> nearest = plan.environment->Query(after.positions.col(k));
      if (!nearest) continue;
      steps[i].push_back({before.positions.col(k), after.positions.col(k), nearest->normal,
                          state.forces[i].col(members[k]).norm()});
    }
  }
  std::vector<Eigen::Vector3d> com;
  for (int i = 0; i < frames.cols(); ++i) com.push_back(frames.col(i).segment<3>(plan.model->layout().c()));
  return ComputeSlip(steps, com);
}

}  // namespace deformplan

// The optimizer's contact forces as a CSV file (contact_forces.csv), for tools that draw them:
// one row per loaded (frame, vertex), "frame,vertex,f_x,f_y,f_z".
#ifndef DEFORMPLAN_SOLVERS_CONTACT_FORCES_CSV_H_
#define DEFORMPLAN_SOLVERS_CONTACT_FORCES_CSV_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/base/status.h"
#include "solvers/plan_problem.h"

namespace deformplan {

struct ContactForceRow {
  int frame = 0;   // The frame whose configuration the force acts at (i + 1 for forces[i]).
  int vertex = 0;  // Model (tet-mesh) vertex index.
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // N, world frame.
};

// The non-zero columns of `forces` (T entries of 3 × |contact_candidates|, PlanState::forces):
// forces[i] acts at v_j(p_{i+1}), so its rows carry frame i + 1.
std::string ContactForcesToCsv(const PlanProblem& plan, const ContactForces& forces);

// Parses contact_forces.csv for a body of `num_vertices` and frames 0..`last_frame`; the
// error names `source`, the line and the value.
StatusOr<std::vector<ContactForceRow>> ContactForcesFromCsv(const std::string& text,
                                                           int num_vertices, int last_frame,
                                                           const std::string& source);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_CONTACT_FORCES_CSV_H_

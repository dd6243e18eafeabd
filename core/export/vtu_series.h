// The animation as a ParaView series, as PolyFEM writes them: the simulation's tet mesh at
// frame i in vtu/frame_NNNN.vtu (XML unstructured grid; points at v_j(p_i), world, m) and
// animation.pvd, a collection listing every frame at its time t_i = i h, so ParaView's time
// slider plays the plan. Point fields: `displacement`, v_j(p_i) − v_j(p_0) (the motion since
// the first frame, m), and, when given, `contact_force` (N).
#ifndef DEFORMPLAN_CORE_EXPORT_VTU_SERIES_H_
#define DEFORMPLAN_CORE_EXPORT_VTU_SERIES_H_

#include <Eigen/Core>
#include <vector>

#include "core/base/status.h"
#include "core/export/export_files.h"
#include "core/mesh/tet_mesh.h"
#include "core/model/reduced_model.h"

namespace deformplan {

// `frames`: n × (T + 1), column i = p_i. `contact_forces`: empty, or T + 1 matrices of 3 × V
// (the force on each tet-mesh vertex in frame i, zero where nothing touches). Fails, naming
// the shapes, when `frames`, `mesh`, the model or `contact_forces` disagree, or h ≤ 0.
StatusOr<ExportFiles> AnimationToVtuSeries(const TetMesh& mesh, const ReducedModel& model,
                                           const Eigen::MatrixXd& frames, double time_step,
                                           const std::vector<Eigen::Matrix3Xd>& contact_forces);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_EXPORT_VTU_SERIES_H_

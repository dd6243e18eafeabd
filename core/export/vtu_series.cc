#include "core/export/vtu_series.h"

#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>

#include "core/mesh/vtk_export.h"

namespace deformplan {

StatusOr<ExportFiles> AnimationToVtuSeries(const TetMesh& mesh, const ReducedModel& model,
                                           const Eigen::MatrixXd& frames, double time_step,
                                           const std::vector<Eigen::Matrix3Xd>& contact_forces) {
  if (!(time_step > 0) || !std::isfinite(time_step))
    return Status::Error("VTU export: time step must be > 0 s, got " + std::to_string(time_step));
  if (frames.rows() != model.dof() || frames.cols() < 1)
    return Status::Error("VTU export: trajectory is " + std::to_string(frames.rows()) + " x " +
                         std::to_string(frames.cols()) + ", expected " +
                         std::to_string(model.dof()) + " x (at least 1 frame)");
  if (mesh.num_vertices() != model.num_vertices())
    return Status::Error("VTU export: the mesh has " + std::to_string(mesh.num_vertices()) +
                         " vertices but the model " + std::to_string(model.num_vertices()));
  if (!contact_forces.empty() && contact_forces.size() != static_cast<size_t>(frames.cols()))
    return Status::Error("VTU export: " + std::to_string(contact_forces.size()) +
                         " frames of contact forces for " + std::to_string(frames.cols()) +
                         " frames");

  std::vector<int> all(mesh.num_vertices());
  std::iota(all.begin(), all.end(), 0);
  ExportFiles files;
  std::ostringstream pvd;
  pvd.precision(std::numeric_limits<double>::max_digits10);
  pvd << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<Collection>\n";
  TetMesh posed = mesh;
  VertexEvaluation first, evaluation;
  model.EvaluateVertices(frames.col(0), all, Derivatives::kNone, &first);
  for (Eigen::Index i = 0; i < frames.cols(); ++i) {
    model.EvaluateVertices(frames.col(i), all, Derivatives::kNone, &evaluation);
    posed.rest = evaluation.positions;
    std::vector<VtkField> fields = {{"displacement", evaluation.positions - first.positions}};
    if (!contact_forces.empty()) fields.push_back({"contact_force", contact_forces[i]});
    const std::string path = "vtu/" + FrameStem(static_cast<int>(i)) + ".vtu";
    StatusOr<std::string> text = VtkText(path, posed, fields);
    if (!text.ok()) return text.status();
    files.push_back({path, std::move(text).value()});
    pvd << "<DataSet timestep=\"" << i * time_step << "\" group=\"\" part=\"0\" file=\"" << path
        << "\"/>\n";
  }
  pvd << "</Collection>\n</VTKFile>\n";
  files.push_back({"animation.pvd", pvd.str()});
  return files;
}

}  // namespace deformplan

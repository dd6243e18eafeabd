#include "solvers/plan_export.h"

#include <filesystem>
#include <sstream>
#include <utility>

#include <glog/logging.h>

#include "core/base/atomic_file.h"
#include "core/base/binary_io.h"
#include "core/base/output_folder.h"
#include "core/export/gltf_export.h"
#include "core/export/mesh_file_uvs.h"
#include "core/export/obj_sequence.h"
#include "core/export/report_page.h"
#include "core/export/surface_animation.h"
#include "core/export/vtu_series.h"

namespace deformplan {
namespace {

// Frame i's force on every tet-mesh vertex (3 × V, T + 1 frames): the contact force of frame
// i − 1's equations acts at v_j(p_i), so frame 0 carries none.
std::vector<Eigen::Matrix3Xd> VertexForces(const PlanProblem& plan, const ContactForces& forces) {
  std::vector<Eigen::Matrix3Xd> per_frame(plan.num_frames + 1,
                                          Eigen::Matrix3Xd::Zero(3, plan.model->num_vertices()));
  for (size_t i = 0; i < forces.size(); ++i)
    for (size_t k = 0; k < plan.contact_candidates.size(); ++k)
      per_frame[i + 1].col(plan.contact_candidates[k]) = forces[i].col(k);
  return per_frame;
}

// The file's text, or "" when it does not exist.
StatusOr<std::string> OptionalFile(const std::string& path) {
  if (!std::filesystem::exists(path)) return std::string();
  return ReadWholeFile(path);
}

StatusOr<std::string> Report(const PlanProblem& plan, const SurfaceAnimation& animation,
                             const SceneGeometry& geometry, const PlanExport& request) {
  StatusOr<std::string> gltf =
      AnimationToGltf(animation, geometry, plan.time_step, GltfContainer::kEmbedded);
  if (!gltf.ok()) return gltf.status();
  ReportPageInputs inputs;
  inputs.title = request.title;
  inputs.gltf = std::move(gltf).value();
  const std::string viewer = ReportViewerPath();
  if (!std::filesystem::exists(viewer))
    return Status::Error("report: the player bundle " + viewer +
                         " is missing; run tools/install_deps.sh (npm ci and npm run build in "
                         "tools/report)");
  StatusOr<std::string> script = ReadWholeFile(viewer);
  if (!script.ok()) return Status::Error("report: " + script.status().message());
  inputs.viewer_script = std::move(script).value();
  StatusOr<std::string> summary = OptionalFile(request.out + "/summary.json");
  if (!summary.ok()) return Status::Error("report: " + summary.status().message());
  inputs.summary_json = std::move(summary).value();
  const std::pair<const char*, const char*> plots[] = {
      {"plot_costs.svg", "Cost terms per outer iteration"},
      {"plot_controls.svg", "Control force over time"}};
  for (const auto& [name, caption] : plots) {
    StatusOr<std::string> svg = OptionalFile(request.out + "/" + name);
    if (!svg.ok()) return Status::Error("report: " + svg.status().message());
    if (!svg.value().empty()) inputs.plots.push_back({caption, std::move(svg).value()});
  }
  StatusOr<std::string> page = ReportPage(inputs);
  if (!page.ok()) return Status::Error(request.out + "/" + page.status().message());
  return page;
}

// The user's UVs on the render surface (core/export/mesh_file_uvs.h). Without them the export
// is the same minus TEXCOORD_0 / "vt"; a mesh file that is missing, changed since the body was
// made or no longer lines up is a warning on stderr, saying so, not a silent loss of the UVs.
void AttachSourceUvs(const Body& body, SurfaceAnimation* animation) {
  if (body.source_mesh.empty() || !body.embedding) return;
  StatusOr<bool> attached =
      AttachMeshFileUvs(body.source_mesh, body.source_mesh_checksum, animation);
  if (!attached.ok()) {
    LOG(WARNING) << "export: no UVs: " << attached.status().message();
  } else if (attached.value()) {
    LOG(INFO) << "export: UVs of " << body.source_mesh << " on " << animation->num_vertices()
              << " render vertices";
  } else {
    LOG(INFO) << "export: no UVs (" << body.source_mesh << " has none)";
  }
}

}  // namespace

StatusOr<std::set<ExportFormat>> ParseExportFormats(const std::string& list,
                                                    const std::string& flag) {
  std::set<ExportFormat> formats;
  std::istringstream items(list);
  for (std::string item; std::getline(items, item, ',');) {
    if (item == "glb") {
      formats.insert(ExportFormat::kGlb);
    } else if (item == "obj") {
      formats.insert(ExportFormat::kObj);
    } else if (item == "vtu") {
      formats.insert(ExportFormat::kVtu);
    } else if (item == "report") {
      formats.insert(ExportFormat::kReport);
    } else if (item == "all") {
      formats = {ExportFormat::kGlb, ExportFormat::kObj, ExportFormat::kVtu, ExportFormat::kReport};
    } else {
      return Status::Error(flag + "=" + list + ": '" + item +
                           "' is not one of glb, obj, vtu, report, all");
    }
  }
  if (formats.empty()) return Status::Error(flag + "=" + list + ": no format given");
  return formats;
}

std::string ReportViewerPath() { return DEFORMPLAN_REPORT_VIEWER_JS; }

Status ExportPlan(const PlanProblem& plan, const Body& body, const Trajectory& frames,
                  const std::set<ExportFormat>& formats, const PlanExport& request) {
  if (Status shape = CheckTrajectoryShape(plan, frames); !shape.ok()) return shape;
  StatusOr<SurfaceAnimation> animation = AnimateSurface(body, *plan.model, frames);
  if (!animation.ok()) return animation.status();
  AttachSourceUvs(body, &animation.value());
  const SceneGeometry geometry = MakeSceneGeometry(plan.environment, animation.value());

  ExportFiles files;
  if (formats.count(ExportFormat::kGlb)) {
    StatusOr<std::string> glb =
        AnimationToGltf(animation.value(), geometry, plan.time_step, GltfContainer::kBinary);
    if (!glb.ok()) return glb.status();
    files.push_back({"animation.glb", std::move(glb).value()});
  }
  if (formats.count(ExportFormat::kObj)) {
    for (auto& file : AnimationToObjSequence(animation.value(), geometry, plan.time_step))
      files.push_back(std::move(file));
  }
  if (formats.count(ExportFormat::kVtu)) {
    if (!request.forces.empty() && request.forces.size() != static_cast<size_t>(plan.num_frames))
      return Status::Error("VTU export: " + std::to_string(request.forces.size()) +
                           " frames of contact forces for a horizon of " +
                           std::to_string(plan.num_frames));
    const std::vector<Eigen::Matrix3Xd> forces = request.forces.empty()
                                                     ? std::vector<Eigen::Matrix3Xd>()
                                                     : VertexForces(plan, request.forces);
    StatusOr<ExportFiles> vtu =
        AnimationToVtuSeries(body.mesh, *plan.model, frames, plan.time_step, forces);
    if (!vtu.ok()) return vtu.status();
    for (auto& file : vtu.value()) files.push_back(std::move(file));
  }
  if (formats.count(ExportFormat::kReport)) {
    StatusOr<std::string> page = Report(plan, animation.value(), geometry, request);
    if (!page.ok()) return page.status();
    files.push_back({"report.html", std::move(page).value()});
  }

  if (Status folder = CreateOutputFolder(request.out); !folder.ok()) return folder;
  for (const char* sub : {"obj", "vtu"}) {
    const std::string prefix = std::string(sub) + "/";
    bool used = false;
    for (const auto& file : files) used = used || file.first.rfind(prefix, 0) == 0;
    if (!used) continue;
    if (Status folder = CreateOutputFolder(request.out + "/" + sub); !folder.ok()) return folder;
  }
  for (auto& file : files) file.first = request.out + "/" + file.first;
  return WriteFilesAtomically(files);
}

}  // namespace deformplan

// Exporting a plan for people to look at (deformplan_export, and deformplan_optimize
// --export): the render surface deformed through the body's reduced model at every frame and
// the environment, as glTF binary, an OBJ sequence, a VTU series and the report page. One
// call writes one all-or-nothing set of files.
#ifndef DEFORMPLAN_SOLVERS_PLAN_EXPORT_H_
#define DEFORMPLAN_SOLVERS_PLAN_EXPORT_H_

#include <set>
#include <string>
#include <vector>

#include "core/base/status.h"
#include "core/body/body.h"
#include "solvers/plan_problem.h"

namespace deformplan {

enum class ExportFormat {
  kGlb,     // animation.glb
  kObj,     // obj/frame_NNNN.obj, obj/environment.obj
  kVtu,     // vtu/frame_NNNN.vtu, animation.pvd
  kReport,  // report.html
};

// A comma-separated list of glb, obj, vtu, report, or all (every format). `flag` names the
// flag in the error, e.g. "--format".
StatusOr<std::set<ExportFormat>> ParseExportFormats(const std::string& list,
                                                    const std::string& flag);

// The path, fixed at configure time, of the report page's player bundle (tools/report).
std::string ReportViewerPath();

struct PlanExport {
  std::string out;    // The export folder (created with its parents if missing).
  std::string title;  // The report's heading, e.g. the scene file.
  // The optimizer's contact forces (PlanState::forces, T entries); empty when the plan's
  // trajectory came from a file, so the VTU series has no contact_force field.
  ContactForces forces;
};

// Writes the formats of `formats` for `frames` (n × (T + 1)) of `plan`, whose model is
// `body`'s. The report inlines out/summary.json, out/plot_costs.svg and
// out/plot_controls.svg when they exist. Everything is built in memory first, then written
// with WriteFilesAtomically: on any error no file of the set is replaced (the obj/ and vtu/
// folders may have been created). Errors name the format or the file.
Status ExportPlan(const PlanProblem& plan, const Body& body, const Trajectory& frames,
                  const std::set<ExportFormat>& formats, const PlanExport& request);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_PLAN_EXPORT_H_

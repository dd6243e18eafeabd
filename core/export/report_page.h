// report.html: one self-contained page (no server, no network) with the plan's animation played
// in three.js (orbit, pause, frame slider), the SVG plots and the summary table.
#ifndef DEFORMPLAN_CORE_EXPORT_REPORT_PAGE_H_
#define DEFORMPLAN_CORE_EXPORT_REPORT_PAGE_H_

#include <string>
#include <utility>
#include <vector>

#include "core/base/status.h"

namespace deformplan {

struct ReportPageInputs {
  std::string title;          // Shown as the heading, e.g. the scene file.
  std::string gltf;           // The animation as embedded glTF text (GltfContainer::kEmbedded).
  std::string viewer_script;  // The player bundle (tools/report: three.js and viewer.js).
  std::string summary_json;   // summary.json's text; empty: no table.
  // (caption, SVG text) of each plot, inlined in this order.
  std::vector<std::pair<std::string, std::string>> plots;
};

// The page's HTML. The glTF goes into a JSON script element (every '<' written as \u003c so
// no text can close it), the SVGs without their XML prolog. Fails when the viewer script is
// empty or contains "</script" (it could not be inlined), or when summary_json is not JSON
// (the message gives the parser's reason).
StatusOr<std::string> ReportPage(const ReportPageInputs& inputs);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_EXPORT_REPORT_PAGE_H_

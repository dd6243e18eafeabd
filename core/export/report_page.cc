#include "core/export/report_page.h"

#include <nlohmann/json.hpp>
#include <sstream>

#include "core/base/xml_text.h"

namespace deformplan {
namespace {

// JSON text safe inside <script type="application/json">: '<' only occurs inside JSON strings,
// where \u003c means the same character.
std::string EscapeJsonForScript(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (char c : json) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
}

// The SVG element itself: everything from "<svg" on (drops an XML prolog, comments and a
// DOCTYPE before it).
std::string SvgElement(const std::string& svg) {
  const size_t start = svg.find("<svg");
  return start == std::string::npos ? std::string() : svg.substr(start);
}

// One table row per leaf of the summary, keyed by its dotted path (cost.total, ...).
void SummaryRows(const nlohmann::ordered_json& value, const std::string& key, std::ostream* out) {
  if (value.is_object() && !value.empty()) {
    for (const auto& [name, child] : value.items())
      SummaryRows(child, key.empty() ? name : key + "." + name, out);
    return;
  }
  const std::string text = value.is_string() ? value.get<std::string>() : value.dump();
  *out << "<tr><th>" << EscapeXml(key) << "</th><td>" << EscapeXml(text) << "</td></tr>\n";
}

constexpr char kStyle[] = R"(
body { font-family: sans-serif; margin: 1.5em; color: #222; max-width: 1100px; }
#viewer { width: 100%; height: 520px; border: 1px solid #ccc; }
#viewer-controls { margin: 0.5em 0 1.5em; display: flex; gap: 1em; align-items: center; }
#frame { flex: 1; }
figure { margin: 1em 0; }
figure svg { max-width: 100%; height: auto; }
table { border-collapse: collapse; font-size: 0.9em; }
th, td { border: 1px solid #ddd; padding: 0.2em 0.6em; text-align: left; }
th { font-weight: normal; color: #555; }
)";

}  // namespace

StatusOr<std::string> ReportPage(const ReportPageInputs& inputs) {
  if (inputs.viewer_script.empty()) return Status::Error("report.html: the viewer script is empty");
  if (inputs.viewer_script.find("</script") != std::string::npos)
    return Status::Error(
        "report.html: the viewer script contains \"</script\" and cannot be "
        "inlined");
  std::ostringstream rows;
  if (!inputs.summary_json.empty()) {
    nlohmann::ordered_json summary = nlohmann::ordered_json::parse(inputs.summary_json, nullptr,
                                                                   /*allow_exceptions=*/false);
    if (summary.is_discarded()) return Status::Error("summary.json: not valid JSON");
    SummaryRows(summary, "", &rows);
  }

  std::ostringstream page;
  page << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       << "<title>deformplan: " << EscapeXml(inputs.title) << "</title>\n<style>" << kStyle
       << "</style>\n</head>\n<body>\n<h1>deformplan: " << EscapeXml(inputs.title) << "</h1>\n"
       << "<h2>Animation</h2>\n<div id=\"viewer\"></div>\n"
       << "<div id=\"viewer-controls\"><button id=\"play\">pause</button>"
       << "<input id=\"frame\" type=\"range\" min=\"0\" max=\"0\" step=\"1\" value=\"0\">"
       << "<span id=\"frame-label\"></span></div>\n"
       << "<p>Drag to orbit, scroll to zoom, right-drag to pan.</p>\n";
  if (!inputs.plots.empty()) {
    page << "<h2>Plots</h2>\n";
    for (const auto& [caption, svg] : inputs.plots)
      page << "<figure>" << SvgElement(svg) << "<figcaption>" << EscapeXml(caption)
           << "</figcaption></figure>\n";
  }
  if (!inputs.summary_json.empty())
    page << "<h2>Summary</h2>\n<table>\n" << rows.str() << "</table>\n";
  page << "<script id=\"deformplan-gltf\" type=\"application/json\">"
       << EscapeJsonForScript(inputs.gltf) << "</script>\n<script>" << inputs.viewer_script
       << "</script>\n</body>\n</html>\n";
  return page.str();
}

}  // namespace deformplan

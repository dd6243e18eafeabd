#include "core/study/study_gather.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/base/binary_io.h"
#include "core/base/xml_text.h"
#include "core/scene/strict_json.h"

namespace deformplan {
namespace {

using Json = nlohmann::ordered_json;
// A run's figures: dotted path → the value as CSV text, plus the numbers for ranking.
struct Figures {
  std::map<std::string, std::string> text;
  std::map<std::string, double> number;
};

std::string NumberText(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

void Flatten(const Json& node, const std::string& path, std::vector<std::string>* columns,
             Figures* figures) {
  if (node.is_object()) {
    for (const auto& [key, value] : node.items())
      Flatten(value, path.empty() ? key : path + "." + key, columns, figures);
    return;
  }
  if (node.is_array() || node.is_null()) return;  // Not one figure.
  if (std::find(columns->begin(), columns->end(), path) == columns->end()) columns->push_back(path);
  if (node.is_number()) {
    figures->number[path] = node.get<double>();
    figures->text[path] = NumberText(node.get<double>());
  } else {
    figures->text[path] = node.is_string() ? node.get<std::string>() : node.dump();
  }
}

// RFC 4180: fields with a comma, quote or line break are quoted, quotes doubled.
std::string CsvField(const std::string& field) {
  if (field.find_first_of(",\"\n\r") == std::string::npos) return field;
  std::string quoted = "\"";
  for (char c : field) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// The SVG table: index, id, state, the overrides, the ranking figure and wall time.
std::string TableSvg(const StudyManifest& m, const std::vector<RunStatusRow>& rows,
                     const std::vector<Figures>& figures, const std::optional<int>& best) {
  std::vector<std::string> header = {"run", "id", "state"};
  for (const std::string& key : m.keys) header.push_back(key);
  header.push_back(m.rank_by + (m.rank_goal == RankGoal::kMinimize ? " (min)" : " (max)"));
  header.push_back("wall s");
  std::vector<std::vector<std::string>> cells;
  for (const RunStatusRow& row : rows) {
    const StudyRun& run = m.runs[row.index];
    std::vector<std::string> line = {std::to_string(row.index), run.id, ToString(row.state)};
    for (const auto& kv : run.overrides) line.push_back(kv.second);
    const auto figure = figures[row.index].text.find(m.rank_by);
    line.push_back(figure == figures[row.index].text.end() ? "" : figure->second);
    line.push_back(row.result ? NumberText(std::round(row.result->wall_seconds * 10) / 10) : "");
    cells.push_back(line);
  }
  constexpr int kRowHeight = 22, kCharWidth = 8, kPad = 12;
  std::vector<int> x = {kPad};
  for (size_t c = 0; c < header.size(); ++c) {
    size_t width = header[c].size();
    for (const auto& line : cells) width = std::max(width, line[c].size());
    x.push_back(x.back() + static_cast<int>(width) * kCharWidth + 2 * kPad);
  }
  const int width = x.back() + kPad, height = kRowHeight * (static_cast<int>(cells.size()) + 2);
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" font-family=\"monospace\" font-size=\"13\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  const auto row_text = [&](const std::vector<std::string>& line, int y, const char* weight) {
    for (size_t c = 0; c < line.size(); ++c)
      svg << "<text x=\"" << x[c] << "\" y=\"" << y << "\" font-weight=\"" << weight << "\">"
          << EscapeXml(line[c]) << "</text>\n";
  };
  row_text(header, kRowHeight, "bold");
  for (size_t r = 0; r < cells.size(); ++r) {
    const int y = kRowHeight * (static_cast<int>(r) + 2);
    if (best && rows[r].index == *best)
      svg << "<rect x=\"0\" y=\"" << y - kRowHeight + 6 << "\" width=\"" << width
          << "\" height=\"" << kRowHeight << "\" fill=\"#cde8c4\"/>\n";
    row_text(cells[r], y, "normal");
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace

StatusOr<StudyGather> GatherStudy(const StudyManifest& m, const std::vector<RunStatusRow>& rows) {
  std::vector<std::string> columns;
  std::vector<Figures> figures(m.runs.size());
  StudyGather gather;
  for (const RunStatusRow& row : rows) {
    if (row.state != RunState::kOk) continue;
    const std::string path = m.OutFolder(m.runs[row.index]) + "/summary.json";
    StatusOr<std::string> text = ReadWholeFile(path, 16 << 20);
    if (!text.ok()) return text.status();
    StatusOr<Json> doc = ParseStrictJson(text.value(), path);
    if (!doc.ok()) return doc.status();
    Flatten(doc.value(), "", &columns, &figures[row.index]);
    const auto value = figures[row.index].number.find(m.rank_by);
    if (value == figures[row.index].number.end() || !std::isfinite(value->second)) continue;
    const bool better = m.rank_goal == RankGoal::kMinimize ? value->second < gather.best_value
                                                           : value->second > gather.best_value;
    if (!gather.best || better) {
      gather.best = row.index;
      gather.best_value = value->second;
    }
  }
  std::ostringstream csv;
  csv << "index,id,state";
  for (const std::string& key : m.keys) csv << "," << CsvField(key);
  csv << ",run_wall_seconds";  // The sweep's clock; summary.json has its own wall_seconds.
  for (const std::string& column : columns) csv << "," << CsvField(column);
  csv << "\n";
  for (const RunStatusRow& row : rows) {
    const StudyRun& run = m.runs[row.index];
    csv << row.index << "," << run.id << "," << ToString(row.state);
    for (const auto& kv : run.overrides) csv << "," << CsvField(kv.second);
    csv << "," << (row.result ? NumberText(row.result->wall_seconds) : "");
    for (const std::string& column : columns) {
      const auto it = figures[row.index].text.find(column);
      csv << "," << (it == figures[row.index].text.end() ? "" : CsvField(it->second));
    }
    csv << "\n";
  }
  gather.csv = csv.str();
  gather.svg = TableSvg(m, rows, figures, gather.best);
  return gather;
}

}  // namespace deformplan

// deformplan_plot_logs: the objective per outer iteration of several runs in one SVG (the
// seed's Fig. 4.9 compares the static and the random start this way), from their log.csv
// files (deformplan_optimize), drawn by core/plot on a log scale.
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <gflags/gflags.h>

#include "core/base/atomic_file.h"
#include "core/base/binary_io.h"
#include "core/plot/svg_plot.h"
#include "solvers/optimization_log_csv.h"
#include "tools/tool_flags.h"

DEFINE_string(logs, "", "Comma-separated log.csv files of deformplan_optimize runs.");
DEFINE_string(labels, "", "Comma-separated legend names, one per --logs file (default: the "
                          "file names).");
DEFINE_string(out, "", "The SVG file to write.");
DEFINE_string(title, "Total cost per outer iteration", "Plot title.");

namespace deformplan {
namespace {

std::vector<std::string> Split(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  for (std::string part; std::getline(stream, part, ',');) parts.push_back(part);
  return parts;
}

// The "iteration" and "total" columns of a log.csv.
StatusOr<PlotSeries> ReadTotals(const std::string& path, const std::string& name) {
  StatusOr<std::string> text = ReadWholeFile(path);
  if (!text.ok()) return text.status();
  StatusOr<OptimizationLogColumns> columns = ParseOptimizationLogCsv(text.value(), path);
  if (!columns.ok()) return columns.status();
  PlotSeries series;
  series.name = name;
  series.x = columns.value().at("iteration");
  series.y = columns.value().at("total");
  return series;
}

int Run() {
  if (FLAGS_logs.empty() || FLAGS_out.empty()) {
    std::cerr << "deformplan_plot_logs: --logs and --out are required\n";
    return 1;
  }
  const std::vector<std::string> logs = Split(FLAGS_logs);
  std::vector<std::string> labels = FLAGS_labels.empty() ? logs : Split(FLAGS_labels);
  if (labels.size() != logs.size()) {
    std::cerr << "deformplan_plot_logs: --labels has " << labels.size() << " names for "
              << logs.size() << " --logs files\n";
    return 1;
  }
  std::vector<PlotSeries> series;
  for (size_t k = 0; k < logs.size(); ++k) {
    StatusOr<PlotSeries> totals = ReadTotals(logs[k], labels[k]);
    if (!totals.ok()) {
      std::cerr << "deformplan_plot_logs: --logs: " << totals.status().message() << "\n";
      return 1;
    }
    series.push_back(std::move(totals).value());
  }
  PlotOptions options;
  options.title = FLAGS_title;
  options.x_label = "outer iteration";
  options.y_label = "total cost (log scale)";
  options.log_y = true;
  const Status written = WriteFilesAtomically({{FLAGS_out, PlotSvg(series, options)}});
  if (!written.ok()) {
    std::cerr << "deformplan_plot_logs: --out: " << written.message() << "\n";
    return 1;
  }
  std::printf("%s: %zu runs\n", FLAGS_out.c_str(), series.size());
  return 0;
}

}  // namespace
}  // namespace deformplan

int main(int argc, char** argv) {
  deformplan::InitTool(
      "plots the total cost per outer iteration of runs: deformplan_plot_logs "
      "--logs=A/log.csv,B/log.csv [--labels=a,b] --out=FILE.svg",
      __FILE__, &argc, &argv);
  return deformplan::Run();
}

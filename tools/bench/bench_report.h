// What deformplan_bench measures and prints: cases of named variants with their raw medians,
// ratios between variants next to their goals, and the machine they ran on.
#ifndef DEFORMPLAN_TOOLS_BENCH_BENCH_REPORT_H_
#define DEFORMPLAN_TOOLS_BENCH_BENCH_REPORT_H_

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace deformplan {

struct BenchVariant {
  std::string name;
  double median_seconds = 0;              // The variant's raw median (what it is, per case).
  std::map<std::string, double> figures;  // Context: iterations, cost, vertices, …
};

struct BenchRatio {
  std::string name;                 // e.g. "400/200 frames"
  double value = 0;
  std::optional<double> goal;       // The goal, when it has one.
  bool at_most = true;              // Goal met when value ≤ goal (else when value ≥ goal).

  bool met() const { return goal && (at_most ? value <= *goal : value >= *goal); }
};

struct BenchCase {
  std::string suite;  // table41, qcqp, scaling, threads, replay
  std::string name;
  std::string setup;  // What ran, in words: sizes, iterations, threads.
  std::vector<BenchVariant> variants;
  std::vector<BenchRatio> ratios;
};

struct BenchMachine {
  std::string hostname;
  int cores = 0;
  double load_average = 0;  // 1-minute, at the start.
  std::string commit;       // git HEAD of the source tree, or "unknown".
  std::string date;         // UTC, ISO 8601.
};
BenchMachine DescribeMachine(const std::string& source_dir);

// A fixed-width table: one row per variant and per ratio.
std::string FormatBenchTable(const BenchMachine& machine, const std::vector<BenchCase>& cases);
nlohmann::json BenchJson(const BenchMachine& machine, const std::vector<BenchCase>& cases);

// The median of `values` (non-empty).
double Median(std::vector<double> values);

}  // namespace deformplan

#endif  // DEFORMPLAN_TOOLS_BENCH_BENCH_REPORT_H_

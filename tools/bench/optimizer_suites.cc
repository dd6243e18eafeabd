#include "tools/bench/optimizer_suites.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <glog/logging.h>
#include <nlohmann/json.hpp>

#include "core/base/binary_io.h"
#include "core/study/run_executor.h"
#include "core/study/study_manifest.h"
#include "core/study/study_spec.h"
#include "solvers/optimization_log_csv.h"

namespace deformplan {
namespace {

constexpr std::uintmax_t kMaxResultBytes = std::uintmax_t{64} << 20;

// One run of a case: its overrides and what it wrote.
struct RunOutput {
  OptimizationLogColumns log;  // log.csv columns by name
  nlohmann::json summary;
};

StatusOr<RunOutput> ReadRunOutput(const std::string& out_folder) {
  RunOutput out;
  const std::string log_path = out_folder + "/log.csv";
  StatusOr<std::string> log = ReadWholeFile(log_path, kMaxResultBytes);
  if (!log.ok()) return log.status();
  StatusOr<OptimizationLogColumns> columns = ParseOptimizationLogCsv(log.value(), log_path);
  if (!columns.ok()) return columns.status();
  out.log = std::move(columns).value();
  StatusOr<std::string> summary = ReadWholeFile(out_folder + "/summary.json", kMaxResultBytes);
  if (!summary.ok()) return summary.status();
  out.summary = nlohmann::json::parse(summary.value(), nullptr, false);
  if (out.summary.is_discarded())
    return Status::Error(out_folder + "/summary.json: not valid JSON");
  if (out.log["seconds_total"].empty())
    return Status::Error(out_folder + "/log.csv: no iteration rows");
  return out;
}

// Plans `axes` over `scene` into <work_dir>/<name>, runs every variant (one at a time, so the
// timings do not compete) and reads their outputs, in the manifest's order.
StatusOr<std::vector<RunOutput>> RunCase(const OptimizerBenchOptions& options,
                                         const std::string& name, const std::string& scene,
                                         std::vector<StudyAxis> axes) {
  StudySpec spec;
  spec.source = "deformplan_bench " + name;
  spec.base_scene = options.scenes_dir + "/" + scene;
  spec.axes = std::move(axes);
  spec.rank_by = "cost.total";
  spec.rank_goal = RankGoal::kMinimize;
  StatusOr<StudyManifest> manifest = PlanStudy(spec, options.work_dir + "/" + name);
  if (!manifest.ok()) return manifest.status();
  RunExecutorOptions executor;
  executor.optimize = options.optimize;
  executor.jobs = 1;
  executor.time_per_run_s = 1800;
  std::vector<int> indices(manifest.value().runs.size());
  for (size_t i = 0; i < indices.size(); ++i) indices[i] = static_cast<int>(i);
  StatusOr<ExecutionCounts> counts = ExecuteRuns(manifest.value(), indices, executor);
  if (!counts.ok()) return counts.status();
  if (counts.value().failed + counts.value().timeout > 0)
    return Status::Error(name + ": " + std::to_string(counts.value().failed) + " runs failed, " +
                         std::to_string(counts.value().timeout) + " timed out (see " +
                         options.work_dir + "/" + name + "/runs/*/log.txt)");
  std::vector<RunOutput> outputs;
  for (const StudyRun& run : manifest.value().runs) {
    StatusOr<RunOutput> output = ReadRunOutput(manifest.value().OutFolder(run));
    if (!output.ok()) return output.status();
    outputs.push_back(std::move(output).value());
  }
  return outputs;
}

// Median seconds per outer iteration, the first left out (it includes the first W-step's
// multi-start and the caches' warm-up); NaN for a column the run's solver leaves empty (the
// hybrid's phases in an lbfgs log).
double MedianIteration(const RunOutput& run, const std::string& column = "seconds_total") {
  std::vector<double> seconds = run.log.at(column);
  if (seconds.size() > 1) seconds.erase(seconds.begin());
  seconds.erase(std::remove_if(seconds.begin(), seconds.end(),
                               [](double s) { return std::isnan(s); }),
                seconds.end());
  return seconds.empty() ? std::numeric_limits<double>::quiet_NaN() : Median(seconds);
}

std::string Value(int v) { return std::to_string(v); }

BenchVariant IterationVariant(const std::string& name, const RunOutput& run) {
  BenchVariant v;
  v.name = name;
  v.median_seconds = MedianIteration(run);
  v.figures = {{"outer_iterations", static_cast<double>(run.log.at("seconds_total").size())},
               {"p_step_median_s", MedianIteration(run, "seconds_trajectory")},
               {"vertices", run.summary.value("vertices", 0.0)},
               {"frames", run.summary.value("frames", 0.0)}};
  return v;
}

// contact.candidate_spacing of the thinned vertex-scaling case: about the voxel size of the
// letter T (0.5 m tall) at resolution 17, so every body keeps the coarsest body's contacts.
constexpr double kThinnedCandidateSpacing = 0.03;

// Time per outer iteration of one scene meshed at voxel resolutions giving about 1k, 5k and
// 20k vertices on the letter T (the modes and cubatures keep r and their sizes), with every
// boundary vertex a contact candidate (spacing 0) or thinned to one per `spacing` cube.
StatusOr<BenchCase> VertexScalingCase(const OptimizerBenchOptions& options, int iterations,
                                      double spacing) {
  const std::string scene = options.quick ? "studies/tiny_t.json" : "letter_t_jump_ballistic.json";
  const std::vector<int> resolutions =
      options.quick ? std::vector<int>{4, 6} : std::vector<int>{17, 37, 63};
  StudyAxis axis{"body.tetrahedralization.resolution", {}};
  for (int r : resolutions) axis.values.push_back(Value(r));
  const std::string spacing_text = nlohmann::json(spacing).dump();
  StatusOr<std::vector<RunOutput>> runs =
      RunCase(options, spacing > 0 ? "scaling_vertices_thinned" : "scaling_vertices", scene,
              {axis, {"solver.outer_iterations", {Value(iterations)}},
               {"solver.threads", {"1"}}, {"contact.candidate_spacing", {spacing_text}}});
  if (!runs.ok()) return runs.status();
  BenchCase c{"scaling", spacing > 0 ? "vertices, thinned contact candidates" : "vertices",
              scene + " at voxel resolutions, same r, " + Value(iterations) +
                  " outer iterations, 1 thread, contact.candidate_spacing " + spacing_text +
                  (spacing > 0 ? " m" : " (every boundary vertex)"),
              {}, {}};
  for (size_t i = 0; i < resolutions.size(); ++i) {
    const RunOutput& run = runs.value()[i];
    c.variants.push_back(IterationVariant(
        Value(run.summary.value("vertices", 0)) + " vertices (resolution " +
            Value(resolutions[i]) + ")",
        run));
  }
  c.ratios.push_back({"largest/smallest body",
                      c.variants.back().median_seconds / c.variants.front().median_seconds, 1.5,
                      true});
  return c;
}

}  // namespace

StatusOr<std::vector<BenchCase>> RunScalingSuite(const OptimizerBenchOptions& options) {
  const int iterations = options.quick ? 2 : 4;
  std::vector<BenchCase> cases;
  {
    // tiny_t's task frames end at 16, the letter T's at 40 (its clearance range ends at 27).
    const std::string scene = options.quick ? "studies/tiny_t.json" : "letter_t_jump_ballistic.json";
    const std::vector<int> frames = options.quick ? std::vector<int>{16, 32}
                                                  : std::vector<int>{50, 100, 200, 400};
    StudyAxis axis{"horizon.frames", {}};
    for (int f : frames) axis.values.push_back(Value(f));
    StatusOr<std::vector<RunOutput>> runs =
        RunCase(options, "scaling_frames", scene,
                {axis, {"solver.outer_iterations", {Value(iterations)}},
                 {"solver.threads", {"1"}}});
    if (!runs.ok()) return runs.status();
    BenchCase c{"scaling", "frames", scene + ", " + Value(iterations) +
                                         " outer iterations per run, 1 thread; median seconds "
                                         "per outer iteration (the first left out)", {}, {}};
    for (size_t i = 0; i < frames.size(); ++i)
      c.variants.push_back(IterationVariant(Value(frames[i]) + " frames", runs.value()[i]));
    const size_t last = frames.size() - 1;
    c.ratios.push_back({Value(frames[last]) + "/" + Value(frames[last - 1]) + " frames",
                        c.variants[last].median_seconds / c.variants[last - 1].median_seconds,
                        2.2, true});
    cases.push_back(std::move(c));
  }
  for (const double spacing : {0.0, kThinnedCandidateSpacing}) {
    StatusOr<BenchCase> c = VertexScalingCase(options, iterations, spacing);
    if (!c.ok()) return c.status();
    cases.push_back(std::move(c).value());
  }
  return cases;
}

StatusOr<std::vector<BenchCase>> RunThreadsSuite(const OptimizerBenchOptions& options) {
  const std::string scene = options.quick ? "studies/tiny_t.json" : "letter_t_jump_ballistic.json";
  const int iterations = options.quick ? 2 : 6;
  StatusOr<std::vector<RunOutput>> runs =
      RunCase(options, "threads", scene,
              {{"solver.threads", {"1", "2"}}, {"solver.outer_iterations", {Value(iterations)}}});
  if (!runs.ok()) return runs.status();
  BenchCase c{"threads", "1 against 2 threads",
              scene + ", " + Value(iterations) + " outer iterations per run", {}, {}};
  c.variants.push_back(IterationVariant("1 thread", runs.value()[0]));
  c.variants.push_back(IterationVariant("2 threads", runs.value()[1]));
  c.ratios.push_back({"1/2 threads, per outer iteration",
                      c.variants[0].median_seconds / c.variants[1].median_seconds, 1.7, false});
  c.ratios.push_back({"1/2 threads, P-step",
                      c.variants[0].figures["p_step_median_s"] /
                          c.variants[1].figures["p_step_median_s"],
                      1.7, false});
  return std::vector<BenchCase>{std::move(c)};
}

StatusOr<std::vector<BenchCase>> RunTable41Suite(const OptimizerBenchOptions& options) {
  struct Problem {
    std::string name, scene;
    std::vector<StudyAxis> axes;  // besides solver.method
  };
  // Two planar problems: the tiny T made planar, and the letter T's jump.
  std::vector<Problem> problems = {
      {"tiny T, planar", "studies/tiny_t.json",
       {{"planar.normal", {"[0, 1, 0]"}},
        {"solver.outer_iterations", {options.quick ? "3" : "60"}}}}};
  if (!options.quick)
    problems.push_back({"letter T jump", "letter_t_jump_ballistic.json", {{"solver.outer_iterations", {"60"}}}});
  std::vector<BenchCase> cases;
  for (const Problem& problem : problems) {
    std::vector<StudyAxis> axes = problem.axes;
    axes.insert(axes.begin(), StudyAxis{"solver.method", {"\"hybrid\"", "\"lbfgs\""}});
    axes.push_back({"solver.threads", {"1"}});
    StatusOr<std::vector<RunOutput>> runs =
        RunCase(options, "table41_" + std::to_string(cases.size()), problem.scene, axes);
    if (!runs.ok()) return runs.status();
    const RunOutput& hybrid = runs.value()[0];
    const RunOutput& lbfgs = runs.value()[1];
    // The common target: the higher of the two solvers' best costs, so both reach it; each
    // solver's first iteration at or below it counts.
    const auto best = [](const RunOutput& run) {
      const std::vector<double>& cost = run.log.at("total");
      return *std::min_element(cost.begin(), cost.end());
    };
    const double target = std::max(best(hybrid), best(lbfgs));
    const auto reach = [&](const RunOutput& run, double* seconds) {
      const std::vector<double>& cost = run.log.at("total");
      const std::vector<double>& time = run.log.at("seconds_total");
      double elapsed = 0;
      for (size_t i = 0; i < cost.size(); ++i) {
        elapsed += time[i];
        if (cost[i] <= target) {
          *seconds = elapsed;
          return static_cast<double>(i + 1);
        }
      }
      LOG(FATAL) << "the target is one of the runs' costs, so it is reached";
      return 0.0;
    };
    double hybrid_s = 0, lbfgs_s = 0;
    const double hybrid_its = reach(hybrid, &hybrid_s), lbfgs_its = reach(lbfgs, &lbfgs_s);
    BenchCase c{"table41", problem.name,
                problem.scene + ", 1 thread; target = the higher of the two best costs, " +
                    std::to_string(target) + " (deformplan_optimize's default 1000 L-BFGS "
                    "iterations, 25 per contact-set update)",
                {}, {}};
    const auto variant = [&](const std::string& name, const RunOutput& run, double its,
                             double seconds) {
      BenchVariant v;
      v.name = name;
      v.median_seconds = seconds;  // one run: the time to reach the target
      const std::vector<double>& cost = run.log.at("total");
      v.figures = {{"iterations_to_target", its},
                   {"iterations_run", static_cast<double>(cost.size())},
                   {"final_cost", cost.back()}};
      return v;
    };
    c.variants.push_back(variant("hybrid (seconds to target)", hybrid, hybrid_its, hybrid_s));
    c.variants.push_back(variant("lbfgs (seconds to target)", lbfgs, lbfgs_its, lbfgs_s));
    c.ratios.push_back({"iterations lbfgs/hybrid", lbfgs_its / hybrid_its, 20.0, false});
    c.ratios.push_back({"wall time lbfgs/hybrid", lbfgs_s / hybrid_s, 10.0, false});
    cases.push_back(std::move(c));
  }
  return cases;
}

}  // namespace deformplan

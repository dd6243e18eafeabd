// deformplan_bench: the project's performance figures in one run, as a table on stdout and a
// JSON file (machine, commit, date; per case the raw median of every variant and the ratios
// next to their goals). Suites: table41 (hybrid against L-BFGS, the seed's Table 4.1), qcqp
// (friction-cone QCQP against the pyramid QP), scaling (frames and vertices), threads, replay
// (steps per second of the open-loop replay on the shipped scenes). The
// optimizer suites run deformplan_optimize on shipped scenes as child processes, one at a
// time, in a fresh work folder; --quick shrinks every suite to seconds (the ctest smoke run).
#include <gflags/gflags.h>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/base/atomic_file.h"
#include "tools/bench/bench_report.h"
#include "tools/bench/optimizer_suites.h"
#include "tools/bench/qcqp_suite.h"
#include "tools/bench/replay_suite.h"
#include "tools/tool_flags.h"

DEFINE_string(suite, "all", "table41, qcqp, scaling, threads, replay or all.");
DEFINE_string(out, "", "JSON file to write (required).");
DEFINE_string(work, "",
              "Folder for the optimizer runs; must not exist (default: a new folder next to "
              "--out, <out>.runs).");
DEFINE_string(scenes, DEFORMPLAN_SOURCE_DIR "/scenes", "The scenes folder the suites run.");
DEFINE_string(optimize, "", "deformplan_optimize binary (default: the one beside this tool).");
DEFINE_string(controllers, "",
              "--suite=replay: DIR/<scene stem>/controller.json to replay (deformplan_optimize "
              "output folders); default: the gallery's swimmer and letter T with the passive "
              "controller W = 0.");
DEFINE_bool(quick, false, "Minimal sizes and iterations: a smoke run of every suite in seconds.");

namespace deformplan {
namespace {

int Run() {
  if (FLAGS_out.empty()) return Fail("--out is required (the JSON file to write)");
  const std::vector<std::string> all = {"qcqp", "replay", "threads", "scaling", "table41"};
  std::vector<std::string> suites;
  if (FLAGS_suite == "all") {
    suites = all;
  } else if (std::find(all.begin(), all.end(), FLAGS_suite) != all.end()) {
    suites = {FLAGS_suite};
  } else {
    return Fail("--suite=" + FLAGS_suite +
                ": expected table41, qcqp, scaling, threads, replay or all");
  }
  OptimizerBenchOptions options;
  options.optimize = FLAGS_optimize.empty() ? SiblingProgram("deformplan_optimize") : FLAGS_optimize;
  options.scenes_dir = std::filesystem::absolute(FLAGS_scenes).lexically_normal().string();
  options.work_dir = FLAGS_work.empty() ? FLAGS_out + ".runs" : FLAGS_work;
  options.quick = FLAGS_quick;
  const bool runs_optimizer = FLAGS_suite != "qcqp" && FLAGS_suite != "replay";
  if (runs_optimizer) {
    std::error_code error;
    if (std::filesystem::exists(options.work_dir, error))
      return Fail("--work: " + options.work_dir +
                  " exists; the runs need a fresh folder (a study there would reuse old results)");
    if (!std::filesystem::is_regular_file(options.optimize, error))
      return Fail("--optimize: " + options.optimize + " is not a file");
  }

  const BenchMachine machine = DescribeMachine(DEFORMPLAN_SOURCE_DIR);
  std::vector<BenchCase> cases;
  const std::map<std::string, std::function<StatusOr<std::vector<BenchCase>>()>> run = {
      {"qcqp", [&] { return StatusOr<std::vector<BenchCase>>(RunQcqpSuite(FLAGS_quick)); }},
      {"replay",
       [&] { return RunReplaySuite({options.scenes_dir, FLAGS_controllers, FLAGS_quick}); }},
      {"threads", [&] { return RunThreadsSuite(options); }},
      {"scaling", [&] { return RunScalingSuite(options); }},
      {"table41", [&] { return RunTable41Suite(options); }}};
  for (const std::string& suite : suites) {
    std::fprintf(stderr, "deformplan_bench: suite %s\n", suite.c_str());
    StatusOr<std::vector<BenchCase>> result = run.at(suite)();
    if (!result.ok()) return Fail("suite " + suite + ": " + result.status().message());
    for (BenchCase& c : result.value()) cases.push_back(std::move(c));
  }
  std::printf("%s", FormatBenchTable(machine, cases).c_str());
  const Status written = WriteFilesAtomically({{FLAGS_out, BenchJson(machine, cases).dump(2)}});
  if (!written.ok()) return Fail(written.message());
  std::printf("wrote %s\n", FLAGS_out.c_str());
  return 0;
}

}  // namespace
}  // namespace deformplan

int main(int argc, char** argv) {
  deformplan::InitTool(
      "measures the project's performance: deformplan_bench "
      "--suite=table41|qcqp|scaling|threads|replay|all --out=FILE.json [--quick] "
      "[--controllers=DIR]",
      __FILE__, &argc, &argv);
  return deformplan::Run();
}

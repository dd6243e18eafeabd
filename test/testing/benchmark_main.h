// The main() the benchmark programs share: glog logs to stderr (no log files in /tmp; GLOG_v=1
// shows a run's inner steps), Google Benchmark parses its flags and refuses unknown ones (a
// mistyped --benchmark_filter would otherwise silently run every benchmark), the program
// describes its set-up, and the benchmarks the flags select run.
#ifndef DEFORMPLAN_TEST_TESTING_BENCHMARK_MAIN_H_
#define DEFORMPLAN_TEST_TESTING_BENCHMARK_MAIN_H_

#include <benchmark/benchmark.h>
#include <glog/logging.h>

#include <functional>

namespace deformplan {
namespace testing_util {

// `describe_setup` runs after flag parsing and before the first benchmark, so it may build the
// set-up the benchmarks share and report on it, by std::printf or benchmark::AddCustomContext
// (which the reporters print in their header, next to the figures). Returns main's exit code.
inline int RunBenchmarkMain(int argc, char** argv,
                            const std::function<void()>& describe_setup = nullptr) {
  FLAGS_logtostderr = true;
  google::InitGoogleLogging(argv[0]);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (describe_setup) describe_setup();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace testing_util
}  // namespace deformplan

#endif  // DEFORMPLAN_TEST_TESTING_BENCHMARK_MAIN_H_

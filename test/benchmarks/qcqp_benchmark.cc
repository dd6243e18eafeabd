// QCQP (second-order friction cones) vs pyramid QP (m-sided linearized cones) on random contact
// frames, cold and warm-started, with H dense or in its low-rank form (the Woodbury KKT path).
// Both cone models run the same interior-point engine, so the comparison isolates the cone
// model: 3 rows and one cone per contact vs m rows per contact. The inscribed m-sided pyramid
// under-estimates the friction force by up to 1 − cos(π/m): 29% for m = 4, 2% for m = 16,
// 0.9% for m = 24, so equal accuracy with the exact cone needs m ≈ 16–24.
// The frames are tools/bench/contact_frames (deformplan_bench --suite=qcqp times the same).
#include <benchmark/benchmark.h>

#include <map>
#include <utility>
#include <vector>

#include "test/testing/benchmark_main.h"
#include "tools/bench/contact_frames.h"

namespace deformplan {
namespace {

constexpr int kFramesPerSize = 32;

// The same frames (same seed per k) in either form.
const std::vector<ContactFrame>& Frames(int k, bool low_rank) {
  static std::map<std::pair<int, bool>, std::vector<ContactFrame>> cache;
  std::vector<ContactFrame>& frames = cache[{k, low_rank}];
  if (frames.empty()) frames = MakeContactFrames(k, low_rank, kFramesPerSize);
  return frames;
}

void BM_ContactForces(benchmark::State& state) {
  const int k = static_cast<int>(state.range(0));
  const int sides = static_cast<int>(state.range(1));
  const bool warm = state.range(2) != 0;
  const bool low_rank = state.range(3) != 0;
  const std::vector<ContactFrame>& frames = Frames(k, low_rank);
  std::vector<QcqpWarmStart> starts;
  for (const ContactFrame& frame : frames)
    starts.push_back(QcqpWarmStart::FromResult(SolveContactFrame(frame.before, sides, nullptr).value()));
  int64_t iterations = 0, solves = 0, failures = 0;
  size_t next = 0;
  for (auto _ : state) {
    const StatusOr<QcqpResult> result =
        SolveContactFrame(frames[next].after, sides, warm ? &starts[next] : nullptr);
    iterations += result.value().iterations;
    failures += result.value().status != QcqpStatus::kSolved;
    ++solves;
    next = (next + 1) % frames.size();
  }
  state.counters["newton_steps"] = static_cast<double>(iterations) / solves;
  state.counters["failures"] = static_cast<double>(failures);
  state.SetLabel(std::string(sides == 0 ? "qcqp" : "pyramid" + std::to_string(sides)) +
                 (warm ? " warm" : " cold") + (low_rank ? " low-rank H" : " dense H"));
}

void Arguments(benchmark::internal::Benchmark* b) {
  // Dense H only up to 64 contacts: its O(k³) factorization makes 256 contacts take seconds.
  for (const int k : {4, 16, 64, 256})
    for (const int sides : {0, 4, 16, 24})
      for (const int warm : {0, 1})
        for (const int low_rank : {0, 1})
          if (low_rank || k <= 64) b->Args({k, sides, warm, low_rank});
  b->ArgNames({"contacts", "sides", "warm", "low_rank"})->Unit(benchmark::kMicrosecond);
}

BENCHMARK(BM_ContactForces)->Apply(Arguments);

}  // namespace
}  // namespace deformplan

int main(int argc, char** argv) {
  return deformplan::testing_util::RunBenchmarkMain(argc, argv, [] {
    benchmark::AddCustomContext(
        "setup",
        "rigid body 10 kg on k contacts (1 m patch, normals tilted <= 14 deg, mu 0.4-0.8), "
        "H = J^T J + 1e-4 I (dense, or low_rank: 1e-4 I + F F^T with F = J^T, 3k x 6), "
        "32 frames per k; warm = from the solution before a 0.1% "
        "change of the target wrench; default QcqpSettings (tolerances 1e-9); "
        "sides = 0 is the QCQP, otherwise the inscribed pyramid QP");
  });
}

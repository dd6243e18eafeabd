#include "tools/bench/qcqp_suite.h"

#include <chrono>
#include <string>

#include <glog/logging.h>

#include "tools/bench/contact_frames.h"

namespace deformplan {
namespace {

struct Solver {
  std::string name;
  int sides;  // 0: the QCQP
  bool low_rank;
};

// Median over `batches` of the mean seconds per solve; each batch solves every frame, repeated
// until it has run for at least `min_batch_seconds`.
BenchVariant TimeSolver(const Solver& solver, const std::vector<ContactFrame>& frames, bool warm,
                        int batches, double min_batch_seconds) {
  std::vector<QcqpWarmStart> starts;
  for (const ContactFrame& frame : frames) {
    const StatusOr<QcqpResult> before = SolveContactFrame(frame.before, solver.sides, nullptr);
    CHECK(before.ok()) << before.status().message();
    starts.push_back(QcqpWarmStart::FromResult(before.value()));
  }
  std::vector<double> per_solve;
  double newton_steps = 0, solves = 0, failures = 0;
  for (int b = 0; b < batches; ++b) {
    const auto start = std::chrono::steady_clock::now();
    double elapsed = 0;
    int count = 0;
    do {
      for (size_t i = 0; i < frames.size(); ++i) {
        const StatusOr<QcqpResult> result =
            SolveContactFrame(frames[i].after, solver.sides, warm ? &starts[i] : nullptr);
        CHECK(result.ok()) << result.status().message();
        newton_steps += result.value().iterations;
        failures += result.value().status != QcqpStatus::kSolved;
        ++solves;
        ++count;
      }
      elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    } while (elapsed < min_batch_seconds);
    per_solve.push_back(elapsed / count);
  }
  BenchVariant variant;
  variant.name = solver.name + (warm ? " warm" : " cold");
  variant.median_seconds = Median(per_solve);
  variant.figures = {{"newton_steps", newton_steps / solves}, {"failures", failures}};
  return variant;
}

}  // namespace

std::vector<BenchCase> RunQcqpSuite(bool quick) {
  const std::vector<int> sizes = quick ? std::vector<int>{4, 16} : std::vector<int>{4, 16, 64, 256};
  const int frames_per_size = quick ? 8 : 32, batches = quick ? 3 : 5;
  const double min_batch_seconds = quick ? 0.01 : 0.1;
  std::vector<BenchCase> cases;
  for (const int k : sizes) {
    BenchCase c;
    c.suite = "qcqp";
    c.name = std::to_string(k) + " contacts";
    c.setup = std::to_string(frames_per_size) + " frames, median of " + std::to_string(batches) +
              " batches of >= " + std::to_string(min_batch_seconds) +
              " s; low-rank H unless named dense; pyramid m under-estimates friction by up to "
              "1 - cos(pi/m): 29% (m = 4), 2% (16), 0.9% (24)";
    std::vector<Solver> solvers = {{"qcqp", 0, true}, {"pyramid4", 4, true},
                                   {"pyramid16", 16, true}, {"pyramid24", 24, true}};
    // The dense KKT path is O(k³): only where it finishes in seconds.
    if (k <= 64 && !quick) solvers.push_back({"qcqp dense H", 0, false});
    const std::vector<ContactFrame> low_rank = MakeContactFrames(k, true, frames_per_size);
    const std::vector<ContactFrame> dense =
        k <= 64 && !quick ? MakeContactFrames(k, false, frames_per_size)
                          : std::vector<ContactFrame>();
    for (const bool warm : {false, true}) {
      for (const Solver& solver : solvers)
        c.variants.push_back(TimeSolver(solver, solver.low_rank ? low_rank : dense, warm,
                                        batches, min_batch_seconds));
    }
    const auto median = [&](const std::string& name) {
      for (const BenchVariant& v : c.variants)
        if (v.name == name) return v.median_seconds;
      LOG(FATAL) << "no variant " << name;
      return 0.0;
    };
    for (const std::string mode : {"cold", "warm"}) {
      c.ratios.push_back({"pyramid4 / qcqp " + mode,
                          median("pyramid4 " + mode) / median("qcqp " + mode), 2.0, false});
      for (const std::string sides : {"16", "24"})
        c.ratios.push_back({"pyramid" + sides + " / qcqp " + mode + " (equal accuracy)",
                            median("pyramid" + sides + " " + mode) / median("qcqp " + mode),
                            2.0, false});
      if (k <= 64 && !quick)
        c.ratios.push_back({"dense / low-rank H, qcqp " + mode,
                            median("qcqp dense H " + mode) / median("qcqp " + mode), {}, false});
    }
    cases.push_back(std::move(c));
  }
  return cases;
}

}  // namespace deformplan

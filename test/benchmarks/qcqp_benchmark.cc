// QCQP (second-order friction cones) vs pyramid QP (m-sided linearized cones) on random contact
// frames, cold and warm-started, with H dense or in its low-rank form (the Woodbury KKT path).
// Both cone models run the same interior-point engine, so the comparison isolates the cone
// model: 3 rows and one cone per contact vs m rows per contact. The inscribed m-sided pyramid
// under-estimates the friction force by up to 1 − cos(π/m): 29% for m = 4, 2% for m = 16,
// 0.9% for m = 24, so equal accuracy with the exact cone needs m ≈ 16–24.
//
// Frame model: a rigid body of mass 10 kg standing on k contacts spread over a 1 m × 1 m bumpy
// patch (normals tilted up to ~15°, μ ∈ [0.4, 0.8]). The objective is the Newton–Euler residual
// |J f − w|² (J: 6 × 3k maps contact forces to the wrench about the centre of mass; w: the
// wrench that yields a random acceleration) plus a contact-integrity weight 1e-4 |f_j|² per
// contact (the C_ENV term), so H = JᵀJ + 1e-4 I and g = −Jᵀw. A warm solve starts from the
// solution of the same frame before its target wrench moved by 0.1% (a late outer iteration).
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <cmath>
#include <map>
#include <utility>
#include <random>
#include <vector>

#include "solvers/pyramid_qp_solver.h"
#include "solvers/qcqp_problem.h"
#include "solvers/qcqp_solver.h"
#include "test/testing/benchmark_main.h"

namespace deformplan {
namespace {

constexpr int kFramesPerSize = 32;
constexpr double kMass = 10;
constexpr double kWarmPerturbation = 1e-3;

Eigen::Matrix3d Cross(const Eigen::Vector3d& r) {
  Eigen::Matrix3d m;
  m << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return m;
}

struct Frame {
  QcqpProblem before;  // the previous outer iteration's objective
  QcqpProblem after;   // the one to solve
};

// H = JᵀJ + 1e-4 I, dense or as diag(1e-4) + F Fᵀ with F = Jᵀ (3k × 6).
QcqpHessian FrameHessian(const Eigen::MatrixXd& jacobian, bool low_rank) {
  const Eigen::Index n = jacobian.cols();
  if (low_rank)
    return QcqpHessian::LowRank(Eigen::VectorXd::Constant(n, 1e-4), jacobian.transpose());
  return QcqpHessian::Dense(jacobian.transpose() * jacobian +
                            1e-4 * Eigen::MatrixXd::Identity(n, n));
}

Frame MakeFrame(int k, bool low_rank, std::mt19937* rng) {
  std::uniform_real_distribution<double> uniform(-1, 1);
  Eigen::Matrix3Xd normals(3, k);
  Eigen::VectorXd mu(k);
  Eigen::MatrixXd jacobian(6, 3 * k);  // wrench = J f
  for (int j = 0; j < k; ++j) {
    normals.col(j) = Eigen::Vector3d(0.25 * uniform(*rng), 0.25 * uniform(*rng), 1).normalized();
    mu[j] = 0.6 + 0.2 * uniform(*rng);
    const Eigen::Vector3d lever(0.5 * uniform(*rng), 0.5 * uniform(*rng), -0.4);
    jacobian.block<3, 3>(0, 3 * j).setIdentity();
    jacobian.block<3, 3>(3, 3 * j) = Cross(lever);
  }
  Eigen::VectorXd wrench(6);
  wrench << kMass * 2 * uniform(*rng), kMass * 2 * uniform(*rng), kMass * (9.81 + uniform(*rng)),
      5 * uniform(*rng), 5 * uniform(*rng), 2 * uniform(*rng);
  const Eigen::VectorXd moved = wrench * (1 + kWarmPerturbation * uniform(*rng));
  return Frame{QcqpProblem::Create(FrameHessian(jacobian, low_rank),
                                   -jacobian.transpose() * wrench, normals, mu).value(),
               QcqpProblem::Create(FrameHessian(jacobian, low_rank),
                                   -jacobian.transpose() * moved, normals, mu).value()};
}

// The same frames (same seed per k) in either form.
const std::vector<Frame>& Frames(int k, bool low_rank) {
  static std::map<std::pair<int, bool>, std::vector<Frame>> cache;
  std::vector<Frame>& frames = cache[{k, low_rank}];
  if (frames.empty()) {
    std::mt19937 rng(1000 + k);
    for (int i = 0; i < kFramesPerSize; ++i) frames.push_back(MakeFrame(k, low_rank, &rng));
  }
  return frames;
}

// sides == 0: the QCQP; otherwise the pyramid QP with that many sides.
StatusOr<QcqpResult> SolveFrame(const QcqpProblem& problem, int sides, const QcqpWarmStart* warm) {
  if (sides == 0) return SolveQcqp(problem, QcqpSettings(), warm);
  PyramidQpSettings settings;
  settings.num_sides = sides;
  return SolvePyramidQp(problem, settings, warm);
}

void BM_ContactForces(benchmark::State& state) {
  const int k = static_cast<int>(state.range(0));
  const int sides = static_cast<int>(state.range(1));
  const bool warm = state.range(2) != 0;
  const bool low_rank = state.range(3) != 0;
  const std::vector<Frame>& frames = Frames(k, low_rank);
  std::vector<QcqpWarmStart> starts;
  for (const Frame& frame : frames)
    starts.push_back(QcqpWarmStart::FromResult(SolveFrame(frame.before, sides, nullptr).value()));
  int64_t iterations = 0, solves = 0, failures = 0;
  size_t next = 0;
  for (auto _ : state) {
    const StatusOr<QcqpResult> result =
        SolveFrame(frames[next].after, sides, warm ? &starts[next] : nullptr);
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

// QCQP (second-order friction cones) vs pyramid QP (m-sided linearized cones) on random contact
// frames, cold and warm-started. Both run the same interior-point engine, so the comparison
// isolates the cone model: 3 rows and one cone per contact vs m rows per contact.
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

Frame MakeFrame(int k, std::mt19937* rng) {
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
  const Eigen::MatrixXd hessian =
      jacobian.transpose() * jacobian + 1e-4 * Eigen::MatrixXd::Identity(3 * k, 3 * k);
  const Eigen::VectorXd moved = wrench * (1 + kWarmPerturbation * uniform(*rng));
  return Frame{QcqpProblem::Create(hessian, -jacobian.transpose() * wrench, normals, mu).value(),
               QcqpProblem::Create(hessian, -jacobian.transpose() * moved, normals, mu).value()};
}

const std::vector<Frame>& Frames(int k) {
  static std::vector<std::vector<Frame>> cache(33);
  if (cache[k].empty()) {
    std::mt19937 rng(1000 + k);
    for (int i = 0; i < kFramesPerSize; ++i) cache[k].push_back(MakeFrame(k, &rng));
  }
  return cache[k];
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
  const std::vector<Frame>& frames = Frames(k);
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
                 (warm ? " warm" : " cold"));
}

void Arguments(benchmark::internal::Benchmark* b) {
  for (const int k : {4, 8, 16, 32})
    for (const int sides : {0, 4, 8, 16})
      for (const int warm : {0, 1}) b->Args({k, sides, warm});
  b->ArgNames({"contacts", "sides", "warm"})->Unit(benchmark::kMicrosecond);
}

BENCHMARK(BM_ContactForces)->Apply(Arguments);

}  // namespace
}  // namespace deformplan

int main(int argc, char** argv) {
  return deformplan::testing_util::RunBenchmarkMain(argc, argv, [] {
    benchmark::AddCustomContext(
        "setup",
        "rigid body 10 kg on k contacts (1 m patch, normals tilted <= 14 deg, mu 0.4-0.8), "
        "H = J^T J + 1e-4 I, 32 frames per k; warm = from the solution before a 0.1% "
        "change of the target wrench; default QcqpSettings (tolerances 1e-9); "
        "sides = 0 is the QCQP, otherwise the inscribed pyramid QP");
  });
}

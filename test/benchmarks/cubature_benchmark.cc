// Cubature training at a realistic size: the reduced force of a nonlinear energy over ~30k
// tetrahedra. Setup: box mesh 20 × 16 × 16 cubes (30 720 tets), r = 20 smooth "modes"
// φ_i(x) = Π_axes cos(π n_a x_a / L_a) (the 20 lowest wave vectors n ≠ 0), strain
// ε_e(u) = Σ_i u_i φ_i(x_e), energy Σ_e V_e (ε²/2 + ε⁴/4), and item e's contribution to the
// force is g_e(u) = V_e (ε_e + ε_e³) φ(x_e) ∈ R^20. Poses u from SampleModalCoordinates with
// ω_i = |π n / L| and scale 1 (ε is O(1), so the cubic term matters); 100 training and 50
// held-out poses. Stored training matrix: 30 720 × 20 × 100 doubles = 492 MB.
//
// Run: ./build/test/benchmarks/deformplan_cubature_benchmark  (GLOG_v=1 logs the λ path)
#include <benchmark/benchmark.h>
#include <glog/logging.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/mesh/box_tet_mesh.h"
#include "core/cubature/cubature.h"
#include "test/testing/benchmark_main.h"

namespace deformplan {
namespace {

constexpr int kModes = 20;

class NonlinearForceSamples : public CubatureSamples {
 public:
  NonlinearForceSamples(const Eigen::MatrixXd& modes, const Eigen::VectorXd& volumes,
                        Eigen::MatrixXd poses)
      : modes_(modes), volumes_(volumes), poses_(std::move(poses)) {}
  int num_items() const override { return static_cast<int>(volumes_.size()); }
  int num_samples() const override { return static_cast<int>(poses_.cols()); }
  int dimension() const override { return kModes; }
  void Contributions(int sample, Eigen::MatrixXd* g) const override {
    const Eigen::ArrayXd strain = (modes_.transpose() * poses_.col(sample)).array();
    const Eigen::ArrayXd stress = volumes_.array() * (strain + strain.cube());
    *g = modes_ * stress.matrix().asDiagonal();
  }

 private:
  const Eigen::MatrixXd& modes_;    // r × K mode values at the element centroids.
  const Eigen::VectorXd& volumes_;  // K
  Eigen::MatrixXd poses_;           // r × S
};

struct Problem {
  Eigen::MatrixXd modes;
  Eigen::VectorXd volumes;
  std::unique_ptr<NonlinearForceSamples> training, heldout;
};

const Problem& GetProblem() {
  static const Problem* problem = [] {
    auto* p = new Problem;
    const Eigen::Vector3d size(2.0, 1.6, 1.6);
    const TetMesh mesh = MakeBoxTetMesh({20, 16, 16}, size);
    // The 20 wave vectors n ∈ {0..3}³ \ {0} of smallest frequency |π n / L|.
    std::vector<std::pair<double, Eigen::Vector3d>> waves;
    for (int i = 0; i <= 3; ++i)
      for (int j = 0; j <= 3; ++j)
        for (int k = 0; k <= 3; ++k) {
          if (i + j + k == 0) continue;
          const Eigen::Vector3d n(i, j, k);
          waves.emplace_back((M_PI * n.cwiseQuotient(size)).norm(), n);
        }
    std::sort(waves.begin(), waves.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    Eigen::VectorXd frequencies(kModes);
    p->modes.resize(kModes, mesh.num_tets());
    p->volumes.resize(mesh.num_tets());
    for (int e = 0; e < mesh.num_tets(); ++e) {
      Eigen::Matrix3d edges;
      Eigen::Vector3d centroid = 0.25 * mesh.rest.col(mesh.tets(0, e));
      for (int c = 0; c < 3; ++c) {
        edges.col(c) = mesh.rest.col(mesh.tets(c + 1, e)) - mesh.rest.col(mesh.tets(0, e));
        centroid += 0.25 * mesh.rest.col(mesh.tets(c + 1, e));
      }
      p->volumes(e) = edges.determinant() / 6.0;
      for (int i = 0; i < kModes; ++i) {
        const Eigen::Vector3d phase =
            M_PI * waves[i].second.cwiseProduct(centroid).cwiseQuotient(size);
        p->modes(i, e) = std::cos(phase.x()) * std::cos(phase.y()) * std::cos(phase.z());
      }
    }
    for (int i = 0; i < kModes; ++i) frequencies(i) = waves[i].first;
    p->training = std::make_unique<NonlinearForceSamples>(
        p->modes, p->volumes, SampleModalCoordinates(frequencies, 1.0, 100, 1).value());
    p->heldout = std::make_unique<NonlinearForceSamples>(
        p->modes, p->volumes, SampleModalCoordinates(frequencies, 1.0, 50, 2).value());
    return p;
  }();
  return *problem;
}

// Args: method (CubatureMethod as int), tolerance exponent (tolerance = 10^-arg),
// greedy candidates per step (0 = all).
void BM_TrainCubature(benchmark::State& state) {
  const Problem& problem = GetProblem();
  CubatureOptions options;
  options.method = static_cast<CubatureMethod>(state.range(0));
  options.tolerance = std::pow(10.0, -static_cast<double>(state.range(1)));
  options.greedy_candidates = static_cast<int>(state.range(2));
  CubatureResult result;
  for (auto _ : state) {
    StatusOr<CubatureResult> trained =
        TrainCubature(*problem.training, problem.heldout.get(), options);
    CHECK(trained.ok()) << trained.status().message();
    result = std::move(trained).value();
  }
  state.SetLabel(std::string(CubatureMethodName(options.method)) +
                 " K=" + std::to_string(problem.training->num_items()) +
                 " d=" + std::to_string(kModes) + " S=100+50");
  state.counters["tolerance"] = options.tolerance;
  state.counters["support"] = static_cast<double>(result.indices.size());
  state.counters["fraction_pct"] = 100.0 * result.fraction;
  state.counters["train_err"] = result.train_error;
  state.counters["heldout_err"] = result.heldout_error;
  state.counters["iterations"] = result.iterations;
  state.counters["reached"] = result.reached_tolerance ? 1 : 0;
}

BENCHMARK(BM_TrainCubature)
    ->ArgsProduct({{static_cast<int>(CubatureMethod::kReweightedLasso),
                    static_cast<int>(CubatureMethod::kGreedyNnls)},
                   {2, 3},
                   {0}})
    ->Args({static_cast<int>(CubatureMethod::kGreedyNnls), 3, 2000})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace deformplan

// glog initialized so that GLOG_v=1 (λ path) or GLOG_v=2 (greedy steps) shows the search.
int main(int argc, char** argv) { return deformplan::testing_util::RunBenchmarkMain(argc, argv); }

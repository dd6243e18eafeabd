// Cost of one frame's vertex evaluation (v, ∂v, ∂²v) for a fixed, cubature-sized set of
// vertices, on box meshes of about 1k, 10k and 50k vertices with the same r, m and element
// cubature size: the RS fast path should not grow with V. The exact path is timed at 1k as a
// reference. The bases are smooth polynomial displacement fields (timing does not depend on
// their values; computing vibration modes at 50k vertices is not this benchmark's business).
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <glog/logging.h>

#include "core/mesh/box_tet_mesh.h"
#include "core/fem/fem.h"
#include "core/model/rs_model.h"
#include "test/testing/benchmark_main.h"
#include "test/testing/polynomial_fields.h"

namespace deformplan {
namespace {

constexpr int kModes = 12;             // r
constexpr int kCubatureElements = 200;  // |T|
constexpr int kEvaluatedVertices = 200;  // K

// Every n-th index of [0, count) for `samples` indices.
std::vector<int> Spread(int count, int samples) {
  std::vector<int> out;
  for (int k = 0; k < samples; ++k) out.push_back(static_cast<int>(int64_t{k} * count / samples));
  return out;
}

struct Setup {
  int vertices = 0;
  int elements = 0;
  std::unique_ptr<RsModel> fast;
  std::unique_ptr<RsModel> exact;  // only for the smallest mesh
  std::vector<int> evaluated;
};

// Meshes are built once per size and kept for all benchmarks of that size.
const Setup& GetSetup(int cells) {
  static std::map<int, Setup> setups;
  auto it = setups.find(cells);
  if (it != setups.end()) return it->second;
  Setup& s = setups[cells];
  auto fem = BuildFemModel(MakeBoxTetMesh(Eigen::Vector3i::Constant(cells),
                                          Eigen::Vector3d(1.0, 1.0, 1.0)),
                           Material());
  CHECK(fem.ok()) << fem.status().message();
  s.vertices = fem.value().num_vertices();
  s.elements = fem.value().num_tets();
  const Eigen::MatrixXd fields = testing_util::PolynomialFields(fem.value().mesh.rest);
  const Eigen::MatrixXd rs_basis = fields.leftCols(kModes);
  const std::vector<int> elements = Spread(s.elements, kCubatureElements);
  const Eigen::VectorXd weights =
      Eigen::VectorXd::Constant(kCubatureElements, double(s.elements) / kCubatureElements);
  auto fast = RsModel::CreateFast(fem.value(), rs_basis, fields, elements, weights, {});
  CHECK(fast.ok()) << fast.status().message();
  s.fast = std::move(fast).value();
  if (cells <= 10) {
    auto exact = RsModel::CreateExact(fem.value(), rs_basis, {});
    CHECK(exact.ok()) << exact.status().message();
    s.exact = std::move(exact).value();
  }
  s.evaluated = Spread(s.vertices, kEvaluatedVertices);
  return s;
}

Derivatives Level(int64_t level) {
  switch (level) {
    case 0:
      return Derivatives::kNone;
    case 1:
      return Derivatives::kFirst;
    case 2:
      return Derivatives::kFirstAndSecond;
    default:
      LOG(FATAL) << "derivative level " << level;
  }
  return Derivatives::kNone;
}

void Run(benchmark::State& state, bool exact) {
  const Setup& s = GetSetup(static_cast<int>(state.range(0)));
  const RsModel& model = exact ? *s.exact : *s.fast;
  Eigen::VectorXd p = Eigen::VectorXd::Zero(model.dof());
  for (int k = 0; k < kModes; ++k) p[k] = 0.05 * (k + 1);
  p.tail<3>() << 0.3, -0.2, 0.5;
  VertexEvaluation out;
  for (auto _ : state) {
    model.EvaluateVertices(p, s.evaluated, Level(state.range(1)), &out);
    benchmark::DoNotOptimize(out.positions.data());
  }
  state.SetLabel("V=" + std::to_string(s.vertices) + " E=" + std::to_string(s.elements) +
                 " r=" + std::to_string(kModes) + " m=27 |T|=" + std::to_string(kCubatureElements) +
                 " K=" + std::to_string(kEvaluatedVertices) +
                 " derivs=" + std::to_string(state.range(1)));
}

void BM_RsFastPath(benchmark::State& state) { Run(state, false); }
void BM_RsExactPath(benchmark::State& state) { Run(state, true); }

// Box cells per side: 9 → 1 000 vertices, 21 → 10 648, 36 → 50 653.
BENCHMARK(BM_RsFastPath)
    ->ArgsProduct({{9, 21, 36}, {0, 1, 2}})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RsExactPath)->ArgsProduct({{9}, {0, 1, 2}})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace deformplan

int main(int argc, char** argv) {
  return deformplan::testing_util::RunBenchmarkMain(argc, argv, [] {
    benchmark::AddCustomContext("setup", "RS fast path, single thread, polynomial bases");
  });
}

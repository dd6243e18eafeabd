// Embree-backed environment and deforming-surface queries against brute force, 10k triangles.
// Run: build/test/benchmarks/deformplan_environment_benchmark --benchmark_min_time=0.2
#include <cstdio>
#include <random>

#include <benchmark/benchmark.h>

#include "core/world/deforming_surface.h"
#include "core/world/environment.h"
#include "core/math/triangle_distance.h"
#include "test/testing/test_meshes.h"
#include "test/testing/benchmark_main.h"

namespace deformplan {
namespace {

// 100 slices × 51 stacks: 2 · 100 · 50 = 10 000 triangles.
constexpr int kSlices = 100;
constexpr int kStacks = 51;

const SurfaceMesh& Mesh() {
  static const SurfaceMesh mesh = [] {
    std::mt19937 rng(1);
    return testing_meshes::MakeLumpySphere(kSlices, kStacks, 0.5, &rng);
  }();
  return mesh;
}

// Query points uniform in a cube of side 2 around the mesh (some inside, some outside).
const Eigen::Matrix3Xd& Points() {
  static const Eigen::Matrix3Xd points = [] {
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> u(-1, 1);
    Eigen::Matrix3Xd p(3, 1024);
    for (int k = 0; k < p.cols(); ++k) p.col(k) = Eigen::Vector3d(u(rng), u(rng), u(rng));
    return p;
  }();
  return points;
}

void BM_BruteForceClosestPoint(benchmark::State& state) {
  const SurfaceMesh& m = Mesh();
  int k = 0;
  for (auto _ : state) {
    const Eigen::Vector3d x = Points().col(k++ % Points().cols());
    double best = std::numeric_limits<double>::infinity();
    for (int t = 0; t < m.num_triangles(); ++t) {
      best = std::min(best, ClosestPointOnTriangle(x, m.vertices.col(m.triangles(0, t)),
                                                   m.vertices.col(m.triangles(1, t)),
                                                   m.vertices.col(m.triangles(2, t)))
                                .squared_distance);
    }
    benchmark::DoNotOptimize(best);
  }
  state.counters["triangles"] = m.num_triangles();
}
BENCHMARK(BM_BruteForceClosestPoint);

// Unsigned closest point through the BVH (DeformingSurface, refit scene).
void BM_EmbreeClosestPoint(benchmark::State& state) {
  const DeformingSurface surface(Mesh(), 1);
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(surface.ClosestPoint(0, Points().col(k++ % Points().cols())));
  }
  state.counters["triangles"] = Mesh().num_triangles();
}
BENCHMARK(BM_EmbreeClosestPoint);

// Signed distance, closest point and normal (closest point + three parity rays).
void BM_EnvironmentSignedQuery(benchmark::State& state) {
  const Environment env = Environment::Create(std::nullopt, {{Mesh(), MeshPose()}}).value();
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(env.Query(Points().col(k++ % Points().cols())));
  }
  state.counters["triangles"] = Mesh().num_triangles();
}
BENCHMARK(BM_EnvironmentSignedQuery);

// The contact-set query: "within ε1 = 1 cm?", culled by the bounded BVH search.
void BM_EnvironmentBoundedQuery(benchmark::State& state) {
  const Environment env = Environment::Create(std::nullopt, {{Mesh(), MeshPose()}}).value();
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(env.Query(Points().col(k++ % Points().cols()), 0.01));
  }
  state.counters["triangles"] = Mesh().num_triangles();
}
BENCHMARK(BM_EnvironmentBoundedQuery);

// Per-frame BVH refit after moving every vertex (LOW scene + REFIT geometry).
void BM_DeformingSurfaceRefit(benchmark::State& state) {
  DeformingSurface surface(Mesh(), 1);
  const Eigen::Matrix3Xd moved[2] = {Mesh().vertices * 1.05, Mesh().vertices * 0.97};
  int k = 0;
  for (auto _ : state) surface.Update(0, moved[k++ % 2]);
  state.counters["triangles"] = Mesh().num_triangles();
}
BENCHMARK(BM_DeformingSurfaceRefit)->Unit(benchmark::kMicrosecond);

// For contrast with the refit: building a one-frame surface from scratch (device included).
void BM_DeformingSurfaceBuild(benchmark::State& state) {
  for (auto _ : state) {
    DeformingSurface surface(Mesh(), 1);
    benchmark::DoNotOptimize(surface.num_frames());
  }
}
BENCHMARK(BM_DeformingSurfaceBuild)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace deformplan

int main(int argc, char** argv) {
  return deformplan::testing_util::RunBenchmarkMain(argc, argv, [] {
    std::printf("setup: lumpy sphere, %d triangles, %d vertices; %d query points uniform in "
                "[-1, 1]^3; queries single-threaded\n",
                deformplan::Mesh().num_triangles(), deformplan::Mesh().num_vertices(),
                static_cast<int>(deformplan::Points().cols()));
  });
}

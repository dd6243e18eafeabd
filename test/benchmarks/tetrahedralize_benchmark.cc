// Tetrahedralization timings at about 30k tets on a UV sphere of radius 1 with 32 rings and
// 64 segments (1 986 vertices, 3 968 triangles).
#include <benchmark/benchmark.h>

#include "core/mesh/surface_embedding.h"
#include "core/mesh/tetgen_tetrahedralizer.h"
#include "core/mesh/voxel_tetrahedralizer.h"
#include "test/testing/procedural_surfaces.h"
#include "test/testing/benchmark_main.h"

namespace deformplan {
namespace {

const SurfaceMesh& Sphere() {
  static const SurfaceMesh sphere = testing_util::MakeUvSphere({0, 0, 0}, 1.0, 32, 64);
  return sphere;
}

void SetCounters(benchmark::State& state, const TetMesh& mesh) {
  state.counters["tets"] = mesh.num_tets();
  state.counters["vertices"] = mesh.num_vertices();
  state.counters["surface_triangles"] = Sphere().num_triangles();
}

// Argument: cells along the longest axis (20 gives 31k tets). Runs on all TBB threads, so the
// CPU column (this thread only) undercounts; read the wall time.
void BM_VoxelTetrahedralize(benchmark::State& state) {
  VoxelTetrahedralizerOptions options;
  options.resolution = static_cast<int>(state.range(0));
  TetMesh mesh;
  for (auto _ : state) mesh = VoxelTetrahedralize(Sphere(), options).value();
  SetCounters(state, mesh);
}
BENCHMARK(BM_VoxelTetrahedralize)
    ->ArgName("resolution")
    ->Arg(20)
    ->Arg(40)
    ->Unit(benchmark::kMillisecond);

// Binding all surface vertices to the voxel mesh.
void BM_EmbedSurface(benchmark::State& state) {
  VoxelTetrahedralizerOptions options;
  options.resolution = static_cast<int>(state.range(0));
  const TetMesh mesh = VoxelTetrahedralize(Sphere(), options).value();
  for (auto _ : state) benchmark::DoNotOptimize(EmbedSurface(mesh, Sphere()).value());
  SetCounters(state, mesh);
}
BENCHMARK(BM_EmbedSurface)->ArgName("resolution")->Arg(20)->Unit(benchmark::kMillisecond);

#ifdef DEFORMPLAN_WITH_TETGEN
// Argument: tet volume bound in 1e-6 m³ (radius-edge ratio 1.414); 0 (unbounded) gives 23k
// tets, 800 gives 39k.
void BM_TetGenTetrahedralize(benchmark::State& state) {
  TetGenOptions options;
  options.max_volume = state.range(0) * 1e-6;
  TetMesh mesh;
  for (auto _ : state) mesh = TetGenTetrahedralize(Sphere(), options).value();
  SetCounters(state, mesh);
}
BENCHMARK(BM_TetGenTetrahedralize)
    ->ArgName("max_volume_1e-6")
    ->Arg(0)
    ->Arg(800)
    ->Unit(benchmark::kMillisecond);
#endif

}  // namespace
}  // namespace deformplan

int main(int argc, char** argv) { return deformplan::testing_util::RunBenchmarkMain(argc, argv); }

// Wall time of ImportSurfaceMesh (fork + assimp read + weld + topology) on assimp test models
// of increasing size. Each iteration forks a fresh importer process, as a real import does.
#include <benchmark/benchmark.h>
#include <glog/logging.h>

#include <string>

#include "core/mesh/mesh_import.h"
#include "test/testing/benchmark_main.h"

namespace deformplan {
namespace {

const char* const kModels[] = {"OBJ/box.obj", "3DS/fels.3ds", "OBJ/spider.obj",
                               "BLEND/HUMAN.blend"};

void BM_ImportSurfaceMesh(benchmark::State& state) {
  const std::string path = std::string(DEFORMPLAN_ASSIMP_MODELS) + "/" + kModels[state.range(0)];
  int triangles = 0;
  for (auto _ : state) {
    const StatusOr<ImportedMesh> m = ImportSurfaceMesh(path);
    CHECK(m.ok()) << m.status().message();
    // No DoNotOptimize: the fork is a side effect, and benchmark 1.7.1's DoNotOptimize(int&)
    // corrupted this counter under GCC 12 -O3.
    triangles = m.value().mesh.num_triangles();
  }
  state.SetLabel(std::string(kModels[state.range(0)]) + ", " + std::to_string(triangles) +
                 " triangles after weld");
}
BENCHMARK(BM_ImportSurfaceMesh)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace deformplan

int main(int argc, char** argv) { return deformplan::testing_util::RunBenchmarkMain(argc, argv); }

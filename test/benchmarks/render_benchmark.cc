// Frames per second of the ray caster at 640×480: a 10k-triangle body moving over the gridded
// ground beside an obstacle, with soft shadows and the centre-of-mass path, on 1 and 2 TBB
// threads, with and without PNG encoding (zlib level 1).
// Run: build/test/benchmarks/deformplan_render_benchmark --benchmark_min_time=0.5
#include <cstdio>
#include <random>

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include "core/render/png.h"
#include "core/render/renderer.h"
#include "test/testing/benchmark_main.h"
#include "test/testing/test_meshes.h"

namespace deformplan {
namespace {

constexpr int kFrames = 40;

const SurfaceMesh& Body() {
  static const SurfaceMesh mesh = [] {
    std::mt19937 rng(1);
    return testing_meshes::MakeLumpySphere(100, 51, 0.25, &rng);  // 10 000 triangles
  }();
  return mesh;
}

// Frame i: the body hops along +x, squashed as it lands.
Eigen::Matrix3Xd FramePositions(int i) {
  const double t = double(i) / kFrames;
  Eigen::Matrix3Xd x = Body().vertices;
  x.row(2) *= 1.0 - 0.3 * std::abs(std::cos(3.14159 * 2 * t));
  x.colwise() += Eigen::Vector3d(-0.8 + 1.6 * t, 0, 0.3 + 0.5 * std::sin(3.14159 * 2 * t) * std::sin(3.14159 * 2 * t));
  return x;
}

void BM_RenderFrame(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const bool encode = state.range(1) != 0;
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  RenderWorld world;
  world.ground = GroundPlane();
  world.obstacles.push_back(testing_meshes::MakeBoxSurface(Eigen::Vector3d(0.3, 0.4, 0),
                                                           Eigen::Vector3d(0.7, 0.8, 0.5)));
  world.body_triangles = Body().triangles;
  world.num_body_vertices = Body().num_vertices();
  StatusOr<std::unique_ptr<Renderer>> renderer = Renderer::Create(world, RenderOptions());
  CHECK(renderer.ok()) << renderer.status().message();
  std::vector<Eigen::Matrix3Xd> frames;
  Eigen::Matrix3Xd path(3, kFrames);
  for (int i = 0; i < kFrames; ++i) {
    frames.push_back(FramePositions(i));
    path.col(i) = frames.back().rowwise().mean();
  }
  const Camera camera = FrameBox(Eigen::AlignedBox3d(Eigen::Vector3d(-1.1, -0.3, 0),
                                                     Eigen::Vector3d(1.1, 0.8, 1.1)),
                                 Eigen::Vector3d(0, -1, 0.35), Eigen::Vector3d::UnitZ(), 40,
                                 640.0 / 480.0, 1.05);
  int i = 0;
  for (auto _ : state) {
    FrameOverlay overlay;
    overlay.path = path;
    overlay.marker = path.col(i % kFrames);
    StatusOr<RgbImage> image = renderer.value()->Render(camera, frames[i % kFrames], {}, overlay);
    CHECK(image.ok()) << image.status().message();
    if (encode) {
      StatusOr<std::string> png = EncodePng(image.value());
      benchmark::DoNotOptimize(png);
    }
    benchmark::DoNotOptimize(image);
    ++i;
  }
  state.counters["frames_per_s"] = benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderFrame)
    ->ArgNames({"threads", "png"})
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace deformplan

int main(int argc, char** argv) {
  return deformplan::testing_util::RunBenchmarkMain(argc, argv, [] {
    std::printf("640 x 480, body %d triangles (lumpy sphere), ground grid, one box obstacle, "
                "soft shadows (1 shadow ray per pixel), path overlay\n",
                deformplan::Body().num_triangles());
  });
}

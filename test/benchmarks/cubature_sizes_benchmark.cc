// Cubature sizes against the paper's (docs/method.md §6: the kinetic set keeps 12% of the
// spider's elements, the drag set 0.7% of the fish's surface patches), at a held-out relative
// force error of at most 5%. One iteration per configuration; the figures are counters, the
// setup is in the name and label. Run:
//   build/test/benchmarks/deformplan_cubature_sizes_benchmark
//
// Both bodies go through the precompute pipeline (core/body/precompute.h: FEM with linear tets,
// r linear modes, 20 modal derivatives in the fast path's basis, the "reconstruction" element
// set) and are evaluated by the RS model on that set (RsModel::CreateFast), as the optimizer
// evaluates them. Trainer: greedy NNLS scoring 1000 random candidates per step (the body
// default), training tolerance 2.5% or 3% for the drag set, 2% or 3% for the spider's two
// sets (reconstruction and kinetic share it; the fish's reconstruction set uses 3%) (held-out
// errors run slightly above training ones; with balanced blocks the trained error is about the RMS
// of the three block errors, so the u block's can exceed it).
//
// Spider: /usr/share/assimp/models/OBJ/spider.obj (assimp's test data, read in place, not
// copied: 18 open parts), scaled to 0.2 m along y (its up axis), voxelized (the legs are one
// to three cells thick; surface cells are always kept, so they survive), E = 1e5 Pa default
// material, r = 12. Kinetic set: items are vertices (the kinetic term Σ_j m_j J_jᵀ A_j is a
// vertex sum), trained on frame triples from BodyKineticFrameSampling.
//
// Fish: core/mesh/fish_surface.h (0.6 m), TetGen (quality 1.414) when available, else voxel;
// E = 2e4 Pa, ν = 0.45, ρ = 1000 kg/m³ (scenes/swimmer.json), r = 8, no gravity. Drag set:
// items are the tet mesh's boundary faces, trained on SampleDragPosePairs steps (modal_scale
// 0.2, modal_rate 1, rotation 1 rad, 0.3 m/s, 1 rad/s, h = 0.05 s) as in drag_benchmark.cc.
//
// Besides the whole-vector error the trainer fits, the counters give the held-out error of
// each block of the generalized force separately: err_u (the r deformation rows, what drives
// the shape), err_c (translation), err_w (rotation). A set can fit the large rigid rows and
// still miss the deformation rows; these show whether it does.
#include <benchmark/benchmark.h>
#include <glog/logging.h>

#include <chrono>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/body/body_cubature.h"
#include "core/cubature/drag_cubature.h"
#include "core/mesh/fish_surface.h"
#include "core/world/fluid_drag.h"
#include "core/cubature/kinetic_cubature.h"
#include "core/mesh/mesh_import.h"
#include "core/body/precompute.h"
#include "core/model/rs_model.h"
#include "core/mesh/surface_patches.h"
#include "test/testing/benchmark_main.h"
#include "test/testing/row_block_samples.h"

namespace deformplan {
namespace {

const char kSpider[] = DEFORMPLAN_ASSIMP_MODELS "/OBJ/spider.obj";
constexpr double kTimeStep = 0.05;

using testing_util::RowBlockSamples;

// Held-out errors per block u, c, w of a set, as counters.
void BlockErrors(const CubatureSamples& heldout, const FrameLayout& layout,
                 const std::vector<int>& indices, const Eigen::VectorXd& weights,
                 benchmark::State* state) {
  const std::pair<const char*, std::pair<int, int>> blocks[] = {
      {"err_u", {0, layout.r}}, {"err_c", {layout.c(), 3}}, {"err_w", {layout.w(), 3}}};
  for (const auto& [name, rows] : blocks) {
    const StatusOr<double> error =
        CubatureRelativeError(RowBlockSamples(heldout, rows.first, rows.second), indices, weights);
    state->counters[name] = error.ok() ? error.value() : -1.0;
  }
}

const StoredCubature& FindSet(const Body& body, const std::string& name) {
  for (const StoredCubature& set : body.cubature)
    if (set.name == name) return set;
  LOG(FATAL) << "no cubature set " << name;
  return body.cubature.front();
}

std::vector<int> ToVector(const Eigen::VectorXi& v) { return {v.data(), v.data() + v.size()}; }

// The RS model the optimizer evaluates: fast path on the body's reconstruction set.
std::unique_ptr<RsModel> FastModel(const FemModel& fem, const Body& body,
                                   const Eigen::Vector3d& gravity) {
  const StoredCubature& set = FindSet(body, kReconstructionCubature);
  RsModelOptions options;
  options.gravity = gravity;
  StatusOr<std::unique_ptr<RsModel>> model = RsModel::CreateFast(
      fem, body.modes, body.extended_basis, ToVector(set.indices), set.weights, options);
  CHECK(model.ok()) << model.status().message();
  return std::move(model).value();
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// range(0): voxel resolution along the longest side; range(1): training frame triples;
// range(2): 1 to balance the u, c, w rows in training (BodyCubatureOptions default), 0 not;
// range(3): training tolerance in ‰.
void BM_SpiderKinetic(benchmark::State& state) {
  PrecomputeOptions options;
  options.import.units.mode = MeshScaleOptions::Mode::kTargetHeight;
  options.import.units.target_height_m = 0.2;
  options.import.units.height_axis = 1;
  options.tetrahedralize.voxel.resolution = static_cast<int>(state.range(0));
  options.modes.num_modes = 12;
  options.cubature_training.trainer.tolerance = 1e-3 * static_cast<double>(state.range(3));
  options.cubature_training.training_samples = static_cast<int>(state.range(1));
  options.cubature_training.heldout_samples = 20;
  options.cubature_training.balance_kinetic_blocks = state.range(2) == 1;
  for (auto _ : state) {
    PrecomputeReport report;
    const auto start = std::chrono::steady_clock::now();
    const StatusOr<Body> body = PrecomputeFromFile(kSpider, options, &report);
    if (!body.ok()) {
      state.SkipWithError(body.status().message().c_str());
      return;
    }
    state.counters["seconds"] = SecondsSince(start);
    const StatusOr<FemModel> fem = BuildFemModel(body.value().mesh, body.value().material);
    CHECK(fem.ok()) << fem.status().message();
    const std::unique_ptr<RsModel> model =
        FastModel(fem.value(), body.value(), RsModelOptions().gravity);
    const StoredCubature& kinetic = FindSet(body.value(), kKineticCubature);
    const KineticCubatureSamples heldout(
        *model,
        SampleKineticFrames(body.value().eigenvalues.cwiseSqrt(),
                            BodyKineticFrameSampling(fem.value().mesh.rest, body.value().modes,
                                                     options.cubature_training, true))
            .value());
    const int kept = static_cast<int>(kinetic.indices.size());
    state.counters["vertices"] = report.num_vertices;
    state.counters["tets"] = report.num_tets;
    state.counters["kept"] = kept;
    state.counters["pct_vertices"] = 100.0 * kept / report.num_vertices;
    state.counters["pct_tets"] = 100.0 * kept / report.num_tets;
    state.counters["heldout_err"] = kinetic.heldout_error;
    BlockErrors(heldout, model->layout(), ToVector(kinetic.indices), kinetic.weights, &state);
    const StoredCubature& reconstruction = FindSet(body.value(), kReconstructionCubature);
    state.counters["recon_kept"] = static_cast<double>(reconstruction.indices.size());
    state.counters["recon_err"] = reconstruction.heldout_error;
    state.SetLabel("spider.obj voxel V=" + std::to_string(report.num_vertices) +
                   " E=" + std::to_string(report.num_tets) +
                   " r=12 n=18 train=" + std::to_string(state.range(1)) +
                   " heldout=20 tol=" + std::to_string(state.range(3)) + "permille" +
                   (state.range(2) == 1 ? " balanced" : " unbalanced"));
  }
}
BENCHMARK(BM_SpiderKinetic)
    ->ArgNames({"res", "train", "balanced", "tol"})
    ->Args({40, 40, 0, 30})
    ->Args({40, 40, 1, 30})
    ->Args({40, 160, 1, 20})
    ->Args({64, 40, 1, 30})
    ->Args({64, 160, 1, 30})
    ->Args({64, 160, 1, 20})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

// range(0), range(1): fish rings and segments (the surface has 2·rings·segments triangles);
// range(2): training steps; range(3): 0 greedy NNLS, 1 best of greedy and reweighted Lasso;
// range(4): training tolerance in ‰.
void BM_FishDrag(benchmark::State& state) {
  FishSurfaceOptions shape;
  shape.rings = static_cast<int>(state.range(0));
  shape.segments = static_cast<int>(state.range(1));
  const SurfaceMesh fish = MakeFishSurface(shape).value();
  PrecomputeOptions options;
  options.tetrahedralize.method = kTetGenAvailable ? TetMethod::kTetGen : TetMethod::kVoxel;
  options.tetrahedralize.voxel.resolution = 3 * shape.rings / 2;
  options.material.youngs_modulus = 2e4;
  options.material.poisson_ratio = 0.45;
  options.material.density = 1000;
  options.modes.num_modes = 8;
  options.cubature_training.trainer.tolerance = 0.03;  // The fish's reconstruction set.
  CubatureOptions trainer = options.cubature_training.trainer;
  trainer.tolerance = 1e-3 * static_cast<double>(state.range(4));
  if (state.range(3) == 1) trainer.method = CubatureMethod::kBestOfBoth;
  for (auto _ : state) {
    PrecomputeReport report;
    const StatusOr<Body> body = PrecomputeFromSurface(fish, options, &report);
    if (!body.ok()) {
      state.SkipWithError(body.status().message().c_str());
      return;
    }
    const StatusOr<FemModel> fem = BuildFemModel(body.value().mesh, body.value().material);
    CHECK(fem.ok()) << fem.status().message();
    const std::unique_ptr<RsModel> model =
        FastModel(fem.value(), body.value(), Eigen::Vector3d::Zero());
    const SurfacePatches patches = ExtractSurfacePatches(body.value().mesh).value();
    const FluidDrag full =
        FluidDrag::Create(*model, patches.triangles, Eigen::VectorXd::Ones(patches.num_patches()),
                          FluidDragOptions(), kTimeStep)
            .value();
    DragPosePairOptions pairs;
    pairs.modal_scale = 0.2;
    pairs.modal_rate = 1.0;
    pairs.num_pairs = static_cast<int>(state.range(2));
    const Eigen::VectorXd frequencies = body.value().eigenvalues.cwiseSqrt();
    const DragPosePairs training =
        SampleDragPosePairs(model->layout(), frequencies, kTimeStep, pairs).value();
    pairs.num_pairs = 50;
    pairs.seed = 2;
    const DragPosePairs heldout =
        SampleDragPosePairs(model->layout(), frequencies, kTimeStep, pairs).value();
    const auto start = std::chrono::steady_clock::now();
    const StatusOr<DragCubature> cubature = TrainDragCubature(full, training, heldout, trainer);
    if (!cubature.ok()) {
      state.SkipWithError(cubature.status().message().c_str());
      return;
    }
    state.counters["train_s"] = SecondsSince(start);
    const CubatureResult& result = cubature.value().result;
    const int kept = static_cast<int>(result.indices.size());
    state.counters["vertices"] = report.num_vertices;
    state.counters["tets"] = report.num_tets;
    state.counters["patches"] = patches.num_patches();
    state.counters["kept"] = kept;
    state.counters["pct_patches"] = 100.0 * result.fraction;
    state.counters["train_err"] = result.train_error;
    state.counters["heldout_err"] = result.heldout_error;
    BlockErrors(DragCubatureSamples(full, heldout), model->layout(), result.indices, result.weights,
                &state);
    state.SetLabel(std::string("fish ") + TetMethodName(options.tetrahedralize.method) +
                   " surface_tris=" + std::to_string(fish.num_triangles()) +
                   " r=8 n=14 train=" + std::to_string(state.range(2)) +
                   " heldout=50 tol=" + std::to_string(state.range(4)) + "permille " +
                   CubatureMethodName(result.method));
  }
}
BENCHMARK(BM_FishDrag)
    ->ArgNames({"rings", "segments", "train", "lasso", "tol"})
    ->Args({24, 12, 400, 0, 30})
    ->Args({48, 24, 400, 0, 30})
    ->Args({96, 48, 400, 0, 30})
    ->Args({96, 48, 400, 0, 25})
    ->Args({48, 24, 800, 0, 30})
    ->Args({48, 24, 400, 1, 30})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace
}  // namespace deformplan

int main(int argc, char** argv) {
  FLAGS_minloglevel = 1;  // The pipeline's stage lines would bury the table.
  return deformplan::testing_util::RunBenchmarkMain(argc, argv);
}

// deformplan_precompute: a user's surface mesh in, a precomputed body file out.
//
//   deformplan_precompute --mesh=letter_t.obj --out=letter_t.body --height=1 --modes=12
//
// Stages: import → tetrahedralize → FEM → modes → modal derivatives → extended basis →
// cubature training → save. Progress lines go to stderr (glog), the summary to stdout. On any
// error (bad flag value, unreadable mesh, failed stage) the message goes to stderr, the exit
// code is non-zero, and no output file is written: all outputs are written at the very end.
// The output files' missing folders are created (with parents) once the flags are valid.
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/base/atomic_file.h"
#include "core/body/body_file.h"
#include "core/body/body_summary.h"
#include "core/base/output_folder.h"
#include "core/body/precompute.h"
#include "core/base/stage_timer.h"
#include "core/mesh/cube_split.h"
#include "core/mesh/vtk_export.h"
#include "tools/memory_flags.h"
#include "tools/tool_flags.h"

DEFINE_string(mesh, "", "Surface mesh to precompute (any format assimp reads). Required.");
DEFINE_string(out, "", "Body file to write. Required.");
DEFINE_int32(modes, 12, "Number r of non-rigid linear modes (the RS coordinates u).");
DEFINE_double(youngs_modulus, deformplan::Material().youngs_modulus, "Young's modulus E, Pa.");
DEFINE_double(poisson_ratio, deformplan::Material().poisson_ratio, "Poisson ratio, (-1, 0.5).");
DEFINE_double(density, deformplan::Material().density, "Density, kg/m^3.");
DEFINE_string(tet_method, "voxel",
              "voxel (robust: open, multi-part, self-intersecting surfaces) or tetgen "
              "(conforming; closed manifold surfaces only).");
DEFINE_int32(voxel_resolution, deformplan::VoxelTetrahedralizerOptions().resolution,
             "Voxel path: cells along the longest bounding-box side.");
DEFINE_string(voxel_cell_split,
              deformplan::CubeSplitName(deformplan::VoxelTetrahedralizerOptions().cell_split),
              "Voxel path: freudenthal6 (six tets per cell) or centred24 (24 around the cell's "
              "and faces' centres: finer tets on the same grid, for thin parts).");
DEFINE_double(tetgen_quality, deformplan::TetGenOptions().max_radius_edge_ratio,
              "TetGen path: radius-edge ratio bound (0 = no quality refinement, else >= 1).");
DEFINE_double(tetgen_max_volume, deformplan::TetGenOptions().max_volume,
              "TetGen path: largest tet volume, m^3 (0 = unbounded).");
DEFINE_double(height, 0.0,
              "Scale the mesh so its extent along --height_axis is this many meters. "
              "Excludes --scale.");
DEFINE_string(height_axis, "z", "Axis --height is measured along: x, y or z.");
DEFINE_double(scale, 1.0, "Uniform factor from file units to meters. Excludes --height.");
DEFINE_bool(modal_derivatives, true, "Extend the Euclidean basis with modal derivatives.");
// 20, not all r(r+1)/2: the reconstruction's cost and its cubature training data grow with
// m = r + derivatives (training holds 8·m·S·E bytes: 2.4 GB for r = 20, all 210, 33k tets).
DEFINE_int32(max_derivatives, 20,
             "Modal derivative columns kept, lowest lambda_i lambda_j first (-1 = all r(r+1)/2).");
DEFINE_bool(cubature, true, "Train the reconstruction and kinetic cubature sets.");
DEFINE_double(cubature_tolerance, deformplan::CubatureOptions().tolerance,
              "Relative training error each cubature set must reach, (0, 1).");
DEFINE_string(cubature_method,
              deformplan::CubatureMethodName(deformplan::DefaultBodyCubatureTrainer().method),
              "Cubature trainer: GreedyNnls (fast), ReweightedLasso (smaller sets, slower) or "
              "BestOfBoth.");
DEFINE_int32(cubature_samples, deformplan::BodyCubatureOptions().training_samples,
             "Training poses per cubature set.");
DEFINE_string(summary_json, "", "Also write the summary as JSON to this file.");
DEFINE_string(vtk, "", "Also write the tet mesh (with its modes) to this .vtk or .vtu file.");

namespace deformplan {
namespace {

// "--name=value: why". gflags prints doubles with 17 digits (0.7 as 0.69999999999999996);
// 15 give back what the user typed.
std::string FlagError(const std::string& name, const std::string& why) {
  const gflags::CommandLineFlagInfo info = gflags::GetCommandLineFlagInfoOrDie(name.c_str());
  std::ostringstream message;
  message << "--" << name << "=";
  if (info.type == "double") {
    message << std::setprecision(15) << std::stod(info.current_value);
  } else {
    message << info.current_value;
  }
  message << ": " << why;
  return message.str();
}

bool IsSet(const char* name) { return !gflags::GetCommandLineFlagInfoOrDie(name).is_default; }

// Applies one flag to `options` and validates the result; the defaults are valid, so a failure
// is this flag's fault and is reported against it.
Status Apply(const std::string& name, PrecomputeOptions* options,
             const std::function<void(PrecomputeOptions*)>& set) {
  set(options);
  std::string why;
  if (options->IsValid(&why)) return Status::Ok();
  return Status::Error(FlagError(name, why));
}

// The output file flags that are set, by flag name.
std::vector<std::pair<std::string, std::string>> OutputPaths() {
  std::vector<std::pair<std::string, std::string>> paths;
  for (const auto& [name, path] : {std::pair<std::string, std::string>{"out", FLAGS_out},
                                   {"summary_json", FLAGS_summary_json},
                                   {"vtk", FLAGS_vtk}}) {
    if (!path.empty()) paths.emplace_back(name, path);
  }
  return paths;
}

// Before hours of work are spent: every output file's folder, with its parents, exists.
Status CreateOutputFolders() {
  for (const auto& [name, path] : OutputPaths()) {
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    if (parent.empty()) continue;
    if (Status status = CreateOutputFolder(parent.string()); !status.ok()) {
      return Status::Error(FlagError(name, status.message()));
    }
  }
  return Status::Ok();
}

// The one place flags become options. Creates nothing, so a bad flag leaves no trace.
StatusOr<PrecomputeOptions> OptionsFromFlags() {
  if (FLAGS_mesh.empty()) return Status::Error("--mesh is required");
  if (FLAGS_out.empty()) return Status::Error("--out is required");
  for (const auto& [name, path] : OutputPaths()) {
    if (std::filesystem::is_directory(path)) {
      return Status::Error(FlagError(name, "is a directory"));
    }
  }
  if (!FLAGS_vtk.empty()) {
    const std::string extension = std::filesystem::path(FLAGS_vtk).extension().string();
    if (extension != ".vtk" && extension != ".vtu") {
      return Status::Error(FlagError("vtk", "the extension must be .vtk or .vtu"));
    }
  }
  if (IsSet("height") && IsSet("scale")) {
    return Status::Error("--height and --scale are mutually exclusive; give one");
  }

  PrecomputeOptions options;
  StatusOr<TetMethod> method = ParseTetMethod(FLAGS_tet_method);
  if (!method.ok()) return Status::Error(FlagError("tet_method", method.status().message()));
  int height_axis = -1;
  for (int axis = 0; axis < 3; ++axis) {
    if (FLAGS_height_axis == std::string(1, "xyz"[axis])) height_axis = axis;
  }
  if (height_axis < 0) return Status::Error(FlagError("height_axis", "must be x, y or z"));
  const std::optional<CubeSplit> cell_split = CubeSplitFromName(FLAGS_voxel_cell_split);
  if (!cell_split) {
    return Status::Error(
        FlagError("voxel_cell_split", "must be freudenthal6 or centred24"));
  }
  std::optional<CubatureMethod> cubature_method;
  for (CubatureMethod m : {CubatureMethod::kGreedyNnls, CubatureMethod::kReweightedLasso,
                           CubatureMethod::kBestOfBoth}) {
    if (FLAGS_cubature_method == CubatureMethodName(m)) cubature_method = m;
  }
  if (!cubature_method) {
    return Status::Error(
        FlagError("cubature_method", "must be GreedyNnls, ReweightedLasso or BestOfBoth"));
  }
  if (FLAGS_max_derivatives < -1) {
    return Status::Error(FlagError("max_derivatives", "must be >= 0, or -1 for all"));
  }

  using O = PrecomputeOptions;
  const std::vector<std::pair<std::string, std::function<void(O*)>>> setters = {
      {"modes", [](O* o) { o->modes.num_modes = FLAGS_modes; }},
      {"youngs_modulus", [](O* o) { o->material.youngs_modulus = FLAGS_youngs_modulus; }},
      {"poisson_ratio", [](O* o) { o->material.poisson_ratio = FLAGS_poisson_ratio; }},
      {"density", [](O* o) { o->material.density = FLAGS_density; }},
      {"tet_method", [&](O* o) { o->tetrahedralize.method = method.value(); }},
      {"voxel_resolution",
       [](O* o) { o->tetrahedralize.voxel.resolution = FLAGS_voxel_resolution; }},
      {"voxel_cell_split", [&](O* o) { o->tetrahedralize.voxel.cell_split = cell_split.value(); }},
      {"tetgen_quality",
       [](O* o) { o->tetrahedralize.tetgen.max_radius_edge_ratio = FLAGS_tetgen_quality; }},
      {"tetgen_max_volume",
       [](O* o) { o->tetrahedralize.tetgen.max_volume = FLAGS_tetgen_max_volume; }},
      {"scale",
       [](O* o) {
         o->import.units.mode = MeshScaleOptions::Mode::kUniformScale;
         o->import.units.uniform_scale = FLAGS_scale;
       }},
      {"modal_derivatives", [](O* o) { o->modal_derivatives = FLAGS_modal_derivatives; }},
      {"max_derivatives",
       [](O* o) {
         o->extended_basis.max_derivatives =
             FLAGS_max_derivatives < 0 ? std::numeric_limits<int>::max() : FLAGS_max_derivatives;
       }},
      {"cubature", [](O* o) { o->cubature = FLAGS_cubature; }},
      {"cubature_tolerance",
       [](O* o) { o->cubature_training.trainer.tolerance = FLAGS_cubature_tolerance; }},
      {"cubature_method", [&](O* o) { o->cubature_training.trainer.method = *cubature_method; }},
      {"cubature_samples",
       [](O* o) { o->cubature_training.training_samples = FLAGS_cubature_samples; }},
  };
  for (const auto& [name, set] : setters) {
    if (Status status = Apply(name, &options, set); !status.ok()) return status;
  }
  if (IsSet("height")) {
    Status status = Apply("height", &options, [height_axis](O* o) {
      o->import.units.mode = MeshScaleOptions::Mode::kTargetHeight;
      o->import.units.target_height_m = FLAGS_height;
      o->import.units.height_axis = height_axis;
    });
    if (!status.ok()) return status;
  }
  StatusOr<double> max_memory = MaxMemoryBytesFromFlags();
  if (!max_memory.ok()) return max_memory.status();
  options.max_memory_bytes = max_memory.value();
  return options;
}

// The tet mesh with each mode as a displacement field mode_1 … mode_r, for ParaView.
Status WriteBodyVtk(const std::string& path, const Body& body) {
  std::vector<VtkField> fields;
  for (int k = 0; k < body.modes.cols(); ++k) {
    fields.push_back({"mode_" + std::to_string(k + 1),
                      Eigen::Map<const Eigen::Matrix3Xd>(body.modes.col(k).data(), 3,
                                                         body.mesh.num_vertices())});
  }
  return WriteVtk(path, body.mesh, fields);
}

int Run() {
  StatusOr<PrecomputeOptions> options = OptionsFromFlags();
  if (!options.ok()) return Fail(options.status().message());
  if (Status folders = CreateOutputFolders(); !folders.ok()) return Fail(folders.message());

  PrecomputeReport report;
  StatusOr<Body> body = PrecomputeFromFile(FLAGS_mesh, options.value(), &report);
  if (!body.ok()) return Fail(body.status().message());

  // Outputs, all or nothing: the VTK file first (WriteVtk is atomic itself), then the body and
  // the JSON as one atomic set; if that fails the VTK file is removed again.
  if (!FLAGS_vtk.empty()) {
    if (Status status = WriteBodyVtk(FLAGS_vtk, body.value()); !status.ok()) {
      return Fail(status.message());
    }
  }
  const StageTimer serialize("serialize");
  std::vector<std::pair<std::string, std::string>> files = {
      {FLAGS_out, SerializeBody(body.value())}};
  report.timings.push_back(serialize.Elapsed());
  if (!FLAGS_summary_json.empty()) {
    files.emplace_back(FLAGS_summary_json, PrecomputeSummaryJson(report));
  }
  const StageTimer write("write");
  if (Status status = WriteFilesAtomically(files); !status.ok()) {
    if (!FLAGS_vtk.empty()) std::remove(FLAGS_vtk.c_str());
    return Fail(status.message());
  }
  report.timings.push_back(write.Elapsed());

  std::cout << PrecomputeSummaryText(report) << "wrote " << FLAGS_out;
  if (!FLAGS_summary_json.empty()) std::cout << ", " << FLAGS_summary_json;
  if (!FLAGS_vtk.empty()) std::cout << ", " << FLAGS_vtk;
  std::cout << std::endl;
  return 0;
}

}  // namespace
}  // namespace deformplan

int main(int argc, char** argv) {
  deformplan::InitTool(
      "precomputes a deformable body: deformplan_precompute --mesh=FILE --out=BODY [flags]",
      __FILE__, &argc, &argv);
  return deformplan::Run();
}

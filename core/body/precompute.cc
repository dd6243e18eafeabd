#include "core/body/precompute.h"

#include <glog/logging.h>

#include <algorithm>
#include <string>
#include <utility>

#include "core/base/binary_io.h"
#include "core/base/memory_limit.h"

namespace deformplan {
namespace {

// An error of `stage`, keeping the stage's own message (which names file, field and value).
Status StageError(const std::string& stage, const Status& status) {
  return Status::Error(stage + " failed: " + status.message());
}

// Records a finished stage and logs its progress line.
void Finish(const StageTimer& timer, PrecomputeReport* report) {
  const StageTiming timing = timer.Elapsed();
  LOG(INFO) << "precompute: " << timing.stage << " done in " << timing.wall_seconds << " s (CPU "
            << timing.cpu_seconds << " s)";
  report->timings.push_back(timing);
}

// Every stage after the import; appends to `report`.
StatusOr<Body> Run(const SurfaceMesh& surface, const PrecomputeOptions& options,
                   PrecomputeReport* report) {
  report->surface = ComputeMeshTopology(surface);
  report->tet_method = options.tetrahedralize.method;

  LOG(INFO) << "precompute: tetrahedralize (" << TetMethodName(options.tetrahedralize.method)
            << ")";
  StageTimer timer("tetrahedralize");
  StatusOr<TetrahedralizeResult> tets = Tetrahedralize(surface, options.tetrahedralize);
  if (!tets.ok()) return StageError("tetrahedralize", tets.status());
  report->voxel = tets.value().voxel;
  report->embedding = tets.value().embedding_report;
  report->tet_stats = ComputeTetMeshStats(tets.value().mesh);
  report->num_vertices = tets.value().mesh.num_vertices();
  report->num_tets = tets.value().mesh.num_tets();
  Finish(timer, report);
  const std::string size = std::to_string(report->num_vertices) + " vertices, " +
                           std::to_string(report->num_tets) + " tets, r = " +
                           std::to_string(options.modes.num_modes);
  if (Status memory = CheckMemoryEstimate(
          "the precompute (" + size + ")",
          EstimatePrecomputeBytes(report->num_vertices, options), options.max_memory_bytes);
      !memory.ok())
    return memory;

  LOG(INFO) << "precompute: fem (" << report->num_vertices << " vertices, " << report->num_tets
            << " tets)";
  timer = StageTimer("fem");
  StatusOr<FemModel> fem = BuildFemModel(tets.value().mesh, options.material);
  if (!fem.ok()) return StageError("fem", fem.status());
  report->volume_m3 = fem.value().total_volume();
  report->mass_kg = fem.value().total_mass();
  Finish(timer, report);

  LOG(INFO) << "precompute: modes (r = " << options.modes.num_modes << ")";
  timer = StageTimer("modes");
  StatusOr<LinearModes> modes = ComputeLinearModes(fem.value(), options.modes);
  if (!modes.ok()) return StageError("modes", modes.status());
  report->frequencies_hz = modes.value().frequencies_hz;
  report->num_rigid_modes = modes.value().num_rigid_modes;
  Finish(timer, report);

  Body body;
  if (options.modal_derivatives) {
    LOG(INFO) << "precompute: modal derivatives";
    timer = StageTimer("modal_derivatives");
    StatusOr<ModalDerivatives> derivatives =
        ComputeModalDerivatives(fem.value(), modes.value().modes);
    if (!derivatives.ok()) return StageError("modal_derivatives", derivatives.status());
    Finish(timer, report);

    LOG(INFO) << "precompute: extended basis";
    timer = StageTimer("extended_basis");
    StatusOr<Eigen::MatrixXd> basis =
        BuildExtendedBasis(fem.value(), modes.value(), derivatives.value(), options.extended_basis);
    if (!basis.ok()) return StageError("extended_basis", basis.status());
    body.extended_basis = std::move(basis).value();
    Finish(timer, report);
  }
  // Without derivatives the fast path's Euclidean subspace is the linear modes themselves.
  const Eigen::MatrixXd& subspace =
      options.modal_derivatives ? body.extended_basis : modes.value().modes;
  report->extended_basis_columns = static_cast<int>(subspace.cols());

  if (options.cubature) {
    LOG(INFO) << "precompute: cubature training (m = " << subspace.cols() << ")";
    timer = StageTimer("cubature");
    StatusOr<std::vector<StoredCubature>> sets =
        TrainBodyCubature(fem.value(), modes.value().modes, modes.value().eigenvalues, subspace,
                          options.cubature_training, &report->cubature);
    if (!sets.ok()) return StageError("cubature", sets.status());
    body.cubature = std::move(sets).value();
    Finish(timer, report);
  }

  body.source_mesh = report->source;
  body.mesh = std::move(tets.value().mesh);
  body.embedding = std::move(tets.value().embedding);
  body.material = options.material;
  body.eigenvalues = modes.value().eigenvalues;
  body.modes = modes.value().modes;
  return body;
}

}  // namespace

double EstimatePrecomputeBytes(int num_vertices, const PrecomputeOptions& options) {
  const double dofs = 3.0 * num_vertices;
  const double r = options.modes.num_modes;
  const double d = options.modal_derivatives
                       ? std::min<double>(options.extended_basis.max_derivatives, r * (r + 1) / 2)
                       : 0;
  const double columns = (2 * r + 1) + r + (r + d) + d;
  return 8.0 * dofs * columns + 12.0 * 100.0 * dofs;
}

bool PrecomputeOptions::IsValid(std::string* why) const {
  std::string sub;
  auto fail = [&](const char* field) {
    if (why != nullptr) *why = std::string(field) + ": " + sub;
    return false;
  };
  if (!import.IsValid(&sub)) return fail("import");
  if (!tetrahedralize.IsValid(&sub)) return fail("tetrahedralize");
  if (!material.IsValid(&sub)) return fail("material");
  if (!modes.IsValid(&sub)) return fail("modes");
  if (modal_derivatives && !extended_basis.IsValid(&sub)) return fail("extended_basis");
  if (cubature && !cubature_training.IsValid(&sub)) return fail("cubature_training");
  return true;
}

StatusOr<Body> PrecomputeFromFile(const std::string& path, const PrecomputeOptions& options,
                                  PrecomputeReport* report) {
  PrecomputeReport local;
  if (report == nullptr) report = &local;
  *report = PrecomputeReport();
  report->source = path;
  std::string why;
  if (!options.IsValid(&why)) return Status::Error("PrecomputeOptions." + why);

  LOG(INFO) << "precompute: import " << path;
  const StageTimer timer("import");
  StatusOr<ImportedMesh> imported = ImportSurfaceMesh(path, options.import);
  if (!imported.ok()) return imported.status();  // Starts with `path`.
  StatusOr<uint64_t> checksum = FileChecksum(path);
  if (!checksum.ok()) return checksum.status();
  Finish(timer, report);
  StatusOr<Body> body = Run(imported.value().mesh, options, report);
  if (body.ok()) body.value().source_mesh_checksum = checksum.value();
  return body;
}

StatusOr<Body> PrecomputeFromSurface(const SurfaceMesh& surface, const PrecomputeOptions& options,
                                     PrecomputeReport* report) {
  PrecomputeReport local;
  if (report == nullptr) report = &local;
  *report = PrecomputeReport();
  std::string why;
  if (!options.IsValid(&why)) return Status::Error("PrecomputeOptions." + why);
  return Run(surface, options, report);
}

}  // namespace deformplan

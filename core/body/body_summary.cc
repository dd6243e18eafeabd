#include "core/body/body_summary.h"

#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

namespace deformplan {
namespace {

std::vector<double> ToVector(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

nlohmann::json SurfaceJson(const MeshTopology& t) {
  nlohmann::json surface = {
      {"vertices", t.num_vertices},
      {"triangles", t.num_triangles},
      {"edges", t.num_edges},
      {"boundary_edges", t.num_boundary_edges},
      {"nonmanifold_edges", t.num_nonmanifold_edges},
      {"misoriented_edges", t.num_misoriented_edges},
      {"components", t.num_components},
      {"closed", t.closed},
      {"bbox_min", {t.bbox_min.x(), t.bbox_min.y(), t.bbox_min.z()}},
      {"bbox_max", {t.bbox_max.x(), t.bbox_max.y(), t.bbox_max.z()}},
  };
  if (t.signed_volume) surface["signed_volume_m3"] = *t.signed_volume;
  return surface;
}

}  // namespace

std::string PrecomputeSummaryText(const PrecomputeReport& report) {
  std::ostringstream out;
  out << std::setprecision(6);
  const MeshTopology& s = report.surface;
  if (!report.source.empty()) out << "mesh: " << report.source << "\n";
  out << "surface: " << s.num_vertices << " vertices, " << s.num_triangles << " triangles, "
      << (s.closed ? "closed" : "open") << ", " << s.num_boundary_edges << " boundary edges, "
      << s.num_nonmanifold_edges << " non-manifold edges, " << s.num_misoriented_edges
      << " misoriented edges, " << s.num_components << " components\n";
  out << "tet mesh (" << TetMethodName(report.tet_method) << "): " << report.num_vertices
      << " vertices, " << report.num_tets << " tets, min quality " << report.tet_stats.min_quality
      << "\n";
  if (report.tet_method == TetMethod::kVoxel) {
    out << "voxels: h = " << report.voxel.voxel_size << " m, " << report.voxel.num_kept_cells
        << " cells kept\n";
  }
  out << "embedding: " << report.embedding.num_outside << " surface vertices outside the tets"
      << " (max distance " << report.embedding.max_distance << " m)\n";
  out << "volume_m3: " << report.volume_m3 << "\n";
  out << "mass_kg: " << report.mass_kg << "\n";
  out << "frequencies_hz (" << report.frequencies_hz.size() << ", " << report.num_rigid_modes
      << " rigid modes excluded):";
  for (int k = 0; k < report.frequencies_hz.size(); ++k) out << " " << report.frequencies_hz(k);
  out << "\n";
  out << "extended basis: " << report.extended_basis_columns << " columns\n";
  for (const CubatureSetReport& set : report.cubature) {
    out << "cubature " << set.name << ": " << set.num_selected << " of " << set.num_items << " ("
        << 100.0 * set.fraction << " %), train error " << set.train_error << ", held-out error "
        << set.heldout_error << (set.reached_tolerance ? "" : " (tolerance NOT reached)") << ", "
        << CubatureMethodName(set.method) << ", " << set.seconds << " s\n";
  }
  if (!report.cubature.empty()) {
    out << "cubature elastic: none needed (the RS potential is exactly 1/2 u^T K_RS u)\n";
  }
  double wall = 0.0, cpu = 0.0;
  for (const StageTiming& t : report.timings) {
    out << "time " << t.stage << ": " << t.wall_seconds << " s (CPU " << t.cpu_seconds << " s)\n";
    wall += t.wall_seconds;
    cpu += t.cpu_seconds;
  }
  out << "time total: " << wall << " s (CPU " << cpu << " s)\n";
  return out.str();
}

std::string PrecomputeSummaryJson(const PrecomputeReport& report) {
  nlohmann::json json;
  json["vertices"] = report.num_vertices;
  json["tets"] = report.num_tets;
  json["volume_m3"] = report.volume_m3;
  json["mass_kg"] = report.mass_kg;
  json["surface_closed"] = report.surface.closed;
  json["frequencies_hz"] = ToVector(report.frequencies_hz);
  json["rigid_modes"] = report.num_rigid_modes;
  json["extended_basis_columns"] = report.extended_basis_columns;
  json["tet_method"] = TetMethodName(report.tet_method);
  json["surface"] = SurfaceJson(report.surface);
  const TetMeshStats& t = report.tet_stats;
  json["tet_mesh"] = {{"min_volume_m3", t.min_volume},
                      {"max_volume_m3", t.max_volume},
                      {"min_quality", t.min_quality},
                      {"max_quality", t.max_quality},
                      {"components", t.num_components}};
  if (report.tet_method == TetMethod::kVoxel) {
    const VoxelTetrahedralizerReport& v = report.voxel;
    json["voxel"] = {{"voxel_size_m", v.voxel_size},
                     {"cells", {v.cells.x(), v.cells.y(), v.cells.z()}},
                     {"kept_cells", v.num_kept_cells},
                     {"surface_cells", v.num_surface_cells},
                     {"bridge_cells", v.num_bridge_cells}};
  }
  json["embedding"] = {{"outside_vertices", report.embedding.num_outside},
                       {"max_distance_m", report.embedding.max_distance}};
  json["cubature"] = nlohmann::json::object();
  for (const CubatureSetReport& set : report.cubature) {
    json["cubature"][set.name] = {
        {"items", set.num_items},
        {"selected", set.num_selected},
        {"fraction", set.fraction},
        {"train_error", set.train_error},
        {"heldout_error", set.heldout_error},
        {"reached_tolerance", set.reached_tolerance},
        {"method", CubatureMethodName(set.method)},
        {"seconds", set.seconds},
    };
  }
  json["timings_s"] = nlohmann::json::object();
  json["cpu_s"] = nlohmann::json::object();
  for (const StageTiming& timing : report.timings) {
    json["timings_s"][timing.stage] = timing.wall_seconds;
    json["cpu_s"][timing.stage] = timing.cpu_seconds;
  }
  return json.dump(2) + "\n";
}

}  // namespace deformplan

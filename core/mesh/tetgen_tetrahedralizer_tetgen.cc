// TetGen 1.5 library calls (built only with DEFORMPLAN_WITH_TETGEN; TETLIBRARY comes from the
// TetGen::tet target).
#include <cstdio>
#include <string>

#include <tetgen.h>
#include <Eigen/Dense>

#include "core/mesh/surface_mesh_validation.h"
#include "core/mesh/tetgen_tetrahedralizer.h"

namespace deformplan {
namespace {

// Fills a PLC with one triangular facet per surface triangle. tetgenio's destructor
// delete[]s every list, so all of them are allocated with new[].
void FillPlc(const SurfaceMesh& surface, tetgenio* in) {
  in->firstnumber = 0;
  in->numberofpoints = surface.num_vertices();
  in->pointlist = new REAL[3 * surface.num_vertices()];
  for (int v = 0; v < surface.num_vertices(); ++v)
    for (int d = 0; d < 3; ++d) in->pointlist[3 * v + d] = surface.vertices(d, v);
  in->numberoffacets = surface.num_triangles();
  in->facetlist = new tetgenio::facet[surface.num_triangles()];
  for (int f = 0; f < surface.num_triangles(); ++f) {
    tetgenio::facet& facet = in->facetlist[f];
    tetgenio::init(&facet);
    facet.numberofpolygons = 1;
    facet.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&facet.polygonlist[0]);
    facet.polygonlist[0].numberofvertices = 3;
    facet.polygonlist[0].vertexlist =
        new int[3]{surface.triangles(0, f), surface.triangles(1, f), surface.triangles(2, f)};
  }
}

// Runs TetGen with `switches` (copied: the API takes a non-const char*); TetGen reports
// failures by throwing an int in library mode.
Status Run(const std::string& switches, tetgenio* in, tetgenio* out) {
  std::string buffer = switches;
  try {
    tetrahedralize(buffer.data(), in, out);
  } catch (int code) {
    return Status::Error("TetGen failed with code " + std::to_string(code) + " (switches \"" +
                         switches + "\")");
  }
  return Status::Ok();
}

}  // namespace

StatusOr<TetMesh> TetGenTetrahedralize(const SurfaceMesh& surface, const TetGenOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) return Status::Error(why);
  if (Status valid = ValidateSurfaceMesh(surface); !valid.ok()) return valid;
  if (Status closed = CheckClosedManifold(surface); !closed.ok()) {
    return Status::Error("TetGen path needs a closed manifold surface: " + closed.message() +
                         "; use the voxel method");
  }

  tetgenio in;
  FillPlc(surface, &in);
  {
    tetgenio intersections;
    if (Status s = Run("pdQ", &in, &intersections); !s.ok()) return s;
    if (intersections.numberoftrifaces > 0) {
      return Status::Error("TetGen path needs a surface without self-intersections: " +
                           std::to_string(intersections.numberoftrifaces) +
                           " faces intersect; use the voxel method");
    }
  }

  std::string switches = "p";
  char number[64];
  if (options.max_radius_edge_ratio > 0) {
    std::snprintf(number, sizeof(number), "q%.17g", options.max_radius_edge_ratio);
    switches += number;
  }
  if (options.max_volume > 0) {
    std::snprintf(number, sizeof(number), "a%.17g", options.max_volume);
    switches += number;
  }
  switches += "Q";
  tetgenio out;
  if (Status s = Run(switches, &in, &out); !s.ok()) return s;
  if (out.numberoftetrahedra == 0 || out.numberofcorners != 4) {
    return Status::Error("TetGen (switches \"" + switches + "\") returned " +
                         std::to_string(out.numberoftetrahedra) + " tets with " +
                         std::to_string(out.numberofcorners) + " corners");
  }

  TetMesh mesh;
  mesh.rest = Eigen::Map<const Eigen::Matrix3Xd>(out.pointlist, 3, out.numberofpoints);
  mesh.tets = Eigen::Map<const Eigen::Matrix4Xi>(out.tetrahedronlist, 4, out.numberoftetrahedra);
  for (int t = 0; t < mesh.num_tets(); ++t) {
    Eigen::Matrix3d edges;
    for (int k = 0; k < 3; ++k)
      edges.col(k) = mesh.rest.col(mesh.tets(k + 1, t)) - mesh.rest.col(mesh.tets(0, t));
    const double det = edges.determinant();
    if (det == 0) return Status::Error("TetGen returned degenerate tet " + std::to_string(t));
    if (det < 0) std::swap(mesh.tets(1, t), mesh.tets(2, t));
  }
  return mesh;
}

}  // namespace deformplan

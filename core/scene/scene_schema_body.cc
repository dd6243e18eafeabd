// The deformable body: its mesh, tetrahedra, material and reduced model.
#include "core/scene/scene_schema_sections.h"

#include "core/scene/scene_schema_ranges.h"

namespace deformplan {

std::vector<SchemaEntry> BodySchema() {
  using T = SchemaType;
  using namespace schema_range;  // Length(), Weight(), ...: the ranges by their short names.
  return {
    {"body", T::kObject, nullptr, Any(), nullptr, "", "The deformable body."},
    {"body.mesh", T::kFile, nullptr, Any(), nullptr, "",
     "Surface mesh of the body, any format assimp reads."},
    {"body.scale", T::kNumber, "1", Scale(), nullptr, "", "Uniform scale applied to the mesh."},
    {"body.size", T::kNumber, "0", Closed(0, 1e4), nullptr, "m",
     "If > 0, scale the mesh so its longest bounding-box side has this length (instead of "
     "body.scale)."},
    {"body.tetrahedralization", T::kObject, nullptr, Any(), nullptr, "",
     "How the surface is filled with tetrahedra."},
    {"body.tetrahedralization.method", T::kString, "\"voxel\"", Any(), "voxel|tetgen", "",
     "voxel: robust, works on open or self-intersecting input; tetgen: conforming, needs a "
     "closed manifold."},
    {"body.tetrahedralization.resolution", T::kInteger, "16", Closed(2, 256), nullptr, "",
     "Voxel cells along the longest bounding-box side."},
    {"body.tetrahedralization.cell_split", T::kString, "\"freudenthal6\"", Any(),
     "freudenthal6|centred24", "",
     "Voxel path: six tets per cell, or 24 around the cell's and faces' centres (4x the tets "
     "on the same grid, less stiff in bending where a part is few cells thick)."},
    {"body.tetrahedralization.tetgen_quality", T::kNumber, "1.414", OpenClosed(1, 10), nullptr,
     "", "TetGen radius-edge ratio bound (its q switch)."},
    {"body.tetrahedralization.tetgen_max_volume", T::kNumber, "0", Closed(0, 1e12), nullptr, "m^3",
     "TetGen maximum tetrahedron volume (its a switch); 0: unbounded."},
    {"body.material", T::kObject, nullptr, Any(), nullptr, "", "Linear-elastic material."},
    {"body.material.youngs_modulus", T::kNumber, "1e5", Closed(1, 1e12), nullptr, "Pa",
     "Young's modulus E."},
    {"body.material.poisson_ratio", T::kNumber, "0.4", Open(-1, 0.5), nullptr, "",
     "Poisson ratio nu."},
    {"body.material.density", T::kNumber, "1000", Closed(1, 1e5), nullptr, "kg/m^3", "Density rho."},
    {"body.num_modes", T::kInteger, "12", Closed(1, 500), nullptr, "",
     "Number of linear deformation modes r (rigid modes excluded)."},
    {"body.modal_derivatives", T::kBool, "true", Any(), nullptr, "",
     "Add modal derivatives to the Euclidean basis of the shape reconstruction."},
  };
}

}  // namespace deformplan

// A resolution-independent subset of a mesh's vertices: at most one per cube of a given side.
// Contact candidates use it (contact.candidate_spacing) so that the contact and collision
// terms, and the per-frame contact QCQP, cost the same for a body meshed with 1k or 50k
// vertices: the force a patch of ground carries is spread over as many points either way.
#ifndef DEFORMPLAN_CORE_MESH_VERTEX_THINNING_H_
#define DEFORMPLAN_CORE_MESH_VERTEX_THINNING_H_

#include <vector>

#include <Eigen/Core>

namespace deformplan {

// Of `vertices` (indices into the columns of `positions`), keeps in each cube of side
// `spacing` of the grid anchored at the positions' lower bounding-box corner the one closest
// to the cube's centre (ties: the lower index). Returns the kept indices sorted ascending.
// spacing = 0 keeps every vertex. Every dropped vertex lies in the cube of a kept one, so
// within √3 · spacing of it. Requires spacing ≥ 0 and finite, indices in range.
std::vector<int> ThinVertices(const Eigen::Matrix3Xd& positions, const std::vector<int>& vertices,
                              double spacing);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MESH_VERTEX_THINNING_H_

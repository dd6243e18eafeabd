// Placing a body at rest on the ground (the scene key initial.on_ground), so that a user need
// not know the height of its centre of mass.
#ifndef DEFORMPLAN_CORE_WORLD_GROUND_PLACEMENT_H_
#define DEFORMPLAN_CORE_WORLD_GROUND_PLACEMENT_H_

#include <Eigen/Core>

#include "core/model/reduced_model.h"
#include "core/world/environment.h"

namespace deformplan {

// The frame configuration `p` moved along the ground's unit normal n̂ only, so that its lowest
// vertex is `gap` above the plane: min_j n̂ᵀv_j(p) = height/|n| + gap. The deformation u, the
// rotation w and the translation's components in the plane are kept.
Eigen::VectorXd RestOnGround(const ReducedModel& model, const Eigen::VectorXd& p,
                             const GroundPlane& ground, double gap);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_WORLD_GROUND_PLACEMENT_H_

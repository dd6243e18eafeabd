#include "solvers/scene_plan.h"

#include <algorithm>
#include <numeric>
#include <sstream>

#include <glog/logging.h>

#include "core/model/linear_modal_model.h"
#include "core/model/rs_model.h"
#include "core/mesh/surface_patches.h"
#include "core/mesh/vertex_thinning.h"
#include "core/world/ground_placement.h"

namespace deformplan {
namespace {

const StoredCubature* FindCubature(const Body& body, const std::string& name) {
  for (const StoredCubature& set : body.cubature)
    if (set.name == name) return &set;
  return nullptr;
}

StatusOr<std::unique_ptr<ReducedModel>> BuildModel(const Body& body, const FemModel& fem,
                                                   ModelKind kind, const Eigen::Vector3d& gravity) {
  if (body.modes.cols() == 0) return Status::Error("the body has no modes");
  if (kind == ModelKind::kLinearModal) {
    LinearModalModelOptions options;
    options.gravity = gravity;
    auto model = LinearModalModel::Create(body.mesh.rest, fem.vertex_masses, body.modes,
                                          body.eigenvalues, options);
    if (!model.ok()) return model.status();
    return std::unique_ptr<ReducedModel>(std::move(model).value());
  }
  RsModelOptions options;
  options.gravity = gravity;
  const Eigen::MatrixXd& subspace =
      body.extended_basis.cols() > 0 ? body.extended_basis : body.modes;
  std::vector<int> elements;
  Eigen::VectorXd weights;
  if (const StoredCubature* set = FindCubature(body, "reconstruction")) {
    elements.assign(set->indices.data(), set->indices.data() + set->indices.size());
    weights = set->weights;
  }
  auto model = RsModel::CreateFast(fem, body.modes, subspace, elements, weights, options);
  if (!model.ok()) return model.status();
  return std::unique_ptr<ReducedModel>(std::move(model).value());
}

std::vector<int> BoundaryVertices(const SurfacePatches& patches) {
  std::vector<int> vertices(patches.triangles.data(),
                            patches.triangles.data() + patches.triangles.size());
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  return vertices;
}

// The start p_0: the scene's pose, or resting on the ground with initial.on_ground.
Eigen::VectorXd StartConfiguration(const Scene& scene, const ReducedModel& m) {
  Eigen::VectorXd initial = Eigen::VectorXd::Zero(m.dof());
  initial.segment<3>(m.layout().c()) = scene.initial.translation;
  initial.segment<3>(m.layout().w()) = scene.initial.rotation;
  if (!scene.initial.on_ground) return initial;
  CHECK(scene.environment.ground) << "the scene loader requires a ground for initial.on_ground";
  return RestOnGround(m, initial, *scene.environment.ground, scene.initial.ground_gap);
}

// C_EOM's kinetic vertices: the body's trained kinetic cubature, or every vertex with weight 1.
void SetKineticCubature(const Body& body, const ReducedModel& m, EomWeights* eom) {
  if (const StoredCubature* kinetic = FindCubature(body, "kinetic")) {
    eom->kinetic_vertices.assign(kinetic->indices.data(),
                                 kinetic->indices.data() + kinetic->indices.size());
    eom->kinetic_weights = kinetic->weights;
    return;
  }
  eom->kinetic_vertices.resize(m.num_vertices());
  std::iota(eom->kinetic_vertices.begin(), eom->kinetic_vertices.end(), 0);
  eom->kinetic_weights = Eigen::VectorXd::Ones(m.num_vertices());
}

// The fluid's drag over the body's surface patches with the drag cubature (solvers/scene_drag.h).
Status AddFluidDrag(const Scene& scene, const Body& body, const SceneDragOptions& drag_options,
                    ScenePlan* result) {
  StatusOr<SurfacePatches> patches = ExtractSurfacePatches(body.mesh);
  if (!patches.ok()) return patches.status();
  FluidDragOptions drag;
  drag.density = scene.environment.fluid->density;
  drag.fluid_velocity = scene.environment.fluid->velocity;
  StatusOr<FluidDrag> full = FluidDrag::Create(
      *result->model, patches.value().triangles,
      Eigen::VectorXd::Ones(patches.value().num_patches()), drag, scene.horizon.time_step);
  if (!full.ok()) return full.status();
  StatusOr<SceneDrag> fluid =
      BuildSceneDrag(full.value(), body.mesh.rest, body.modes, body.eigenvalues, drag_options);
  if (!fluid.ok()) return fluid.status();
  result->drag = std::make_unique<FluidDrag>(std::move(fluid.value().drag));
  result->drag_cubature = std::move(fluid.value().trained);
  result->plan.external_force = result->drag.get();
  return Status::Ok();
}

}  // namespace

StatusOr<ModelKind> ParseModelKind(const std::string& name) {
  if (name == "rs") return ModelKind::kRotationStrain;
  if (name == "linear") return ModelKind::kLinearModal;
  return Status::Error("model '" + name + "' is not one of: rs, linear");
}

const char* ToString(ModelKind kind) {
  switch (kind) {
    case ModelKind::kRotationStrain: return "rs";
    case ModelKind::kLinearModal: return "linear";
  }
  LOG(FATAL) << "unknown ModelKind " << static_cast<int>(kind);
  return "";
}

std::string StartPenetrationWarning(const Scene& scene, const PlanProblem& plan) {
  if (plan.environment == nullptr || plan.contact_candidates.empty()) return "";
  VertexEvaluation eval;
  plan.model->EvaluateVertices(plan.initial, plan.contact_candidates, Derivatives::kNone, &eval);
  int deepest = 0;
  double depth = 0;
  for (int k = 0; k < eval.positions.cols(); ++k) {
    const double d = -plan.environment->SignedDistance(eval.positions.col(k));
    if (d > depth) {
      depth = d;
      deepest = plan.contact_candidates[k];
    }
  }
  if (depth <= scene.contact.contact_set.distance_threshold) return "";
  std::ostringstream message;
  const Eigen::Vector3d& t = scene.initial.translation;
  message << "initial.translation = [" << t.x() << ", " << t.y() << ", " << t.z()
          << "]: the body starts " << depth << " m inside the ground or an obstacle (vertex "
          << deepest
          << "), more than contact.distance_threshold; the contact terms will push it out (set "
             "initial.on_ground to start resting on the ground)";
  return message.str();
}


StatusOr<std::unique_ptr<ScenePlan>> BuildScenePlan(const Scene& scene, const Body& body,
                                                    ModelKind kind,
                                                    const SurfaceMeshLoader& load_mesh,
                                                    const SceneDragOptions& drag_options) {
  auto result = std::make_unique<ScenePlan>();
  StatusOr<FemModel> fem = BuildFemModel(body.mesh, body.material);
  if (!fem.ok()) return fem.status();
  result->fem = std::move(fem).value();
  StatusOr<std::unique_ptr<ReducedModel>> model = BuildModel(body, result->fem, kind, scene.gravity);
  if (!model.ok()) return model.status();
  result->model = std::move(model).value();
  const ReducedModel& m = *result->model;

  const EnvironmentSettings& world = scene.environment;
  if (world.ground || !world.obstacles.empty()) {
    StatusOr<Environment> environment = BuildEnvironment(world, load_mesh);
    if (!environment.ok()) return environment.status();
    result->environment = std::make_unique<Environment>(std::move(environment).value());
  }

  // Horizon, body and start.
  PlanProblem& plan = result->plan;
  plan.model = result->model.get();
  plan.environment = result->environment.get();
  plan.friction = world.friction;
  plan.num_frames = scene.horizon.num_frames;
  plan.time_step = scene.horizon.time_step;
  plan.gravity = scene.gravity;
  const Eigen::Vector3d extent = body.mesh.rest.rowwise().maxCoeff() - body.mesh.rest.rowwise().minCoeff();
  plan.body_size = extent.norm();
  plan.initial = StartConfiguration(scene, m);

  // Contact candidates (the boundary vertices, thinned by contact.candidate_spacing) and the
  // surface for self-collision.
  if (plan.environment != nullptr || scene.weights.self_collision > 0) {
    StatusOr<SurfacePatches> patches = ExtractSurfacePatches(body.mesh);
    if (!patches.ok()) return patches.status();
    if (plan.environment != nullptr)
      plan.contact_candidates = ThinVertices(body.mesh.rest, BoundaryVertices(patches.value()),
                                             scene.contact.candidate_spacing);
    plan.surface_triangles = patches.value().triangles;
  }
  if (const std::string warning = StartPenetrationWarning(scene, plan); !warning.empty())
    LOG(WARNING) << warning;

  // The objective's weights, task and controller.
  SetKineticCubature(body, m, &plan.eom);
  plan.eom.eom = scene.weights.eom;
  plan.eom.dmp = scene.weights.dmp;
  const double acceleration =
      std::max(scene.gravity.norm(), plan.body_size / (plan.t_end() * plan.t_end()));
  plan.eom.force_scale = m.total_mass() * acceleration;
  plan.weights = scene.weights;
  plan.regularizers = scene.regularizers;
  plan.contact_set = scene.contact.contact_set;
  plan.collision_margin = scene.contact.collision_margin;
  plan.touch_distance = scene.contact.touch_distance;
  plan.task = scene.task;
  plan.dmp.kind = scene.controller.periodic ? DmpKind::kPeriodic : DmpKind::kNonPeriodic;
  plan.dmp.num_neurons = scene.controller.num_neurons;
  plan.dmp.num_outputs = m.num_modes();
  plan.dmp.t_end = plan.t_end();
  plan.planar_normal = scene.planar_normal;
  if (world.fluid) {
    if (Status drag = AddFluidDrag(scene, body, drag_options, result.get()); !drag.ok())
      return drag;
  }
  std::string why;
  if (!plan.IsValid(&why)) return Status::Error(why);
  return result;
}

}  // namespace deformplan

// The whole objective C(P, Q, f_E, W) of one state as a Ceres problem over the trajectory,
// with each term's share (Eq. 4.14, docs/method.md §2). The P-step minimizes it; logs show terms.
#ifndef DEFORMPLAN_SOLVERS_PLAN_OBJECTIVE_H_
#define DEFORMPLAN_SOLVERS_PLAN_OBJECTIVE_H_

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/model/cached_reduced_model.h"
#include "core/model/frame_cache.h"
#include "solvers/frame_cache_callback.h"
#include "core/world/self_contact_set.h"
#include "solvers/plan_problem.h"

#include <ceres/problem.h>

namespace deformplan {

// Everything but P that the objective depends on, held fixed while P moves.
struct PlanState {
  Eigen::MatrixXd dmp_targets;  // r × T: D(t_i; W) for the equations of frames i = 0..T−1.
  ContactForces forces;         // T entries (see plan_problem.h).
  // C_ENV per frame: indices into PlanProblem::contact_candidates; C_SHUFFLE equals it.
  std::vector<std::vector<int>> contacts;
  // C_COLL,SELF per frame i = 0..T (T + 1 entries, SelfContactSet::all_pairs()); empty: no
  // self-collision term.
  std::vector<std::vector<SelfContactPair>> self_contacts;
};

// The self-contact finder of `plan`'s body, or null when the plan has no C_COLL,SELF (no
// surface triangles, zero weight or zero margin). It searches up to twice the margin δ, so
// that pairs LM moves into the margin within one P-step are already in the problem.
std::unique_ptr<SelfContactSet> MakeSelfContactSet(const PlanProblem& plan);

// Frame i's equations-of-motion data: its contact members' vertices and forces under
// `dmp_target`.
EomFrameData MakeEomFrameData(const PlanProblem& plan, const PlanState& state, int frame,
                              const Eigen::VectorXd& dmp_target);

// The parameter blocks of frame i's equations, [p_{i+1}, p_i, p_{i−1}] (the first frame
// repeats p_0 in the unused last slot), for evaluating an EomResidual outside a problem.
std::array<const double*, 3> EquationBlocks(const Trajectory& frames, int frame);

// The objective's terms, as named in logs and summaries.
enum class PlanTerm {
  kEom,              // C_EOM with Q eliminated (includes C_DMP's share).
  kEnv,              // C_ENV.
  kShuffle,          // C_SHUFFLE.
  kCollision,        // Static-obstacle penetration.
  kSelfCollision,    // C_COLL,SELF: the body's own surface.
  kModalAmplitude,   // Regularizer λ_u Σ |u_i|² / (M L²).
  kModalVelocity,    // Regularizer λ_du Σ |(u_i − u_{i−1})/h|² / (M L²).
  kComTarget,        // Task terms follow.
  kComVelocity,
  kHeight,
  kClearance,
  kOrientation,
  kAngularVelocity,
  kWaypoints,
};
const char* ToString(PlanTerm term);
// Every PlanTerm, in declaration order (log columns, summaries).
extern const std::array<PlanTerm, 14> kAllPlanTerms;

// The first term (in kAllPlanTerms order) whose cost is NaN or ±Inf, if any.
std::optional<PlanTerm> FirstNonFiniteTerm(const std::map<PlanTerm, double>& costs);

// What both optimizers check before their first step: every value of `initial` is finite and
// so is every term of the objective there (with no contacts, zero forces and zero controller
// targets), so that scales beyond double precision (e.g. a position of 1e300 m) are refused
// up front; the error names the frame and coordinate, or the term.
Status CheckStartIsFinite(const PlanProblem& plan, const Trajectory& initial);

// How the terms evaluate the reduced model.
enum class ModelEvaluation {
  // Through a FrameCache filled once per evaluation point, all frames in parallel, by an
  // evaluation callback; each frame caches exactly what its terms read.
  kFrameCache,
  // Each residual evaluates the model itself (the reference the cache is tested against).
  kDirect,
};

// Owns a ceres::Problem whose parameter blocks are the columns of *frames (p_0 constant).
class PlanObjective {
 public:
  PlanObjective(const PlanProblem& problem, const PlanState& state, Trajectory* frames,
                ModelEvaluation evaluation = ModelEvaluation::kFrameCache);
  ~PlanObjective();

  ceres::Problem* problem() { return problem_.get(); }
  // The cache the terms read (null for kDirect), e.g. for its hit and miss counts.
  const FrameCache* frame_cache() const { return cache_.get(); }

  // Σ |r|² of each term present (C's convention, twice Ceres' ½ Σ r²) at the current frames.
  // A term whose evaluation is not finite (Ceres refuses a residual block that returns false
  // or a NaN or Inf) is NaN, never a crash: callers check with FirstNonFiniteTerm.
  std::map<PlanTerm, double> TermCosts();
  double TotalCost();

 private:
  void AddEquationsOfMotion(const PlanState& state);
  void AddContactTerms(const PlanState& state);
  void AddCollisionTerms();
  void AddSelfCollisionTerms(const PlanState& state);
  void AddRegularizerTerms();
  void AddTaskTerms();
  void Add(PlanTerm term, std::unique_ptr<ceres::CostFunction> cost, std::vector<int> frames);
  // The model the terms evaluate: the cached decorator or the plan's model.
  const ReducedModel& model() const;

  const PlanProblem& plan_;
  // The plan's external force read through the cached model (null without a cache or force).
  std::unique_ptr<GeneralizedForce> cached_force_;
  Trajectory* frames_;
  std::unique_ptr<FrameCache> cache_;
  std::unique_ptr<CachedReducedModel> cached_model_;
  std::unique_ptr<FrameCacheCallback> callback_;
  std::vector<FrameRequest> requests_;  // T + 1: what each frame's terms read, while adding them.
  std::unique_ptr<ceres::Problem> problem_;
  std::map<PlanTerm, std::vector<ceres::ResidualBlockId>> blocks_;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_PLAN_OBJECTIVE_H_

// Keeping the rotation vectors w of a trajectory's frames (p = [u; c; w], R(w) = exp([w]×))
// well conditioned for the solver and continuous for the user.
//
// Why: the angular Jacobian of the exp map, J(w) with columns axial(∂R/∂w_k Rᵀ), has singular
// values 1 (along ŵ) and 2|sin(θ/2)|/θ (twice, across ŵ), θ = |w|. They vanish at θ = 2πk,
// k ≥ 1 (there J = ŵŵᵀ): a frame whose w has rolled to about one full turn can hardly be
// tilted by a Levenberg–Marquardt step on w, which needs |Δw| ≈ θ / (2|sin(θ/2)|) times the
// tilt. Values and derivatives stay correct (test/core/model/frame_rotations_test.cc); only the
// conditioning degrades. Replacing w by its equivalent of length ≤ π keeps every singular
// value ≥ 2/π and changes nothing the objective sees: every term depends on w through R(w)
// (vertex positions, orientation) or through relative rotations R_i R_{i−1}ᵀ (angular
// velocity), which equivalent vectors share.
//
// When: between outer iterations (the hybrid optimizer calls ReanchorFrameRotations at the
// start of each, so on the initial guess and after every P-step), never inside a
// solve, where the minimizer's state (trust region, previous step) refers to the current w.
// Re-anchored frames are independent per frame, so consecutive w may differ by about 2π; a
// trajectory handed to the user (and to anything that differences w across frames) is made
// continuous again by UnwrapFrameRotations.
#ifndef DEFORMPLAN_CORE_MODEL_FRAME_ROTATIONS_H_
#define DEFORMPLAN_CORE_MODEL_FRAME_ROTATIONS_H_

#include <Eigen/Core>

#include "core/model/reduced_model.h"

namespace deformplan {

// The rotation vector equivalent to w (same R) with length ≤ π: (θ − 2πk) ŵ, k = round(θ/2π).
Eigen::Vector3d ReanchorRotationVector(const Eigen::Vector3d& w);

// `frames`: n × (T + 1), one p per column. Re-anchors the w of columns first, first + 1, …
// (first = 1 leaves a fixed initial frame as given).
void ReanchorFrameRotations(const FrameLayout& layout, int first, Eigen::MatrixXd* frames);

// Rewrites the w of columns 1, 2, … as the equivalents closest to their predecessors
// (UnwrapRotationVectors), so w is continuous from column 0 on.
void UnwrapFrameRotations(const FrameLayout& layout, Eigen::MatrixXd* frames);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MODEL_FRAME_ROTATIONS_H_

// Baseline trajectories for the figure-eight demonstration (TR-98-20 Figure 4, THIRD and BOTTOM
// panels), built from the same state Gaussians as the eq. 3 solve so that the comparison isolates
// what the velocity model contributes.
#pragma once

#include <span>

#include <Eigen/Core>

#include "synth/trajectory_solver.h"

namespace vox::synth {

// "pos_only": the geodesic on positional distributions alone, argmin Σ_t (y_t − μ_t)ᵀ (K^pp)⁻¹
// (y_t − μ_t). The frames decouple, so every frame sits on its state's position mean — the
// clumping of Figure 4 (THIRD). Soft: y_t = (Σ_i γ_ti (K^pp_i)⁻¹)⁻¹ Σ_i γ_ti (K^pp_i)⁻¹ μ_i.
Eigen::MatrixXd PositionOnlyTrajectory(const TrajectorySynthesizer& model,
                                       std::span<const int> states);
Eigen::MatrixXd PositionOnlyTrajectorySoft(const TrajectorySynthesizer& model,
                                           const Eigen::MatrixXd& gamma);

struct SmoothingOptions {
  // Weight λ of the penalty λ Σ_t ‖y_t − y_{t-1}‖², relative to the mean position precision
  // tr((K^pp)⁻¹)/D over states, so the default means the same on pixel or PCA scales. 1 weighs a
  // unit-σ step like a unit-σ offset from the mean: it visibly unclumps the frames yet still
  // cuts corners, as Figure 4 (BOTTOM) shows; any value is a hand-tuned compromise (TR §2.3).
  double lambda = 1.0;
  void Validate() const;
};

// "pos_smooth": argmin Σ_t (y_t − μ_t)ᵀ (K^pp)⁻¹ (y_t − μ_t) + λ Σ_{t≥1} ‖y_t − y_{t-1}‖²,
// a block-tridiagonal SPD system solved like eq. 3 (algorithms.md §3.3) in O(T D³).
Eigen::MatrixXd SmoothedPositionTrajectory(const TrajectorySynthesizer& model,
                                           std::span<const int> states,
                                           const SmoothingOptions& options = {});
Eigen::MatrixXd SmoothedPositionTrajectorySoft(const TrajectorySynthesizer& model,
                                               const Eigen::MatrixXd& gamma,
                                               const SmoothingOptions& options = {});

// The absolute weight λ · mean_i tr((K^pp_i)⁻¹) / D that the smoothing baseline uses.
double AbsoluteSmoothingWeight(const TrajectorySynthesizer& model, const SmoothingOptions& options);

}  // namespace vox::synth

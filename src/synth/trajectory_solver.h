// Closed-form most probable trajectory from position+velocity state Gaussians (TR-98-20 §2.3,
// eq. 3; algorithms.md §3): Y* = argmin_Y Σ_t ỹ_t K_{s(t)}⁻¹ ỹ_tᵀ / 2 with
// ỹ_t = [y_t − μ_s, (y_t − y_{t-1}) − μ̇_s]. Hard (Viterbi state sequence) or soft (occupancy
// matrix γ, algorithms.md §2 step 4). Frame 0 uses the position marginal (§3.2).
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "synth/trajectory_block_solver.h"

namespace vox::synth {

// One HMM state's output Gaussian over the stacked observation [y; y − y_prev] (glossary.h).
struct PosVelGaussian {
  Eigen::VectorXd mean;        // 2D: position mean μ, then velocity mean μ̇
  Eigen::MatrixXd covariance;  // 2D x 2D full covariance, pos–vel cross-covariance included
};

struct TrajectoryOptions {
  // ε added to every state precision K_i⁻¹ (and to the frame-0 marginal (K^pp)⁻¹), i.e. an extra
  // isotropic pull of each frame's position and velocity towards the state's means. 0 solves
  // eq. 3 exactly: trained covariances are PD, so the system is SPD; raise it only when some
  // covariance is near-singular and A ill-conditioned (algorithms.md §3.3).
  double ridge = 0.0;
  // How strongly each frame's velocity is held to its state's velocity Gaussian, against its
  // position to the position Gaussian: the state's velocity s.d. is divided by √w. 1 solves eq. 3
  // as written; above 1 trades the position fit for smoother, more damped motion (docs/train-eval.md
  // measures it against the held-out clips' velocity error).
  double velocity_weight = 1.0;
  void Validate() const;
};

// Per-state blocks of the normal equations (algorithms.md §3.1), computed once so that neither
// the hard nor the soft solve inverts anything per frame. P = K⁻¹ (+ εI), h = P [μ; μ̇].
struct StateBlocks {
  Eigen::MatrixXd diag;        // [I I] P [I; I] = P11 + P12 + P21 + P22
  Eigen::MatrixXd sub;         // A_{t,t-1} contribution −(P12 + P22) (not P21: §3.1 pitfall)
  Eigen::MatrixXd p22;         // added to A_{t-1,t-1} by frame t
  Eigen::VectorXd rhs;         // h^p + h^v, frame t's own part of b_t
  Eigen::VectorXd hv;          // h^v, subtracted from b_{t-1} by frame t
  Eigen::MatrixXd first_diag;  // frame 0 / position marginal: (K^pp)⁻¹ (+ εI)
  Eigen::VectorXd first_rhs;   // (K^pp)⁻¹ μ
  Eigen::MatrixXd precision;   // full P, for the objective
};

// Caller-owned buffers (the packed factors dominate: T·D(D+1)/2 doubles). The soft case mixes
// per-state blocks on demand, frame by frame, so it needs no T copies of P_t either.
struct TrajectoryScratch {
  BlockSolverScratch block;
};

// A const computer: build once from the facial HMM's output Gaussians, then Run() per state
// sequence or occupancy matrix with caller-owned scratch.
class TrajectorySynthesizer {
 public:
  // Throws vox::Error on no states, mismatched or odd sizes, non-finite entries, an asymmetric
  // or non-positive-definite covariance.
  explicit TrajectorySynthesizer(const std::vector<PosVelGaussian>& states,
                                 TrajectoryOptions options = {});

  Eigen::Index dim() const { return dim_; }  // D (positions), half the Gaussians' dimension
  int num_states() const { return static_cast<int>(blocks_.size()); }
  const StateBlocks& blocks(int state) const { return blocks_[static_cast<size_t>(state)]; }
  const PosVelGaussian& state(int i) const { return states_[static_cast<size_t>(i)]; }

  // Hard case: states[t] = s(t). Writes T x D positions. Throws on an empty sequence or an id
  // outside [0, num_states()).
  void Run(std::span<const int> states, TrajectoryScratch& scratch, Eigen::MatrixXd& y) const;
  Eigen::MatrixXd Run(std::span<const int> states) const;

  // Soft case: gamma is T x N (row t = P(s_t = i | audio)), entries >= 0, each row sum > 0.
  // P_t = Σ_i γ_ti K_i⁻¹, h_t = Σ_i γ_ti K_i⁻¹ μ_i (algorithms.md §2 step 4).
  void RunSoft(const Eigen::MatrixXd& gamma, TrajectoryScratch& scratch, Eigen::MatrixXd& y) const;
  Eigen::MatrixXd RunSoft(const Eigen::MatrixXd& gamma) const;

  // The eq. 3 objective Σ_t ỹ_t P_t ỹ_tᵀ / 2 (frame 0 position marginal), without the constant;
  // soft: the γ-weighted sum of the per-state quadratic forms. For tests and reports.
  double Objective(const Eigen::MatrixXd& y, std::span<const int> states) const;
  double ObjectiveSoft(const Eigen::MatrixXd& y, const Eigen::MatrixXd& gamma) const;

  // Validation shared with the baselines.
  void CheckStates(std::span<const int> states) const;
  void CheckGamma(const Eigen::MatrixXd& gamma) const;

 private:
  double StateTerm(const Eigen::MatrixXd& y, Eigen::Index t, int state) const;

  Eigen::Index dim_ = 0;
  TrajectoryOptions options_;
  std::vector<PosVelGaussian> states_;
  std::vector<StateBlocks> blocks_;
};

}  // namespace vox::synth

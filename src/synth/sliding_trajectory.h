// Eq. 3 over a sliding window (TR-98-20 §2.3; issue 24 point 1): the trajectory of frames that
// arrive one window at a time, each frame final once the window it was decided in has been
// solved. The block-tridiagonal system's Cholesky factorisation (algorithms.md §3.3) runs
// forward in time: frame k's factor needs only frames k - 1, k and k + 1. So the factors of
// decided frames are kept (committed) as their neighbours become final, the window's pending
// frames are factored as if the input ended at its newest frame, and the back-substitution runs
// from there to the decided frames. A window reaching the input's end solves the system of the
// whole input: TrajectorySynthesizer::RunSoft's result, up to rounding. Memory O(window D^2).
//
//   synth::SlidingTrajectory s(synthesizer);
//   s.Solve(w.first, w.gamma, w.decided, y);   // per hmm::FixedLagDecoder window
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "synth/trajectory_solver.h"

namespace vox::synth {

class SlidingTrajectory {
 public:
  // `synthesizer` (not owned) must outlive this.
  explicit SlidingTrajectory(const TrajectorySynthesizer& synthesizer);

  // The window of frames [first, first + W): gamma (W x N) their state occupancies (a one-hot
  // row for a hard path), the first `decided` rows final. Calls follow the input: `first` is
  // the number of frames decided by earlier calls. Writes y (decided x D): the decided frames'
  // positions, eq. 3 over every frame so far with the window's newest frame taken as the end.
  // Throws vox::Error on an occupancy row that is negative or sums to 0, a window out of
  // order, or a pivot that is not positive definite.
  void Solve(std::int64_t first, const Eigen::MatrixXd& gamma, Eigen::Index decided, Eigen::MatrixXd& y);

 private:
  // One frame's blocks, mixed from the per-state ones by its occupancies.
  struct Mixed {
    Eigen::MatrixXd own_diag, sub, p22;  // Σγ diag (first_diag at frame 0), Σγ sub, Σγ p22
    Eigen::VectorXd own_rhs, hv;         // Σγ rhs (first_rhs at frame 0), Σγ hv
  };
  // One frame's forward factor: S = R Rᵀ, X = A_{k,k-1} R_{k-1}^{-T}, z = R^{-1}(b - X z_{k-1}).
  struct Factor {
    Eigen::MatrixXd r, x;
    Eigen::VectorXd z;
  };
  void Mix(std::int64_t frame, const Eigen::RowVectorXd& gamma, Mixed& out) const;
  // Frame `frame`'s factor after `prev` (none for frame 0); `next` its successor's blocks, or
  // null when it is the system's last frame.
  void FactorFrame(std::int64_t frame, const Mixed& own, const Mixed* next, const Factor* prev, Factor& out);

  const TrajectorySynthesizer* synthesizer_;
  Eigen::Index dim_ = 0;
  std::int64_t decided_total_ = 0;  // frames decided so far; [0, decided_total_ - 1) have final factors
  Factor last_committed_;          // frame decided_total_ - 2's
  Mixed last_decided_;             // the blocks of frame decided_total_ - 1
  std::vector<Mixed> mixed_;    // the window's frames
  std::vector<Factor> factors_;
  Eigen::MatrixXd a_, work_;
  Eigen::VectorXd v_;
};

}  // namespace vox::synth

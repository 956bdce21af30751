// Eq. 3 over a sliding window (sliding_trajectory.h). The blocks are trajectory_solver.cpp's
// SoftSystem's (a one-hot occupancy gives its HardSystem's exactly); the factorisation is
// trajectory_block_solver.h's block Cholesky, one frame at a time with Eigen's dense LLT.
#include "synth/sliding_trajectory.h"

#include <Eigen/Cholesky>

#include "core/error.h"

namespace vox::synth {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

SlidingTrajectory::SlidingTrajectory(const TrajectorySynthesizer& synthesizer)
    : synthesizer_(&synthesizer), dim_(synthesizer.dim()) {}

void SlidingTrajectory::Mix(std::int64_t frame, const Eigen::RowVectorXd& gamma, Mixed& out) const {
  const Index d = dim_;
  const TrajectorySynthesizer& m = *synthesizer_;
  if (gamma.size() != m.num_states())
    Fail("trajectory: frame {}: {} occupancies for {} states", frame, gamma.size(), m.num_states());
  if (!gamma.allFinite() || (gamma.array() < 0).any() || !(gamma.sum() > 0))
    Fail("trajectory: frame {}: the occupancies must be finite, >= 0 and sum above 0", frame);
  out.own_diag.setZero(d, d);
  out.sub.setZero(d, d);
  out.p22.setZero(d, d);
  out.own_rhs.setZero(d);
  out.hv.setZero(d);
  for (int i = 0; i < m.num_states(); ++i) {
    const double g = gamma(i);
    if (!(g > 0)) continue;
    const StateBlocks& b = m.blocks(i);
    out.own_diag += g * (frame == 0 ? b.first_diag : b.diag);
    out.own_rhs += g * (frame == 0 ? b.first_rhs : b.rhs);
    out.sub += g * b.sub;
    out.p22 += g * b.p22;
    out.hv += g * b.hv;
  }
}

void SlidingTrajectory::FactorFrame(std::int64_t frame, const Mixed& own, const Mixed* next, const Factor* prev,
                                    Factor& out) {
  // A_kk = own + P22 of the successor; b_k = own - h^v of the successor (algorithms.md §3.1).
  a_ = own.own_diag;
  v_ = own.own_rhs;
  if (next) {
    a_ += next->p22;
    v_ -= next->hv;
  }
  if (prev) {
    // X = A_{k,k-1} R_{k-1}^{-T}, i.e. Xᵀ = R_{k-1}^{-1} A_{k,k-1}ᵀ.
    work_ = own.sub.transpose();
    prev->r.triangularView<Eigen::Lower>().solveInPlace(work_);
    out.x = work_.transpose();
    a_.noalias() -= out.x * out.x.transpose();
    v_.noalias() -= out.x * prev->z;
  } else {
    out.x.resize(0, 0);
  }
  Eigen::LLT<MatrixXd> llt(a_);
  if (llt.info() != Eigen::Success)
    Fail("trajectory: frame {}: the pivot block is not positive definite (a singular precision)", frame);
  out.r = llt.matrixL();
  out.z = v_;
  out.r.triangularView<Eigen::Lower>().solveInPlace(out.z);
}

void SlidingTrajectory::Solve(std::int64_t first, const MatrixXd& gamma, Index decided, MatrixXd& y) {
  const Index w = gamma.rows();
  if (first != decided_total_)
    Fail("trajectory: a window starting at frame {} after {} decided frames", first, decided_total_);
  if (decided < 1 || decided > w) Fail("trajectory: {} decided frames in a window of {}", decided, w);
  if (mixed_.size() < static_cast<std::size_t>(w)) {
    mixed_.resize(static_cast<std::size_t>(w));
    factors_.resize(static_cast<std::size_t>(w));
  }
  for (Index k = 0; k < w; ++k) Mix(first + k, gamma.row(k), mixed_[static_cast<std::size_t>(k)]);
  // The last frame decided before this window is final now that its successor is.
  const Factor* prev = nullptr;
  if (first > 0) {
    Factor f;
    FactorFrame(first - 1, last_decided_, &mixed_[0], first > 1 ? &last_committed_ : nullptr, f);
    last_committed_ = std::move(f);
    prev = &last_committed_;
  }
  // Decided frames but the last: committed. The rest: as if the input ended at the newest.
  for (Index k = 0; k < w; ++k) {
    const auto i = static_cast<std::size_t>(k);
    FactorFrame(first + k, mixed_[i], k + 1 < w ? &mixed_[i + 1] : nullptr, prev, factors_[i]);
    prev = &factors_[i];
  }
  // Back-substitution from the newest frame: R_kᵀ y_k = z_k - X_{k+1}ᵀ y_{k+1}.
  y.resize(decided, dim_);
  VectorXd next = factors_[static_cast<std::size_t>(w - 1)].z;
  factors_[static_cast<std::size_t>(w - 1)].r.transpose().triangularView<Eigen::Upper>().solveInPlace(next);
  if (w - 1 < decided) y.row(w - 1) = next.transpose();
  for (Index k = w - 2; k >= 0; --k) {
    const Factor& f = factors_[static_cast<std::size_t>(k)];
    VectorXd cur = f.z - factors_[static_cast<std::size_t>(k + 1)].x.transpose() * next;
    f.r.transpose().triangularView<Eigen::Upper>().solveInPlace(cur);
    if (k < decided) y.row(k) = cur.transpose();
    next.swap(cur);
  }
  if (!y.allFinite()) Fail("trajectory: frame {}: the solution is not finite", first);
  if (decided >= 2) last_committed_ = factors_[static_cast<std::size_t>(decided - 2)];
  decided_total_ = first + decided;
  last_decided_ = mixed_[static_cast<std::size_t>(decided - 1)];
}

}  // namespace vox::synth

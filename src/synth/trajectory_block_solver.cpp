#include "synth/trajectory_block_solver.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <utility>

#include "core/error.h"
#include "synth/block_frame_kernels.h"

namespace vox::synth {
namespace {

using Eigen::Index;

// Packed row-major lower triangle: row i holds entries (i, 0..i) at offset i(i+1)/2. Halves the
// O(T D²) factor storage (1.7 GB instead of 3.2 GB at T = 10⁶, D = 20).
void PackLower(const Eigen::MatrixXd& r, double* out) {
  const Index d = r.rows();
  for (Index i = 0; i < d; ++i)
    for (Index j = 0; j <= i; ++j) *out++ = r(i, j);
}

// v := R⁻¹ v for packed lower-triangular R.
void SolveLower(const double* r, double* v, Index d) {
  for (Index i = 0; i < d; ++i) {
    const double* row = r + i * (i + 1) / 2;
    double sum = v[i];
    for (Index j = 0; j < i; ++j) sum -= row[j] * v[j];
    v[i] = sum / row[i];
  }
}

// v := R⁻ᵀ v for packed lower-triangular R (column sweep over rows of R, which are contiguous).
void SolveLowerTransposed(const double* r, double* v, Index d) {
  for (Index i = d - 1; i >= 0; --i) {
    const double* row = r + i * (i + 1) / 2;
    v[i] /= row[i];
    const double vi = v[i];
    for (Index j = 0; j < i; ++j) v[j] -= row[j] * vi;
  }
}

[[noreturn]] void NotPositiveDefinite(Index t) {
  Fail("trajectory: normal equations are not positive definite at frame {} (a state "
       "precision is singular or not finite; see TrajectoryOptions::ridge)", t);
}

// Sizes every buffer both kernels use; `packed` doubles of factor per frame.
void Resize(BlockSolverScratch& sc, Index frames, Index d, Index packed) {
  sc.factors.Resize(static_cast<size_t>(frames * packed));
  sc.s.resize(d, d);
  sc.prev.resize(d, d);
  sc.x.resize(d, d);
  sc.sub.resize(d, d);
  sc.c.resize(d);
  sc.v.resize(d);
  sc.cols.resize(d, frames);
}

void SolveDynamic(const BlockTridiagonalSystem& system, BlockSolverScratch& scratch,
                  Eigen::MatrixXd& y) {
  const Index frames = system.frames();
  const Index d = system.dim();
  VOX_ASSERT(frames > 0 && d > 0);
  const Index packed = d * (d + 1) / 2;
  auto& sc = scratch;
  Resize(sc, frames, d, packed);
  // z_t (forward sweep) and then y_t (backward sweep) are kept as the columns of a D x T buffer so
  // that each frame's vector is contiguous; it is transposed into the T x D result at the end.
  Eigen::MatrixXd& cols = sc.cols;

  // Forward elimination (algorithms.md §3.3): S_t = A_tt − X_t X_tᵀ with X_t = A_{t,t-1} R_{t-1}⁻ᵀ,
  // z_t = R_t⁻¹ (b_t − X_t z_{t-1}).
  for (Index t = 0; t < frames; ++t) {
    system.Diagonal(t, sc.s);
    system.Rhs(t, sc.c);
    if (t > 0) {
      system.SubDiagonal(t, sc.sub);
      sc.x = sc.sub;
      sc.prev.triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(sc.x);
      sc.s.selfadjointView<Eigen::Lower>().rankUpdate(sc.x, -1.0);
      sc.c.noalias() -= sc.x * cols.col(t - 1);
    }
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(sc.s);
    if (llt.info() != Eigen::Success || !(sc.s.diagonal().array() > 0.0).all())
      NotPositiveDefinite(t);
    double* factor = sc.factors.data() + t * packed;
    PackLower(sc.s, factor);
    SolveLower(factor, sc.c.data(), d);
    cols.col(t) = sc.c;
    std::swap(sc.s, sc.prev);
  }

  // Back substitution: y_T = R_T⁻ᵀ z_T; y_t = R_t⁻ᵀ (z_t − X_{t+1}ᵀ y_{t+1}) with
  // X_{t+1}ᵀ y = R_t⁻¹ A_{t+1,t}ᵀ y, so only R_t (not X_t) needs to be stored.
  SolveLowerTransposed(sc.factors.data() + (frames - 1) * packed, cols.col(frames - 1).data(), d);
  for (Index t = frames - 2; t >= 0; --t) {
    const double* factor = sc.factors.data() + t * packed;
    system.SubDiagonal(t + 1, sc.sub);
    sc.v.noalias() = sc.sub.transpose() * cols.col(t + 1);
    SolveLower(factor, sc.v.data(), d);
    cols.col(t) -= sc.v;
    SolveLowerTransposed(factor, cols.col(t).data(), d);
  }
  y = cols.transpose();
}

// ---- Fixed-size kernels (algorithms.md §3.3 with D a compile-time constant) ---------------------
// The frame loop stays here (it calls the system's Eigen-typed callbacks); each frame's
// arithmetic runs in block_frame_kernels (one build per instruction set, chosen by the CPU).

// A_{t,t-1}, read in place when the system stores it, else written into `buffer`.
inline const double* SubDiagonalData(const BlockTridiagonalSystem& system, Index t,
                                     Eigen::MatrixXd& buffer) {
  if (const Eigen::MatrixXd* stored = system.StoredSubDiagonal(t)) return stored->data();
  system.SubDiagonal(t, buffer);
  return buffer.data();
}

void SolveFixed(const BlockTridiagonalSystem& system, BlockSolverScratch& sc, Eigen::MatrixXd& y,
                const kernels::FrameKernels& k) {
  const Index frames = system.frames();
  const Index d = system.dim();
  const Index packed = d * (d + 1) / 2;
  Resize(sc, frames, d, packed);
  sc.work.resize(k.workspace_doubles);
  Eigen::MatrixXd& cols = sc.cols;
  // Forward sweep: X_t = A_{t,t-1} L_{t-1}⁻ᵀ, the factor of S_t = A_tt − X_t X_tᵀ by left-looking
  // columns (the rank-D update is never formed separately), z_t = L_t⁻¹ (b_t − X_t z_{t-1}).
  for (Index t = 0; t < frames; ++t) {
    const Eigen::MatrixXd* first = nullptr;
    const Eigen::MatrixXd* second = nullptr;
    const double* diag = sc.s.data();
    if (system.StoredDiagonal(t, &first, &second))
      diag = first->data();
    else
      system.Diagonal(t, sc.s);
    system.Rhs(t, sc.c);
    const double* sub = t > 0 ? SubDiagonalData(system, t, sc.sub) : nullptr;
    if (!k.forward(static_cast<long>(t), diag, second != nullptr ? second->data() : nullptr, sub,
                   t > 0 ? cols.col(t - 1).data() : nullptr, sc.work.data(), sc.c.data(),
                   sc.factors.data() + t * packed))
      NotPositiveDefinite(t);
    cols.col(t) = sc.c;
  }
  // Back substitution, as in SolveDynamic: y_t = L_t⁻ᵀ (z_t − L_t⁻¹ A_{t+1,t}ᵀ y_{t+1}).
  k.back_last(sc.factors.data() + (frames - 1) * packed, sc.work.data(), cols.col(frames - 1).data());
  for (Index t = frames - 2; t >= 0; --t)
    k.backward(sc.factors.data() + t * packed, SubDiagonalData(system, t + 1, sc.sub),
               cols.col(t + 1).data(), sc.work.data(), cols.col(t).data());
  y = cols.transpose();
}

}  // namespace

void SolveBlockTridiagonal(const BlockTridiagonalSystem& system, BlockSolverScratch& scratch,
                           Eigen::MatrixXd& y, BlockKernel kernel) {
  const Index d = system.dim();
  VOX_ASSERT(system.frames() > 0 && d > 0);
  const int di = static_cast<int>(d);
  switch (kernel) {
    case BlockKernel::kAuto:
      if (d <= kMaxFixedBlockDim) return SolveFixed(system, scratch, y, kernels::BestKernels(di));
      break;
    case BlockKernel::kFixedBaseline:
      if (d <= kMaxFixedBlockDim) return SolveFixed(system, scratch, y, kernels::BaselineKernels(di));
      break;
    case BlockKernel::kDynamic:
      break;
  }
  SolveDynamic(system, scratch, y);
}

}  // namespace vox::synth

// Symmetric positive-definite block-tridiagonal solver for the normal equations of TR-98-20 eq. 3
// (algorithms.md §3.3): block Cholesky A = L Lᵀ with diagonal blocks R_t (lower triangular) and
// sub-diagonal blocks X_t = A_{t,t-1} R_{t-1}^{-T}. Time O(T D³), memory O(T D²) (one packed
// triangular factor per frame), and the dense T·D × T·D matrix is never formed.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "synth/factor_buffer.h"

namespace vox::synth {

// The system A Y = b, given frame by frame. Implementations write blocks on demand so that the
// hard (Viterbi) case can share per-state blocks and the soft case can mix them (algorithms.md §2
// step 4) without storing T copies.
class BlockTridiagonalSystem {
 public:
  virtual ~BlockTridiagonalSystem() = default;
  virtual Eigen::Index frames() const = 0;
  virtual Eigen::Index dim() const = 0;
  // Writes A_{t,t} (symmetric; the full block must be written).
  virtual void Diagonal(Eigen::Index t, Eigen::MatrixXd& out) const = 0;
  // Writes A_{t,t-1} (row block t, column block t-1), for t >= 1.
  virtual void SubDiagonal(Eigen::Index t, Eigen::MatrixXd& out) const = 0;
  // Writes b_t.
  virtual void Rhs(Eigen::Index t, Eigen::VectorXd& out) const = 0;
  // Optional: A_{t,t-1} when it is a stored D x D matrix that the solver may read in place (the
  // hard case's per-state blocks), saving the copy SubDiagonal makes twice per frame; null when
  // blocks are formed on demand. Must equal what SubDiagonal writes.
  virtual const Eigen::MatrixXd* StoredSubDiagonal(Eigen::Index /*t*/) const { return nullptr; }
  // Optional: A_{t,t} as the sum of one or two stored D x D matrices (`*second` may be set to
  // null), read in place; false when blocks are formed on demand. Must equal what Diagonal writes.
  virtual bool StoredDiagonal(Eigen::Index /*t*/, const Eigen::MatrixXd** /*first*/,
                              const Eigen::MatrixXd** /*second*/) const {
    return false;
  }
};

// Caller-owned buffers; after the first solve of a given size nothing is allocated.
struct BlockSolverScratch {
  FactorBuffer factors;  // T packed lower-triangular R_t, D(D+1)/2 each (layout per kernel)
  Eigen::MatrixXd s, prev, x, sub;
  Eigen::MatrixXd cols;  // D x T: z_t, then y_t, one contiguous column per frame
  Eigen::VectorXd c, v;
  std::vector<double> work;  // the fixed-size kernels' workspace (block_frame_kernels.h)
};

// Which per-frame kernel runs. kAuto takes the fixed-size kernels (D a compile-time constant, so
// every D-long column operation is unrolled and vectorised; ~4x faster at D = 20), in their
// AVX2 + FMA build where the CPU has it (~2x more), for D <= kMaxFixedBlockDim, and Eigen's
// dynamic-size routines above it. kFixedBaseline forces the fixed-size kernels without AVX2,
// kDynamic the dynamic path (tests compare all three).
enum class BlockKernel { kAuto, kFixedBaseline, kDynamic };
inline constexpr int kMaxFixedBlockDim = 32;  // = kernels::kMaxKernelDim

// Solves A Y = b; Y is T x D (row t = y_t, glossary.h). Throws vox::Error naming the frame if a
// pivot block S_t is not positive definite (then A is not SPD: a singular precision somewhere).
void SolveBlockTridiagonal(const BlockTridiagonalSystem& system, BlockSolverScratch& scratch,
                           Eigen::MatrixXd& y, BlockKernel kernel = BlockKernel::kAuto);

}  // namespace vox::synth

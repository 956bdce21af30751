// Per-frame kernels of the fixed-size block-tridiagonal solve (TR-98-20 eq. 3, algorithms.md
// §3.3) on raw column-major buffers, built twice: once for the baseline instruction set and once
// with AVX2 + FMA (block_frame_kernels_avx2.cpp, its own compile flags), picked at run time by
// the CPU. The kernels use no Eigen types: Eigen's fixed-size objects change alignment and
// layout with -mavx, so sharing them across the two builds would break the ABI.
//
// Layout (glossary): a D x D block is column-major, element (row m, column k) at [k·D + m].
// Inside the kernels blocks are padded to whole 4-double vectors. L_t, the Cholesky factor of
// the pivot block S_t, has 1/L(j,j) on its diagonal; packed by columns (what the solver stores
// per frame) it holds column j as 1/L(j,j), L(j+1..D−1, j) at offset j·D − j(j−1)/2.
#pragma once

namespace vox::synth::kernels {

struct FrameKernels {
  // Forward sweep at frame t. A_tt (D x D, column-major) is `diag` + `diag_add` (the second may
  // be null: the hard case's A_tt is the sum of two stored per-state blocks); for t > 0 `sub` is
  // A_{t,t−1} and `zprev` is z_{t−1} (both ignored at t = 0). `work` holds workspace_doubles
  // and carries L_{t−1} from the previous call: pass the same buffer for t = 0, 1, 2, ….
  // `c`: b_t on entry, z_t = L_t⁻¹ (b_t − X_t z_{t−1}) on exit, X_t = A_{t,t−1} L_{t−1}⁻ᵀ.
  // `packed`: receives L_t packed. Returns false when a pivot of S_t = A_tt − X_t X_tᵀ is not
  // positive (then A is not positive definite).
  bool (*forward)(long t, const double* diag, const double* diag_add, const double* sub,
                  const double* zprev, double* work, double* c, double* packed);
  // Back substitution at frame t < T−1: y_t := L_t⁻ᵀ (y_t − L_t⁻¹ A_{t+1,t}ᵀ y_{t+1}), with
  // y_t holding z_t on entry; `work` is the forward sweep's workspace.
  void (*backward)(const double* packed, const double* sub_next, const double* y_next, double* work,
                   double* y);
  // The last frame: y_{T−1} := L_{T−1}⁻ᵀ z_{T−1}.
  void (*back_last)(const double* packed, double* work, double* y);
  int workspace_doubles;
  const char* isa;  // "baseline" or "avx2+fma", for benchmarks and logs
};

inline constexpr int kMaxKernelDim = 32;

// Kernels for block size d (1 <= d <= kMaxKernelDim) for the baseline instruction set.
const FrameKernels& BaselineKernels(int d);
// The AVX2 + FMA build, or null when this CPU lacks either or the build is not x86-64.
const FrameKernels* Avx2Kernels(int d);
// The fastest kernels this CPU runs. Results differ from the baseline's in the last bits (FMA
// rounds once), so runs are reproducible per machine, not across instruction sets.
const FrameKernels& BestKernels(int d);

}  // namespace vox::synth::kernels

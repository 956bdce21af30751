// Template bodies of block_frame_kernels.h, included by exactly the two kernel builds with
// VOX_KERNEL_ISA naming a namespace of their own (baseline, avx2), so the instantiations of the
// two instruction sets never share a symbol. Every loop has a compile-time length (D and the
// column index are template arguments) so the compiler unrolls and vectorises it.
#pragma once

#include <array>
#include <cmath>
#include <utility>

#include "synth/block_frame_kernels.h"

#ifndef VOX_KERNEL_ISA
#error "define VOX_KERNEL_ISA before including block_frame_kernels_impl.h"
#endif

// 32-byte vector values passed and returned by value: GCC notes (-Wpsabi) that the baseline
// build's calling convention for them differs from an AVX build's. These functions are internal
// to one ISA's namespace and inlined, never called across that boundary, so the note is moot.
// (No push/pop: GCC reports it at the end of the translation unit; this header is included only
// by the two kernel files, block_frame_kernels.cpp and block_frame_kernels_avx2.cpp.)
#pragma GCC diagnostic ignored "-Wpsabi"

namespace vox::synth::kernels::VOX_KERNEL_ISA {

// Four doubles as one value: an AVX register in the avx2 build, two SSE2 registers in the
// baseline build (GCC vector extension; no Eigen types, see block_frame_kernels.h).
typedef double V4 __attribute__((vector_size(32)));

inline V4 Load(const double* p) {
  V4 v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
inline void Store(double* p, const V4& v) { __builtin_memcpy(p, &v, sizeof v); }
inline V4 Splat(double x) { return V4{x, x, x, x}; }
inline double Sum(const V4& v) { return (v[0] + v[1]) + (v[2] + v[3]); }

// Rows of a block padded to whole V4s: the working blocks are column-major with leading
// dimension Padded(D) and zero pad rows, so every column operation is whole vectors.
constexpr int Padded(int d) { return (d + 3) / 4 * 4; }

template <int D, int J>
constexpr int PackedOffset() {
  return J * D - J * (J - 1) / 2;
}

// Σ a_i b_i over N contiguous doubles, unaligned.
template <int N>
inline double Dot(const double* __restrict a, const double* __restrict b) {
  V4 acc = Splat(0.0);
  int i = 0;
#pragma GCC unroll 8
  for (; i + 4 <= N; i += 4) acc += Load(a + i) * Load(b + i);
  double s = Sum(acc);
  for (; i < N; ++i) s += a[i] * b[i];
  return s;
}

// Column J of the factor of S = A − X Xᵀ, left-looking, in place in the padded block s (A's
// lower triangle and L's finished columns 0..J−1); 1/L(J,J) on the diagonal. The work starts at
// the vector holding row J: the few rows above J in it are computed and dropped. False when the
// pivot is not positive.
template <int D, int J, bool kCoupled>
inline bool FactorColumn(double* __restrict s, const double* __restrict x) {
  constexpr int kP = Padded(D), kV0 = J / 4, kNv = kP / 4 - kV0;
  V4 acc[kNv];
  double* sj = s + J * kP + 4 * kV0;
#pragma GCC unroll 8
  for (int v = 0; v < kNv; ++v) acc[v] = Load(sj + 4 * v);
  if constexpr (kCoupled)
    for (int k = 0; k < D; ++k) {
      const double* xk = x + k * kP + 4 * kV0;
      const V4 f = Splat(x[k * kP + J]);
#pragma GCC unroll 8
      for (int v = 0; v < kNv; ++v) acc[v] -= f * Load(xk + 4 * v);
    }
  for (int k = 0; k < J; ++k) {
    const double* lk = s + k * kP + 4 * kV0;
    const V4 f = Splat(s[k * kP + J]);
#pragma GCC unroll 8
    for (int v = 0; v < kNv; ++v) acc[v] -= f * Load(lk + 4 * v);
  }
  const double pivot = acc[0][J % 4];
  if (!(pivot > 0.0) || !std::isfinite(pivot)) return false;
  const double inv = 1.0 / std::sqrt(pivot);
  double out[4 * kNv];
#pragma GCC unroll 8
  for (int v = 0; v < kNv; ++v) Store(out + 4 * v, acc[v] * Splat(inv));
  out[J % 4] = inv;
  // Rows J..P−1 only: rows above J in this column still hold A's upper triangle, unused.
  __builtin_memcpy(sj + J % 4, out + J % 4, sizeof(double) * (4 * kNv - J % 4));
  return true;
}

template <int D, bool kCoupled, int... J>
inline bool FactorColumns(double* __restrict s, const double* __restrict x, std::integer_sequence<int, J...>) {
  return (FactorColumn<D, J, kCoupled>(s, x) && ...);
}

// Packs the finished factor (padded, inverse diagonal) by columns.
template <int D, int... J>
inline void PackImpl(const double* __restrict s, double* __restrict out, std::integer_sequence<int, J...>) {
  constexpr int kP = Padded(D);
  ((__builtin_memcpy(out + PackedOffset<D, J>(), s + J * kP + J, sizeof(double) * (D - J))), ...);
}

// to := from + add (add may be null), D x D column-major into padded, pad rows zero.
template <int D>
inline void SumPadded(const double* __restrict from, const double* __restrict add, double* __restrict to) {
  constexpr int kP = Padded(D);
  for (int k = 0; k < D; ++k) {
    for (int m = 0; m < D; ++m) to[k * kP + m] = from[k * D + m] + add[k * D + m];
    for (int m = D; m < kP; ++m) to[k * kP + m] = 0.0;
  }
}

// Copies a D x D column-major block into a padded one (pad rows zero).
template <int D>
inline void CopyPadded(const double* __restrict from, double* __restrict to) {
  constexpr int kP = Padded(D);
  for (int k = 0; k < D; ++k) {
    __builtin_memcpy(to + k * kP, from + k * D, sizeof(double) * D);
    for (int m = D; m < kP; ++m) to[k * kP + m] = 0.0;
  }
}

// Lane mask of vector B for column J: 1 on rows below J (4B + lane > J), else 0. Multiplying
// by it lets a padded column be used whole although its rows at or above J are not L's.
template <int B, int J>
constexpr V4 Below() {
  return V4{4 * B > J ? 1.0 : 0.0, 4 * B + 1 > J ? 1.0 : 0.0, 4 * B + 2 > J ? 1.0 : 0.0,
            4 * B + 3 > J ? 1.0 : 0.0};
}

// v := L⁻¹ v with L padded (leading dimension Padded(D), 1/L(j,j) on the diagonal, entries above
// it finite and ignored) and v as Padded(D)/4 aligned vectors: every store and the next step's
// load cover the same vector, so store-to-load forwarding never stalls.
template <int D, int... J>
[[gnu::always_inline]] inline void PaddedSolveLower(const double* __restrict l, V4* __restrict v,
                                                    std::integer_sequence<int, J...>) {
  constexpr int kP = Padded(D), kNv = kP / 4;
  const auto step = [&]<int kJ>(std::integral_constant<int, kJ>) __attribute__((always_inline)) {
    constexpr int kB0 = kJ / 4;
    const double* col = l + kJ * kP;
    const double vj = v[kB0][kJ % 4] * col[kJ];
    v[kB0][kJ % 4] = vj;
    const V4 f = Splat(vj);
    v[kB0] -= f * (Below<kB0, kJ>() * Load(col + 4 * kB0));
#pragma GCC unroll 8
    for (int b = kB0 + 1; b < kNv; ++b) v[b] -= f * Load(col + 4 * b);
  };
  (step(std::integral_constant<int, J>{}), ...);
}

// v := L⁻ᵀ v, same storage: column dots over the rows below the diagonal, last column first.
template <int D, int... J>
[[gnu::always_inline]] inline void PaddedSolveLowerTransposed(const double* __restrict l, V4* __restrict v,
                                                              std::integer_sequence<int, J...>) {
  constexpr int kP = Padded(D), kNv = kP / 4;
  const auto step = [&]<int kJ>(std::integral_constant<int, kJ>) __attribute__((always_inline)) {
    constexpr int kCol = D - 1 - kJ, kB0 = kCol / 4;
    const double* col = l + kCol * kP;
    V4 acc = Below<kB0, kCol>() * Load(col + 4 * kB0) * v[kB0];
#pragma GCC unroll 8
    for (int b = kB0 + 1; b < kNv; ++b) acc += Load(col + 4 * b) * v[b];
    v[kB0][kCol % 4] = (v[kB0][kCol % 4] - Sum(acc)) * col[kCol];
  };
  (step(std::integral_constant<int, J>{}), ...);
}

// Packed factor -> padded block (rows at and below the diagonal; the rest keeps what it held).
template <int D, int... J>
[[gnu::always_inline]] inline void UnpackImpl(const double* __restrict packed, double* __restrict l,
                                              std::integer_sequence<int, J...>) {
  constexpr int kP = Padded(D);
  ((__builtin_memcpy(l + J * kP + J, packed + PackedOffset<D, J>(), sizeof(double) * (D - J))), ...);
}

template <int D>
[[gnu::always_inline]] inline void ToVectors(const double* __restrict x, V4* __restrict v) {
  double pad[Padded(D)] = {};
  __builtin_memcpy(pad, x, sizeof(double) * D);
  for (int b = 0; b < Padded(D) / 4; ++b) v[b] = Load(pad + 4 * b);
}

template <int D>
[[gnu::always_inline]] inline void FromVectors(const V4* __restrict v, double* __restrict x) {
  double pad[Padded(D)];
  for (int b = 0; b < Padded(D) / 4; ++b) Store(pad + 4 * b, v[b]);
  __builtin_memcpy(x, pad, sizeof(double) * D);
}

template <int D>
constexpr int WorkspaceSize() {
  // Two factor blocks (this frame's, the previous), X, A_{t,t−1}, the back sweep's unpacked factor.
  return 5 * Padded(D) * D;
}

template <int D>
bool Forward(long t, const double* __restrict diag, const double* __restrict diag_add,
             const double* __restrict sub, const double* __restrict zprev, double* __restrict work,
             double* __restrict c, double* __restrict packed) {
  constexpr int kP = Padded(D), kNv = kP / 4;
  double* s = work + (t & 1) * kP * D;
  const double* prev = work + ((t + 1) & 1) * kP * D;
  double* x = work + 2 * kP * D;
  double* b = work + 3 * kP * D;
  if (diag_add != nullptr)
    SumPadded<D>(diag, diag_add, s);
  else
    CopyPadded<D>(diag, s);
  bool ok;
  if (t > 0) {
    CopyPadded<D>(sub, b);
    // X = A_{t,t−1} L_{t−1}⁻ᵀ, column i from columns k < i.
    for (int i = 0; i < D; ++i) {
      V4 acc[kNv];
#pragma GCC unroll 8
      for (int v = 0; v < kNv; ++v) acc[v] = Load(b + i * kP + 4 * v);
      for (int k = 0; k < i; ++k) {
        const V4 f = Splat(prev[k * kP + i]);
#pragma GCC unroll 8
        for (int v = 0; v < kNv; ++v) acc[v] -= f * Load(x + k * kP + 4 * v);
      }
      const V4 inv = Splat(prev[i * kP + i]);
#pragma GCC unroll 8
      for (int v = 0; v < kNv; ++v) Store(x + i * kP + 4 * v, acc[v] * inv);
    }
    // c −= X z_{t−1}.
    double cz[kP] = {};
    __builtin_memcpy(cz, c, sizeof(double) * D);
    V4 acc[kNv];
#pragma GCC unroll 8
    for (int v = 0; v < kNv; ++v) acc[v] = Load(cz + 4 * v);
    for (int k = 0; k < D; ++k) {
      const V4 f = Splat(zprev[k]);
#pragma GCC unroll 8
      for (int v = 0; v < kNv; ++v) acc[v] -= f * Load(x + k * kP + 4 * v);
    }
#pragma GCC unroll 8
    for (int v = 0; v < kNv; ++v) Store(cz + 4 * v, acc[v]);
    __builtin_memcpy(c, cz, sizeof(double) * D);
    ok = FactorColumns<D, true>(s, x, std::make_integer_sequence<int, D>{});
  } else {
    ok = FactorColumns<D, false>(s, x, std::make_integer_sequence<int, D>{});
  }
  if (!ok) return false;
  PackImpl<D>(s, packed, std::make_integer_sequence<int, D>{});
  V4 cv[kNv];
  ToVectors<D>(c, cv);
  PaddedSolveLower<D>(s, cv, std::make_integer_sequence<int, D>{});
  FromVectors<D>(cv, c);
  return true;
}

template <int D>
void Backward(const double* __restrict packed, const double* __restrict sub_next,
              const double* __restrict y_next, double* __restrict work, double* __restrict y) {
  constexpr int kNv = Padded(D) / 4;
  double* l = work + 4 * Padded(D) * D;
  UnpackImpl<D>(packed, l, std::make_integer_sequence<int, D>{});
  double v[D];
  for (int j = 0; j < D; ++j) v[j] = Dot<D>(sub_next + j * D, y_next);  // A_{t+1,t}ᵀ y_{t+1}
  V4 vv[kNv], yv[kNv];
  ToVectors<D>(v, vv);
  PaddedSolveLower<D>(l, vv, std::make_integer_sequence<int, D>{});
  ToVectors<D>(y, yv);
#pragma GCC unroll 8
  for (int b = 0; b < kNv; ++b) yv[b] -= vv[b];
  PaddedSolveLowerTransposed<D>(l, yv, std::make_integer_sequence<int, D>{});
  FromVectors<D>(yv, y);
}

template <int D>
void BackLast(const double* __restrict packed, double* __restrict work, double* __restrict y) {
  double* l = work + 4 * Padded(D) * D;
  UnpackImpl<D>(packed, l, std::make_integer_sequence<int, D>{});
  V4 yv[Padded(D) / 4];
  ToVectors<D>(y, yv);
  PaddedSolveLowerTransposed<D>(l, yv, std::make_integer_sequence<int, D>{});
  FromVectors<D>(yv, y);
}

template <int... Ds>
constexpr auto MakeTable(const char* isa, std::integer_sequence<int, Ds...>) {
  return std::array<FrameKernels, sizeof...(Ds)>{FrameKernels{
      &Forward<Ds + 1>, &Backward<Ds + 1>, &BackLast<Ds + 1>, WorkspaceSize<Ds + 1>(), isa}...};
}

}  // namespace vox::synth::kernels::VOX_KERNEL_ISA

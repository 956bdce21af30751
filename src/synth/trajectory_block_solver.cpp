#include "synth/trajectory_block_solver.h"

#include <Eigen/Cholesky>
#include <array>
#include <cmath>
#include <utility>

#include "core/error.h"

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
  sc.factors.resize(static_cast<size_t>(frames * packed));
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

// ---- Fixed-size kernel (algorithms.md §3.3 with D a compile-time constant) ----------------------
// Every operation is a D-long (or shorter) column axpy or dot on column-major data, which the
// compiler unrolls and vectorises once D is known. L_t is kept in a full D x D column-major buffer
// with 1/L_t(j,j) on its diagonal (substitutions multiply instead of divide), and stored per frame
// packed by columns: column j holds 1/L(j,j), L(j+1..D-1, j) at offset j·D − j(j−1)/2, so both
// substitutions of the back sweep read contiguous segments.

// A_{t,t-1}, read in place when the system stores it, else written into `buffer`.
inline const double* SubDiagonalData(const BlockTridiagonalSystem& system, Index t,
                                     Eigen::MatrixXd& buffer) {
  if (const Eigen::MatrixXd* stored = system.StoredSubDiagonal(t)) return stored->data();
  system.SubDiagonal(t, buffer);
  return buffer.data();
}

// Packed column J of L: 1/L(J,J), then L(J+1..D−1, J).
template <int D, int J>
constexpr int PackedOffset() {
  return J * D - J * (J - 1) / 2;
}

// v := L⁻¹ v in place, L packed by columns (inverse diagonal): column axpys. J is a template
// argument (fold over the columns) so every segment has a compile-time length.
template <int D, int... J>
inline void PackedSolveLowerImpl(const double* __restrict p, double* __restrict v,
                                 std::integer_sequence<int, J...>) {
  const auto step = [p, v]<int kJ>(std::integral_constant<int, kJ>) {
    const double* col = p + PackedOffset<D, kJ>();
    const double vj = v[kJ] * col[0];
    v[kJ] = vj;
    for (int i = 1; i < D - kJ; ++i) v[kJ + i] -= col[i] * vj;
  };
  (step(std::integral_constant<int, J>{}), ...);
}

template <int D>
inline void PackedSolveLower(const double* p, double* v) {
  PackedSolveLowerImpl<D>(p, v, std::make_integer_sequence<int, D>{});
}

// v := L⁻ᵀ v in place: column dots, last column first. Eigen's fixed-size dot keeps several
// packet accumulators (a plain loop would be one serial chain of adds).
template <int D, int... J>
inline void PackedSolveLowerTransposedImpl(const double* __restrict p, double* __restrict v,
                                           std::integer_sequence<int, J...>) {
  const auto step = [p, v]<int kJ>(std::integral_constant<int, kJ>) {
    constexpr int kJj = D - 1 - kJ;  // columns D−1 down to 0
    const double* col = p + PackedOffset<D, kJj>();
    double sum = v[kJj];
    if constexpr (kJj + 1 < D) {
      using Seg = Eigen::Matrix<double, D - 1 - kJj, 1>;
      sum -= Eigen::Map<const Seg>(col + 1).dot(Eigen::Map<const Seg>(v + kJj + 1));
    }
    v[kJj] = sum * col[0];
  };
  (step(std::integral_constant<int, J>{}), ...);
}

template <int D>
inline void PackedSolveLowerTransposed(const double* p, double* v) {
  PackedSolveLowerTransposedImpl<D>(p, v, std::make_integer_sequence<int, D>{});
}

// Column J of the Cholesky factor of S = A − X Xᵀ (left-looking, in place in s, which holds A's
// lower triangle and L's finished columns 0..J−1). J is a template argument so each column's
// segment rows J..D−1 has a compile-time length and is fully unrolled and vectorised; the
// accumulator is local so nothing aliases. Stores 1/L(J,J) on the diagonal.
template <int D, int J, bool kCoupled>
inline void FactorColumn(double* __restrict s, const double* __restrict x, Index t) {
  constexpr int kN = D - J;
  double acc[kN];
  double* sj = s + J * D + J;
  for (int m = 0; m < kN; ++m) acc[m] = sj[m];
  if constexpr (kCoupled)
    for (int k = 0; k < D; ++k) {
      const double* xk = x + k * D + J;  // X(J.., k)
      const double xjk = xk[0];
      for (int m = 0; m < kN; ++m) acc[m] -= xjk * xk[m];
    }
  for (int k = 0; k < J; ++k) {
    const double* lk = s + k * D + J;  // L(J.., k)
    const double ljk = lk[0];
    for (int m = 0; m < kN; ++m) acc[m] -= ljk * lk[m];
  }
  if (!(acc[0] > 0.0) || !std::isfinite(acc[0])) NotPositiveDefinite(t);
  const double inv = 1.0 / std::sqrt(acc[0]);
  sj[0] = inv;
  for (int m = 1; m < kN; ++m) sj[m] = acc[m] * inv;
}

template <int D, bool kCoupled, int... J>
inline void FactorColumns(double* __restrict s, const double* __restrict x, Index t,
                          std::integer_sequence<int, J...>) {
  (FactorColumn<D, J, kCoupled>(s, x, t), ...);
}

template <int D>
void SolveFixed(const BlockTridiagonalSystem& system, BlockSolverScratch& sc, Eigen::MatrixXd& y) {
  const Index frames = system.frames();
  VOX_ASSERT(system.dim() == D);
  constexpr Index kPacked = D * (D + 1) / 2;
  Resize(sc, frames, D, kPacked);
  Eigen::MatrixXd& cols = sc.cols;

  // Forward sweep. Frame t: X = A_{t,t-1} L_{t-1}⁻ᵀ (column i of X from columns k < i), then the
  // Cholesky factor of S_t = A_tt − X Xᵀ by left-looking columns that subtract the X and the
  // already-finished L_t columns in one pass (the rank-D update is never formed separately), then
  // z_t = L_t⁻¹ (b_t − X z_{t-1}).
  for (Index t = 0; t < frames; ++t) {
    system.Diagonal(t, sc.s);
    system.Rhs(t, sc.c);
    double* s = sc.s.data();
    double* x = sc.x.data();
    double* c = sc.c.data();
    const bool coupled = t > 0;
    if (coupled) {
      const double* b = SubDiagonalData(system, t, sc.sub);
      const double* r = sc.prev.data();  // L_{t-1}, inverse diagonal
      for (int i = 0; i < D; ++i) {
        double acc[D];
        for (int m = 0; m < D; ++m) acc[m] = b[i * D + m];
        for (int k = 0; k < i; ++k) {
          const double rik = r[k * D + i];
          for (int m = 0; m < D; ++m) acc[m] -= rik * x[k * D + m];
        }
        const double inv = r[i * D + i];
        for (int m = 0; m < D; ++m) x[i * D + m] = acc[m] * inv;
      }
      const double* z = cols.col(t - 1).data();
      for (int k = 0; k < D; ++k)
        for (int m = 0; m < D; ++m) c[m] -= x[k * D + m] * z[k];
    }
    if (coupled)
      FactorColumns<D, true>(s, x, t, std::make_integer_sequence<int, D>{});
    else
      FactorColumns<D, false>(s, x, t, std::make_integer_sequence<int, D>{});
    double* factor = sc.factors.data() + t * kPacked;
    for (int j = 0; j < D; ++j)
      for (int m = j; m < D; ++m) *factor++ = s[j * D + m];
    PackedSolveLower<D>(sc.factors.data() + t * kPacked, c);
    double* zt = cols.col(t).data();
    for (int m = 0; m < D; ++m) zt[m] = c[m];
    std::swap(sc.s, sc.prev);
  }

  // Back substitution, as in SolveDynamic: y_t = L_t⁻ᵀ (z_t − L_t⁻¹ A_{t+1,t}ᵀ y_{t+1}).
  PackedSolveLowerTransposed<D>(sc.factors.data() + (frames - 1) * kPacked,
                                cols.col(frames - 1).data());
  for (Index t = frames - 2; t >= 0; --t) {
    const double* factor = sc.factors.data() + t * kPacked;
    const double* b = SubDiagonalData(system, t + 1, sc.sub);
    const double* next = cols.col(t + 1).data();
    double* v = sc.v.data();
    using Block = Eigen::Matrix<double, D, D>;
    using Vec = Eigen::Matrix<double, D, 1>;
    Eigen::Map<Vec>(v).noalias() =
        Eigen::Map<const Block>(b).transpose() * Eigen::Map<const Vec>(next);
    PackedSolveLower<D>(factor, v);
    double* yt = cols.col(t).data();
    for (int m = 0; m < D; ++m) yt[m] -= v[m];
    PackedSolveLowerTransposed<D>(factor, yt);
  }
  y = cols.transpose();
}

using SolveFn = void (*)(const BlockTridiagonalSystem&, BlockSolverScratch&, Eigen::MatrixXd&);

template <int... Ds>
constexpr std::array<SolveFn, sizeof...(Ds)> FixedKernels(std::integer_sequence<int, Ds...>) {
  return {&SolveFixed<Ds + 1>...};
}

// kFixedKernels[d - 1] solves D = d.
constexpr auto kFixedKernels = FixedKernels(std::make_integer_sequence<int, kMaxFixedBlockDim>{});

}  // namespace

void SolveBlockTridiagonal(const BlockTridiagonalSystem& system, BlockSolverScratch& scratch,
                           Eigen::MatrixXd& y, BlockKernel kernel) {
  const Index d = system.dim();
  VOX_ASSERT(system.frames() > 0 && d > 0);
  if (kernel == BlockKernel::kAuto && d <= kMaxFixedBlockDim)
    kFixedKernels[static_cast<size_t>(d - 1)](system, scratch, y);
  else
    SolveDynamic(system, scratch, y);
}

}  // namespace vox::synth

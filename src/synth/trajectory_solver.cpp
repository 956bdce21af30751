#include "synth/trajectory_solver.h"

#include <cmath>

#include <Eigen/Cholesky>

#include "core/error.h"
#include "core/numeric.h"

namespace vox::synth {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

// Inverse of an SPD matrix through its Cholesky factor (never a general inverse); symmetrised.
MatrixXd SpdInverse(const MatrixXd& k, int state, const char* what) {
  Eigen::LLT<MatrixXd> llt(k);
  if (llt.info() != Eigen::Success || !(llt.matrixL().toDenseMatrix().diagonal().array() > 0).all())
    Fail("trajectory: state {}: {} is not positive definite", state, what);
  MatrixXd inv = llt.solve(MatrixXd::Identity(k.rows(), k.cols()));
  return 0.5 * (inv + inv.transpose());
}

// Hard case (algorithms.md §3.1): A_tt = diag_{s_t} + P22_{s_{t+1}}, A_{t,t-1} = sub_{s_t},
// b_t = rhs_{s_t} − hv_{s_{t+1}}; frame 0 takes the position-marginal blocks (§3.2).
class HardSystem final : public BlockTridiagonalSystem {
 public:
  HardSystem(const TrajectorySynthesizer& m, std::span<const int> s) : m_(m), s_(s) {}
  Index frames() const override { return static_cast<Index>(s_.size()); }
  Index dim() const override { return m_.dim(); }
  void Diagonal(Index t, MatrixXd& out) const override {
    const StateBlocks& b = m_.blocks(s_[t]);
    out = t == 0 ? b.first_diag : b.diag;
    if (t + 1 < frames()) out += m_.blocks(s_[t + 1]).p22;
  }
  void SubDiagonal(Index t, MatrixXd& out) const override { out = m_.blocks(s_[t]).sub; }
  const MatrixXd* StoredSubDiagonal(Index t) const override { return &m_.blocks(s_[t]).sub; }
  bool StoredDiagonal(Index t, const MatrixXd** first, const MatrixXd** second) const override {
    const StateBlocks& b = m_.blocks(s_[t]);
    *first = t == 0 ? &b.first_diag : &b.diag;
    *second = t + 1 < frames() ? &m_.blocks(s_[t + 1]).p22 : nullptr;
    return true;
  }
  void Rhs(Index t, VectorXd& out) const override {
    const StateBlocks& b = m_.blocks(s_[t]);
    out = t == 0 ? b.first_rhs : b.rhs;
    if (t + 1 < frames()) out -= m_.blocks(s_[t + 1]).hv;
  }

 private:
  const TrajectorySynthesizer& m_;
  std::span<const int> s_;
};

// Soft case (algorithms.md §2 step 4): every block is linear in P_t and h_t, so each is the
// γ-weighted sum of the per-state blocks; states with γ = 0 are skipped.
class SoftSystem final : public BlockTridiagonalSystem {
 public:
  SoftSystem(const TrajectorySynthesizer& m, const MatrixXd& g) : m_(m), g_(g) {}
  Index frames() const override { return g_.rows(); }
  Index dim() const override { return m_.dim(); }
  void Diagonal(Index t, MatrixXd& out) const override {
    out.setZero();
    for (int i = 0; i < m_.num_states(); ++i)
      if (g_(t, i) > 0) out += g_(t, i) * (t == 0 ? m_.blocks(i).first_diag : m_.blocks(i).diag);
    if (t + 1 < frames())
      for (int i = 0; i < m_.num_states(); ++i)
        if (g_(t + 1, i) > 0) out += g_(t + 1, i) * m_.blocks(i).p22;
  }
  void SubDiagonal(Index t, MatrixXd& out) const override {
    out.setZero();
    for (int i = 0; i < m_.num_states(); ++i)
      if (g_(t, i) > 0) out += g_(t, i) * m_.blocks(i).sub;
  }
  void Rhs(Index t, VectorXd& out) const override {
    out.setZero();
    for (int i = 0; i < m_.num_states(); ++i)
      if (g_(t, i) > 0) out += g_(t, i) * (t == 0 ? m_.blocks(i).first_rhs : m_.blocks(i).rhs);
    if (t + 1 < frames())
      for (int i = 0; i < m_.num_states(); ++i)
        if (g_(t + 1, i) > 0) out -= g_(t + 1, i) * m_.blocks(i).hv;
  }

 private:
  const TrajectorySynthesizer& m_;
  const MatrixXd& g_;
};

}  // namespace

void TrajectoryOptions::Validate() const {
  if (!std::isfinite(ridge) || ridge < 0) FailOption("trajectory: ridge must be >= 0, got {}", ridge);
  if (!(velocity_weight > 0) || !(velocity_weight <= 1e3))
    FailOption("trajectory: velocity weight must be in (0, 1000], got {}", velocity_weight);
}

TrajectorySynthesizer::TrajectorySynthesizer(const std::vector<PosVelGaussian>& states,
                                             TrajectoryOptions options)
    : options_(options), states_(states) {
  options_.Validate();
  if (states.empty()) Fail("trajectory: the model has no states");
  const Index n = states.front().mean.size();
  if (n < 2 || n % 2 != 0)
    Fail("trajectory: state 0: mean has {} entries; need [position; velocity], even and >= 2", n);
  dim_ = n / 2;
  const Index d = dim_;
  for (size_t i = 0; i < states.size(); ++i) {
    const PosVelGaussian& g = states[i];
    const int id = static_cast<int>(i);
    if (g.mean.size() != n || g.covariance.rows() != n || g.covariance.cols() != n)
      Fail("trajectory: state {}: expected a {}-vector mean and {}x{} covariance, got {} and {}x{}",
           id, n, n, n, g.mean.size(), g.covariance.rows(), g.covariance.cols());
    RequireFinite(g.mean, fmt::format("trajectory: state {} mean", id));
    RequireFinite(g.covariance, fmt::format("trajectory: state {} covariance", id));
    const double scale = g.covariance.cwiseAbs().maxCoeff();
    if ((g.covariance - g.covariance.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale)
      Fail("trajectory: state {}: covariance is not symmetric", id);
    const MatrixXd k = 0.5 * (g.covariance + g.covariance.transpose());
    // P = K⁻¹ (+ εI), h = P μ (TR-98-20 eq. 3; algorithms.md §3.1).
    MatrixXd p = SpdInverse(k, id, "covariance");
    // Velocity weight w: the velocity block of the precision times w and the cross blocks times
    // √w, i.e. the state's velocity s.d. divided by √w (w = 1: eq. 3 as written).
    if (options_.velocity_weight != 1) {
      const double r = std::sqrt(options_.velocity_weight);
      p.topRightCorner(d, d) *= r;
      p.bottomLeftCorner(d, d) *= r;
      p.bottomRightCorner(d, d) *= options_.velocity_weight;
    }
    p.diagonal().array() += options_.ridge;
    const VectorXd h = p * g.mean;
    StateBlocks b;
    const auto p11 = p.topLeftCorner(d, d), p12 = p.topRightCorner(d, d);
    const auto p21 = p.bottomLeftCorner(d, d), p22 = p.bottomRightCorner(d, d);
    b.diag = p11 + p12 + p21 + p22;
    b.sub = -(p12 + p22);
    b.p22 = p22;
    b.rhs = h.head(d) + h.tail(d);
    b.hv = h.tail(d);
    // Frame 0: the marginal of the position block, blkdiag((K^pp)⁻¹, 0) (§3.2, recommended).
    b.first_diag = SpdInverse(k.topLeftCorner(d, d), id, "position covariance");
    b.first_diag.diagonal().array() += options_.ridge;
    b.first_rhs = b.first_diag * g.mean.head(d);
    b.precision = std::move(p);
    blocks_.push_back(std::move(b));
  }
}

void TrajectorySynthesizer::CheckStates(std::span<const int> states) const {
  if (states.empty()) Fail("trajectory: empty state sequence");
  for (size_t t = 0; t < states.size(); ++t)
    if (states[t] < 0 || states[t] >= num_states())
      Fail("trajectory: frame {}: state id {} is outside [0, {})", t, states[t], num_states());
}

void TrajectorySynthesizer::CheckGamma(const MatrixXd& gamma) const {
  if (gamma.rows() == 0) Fail("trajectory: empty occupancy matrix");
  if (gamma.cols() != num_states())
    Fail("trajectory: occupancy matrix has {} columns, the model has {} states", gamma.cols(),
         num_states());
  RequireFinite(gamma, "trajectory: occupancy matrix");
  for (Index t = 0; t < gamma.rows(); ++t)
    if ((gamma.row(t).array() < 0).any() || !(gamma.row(t).sum() > 0))
      Fail("trajectory: occupancy row {} must be >= 0 with a positive sum", t);
}

void TrajectorySynthesizer::Run(std::span<const int> states, TrajectoryScratch& scratch,
                                MatrixXd& y) const {
  CheckStates(states);
  SolveBlockTridiagonal(HardSystem(*this, states), scratch.block, y);
  RequireFinite(y, "trajectory: solution");
}

MatrixXd TrajectorySynthesizer::Run(std::span<const int> states) const {
  TrajectoryScratch scratch;
  MatrixXd y;
  Run(states, scratch, y);
  return y;
}

void TrajectorySynthesizer::RunSoft(const MatrixXd& gamma, TrajectoryScratch& scratch,
                                    MatrixXd& y) const {
  CheckGamma(gamma);
  SolveBlockTridiagonal(SoftSystem(*this, gamma), scratch.block, y);
  RequireFinite(y, "trajectory: solution");
}

MatrixXd TrajectorySynthesizer::RunSoft(const MatrixXd& gamma) const {
  TrajectoryScratch scratch;
  MatrixXd y;
  RunSoft(gamma, scratch, y);
  return y;
}

double TrajectorySynthesizer::StateTerm(const MatrixXd& y, Index t, int state) const {
  const Index d = dim_;
  const PosVelGaussian& g = states_[static_cast<size_t>(state)];
  const StateBlocks& b = blocks_[static_cast<size_t>(state)];
  const VectorXd rp = y.row(t).transpose() - g.mean.head(d);
  if (t == 0) return 0.5 * rp.dot(b.first_diag * rp);
  VectorXd r(2 * d);
  r << rp, (y.row(t) - y.row(t - 1)).transpose() - g.mean.tail(d);
  return 0.5 * r.dot(b.precision * r);
}

double TrajectorySynthesizer::Objective(const MatrixXd& y, std::span<const int> states) const {
  CheckStates(states);
  VOX_ASSERT(y.rows() == static_cast<Index>(states.size()) && y.cols() == dim_);
  double sum = 0;
  for (Index t = 0; t < y.rows(); ++t) sum += StateTerm(y, t, states[t]);
  return sum;
}

double TrajectorySynthesizer::ObjectiveSoft(const MatrixXd& y, const MatrixXd& gamma) const {
  CheckGamma(gamma);
  VOX_ASSERT(y.rows() == gamma.rows() && y.cols() == dim_);
  double sum = 0;
  for (Index t = 0; t < y.rows(); ++t)
    for (int i = 0; i < num_states(); ++i)
      if (gamma(t, i) > 0) sum += gamma(t, i) * StateTerm(y, t, i);
  return sum;
}

}  // namespace vox::synth

#include "synth/trajectory_baselines.h"

#include <cmath>

#include <Eigen/Cholesky>

#include "core/error.h"
#include "core/numeric.h"

namespace vox::synth {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

// Frame t's position-only precision and information vector: the state's position marginal
// ((K^pp)⁻¹, (K^pp)⁻¹ μ) — hard: one state, soft: the γ-weighted sum over states.
class PositionTerms {
 public:
  PositionTerms(const TrajectorySynthesizer& m, std::span<const int> s, const MatrixXd* g)
      : m_(m), s_(s), g_(g) {}
  Index frames() const { return g_ ? g_->rows() : static_cast<Index>(s_.size()); }
  void Precision(Index t, MatrixXd& out) const {
    if (!g_) {
      out = m_.blocks(s_[t]).first_diag;
      return;
    }
    out.setZero(m_.dim(), m_.dim());
    for (int i = 0; i < m_.num_states(); ++i)
      if ((*g_)(t, i) > 0) out += (*g_)(t, i) * m_.blocks(i).first_diag;
  }
  void Info(Index t, VectorXd& out) const {
    if (!g_) {
      out = m_.blocks(s_[t]).first_rhs;
      return;
    }
    out.setZero(m_.dim());
    for (int i = 0; i < m_.num_states(); ++i)
      if ((*g_)(t, i) > 0) out += (*g_)(t, i) * m_.blocks(i).first_rhs;
  }

 private:
  const TrajectorySynthesizer& m_;
  std::span<const int> s_;
  const MatrixXd* g_;
};

// A_tt = P^pp_t + λ·(number of neighbours of t)·I, A_{t,t-1} = −λI, b_t = (K^pp)⁻¹ μ_t.
class SmoothSystem final : public BlockTridiagonalSystem {
 public:
  SmoothSystem(const PositionTerms& terms, Index dim, double lambda)
      : terms_(terms), dim_(dim), lambda_(lambda) {}
  Index frames() const override { return terms_.frames(); }
  Index dim() const override { return dim_; }
  void Diagonal(Index t, MatrixXd& out) const override {
    terms_.Precision(t, out);
    const int neighbours = (t > 0 ? 1 : 0) + (t + 1 < frames() ? 1 : 0);
    out.diagonal().array() += lambda_ * neighbours;
  }
  void SubDiagonal(Index, MatrixXd& out) const override {
    out = -lambda_ * MatrixXd::Identity(dim_, dim_);
  }
  void Rhs(Index t, VectorXd& out) const override { terms_.Info(t, out); }

 private:
  const PositionTerms& terms_;
  Index dim_;
  double lambda_;
};

MatrixXd PositionOnly(const PositionTerms& terms, Index dim) {
  MatrixXd y(terms.frames(), dim);
  MatrixXd p;
  VectorXd h;
  for (Index t = 0; t < terms.frames(); ++t) {
    terms.Precision(t, p);
    terms.Info(t, h);
    y.row(t) = Eigen::LLT<MatrixXd>(p).solve(h).transpose();
  }
  return y;
}

MatrixXd Smoothed(const TrajectorySynthesizer& model, const PositionTerms& terms,
                  const SmoothingOptions& options) {
  BlockSolverScratch scratch;
  MatrixXd y;
  SolveBlockTridiagonal(SmoothSystem(terms, model.dim(), AbsoluteSmoothingWeight(model, options)),
                        scratch, y);
  RequireFinite(y, "trajectory: smoothed positions");
  return y;
}

}  // namespace

void SmoothingOptions::Validate() const {
  if (!std::isfinite(lambda) || lambda < 0)
    FailOption("trajectory: smoothing lambda must be >= 0, got {}", lambda);
}

double AbsoluteSmoothingWeight(const TrajectorySynthesizer& model,
                               const SmoothingOptions& options) {
  options.Validate();
  double trace = 0;
  for (int i = 0; i < model.num_states(); ++i) trace += model.blocks(i).first_diag.trace();
  return options.lambda * trace / (model.num_states() * static_cast<double>(model.dim()));
}

MatrixXd PositionOnlyTrajectory(const TrajectorySynthesizer& model, std::span<const int> states) {
  model.CheckStates(states);
  // The minimiser decouples per frame: y_t = μ_{s_t} exactly, no solve needed.
  MatrixXd y(static_cast<Index>(states.size()), model.dim());
  for (size_t t = 0; t < states.size(); ++t)
    y.row(static_cast<Index>(t)) = model.state(states[t]).mean.head(model.dim()).transpose();
  return y;
}

MatrixXd PositionOnlyTrajectorySoft(const TrajectorySynthesizer& model, const MatrixXd& gamma) {
  model.CheckGamma(gamma);
  return PositionOnly(PositionTerms(model, {}, &gamma), model.dim());
}

MatrixXd SmoothedPositionTrajectory(const TrajectorySynthesizer& model, std::span<const int> states,
                                    const SmoothingOptions& options) {
  model.CheckStates(states);
  return Smoothed(model, PositionTerms(model, states, nullptr), options);
}

MatrixXd SmoothedPositionTrajectorySoft(const TrajectorySynthesizer& model, const MatrixXd& gamma,
                                        const SmoothingOptions& options) {
  model.CheckGamma(gamma);
  return Smoothed(model, PositionTerms(model, {}, &gamma), options);
}

}  // namespace vox::synth

// Fixed-lag forward-backward and Viterbi (fixed_lag.h): the recursions of forward_backward.cpp's
// log-space form and viterbi.cpp's, frame by frame, each frame's log alpha and the window's log
// beta renormalised (gamma is renormalised per frame anyway, so only their ratios matter).
#include "hmm/fixed_lag.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "hmm/forward_backward.h"

namespace vox::hmm {
namespace {

constexpr double kLagNegInf = -std::numeric_limits<double>::infinity();
// Viterbi scores fall by tens of nats a frame; past this they are shifted back towards 0 (the
// path is unchanged), so a day-long stream keeps its precision.
constexpr double kLagShiftScores = -1e12;

double LagSafeLog(double x) { return x > 0 ? std::log(x) : kLagNegInf; }
// exp element by element: Eigen's vectorised exp clamps its argument at about -709.8, so
// exp(-inf), an impossible state, would come out as 5.6e-309 instead of 0.
Eigen::VectorXd LagExp(const Eigen::VectorXd& x) { return x.unaryExpr([](double v) { return std::exp(v); }); }

// log sum exp(v), -inf when every entry is. Eigen's vectorised exp (clamped near -709.8, where
// its result is 5.6e-309 rather than 0) is exact enough inside a sum dominated by exp(0) = 1.
double LagLogSumExp(const Eigen::VectorXd& v) {
  const double top = v.maxCoeff();
  if (!(top > kLagNegInf)) return kLagNegInf;
  return top + std::log((v.array() - top).exp().sum());
}

// out = softmax(m) over its finite entries; false when none is finite.
bool LagSoftMax(const Eigen::VectorXd& m, Eigen::VectorXd& out) {
  const double top = m.maxCoeff();
  if (!(top > kLagNegInf)) return false;
  out = LagExp(m.array() - top);
  out /= out.sum();
  return true;
}

// Below this a sum of products may have lost a term to underflow (each exp(x - max) term is at
// least e^-745 before it vanishes, and a product of two tiny probabilities may vanish too): the
// sum is then taken again in logs. Far above DBL_MIN, so a lost term is below rounding anywhere else.
constexpr double kLagRecheck = 1e-280;

// out(c) = log sum_r exp(x(r)) m(r, c) for every column c of m (a probability matrix, log_m its
// log): by the max-shifted product, one matrix-vector product where a log-sum-exp per column
// costs N exponentials each; any column whose sum falls under kLagRecheck is redone in logs,
// so a state e^-745 below the best still counts where nothing else does.
void LagLogProduct(const Eigen::VectorXd& x, const Eigen::MatrixXd& m_t, const Eigen::MatrixXd& log_m,
                   Eigen::VectorXd& p, Eigen::VectorXd& q, Eigen::VectorXd& candidate, Eigen::VectorXd& out) {
  const double top = x.maxCoeff();
  if (!(top > kLagNegInf)) {
    out.setConstant(x.size(), kLagNegInf);
    return;
  }
  p = LagExp(x.array() - top);
  q.noalias() = m_t * p;
  out.resize(q.size());
  for (Eigen::Index c = 0; c < q.size(); ++c) {
    if (q(c) >= kLagRecheck) {
      out(c) = top + std::log(q(c));
    } else {
      candidate = x + log_m.col(c);
      out(c) = LagLogSumExp(candidate);
    }
  }
}

}  // namespace

void FixedLagOptions::Validate() const {
  if (lag < 0 || lag > 1'000'000) FailOption("fixed-lag decoding: the lag must be 0-1000000 frames, got {}", lag);
  if (block < 1 || block > 1'000'000) FailOption("fixed-lag decoding: the block must be 1-1000000 frames, got {}", block);
}

FixedLagDecoder::FixedLagDecoder(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition,
                                 FixedLagOptions options)
    : options_(options), n_(initial.size()) {
  options_.Validate();
  ValidateInferenceInputs(initial, transition, Eigen::MatrixXd::Zero(1, initial.size()));
  log_a_ = transition.unaryExpr([](double x) { return LagSafeLog(x); });
  log_a_rows_ = log_a_.transpose();  // column i = row i of log A, contiguous
  a_ = transition;
  a_t_ = transition.transpose();
  log_initial_ = initial.unaryExpr([](double x) { return LagSafeLog(x); });
  const Eigen::Index capacity = static_cast<Eigen::Index>(options_.lag) + options_.block;
  log_alpha_.resize(n_, capacity);
  lb_.resize(n_, capacity);
  back_.resize(n_, capacity);
}

bool FixedLagDecoder::Push(const double* log_b) {
  const Eigen::Map<const Eigen::VectorXd> lb(log_b, n_);
  for (Eigen::Index i = 0; i < n_; ++i)
    if (std::isnan(lb(i)) || lb(i) == std::numeric_limits<double>::infinity())
      Fail("HMM inference: emission log-likelihood at frame {}, state {} is {}", pushed_, i, lb(i));
  const Eigen::Index k = static_cast<Eigen::Index>(pushed_ - first_);
  lb_.col(k) = lb;
  // The forward recursion in logs, log alpha normalised per frame (a scaled recursion loses a
  // state whose probability falls e^-745 below the best one, and the frames after may need it),
  // beside the Viterbi recursion (viterbi.cpp: lowest index wins ties).
  next_.resize(n_);
  if (pushed_ == 0) {
    next_ = log_initial_ + lb;
    delta_ = next_;
    back_.col(k).setZero();
  } else {
    if (k > 0) alpha_prev_ = log_alpha_.col(k - 1);  // else the last decided frame's, kept by Decide
    viterbi_.resize(n_);
    // log alpha_t(j) = logsumexp_i(log alpha_{t-1}(i) + log a_ij) + log b_t(j).
    LagLogProduct(alpha_prev_, a_t_, log_a_, p_, q_, candidate_, next_);
    next_ += lb;
    for (Eigen::Index j = 0; j < n_; ++j) {
      candidate_ = delta_ + log_a_.col(j);
      Eigen::Index best = 0;
      viterbi_(j) = candidate_.maxCoeff(&best) + lb(j);
      back_(j, k) = static_cast<int>(best);
    }
    delta_.swap(viterbi_);
  }
  const double total = LagLogSumExp(next_);
  if (!(total > kLagNegInf))
    Fail("HMM inference: the sequence has probability 0 under the model (no state path can produce it)");
  log_alpha_.col(k) = next_.array() - total;
  const double top = delta_.maxCoeff();
  if (top < kLagShiftScores) delta_.array() -= top;
  ++pushed_;
  const Eigen::Index pending = static_cast<Eigen::Index>(pushed_ - first_);
  if (pending < static_cast<Eigen::Index>(options_.lag) + options_.block) return false;
  Decide(options_.block);
  return true;
}

bool FixedLagDecoder::Finish() {
  const Eigen::Index pending = static_cast<Eigen::Index>(pushed_ - first_);
  if (pending == 0) return false;
  Decide(pending);
  return true;
}

void FixedLagDecoder::Decide(Eigen::Index count) {
  const Eigen::Index w = static_cast<Eigen::Index>(pushed_ - first_);
  window_.first = first_;
  window_.decided = count;
  window_.gamma.resize(w, n_);
  // Backward from the newest frame, log beta = 0 there:
  // log beta_k(i) = logsumexp_j(log a_ij + log b_{k+1}(j) + log beta_{k+1}(j)).
  log_beta_ = Eigen::VectorXd::Zero(n_);
  Eigen::VectorXd g(n_);
  for (Eigen::Index k = w - 1;; --k) {
    if (!LagSoftMax(log_alpha_.col(k) + log_beta_, g))
      Fail("HMM inference: the sequence has probability 0 under the model (no state path can produce it)");
    window_.gamma.row(k) = g.transpose();
    if (k == 0) break;
    column_ = lb_.col(k) + log_beta_;
    LagLogProduct(column_, a_, log_a_rows_, p_, q_, candidate_, next_);
    const double top = next_.maxCoeff();
    if (!(top > kLagNegInf))
      Fail("HMM inference: the sequence has probability 0 under the model (no state path can produce it)");
    log_beta_ = next_.array() - top;  // gamma is renormalised: only beta's ratios matter
  }
  // The Viterbi path over the window, from the newest frame's best state.
  window_.states.assign(static_cast<std::size_t>(w), 0);
  Eigen::Index last = 0;
  delta_.maxCoeff(&last);
  window_.states[static_cast<std::size_t>(w - 1)] = static_cast<int>(last);
  for (Eigen::Index k = w - 1; k > 0; --k)
    window_.states[static_cast<std::size_t>(k - 1)] = back_(window_.states[static_cast<std::size_t>(k)], k);
  // The decided frames leave; the forward state of the last one stays for the next step.
  alpha_prev_ = log_alpha_.col(count - 1);
  const Eigen::Index keep = w - count;
  if (keep > 0) {
    log_alpha_.leftCols(keep) = log_alpha_.middleCols(count, keep).eval();
    lb_.leftCols(keep) = lb_.middleCols(count, keep).eval();
    back_.leftCols(keep) = back_.middleCols(count, keep).eval();
  }
  first_ += count;
}

}  // namespace vox::hmm

#include "hmm/viterbi.h"

#include <cmath>
#include <limits>

#include "core/error.h"
#include "hmm/forward_backward.h"

namespace vox::hmm {
namespace {
constexpr double kNegInf = -std::numeric_limits<double>::infinity();
double SafeLog(double x) { return x > 0 ? std::log(x) : kNegInf; }
}  // namespace

void Viterbi(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition,
             const Eigen::MatrixXd& log_b, ViterbiPath& out, ViterbiScratch& s) {
  ValidateInferenceInputs(initial, transition, log_b);
  const Eigen::Index n = initial.size(), t_len = log_b.rows();
  s.log_a = transition.unaryExpr([](double x) { return SafeLog(x); });
  s.back.resize(n, t_len);
  s.delta.resize(n);
  s.next.resize(n);
  s.candidate.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) s.delta(i) = SafeLog(initial(i)) + log_b(0, i);
  for (Eigen::Index t = 1; t < t_len; ++t) {
    for (Eigen::Index j = 0; j < n; ++j) {
      // Column j of log A is contiguous (column-major), so this loop vectorises.
      s.candidate = s.delta + s.log_a.col(j);
      Eigen::Index best = 0;
      const double v = s.candidate.maxCoeff(&best);  // first maximum: lowest index wins ties
      s.next(j) = v + log_b(t, j);
      s.back(j, t) = static_cast<int>(best);
    }
    s.delta.swap(s.next);
  }
  Eigen::Index last = 0;
  out.log_probability = s.delta.maxCoeff(&last);
  if (!(out.log_probability > kNegInf))
    Fail("Viterbi: the sequence has probability 0 under the model (no state path can produce it)");
  out.states.resize(static_cast<size_t>(t_len));
  out.states[static_cast<size_t>(t_len - 1)] = static_cast<int>(last);
  for (Eigen::Index t = t_len - 1; t > 0; --t)
    out.states[static_cast<size_t>(t - 1)] = s.back(out.states[static_cast<size_t>(t)], t);
}

ViterbiPath Viterbi(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition,
                    const Eigen::MatrixXd& log_b) {
  ViterbiPath out;
  ViterbiScratch scratch;
  Viterbi(initial, transition, log_b, out, scratch);
  return out;
}

double PathLogProbability(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition,
                          const Eigen::MatrixXd& log_b, const std::vector<int>& path) {
  ValidateInferenceInputs(initial, transition, log_b);
  if (static_cast<Eigen::Index>(path.size()) != log_b.rows())
    Fail("path has {} frames but the emissions have {}", path.size(), log_b.rows());
  for (int s : path)
    if (s < 0 || s >= initial.size()) Fail("path state {} outside 0..{}", s, initial.size() - 1);
  double lp = SafeLog(initial(path[0])) + log_b(0, path[0]);
  for (size_t t = 1; t < path.size(); ++t)
    lp += SafeLog(transition(path[t - 1], path[t])) + log_b(static_cast<Eigen::Index>(t), path[t]);
  return lp;
}

}  // namespace vox::hmm

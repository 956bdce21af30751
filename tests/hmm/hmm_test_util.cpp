#include "hmm_test_util.h"

#include <cmath>
#include <random>

namespace vox::hmm::testing {

BruteForce Enumerate(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition,
                     const Eigen::MatrixXd& log_b) {
  const int n = static_cast<int>(initial.size()), t_len = static_cast<int>(log_b.rows());
  long paths = 1;
  for (int t = 0; t < t_len; ++t) paths *= n;
  std::vector<double> logp(static_cast<size_t>(paths));
  std::vector<std::vector<int>> all(static_cast<size_t>(paths), std::vector<int>(t_len));
  BruteForce out;
  out.best_log_probability = -INFINITY;
  double max_lp = -INFINITY;
  for (long p = 0; p < paths; ++p) {
    long code = p;
    for (int t = 0; t < t_len; ++t) {
      all[p][t] = static_cast<int>(code % n);
      code /= n;
    }
    double lp = std::log(initial(all[p][0])) + log_b(0, all[p][0]);
    for (int t = 1; t < t_len; ++t)
      lp += std::log(transition(all[p][t - 1], all[p][t])) + log_b(t, all[p][t]);
    logp[p] = lp;
    max_lp = std::max(max_lp, lp);
    if (lp > out.best_log_probability) {
      out.best_log_probability = lp;
      out.best_path = all[p];
    }
  }
  double total = 0;
  for (double lp : logp) total += std::exp(lp - max_lp);
  out.log_likelihood = max_lp + std::log(total);
  out.gamma = Eigen::MatrixXd::Zero(t_len, n);
  out.xi_sum = Eigen::MatrixXd::Zero(n, n);
  for (long p = 0; p < paths; ++p) {
    const double post = std::exp(logp[p] - out.log_likelihood);
    if (post > 0) out.conditional_entropy -= post * (logp[p] - out.log_likelihood);
    for (int t = 0; t < t_len; ++t) out.gamma(t, all[p][t]) += post;
    for (int t = 0; t + 1 < t_len; ++t) out.xi_sum(all[p][t], all[p][t + 1]) += post;
  }
  return out;
}

GaussianHmm RandomHmm(int states, int dims, unsigned long long seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.1, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  GaussianHmm m;
  m.initial.resize(states);
  m.transition.resize(states, states);
  for (int i = 0; i < states; ++i) {
    m.initial(i) = u(rng);
    for (int j = 0; j < states; ++j) m.transition(i, j) = u(rng);
    m.transition.row(i) /= m.transition.row(i).sum();
    Gaussian out;
    out.mean = Eigen::VectorXd::NullaryExpr(dims, [&] { return 2.0 * g(rng); });
    Eigen::MatrixXd r = Eigen::MatrixXd::NullaryExpr(dims, dims, [&] { return g(rng); });
    out.covariance = 0.3 * r * r.transpose() / dims + 0.2 * Eigen::MatrixXd::Identity(dims, dims);
    m.outputs.push_back(out);
  }
  m.initial /= m.initial.sum();
  return m;
}

GaussianHmm SeparatedHmm() {
  GaussianHmm m;
  m.initial = Eigen::Vector3d(0.5, 0.3, 0.2);
  m.transition.resize(3, 3);
  m.transition << 0.90, 0.08, 0.02,  //
      0.05, 0.90, 0.05,              //
      0.10, 0.05, 0.85;
  const double means[3][2] = {{0, 0}, {10, 0}, {0, 10}};
  for (int i = 0; i < 3; ++i) {
    Gaussian g;
    g.mean = Eigen::Vector2d(means[i][0], means[i][1]);
    g.covariance.resize(2, 2);
    g.covariance << 1.0, 0.3 * (i - 1), 0.3 * (i - 1), 0.5 + 0.25 * i;
    m.outputs.push_back(g);
  }
  return m;
}

DiscreteCase Section41Case() {
  DiscreteCase c;
  c.initial = Eigen::Vector3d(0.5, 0.3, 0.2);
  c.transition.resize(3, 3);
  c.transition << 0.8, 0.15, 0.05, 0.1, 0.7, 0.2, 0.25, 0.25, 0.5;
  Eigen::Matrix3d b;
  b << 0.7, 0.2, 0.1, 0.1, 0.6, 0.3, 0.3, 0.3, 0.4;  // b(state, symbol)
  const int x[7] = {0, 0, 1, 2, 1, 0, 2};
  c.log_b.resize(7, 3);
  for (int t = 0; t < 7; ++t)
    for (int s = 0; s < 3; ++s) c.log_b(t, s) = std::log(b(s, x[t]));
  return c;
}

}  // namespace vox::hmm::testing

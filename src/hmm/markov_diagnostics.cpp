// Markov-chain diagnostics (algorithms.md §4.2). The stationary distribution is the exact Cesaro
// limit from the uniform start, so reducible and periodic entropic models (many extinct
// transitions, §1.7) get a well-defined answer instead of a singular solve or a power iteration
// that never settles.
#include "hmm/markov_diagnostics.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>
#include <vector>

#include <Eigen/LU>
#include <Eigen/QR>

#include "core/error.h"

namespace vox::hmm {
namespace {

// Row sums may drift from 1 by accumulated rounding in training; anything larger is a bug.
constexpr double kRowSumTolerance = 1e-8;

void ValidateTransition(const Eigen::MatrixXd& a) {
  if (a.rows() == 0 || a.rows() != a.cols())
    Fail("Markov chain: transition matrix is {}x{}, expected square and non-empty", a.rows(),
         a.cols());
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    for (Eigen::Index j = 0; j < a.cols(); ++j)
      if (!std::isfinite(a(i, j)) || a(i, j) < 0)
        Fail("Markov chain: a[{}][{}] = {} is not a finite probability", i, j, a(i, j));
    if (std::fabs(a.row(i).sum() - 1.0) > kRowSumTolerance)
      Fail("Markov chain: row {} sums to {}, not 1", i, a.row(i).sum());
  }
}

// reach(i, j): j reachable from i in >= 0 steps along a_ij > 0 (BFS from every state).
std::vector<std::vector<char>> Reachability(const Eigen::MatrixXd& a) {
  const Eigen::Index n = a.rows();
  std::vector<std::vector<char>> reach(n, std::vector<char>(n, 0));
  for (Eigen::Index s = 0; s < n; ++s) {
    std::deque<Eigen::Index> queue{s};
    reach[s][s] = 1;
    while (!queue.empty()) {
      const Eigen::Index i = queue.front();
      queue.pop_front();
      for (Eigen::Index j = 0; j < n; ++j)
        if (a(i, j) > 0 && !reach[s][j]) {
          reach[s][j] = 1;
          queue.push_back(j);
        }
    }
  }
  return reach;
}

struct ClassStructure {
  std::vector<std::vector<Eigen::Index>> closed;  // recurrent classes, states in index order
  std::vector<Eigen::Index> transient;
};

ClassStructure Classify(const Eigen::MatrixXd& a) {
  const Eigen::Index n = a.rows();
  const auto reach = Reachability(a);
  ClassStructure out;
  std::vector<char> assigned(n, 0);
  for (Eigen::Index i = 0; i < n; ++i) {
    // i is recurrent iff every state reachable from i leads back to i.
    bool recurrent = true;
    for (Eigen::Index j = 0; j < n && recurrent; ++j) recurrent = !reach[i][j] || reach[j][i];
    if (!recurrent) {
      out.transient.push_back(i);
    } else if (!assigned[i]) {
      std::vector<Eigen::Index> members;
      for (Eigen::Index j = 0; j < n; ++j)
        if (reach[i][j]) {  // within a closed class, reachable = same class
          members.push_back(j);
          assigned[j] = 1;
        }
      out.closed.push_back(std::move(members));
    }
  }
  return out;
}

// Stationary vector of an irreducible block: least squares on [A^T - I; 1^T] pi = [0; 1], which
// has full column rank for an irreducible chain whatever its period.
Eigen::VectorXd ClassStationary(const Eigen::MatrixXd& a, const std::vector<Eigen::Index>& c) {
  const Eigen::Index m = Eigen::Index(c.size());
  Eigen::MatrixXd system = Eigen::MatrixXd::Zero(m + 1, m);
  for (Eigen::Index r = 0; r < m; ++r)
    for (Eigen::Index s = 0; s < m; ++s) system(r, s) = a(c[s], c[r]) - (r == s ? 1.0 : 0.0);
  system.row(m).setOnes();
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(m + 1);
  rhs(m) = 1.0;
  Eigen::VectorXd pi = system.colPivHouseholderQr().solve(rhs);
  pi = pi.cwiseMax(0.0);  // rounding-level negatives
  return pi / pi.sum();
}

// Cesaro limit from the uniform start; *classes = number of closed classes.
Eigen::VectorXd Stationary(const Eigen::MatrixXd& transition, int* classes) {
  ValidateTransition(transition);
  const Eigen::Index n = transition.rows();
  const ClassStructure cs = Classify(transition);
  const Eigen::Index nc = Eigen::Index(cs.closed.size());
  *classes = int(nc);
  VOX_ASSERT(nc >= 1);  // a finite chain always has a closed class
  // Probability that the uniform start ends in each class: 1/N per member plus, for each
  // transient state, its absorption probability h = (I - Q)^{-1} R (Q transient block).
  Eigen::VectorXd mass(nc);
  for (Eigen::Index c = 0; c < nc; ++c) mass(c) = double(cs.closed[c].size());
  const Eigen::Index nt = Eigen::Index(cs.transient.size());
  if (nt > 0) {
    Eigen::MatrixXd q(nt, nt), r = Eigen::MatrixXd::Zero(nt, nc);
    for (Eigen::Index i = 0; i < nt; ++i) {
      for (Eigen::Index j = 0; j < nt; ++j)
        q(i, j) = (i == j ? 1.0 : 0.0) - transition(cs.transient[i], cs.transient[j]);
      for (Eigen::Index c = 0; c < nc; ++c)
        for (Eigen::Index s : cs.closed[c]) r(i, c) += transition(cs.transient[i], s);
    }
    const Eigen::MatrixXd h = q.partialPivLu().solve(r);  // I - Q is non-singular
    mass += h.colwise().sum().transpose().cwiseMax(0.0);
  }
  Eigen::VectorXd pi = Eigen::VectorXd::Zero(n);
  for (Eigen::Index c = 0; c < nc; ++c) {
    const Eigen::VectorXd pc = ClassStationary(transition, cs.closed[c]);
    for (Eigen::Index k = 0; k < pc.size(); ++k) pi(cs.closed[c][k]) = mass(c) * pc(k);
  }
  return pi / pi.sum();
}

}  // namespace

Eigen::VectorXd StationaryDistribution(const Eigen::MatrixXd& transition) {
  int classes = 0;
  return Stationary(transition, &classes);
}

void MarkovDiagnosticsOptions::Validate() const {
  if (!std::isfinite(max_dwell_frames) || max_dwell_frames < 1)
    FailOption("Markov diagnostics: max_dwell_frames = {} must be finite and >= 1", max_dwell_frames);
}

MarkovDiagnostics DiagnoseMarkovChain(const Eigen::MatrixXd& transition) {
  return DiagnoseMarkovChain(transition, MarkovDiagnosticsOptions{});
}

MarkovDiagnostics DiagnoseMarkovChain(const Eigen::MatrixXd& transition,
                                      const MarkovDiagnosticsOptions& options) {
  options.Validate();
  MarkovDiagnostics d;
  const Eigen::VectorXd pi = Stationary(transition, &d.recurrent_classes);  // validates A
  const Eigen::Index n = transition.rows();
  double rate = 0.0, row_sum = 0.0, dwell = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    double h = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) {
      const double p = transition(i, j);
      if (p > 0) {
        h -= p * std::log(p);
        ++d.transitions;
      }
    }
    rate += pi(i) * h;
    row_sum += h;
    const double stay = transition(i, i);
    if (stay >= 1.0) ++d.absorbing_states;
    const double leave = 1.0 - stay;
    dwell += pi(i) * (leave * options.max_dwell_frames <= 1.0 ? options.max_dwell_frames
                                                               : 1.0 / leave);
    if (pi(i) > 0) ++d.states;
  }
  d.entropy_rate_nats = rate;
  d.entropy_rate_bits = rate / std::numbers::ln2;
  d.perplexity = std::exp(rate);
  d.mean_row_entropy_nats = row_sum / double(n);
  d.mean_dwell_frames = dwell;
  return d;
}

}  // namespace vox::hmm

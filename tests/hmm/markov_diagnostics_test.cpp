// Markov-chain diagnostics (algorithms.md §4.2): the verified 3-state chain, deterministic
// cycles, identity, reducible chains against a brute-force Cesaro average, dwell times.
#include "hmm/markov_diagnostics.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/error.h"

namespace vox::hmm {
namespace {

Eigen::MatrixXd Section41Chain() {
  Eigen::MatrixXd a(3, 3);
  a << 0.8, 0.15, 0.05, 0.1, 0.7, 0.2, 0.25, 0.25, 0.5;
  return a;
}

TEST(MarkovDiagnostics, KnownAnswerThreeStateChain) {
  const Eigen::VectorXd pi = StationaryDistribution(Section41Chain());
  EXPECT_NEAR(pi(0), 0.43010752688172, 1e-10);
  EXPECT_NEAR(pi(1), 0.376344086021506, 1e-10);
  EXPECT_NEAR(pi(2), 0.193548387096775, 1e-10);
  const MarkovDiagnostics d = DiagnoseMarkovChain(Section41Chain());
  EXPECT_NEAR(d.entropy_rate_nats, 0.766595713038854, 1e-10);
  EXPECT_NEAR(d.entropy_rate_bits, 1.10596383356789, 1e-10);
  EXPECT_NEAR(d.perplexity, 2.15242629044745, 1e-10);
  EXPECT_NEAR(d.mean_row_entropy_nats, 0.818136258615068, 1e-10);
  EXPECT_NEAR(std::exp(d.mean_row_entropy_nats), 2.26627215389894, 1e-10);
  EXPECT_EQ(d.states, 3);
  EXPECT_EQ(d.transitions, 9);
  EXPECT_EQ(d.recurrent_classes, 1);
  EXPECT_EQ(d.absorbing_states, 0);
  // Dwell sum_i pi_i / (1 - a_ii) = pi . [5, 10/3, 2].
  EXPECT_NEAR(d.mean_dwell_frames, pi(0) * 5 + pi(1) * 10.0 / 3 + pi(2) * 2, 1e-12);
}

TEST(MarkovDiagnostics, DeterministicCycleHasZeroRateAndUnitPerplexity) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(4, 4);
  for (int i = 0; i < 4; ++i) a(i, (i + 1) % 4) = 1.0;  // period 4
  const Eigen::VectorXd pi = StationaryDistribution(a);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(pi(i), 0.25, 1e-14);
  const MarkovDiagnostics d = DiagnoseMarkovChain(a);
  EXPECT_EQ(d.entropy_rate_nats, 0.0);
  EXPECT_EQ(d.perplexity, 1.0);
  EXPECT_NEAR(d.mean_dwell_frames, 1.0, 1e-14);
  EXPECT_EQ(d.transitions, 4);
  EXPECT_EQ(d.recurrent_classes, 1);
}

TEST(MarkovDiagnostics, IdentityIsAbsorbingEverywhere) {
  const MarkovDiagnostics d = DiagnoseMarkovChain(Eigen::MatrixXd::Identity(3, 3));
  const Eigen::VectorXd pi = StationaryDistribution(Eigen::MatrixXd::Identity(3, 3));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(pi(i), 1.0 / 3, 1e-15);  // the uniform start stays put
  EXPECT_EQ(d.entropy_rate_nats, 0.0);
  EXPECT_EQ(d.perplexity, 1.0);
  EXPECT_EQ(d.absorbing_states, 3);
  EXPECT_EQ(d.recurrent_classes, 3);
  EXPECT_DOUBLE_EQ(d.mean_dwell_frames, MarkovDiagnosticsOptions{}.max_dwell_frames);
  MarkovDiagnosticsOptions short_cap;
  short_cap.max_dwell_frames = 500;
  EXPECT_DOUBLE_EQ(DiagnoseMarkovChain(Eigen::MatrixXd::Identity(3, 3), short_cap)
                       .mean_dwell_frames, 500.0);
}

TEST(MarkovDiagnostics, ReducibleChainSplitsTransientMass) {
  // State 0 is transient and leaves to absorbing states 1 and 2 equally; the uniform start puts
  // 1/3 in each, so classes {1} and {2} end with 1/3 + 1/3 * 1/2 each.
  Eigen::MatrixXd a(3, 3);
  a << 0.5, 0.25, 0.25, 0, 1, 0, 0, 0, 1;
  const Eigen::VectorXd pi = StationaryDistribution(a);
  EXPECT_NEAR(pi(0), 0.0, 1e-15);
  EXPECT_NEAR(pi(1), 0.5, 1e-14);
  EXPECT_NEAR(pi(2), 0.5, 1e-14);
  const MarkovDiagnostics d = DiagnoseMarkovChain(a);
  EXPECT_EQ(d.states, 2);
  EXPECT_EQ(d.recurrent_classes, 2);
}

// Random sparse chains (often reducible or periodic): the exact Cesaro limit agrees with the
// brute-force average (1/n) sum_k pi_0 A^k to O(1/n), and is invariant, pi A = pi.
TEST(MarkovDiagnostics, MatchesCesaroAverageOnRandomSparseChains) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 2 + trial % 6;
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) if (unit(rng) < 0.35) a(i, j) = unit(rng);
      if (a.row(i).sum() == 0) a(i, int(unit(rng) * n) % n) = 1.0;
      a.row(i) /= a.row(i).sum();
    }
    const Eigen::VectorXd pi = StationaryDistribution(a);
    EXPECT_NEAR(pi.sum(), 1.0, 1e-14);
    EXPECT_LE((pi.transpose() * a - pi.transpose()).cwiseAbs().maxCoeff(), 1e-12) << a;
    const int steps = 20000;
    Eigen::RowVectorXd p = Eigen::RowVectorXd::Constant(n, 1.0 / n), avg = p * 0.0;
    for (int k = 0; k < steps; ++k) {
      avg += p;
      p = p * a;
    }
    avg /= steps;
    EXPECT_LE((avg.transpose() - pi).cwiseAbs().maxCoeff(), 5e-3) << a;
  }
}

TEST(MarkovDiagnostics, TwoStateDwellAndEntropyRate) {
  // Stay probabilities 0.9 and 0.5: pi = [q, p]/(p + q) = [5/6, 1/6] with p = 0.1, q = 0.5;
  // dwell = 5/6 * 10 + 1/6 * 2 = 26/3 frames.
  Eigen::MatrixXd a(2, 2);
  a << 0.9, 0.1, 0.5, 0.5;
  const MarkovDiagnostics d = DiagnoseMarkovChain(a);
  EXPECT_NEAR(d.mean_dwell_frames, 26.0 / 3.0, 1e-12);
  const double h0 = -(0.9 * std::log(0.9) + 0.1 * std::log(0.1));
  EXPECT_NEAR(d.entropy_rate_nats, 5.0 / 6 * h0 + 1.0 / 6 * std::log(2.0), 1e-14);
  EXPECT_NEAR(d.entropy_rate_bits * std::log(2.0), d.entropy_rate_nats, 1e-15);
  EXPECT_NEAR(d.perplexity, std::pow(2.0, d.entropy_rate_bits), 1e-14);
}

TEST(MarkovDiagnostics, RejectsInvalidMatrices) {
  EXPECT_THROW(StationaryDistribution(Eigen::MatrixXd(0, 0)), Error);
  EXPECT_THROW(StationaryDistribution(Eigen::MatrixXd::Constant(2, 3, 1.0 / 3)), Error);
  Eigen::MatrixXd a(2, 2);
  a << 0.5, 0.6, 0.5, 0.5;  // row 0 sums to 1.1
  EXPECT_THROW(StationaryDistribution(a), Error);
  a << 1.5, -0.5, 0.5, 0.5;
  EXPECT_THROW(DiagnoseMarkovChain(a), Error);
  a << NAN, 1, 0.5, 0.5;
  EXPECT_THROW(DiagnoseMarkovChain(a), Error);
  MarkovDiagnosticsOptions bad;
  bad.max_dwell_frames = 0.5;
  EXPECT_THROW(DiagnoseMarkovChain(Eigen::MatrixXd::Identity(2, 2), bad), Error);
}

}  // namespace
}  // namespace vox::hmm

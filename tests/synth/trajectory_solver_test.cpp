#include "synth/trajectory_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.h"
#include "synth/trajectory_test_util.h"

namespace vox::synth {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using testing::DenseSolve;
using testing::OneHot;
using testing::RandomGamma;
using testing::RandomSequence;
using testing::RandomStates;
using testing::RelativeError;
using testing::Unstack;

PosVelGaussian Gaussian(std::initializer_list<double> mean, const MatrixXd& cov) {
  PosVelGaussian g;
  g.mean = Eigen::Map<const VectorXd>(mean.begin(), static_cast<Eigen::Index>(mean.size()));
  g.covariance = cov;
  return g;
}

TEST(TrajectorySolver, HardMatchesDenseSolve) {
  for (uint64_t seed : {1u, 2u, 3u, 4u}) {
    for (Eigen::Index d : {1, 2, 3, 5}) {
      for (int frames : {1, 2, 7, 40}) {
        std::mt19937_64 rng(seed * 1000 + d * 10 + frames);
        const auto states = RandomStates(4, d, rng);
        const auto seq = RandomSequence(frames, 4, rng);
        const MatrixXd y = TrajectorySynthesizer(states).Run(seq);
        const MatrixXd ref = Unstack(DenseSolve(states, OneHot(seq, 4)), d);
        EXPECT_LT(RelativeError(y, ref), 1e-9) << "seed " << seed << " D " << d << " T " << frames;
      }
    }
  }
}

TEST(TrajectorySolver, SoftMatchesDenseSolve) {
  for (uint64_t seed : {5u, 6u, 7u}) {
    for (Eigen::Index d : {1, 2, 5}) {
      for (int frames : {1, 3, 40}) {
        std::mt19937_64 rng(seed * 1000 + d * 10 + frames);
        const auto states = RandomStates(5, d, rng);
        const MatrixXd gamma = RandomGamma(frames, 5, rng);
        const MatrixXd y = TrajectorySynthesizer(states).RunSoft(gamma);
        EXPECT_LT(RelativeError(y, Unstack(DenseSolve(states, gamma), d)), 1e-9)
            << "seed " << seed << " D " << d << " T " << frames;
      }
    }
  }
}

TEST(TrajectorySolver, SoftWithOneHotOccupancyEqualsHard) {
  std::mt19937_64 rng(11);
  const auto states = RandomStates(3, 3, rng);
  const auto seq = RandomSequence(25, 3, rng);
  const TrajectorySynthesizer synth(states);
  EXPECT_LT(RelativeError(synth.RunSoft(OneHot(seq, 3)), synth.Run(seq)), 1e-13);
}

TEST(TrajectorySolver, HugeVelocityVarianceGivesStateMeans) {
  // Block-diagonal K with velocity variance 1e12: P12 = 0, P22 ≈ 0, so eq. 3 decouples per frame.
  std::mt19937_64 rng(3);
  auto states = RandomStates(3, 2, rng);
  for (auto& g : states) {
    g.covariance.topRightCorner(2, 2).setZero();
    g.covariance.bottomLeftCorner(2, 2).setZero();
    g.covariance.bottomRightCorner(2, 2) = 1e12 * MatrixXd::Identity(2, 2);
  }
  const std::vector<int> seq = {0, 0, 1, 2, 2, 2, 1, 0};
  const MatrixXd y = TrajectorySynthesizer(states).Run(seq);
  for (size_t t = 0; t < seq.size(); ++t)
    EXPECT_LT((y.row(static_cast<Eigen::Index>(t)).transpose() - states[seq[t]].mean.head(2))
                  .cwiseAbs()
                  .maxCoeff(),
              1e-9);
}

// algorithms.md §3.4, scalar diagonal: m^p = [0, 2, 1], var 1; m^v = [–, 1, 0], var 0.25.
TEST(TrajectorySolver, HandWorkedScalarDiagonal) {
  const MatrixXd k = (MatrixXd(2, 2) << 1.0, 0.0, 0.0, 0.25).finished();
  const std::vector<PosVelGaussian> states = {Gaussian({0, 7}, k), Gaussian({2, 1}, k),
                                              Gaussian({1, 0}, k)};
  const MatrixXd y = TrajectorySynthesizer(states).Run(std::vector<int>{0, 1, 2});
  EXPECT_NEAR(y(0, 0), 4.0 / 13, 1e-12);
  EXPECT_NEAR(y(1, 0), 18.0 / 13, 1e-12);
  EXPECT_NEAR(y(2, 0), 17.0 / 13, 1e-12);
}

// algorithms.md §3.4, same means with K = [[1, .3], [.3, .25]] at frames 2 and 3.
TEST(TrajectorySolver, HandWorkedScalarPosVelCovariance) {
  const MatrixXd k = (MatrixXd(2, 2) << 1.0, 0.3, 0.3, 0.25).finished();
  const MatrixXd k0 = (MatrixXd(2, 2) << 1.0, 0.0, 0.0, 5.0).finished();
  const std::vector<PosVelGaussian> states = {Gaussian({0, 3}, k0), Gaussian({2, 1}, k),
                                              Gaussian({1, 0}, k)};
  const TrajectorySynthesizer synth(states);
  // The precomputed blocks reproduce A and b of §3.4.
  EXPECT_NEAR(synth.blocks(1).sub(0, 0), -4.375, 1e-12);
  EXPECT_NEAR(synth.blocks(1).diag(0, 0) + synth.blocks(2).p22(0, 0), 10.3125, 1e-12);
  const MatrixXd y = synth.Run(std::vector<int>{0, 1, 2});
  EXPECT_NEAR(y(0, 0), 0.425531914893617, 1e-12);
  EXPECT_NEAR(y(1, 0), 1.276595744680851, 1e-12);
  EXPECT_NEAR(y(2, 0), 1.297872340425532, 1e-12);
}

// The three D = 2 states of verify/trajectory.py (shared/design/verify).
std::vector<PosVelGaussian> VerifyStates() {
  const auto cov = [](std::initializer_list<double> v) {
    return Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(v.begin()).eval();
  };
  return {Gaussian({0, 0, 0, 0}, cov({1.0, 0.2, 0.3, 0.0, 0.2, 0.5, 0.0, 0.1, 0.3, 0.0, 0.4, 0.05,
                                       0.0, 0.1, 0.05, 0.2})),
          Gaussian({2, 1, 0.5, 0.2}, cov({0.5, 0.1, 0.1, 0.0, 0.1, 0.5, 0.0, 0.1, 0.1, 0.0, 0.2,
                                           0.0, 0.0, 0.1, 0.0, 0.2})),
          Gaussian({-1, 3, -0.5, 0.3}, cov({2.0, 0.0, 0.5, 0.0, 0.0, 1.0, 0.0, 0.2, 0.5, 0.0, 0.5,
                                             0.0, 0.0, 0.2, 0.0, 0.3}))};
}

TEST(TrajectorySolver, VerifyScriptViterbiSequence) {
  const MatrixXd y = TrajectorySynthesizer(VerifyStates()).Run(std::vector<int>{0, 0, 1, 1, 1, 2, 2, 0});
  const double expected[8][2] = {{0.410580842715, 0.237579609543}, {0.723431830293, 0.367993569968},
                                 {1.237543657172, 0.678876358657}, {1.507828586721, 0.940154051007},
                                 {1.643601555721, 1.255136758997}, {0.820044767204, 1.470559799015},
                                 {0.436502901088, 1.187442763663}, {0.335227344804, 0.949954210931}};
  for (int t = 0; t < 8; ++t)
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(y(t, j), expected[t][j], 1e-12) << t << "," << j;
  EXPECT_NEAR(TrajectorySynthesizer(VerifyStates()).Objective(y, std::vector<int>{0, 0, 1, 1, 1, 2, 2, 0}),
              8.622728854429, 1e-11);
}

TEST(TrajectorySolver, VerifyScriptSoftOccupancy) {
  const MatrixXd gamma = (MatrixXd(8, 3) << 1, 0, 0, 0.9, 0.1, 0, 0.2, 0.8, 0, 0, 1, 0, 0, 0.7, 0.3,
                          0, 0.1, 0.9, 0, 0, 1, 0.6, 0, 0.4)
                             .finished();
  const MatrixXd y = TrajectorySynthesizer(VerifyStates()).RunSoft(gamma);
  const double expected[8][2] = {{0.412139107360, 0.251929025078}, {0.725204263923, 0.399881555389},
                                 {1.180744710458, 0.698647849016}, {1.462026841353, 1.032525623736},
                                 {1.452062803648, 1.404801429988}, {0.863698542965, 1.687624463260},
                                 {0.423649072002, 1.614433913539}, {0.207804343682, 1.499042454571}};
  for (int t = 0; t < 8; ++t)
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(y(t, j), expected[t][j], 1e-12) << t << "," << j;
}

// The objective is quadratic, so central differences give its gradient exactly up to rounding.
template <typename F>
void ExpectStationaryMinimum(const MatrixXd& y, F objective, std::mt19937_64& rng) {
  const double f0 = objective(y);
  const double h = 1e-4;
  for (Eigen::Index t = 0; t < y.rows(); ++t)
    for (Eigen::Index j = 0; j < y.cols(); ++j) {
      MatrixXd a = y, b = y;
      a(t, j) += h;
      b(t, j) -= h;
      EXPECT_NEAR((objective(a) - objective(b)) / (2 * h), 0.0, 1e-6 * (1 + std::abs(f0)));
    }
  for (int k = 0; k < 20; ++k) {
    const MatrixXd p = y + 1e-3 * testing::RandomNormal(y.rows(), y.cols(), rng);
    EXPECT_GT(objective(p), f0);
  }
}

TEST(TrajectorySolver, HardSolutionIsStationaryMinimum) {
  std::mt19937_64 rng(21);
  const auto states = RandomStates(4, 3, rng);
  const auto seq = RandomSequence(15, 4, rng);
  const TrajectorySynthesizer synth(states);
  ExpectStationaryMinimum(synth.Run(seq), [&](const MatrixXd& y) { return synth.Objective(y, seq); },
                          rng);
}

TEST(TrajectorySolver, SoftSolutionIsStationaryMinimum) {
  std::mt19937_64 rng(22);
  const auto states = RandomStates(4, 2, rng);
  const MatrixXd gamma = RandomGamma(12, 4, rng);
  const TrajectorySynthesizer synth(states);
  ExpectStationaryMinimum(synth.RunSoft(gamma),
                          [&](const MatrixXd& y) { return synth.ObjectiveSoft(y, gamma); }, rng);
}

TEST(TrajectorySolver, RidgeMatchesDenseSolveAndDominatesWhenLarge) {
  std::mt19937_64 rng(31);
  const auto states = RandomStates(3, 2, rng);
  const auto seq = RandomSequence(10, 3, rng);
  const MatrixXd y = TrajectorySynthesizer(states, {.ridge = 0.5}).Run(seq);
  EXPECT_LT(RelativeError(y, Unstack(DenseSolve(states, OneHot(seq, 3), 0.5), 2)), 1e-9);
  // A dominant ridge makes every precision ≈ εI: the solve then equals the one with identity
  // covariances (eq. 3 is invariant to a common scale of the precisions).
  const MatrixXd far = TrajectorySynthesizer(states, {.ridge = 1e12}).Run(seq);
  auto isotropic = states;
  for (auto& g : isotropic) g.covariance.setIdentity();
  EXPECT_LT(RelativeError(far, TrajectorySynthesizer(isotropic).Run(seq)), 1e-9);
}

TEST(TrajectorySolver, ScratchReuseGivesSameResult) {
  std::mt19937_64 rng(41);
  const auto states = RandomStates(3, 4, rng);
  const TrajectorySynthesizer synth(states);
  TrajectoryScratch scratch;
  MatrixXd y;
  const auto long_seq = RandomSequence(30, 3, rng), short_seq = RandomSequence(9, 3, rng);
  synth.Run(long_seq, scratch, y);
  synth.Run(short_seq, scratch, y);
  EXPECT_EQ(y.rows(), 9);
  EXPECT_EQ(y, synth.Run(short_seq));
}

TEST(TrajectorySolver, RejectsBadInput) {
  std::mt19937_64 rng(51);
  auto states = RandomStates(2, 2, rng);
  const TrajectorySynthesizer synth(states);
  EXPECT_THROW(synth.Run(std::vector<int>{}), Error);
  EXPECT_THROW(synth.Run(std::vector<int>{0, 2}), Error);
  EXPECT_THROW(synth.Run(std::vector<int>{-1}), Error);
  EXPECT_THROW(synth.RunSoft(MatrixXd::Ones(3, 3)), Error);
  EXPECT_THROW(synth.RunSoft(MatrixXd::Zero(3, 2)), Error);
  EXPECT_THROW(synth.RunSoft((MatrixXd(1, 2) << 1.5, -0.5).finished()), Error);
  EXPECT_THROW(TrajectorySynthesizer({}), Error);
  EXPECT_THROW(TrajectorySynthesizer(states, {.ridge = -1}), Error);
  auto bad = states;
  bad[1].covariance(0, 0) = -1;  // not positive definite
  EXPECT_THROW(TrajectorySynthesizer{bad}, Error);
  bad = states;
  bad[0].mean(1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(TrajectorySynthesizer{bad}, Error);
  bad = states;
  bad[0].covariance(0, 1) += 1.0;  // asymmetric
  EXPECT_THROW(TrajectorySynthesizer{bad}, Error);
  bad = states;
  bad[1].mean.resize(3);
  EXPECT_THROW(TrajectorySynthesizer{bad}, Error);
  MatrixXd gamma = MatrixXd::Constant(2, 2, 0.5);
  gamma(1, 0) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(synth.RunSoft(gamma), Error);
}

}  // namespace
}  // namespace vox::synth

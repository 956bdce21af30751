#include "synth/trajectory_baselines.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "synth/trajectory_test_util.h"

namespace vox::synth {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using testing::OneHot;
using testing::RandomGamma;
using testing::RandomSequence;
using testing::RandomStates;
using testing::RelativeError;

// Dense reference for pos_smooth: (blkdiag P^pp_t + λ DᵀD ⊗ I) y = [P^pp_t μ_t], D = differences.
MatrixXd DenseSmoothed(const std::vector<PosVelGaussian>& states, const MatrixXd& gamma,
                       double lambda) {
  const Eigen::Index d = states.front().mean.size() / 2, frames = gamma.rows();
  MatrixXd a = MatrixXd::Zero(d * frames, d * frames);
  VectorXd b = VectorXd::Zero(d * frames);
  for (Eigen::Index t = 0; t < frames; ++t)
    for (size_t i = 0; i < states.size(); ++i) {
      const MatrixXd p = states[i].covariance.topLeftCorner(d, d).inverse();
      a.block(d * t, d * t, d, d) += gamma(t, static_cast<Eigen::Index>(i)) * p;
      b.segment(d * t, d) += gamma(t, static_cast<Eigen::Index>(i)) * p * states[i].mean.head(d);
    }
  MatrixXd diff = MatrixXd::Zero(d * (frames - 1), d * frames);
  for (Eigen::Index t = 1; t < frames; ++t) {
    diff.block(d * (t - 1), d * t, d, d) = MatrixXd::Identity(d, d);
    diff.block(d * (t - 1), d * (t - 1), d, d) = -MatrixXd::Identity(d, d);
  }
  a += lambda * diff.transpose() * diff;
  return testing::Unstack(a.ldlt().solve(b), d);
}

double SquaredSteps(const MatrixXd& y) {
  return (y.bottomRows(y.rows() - 1) - y.topRows(y.rows() - 1)).squaredNorm();
}

TEST(PositionOnlyTrajectory, ClumpsOnStateMeans) {
  std::mt19937_64 rng(1);
  const auto states = RandomStates(4, 3, rng);
  const auto seq = RandomSequence(20, 4, rng);
  const TrajectorySynthesizer synth(states);
  const MatrixXd y = PositionOnlyTrajectory(synth, seq);
  for (size_t t = 0; t < seq.size(); ++t)
    EXPECT_EQ(y.row(static_cast<Eigen::Index>(t)).transpose(), states[seq[t]].mean.head(3));
  EXPECT_LT(RelativeError(PositionOnlyTrajectorySoft(synth, OneHot(seq, 4)), y), 1e-12);
}

TEST(PositionOnlyTrajectory, SoftIsPrecisionWeightedMean) {
  std::mt19937_64 rng(2);
  const auto states = RandomStates(3, 2, rng);
  const MatrixXd gamma = RandomGamma(6, 3, rng);
  const MatrixXd y = PositionOnlyTrajectorySoft(TrajectorySynthesizer(states), gamma);
  // With λ = 0 the smoothing reference is exactly the decoupled precision-weighted mean.
  EXPECT_LT(RelativeError(y, DenseSmoothed(states, gamma, 0.0)), 1e-10);
}

TEST(SmoothedPositionTrajectory, MatchesDenseSolve) {
  for (uint64_t seed : {3u, 4u, 5u}) {
    std::mt19937_64 rng(seed);
    const auto states = RandomStates(4, 3, rng);
    const auto seq = RandomSequence(30, 4, rng);
    const TrajectorySynthesizer synth(states);
    const SmoothingOptions options{.lambda = 0.7};
    // λ in absolute units from its definition (trajectory_baselines.h): the relative weight
    // times the states' mean position precision tr((K^pp)⁻¹) / D, computed here.
    double trace = 0;
    for (const PosVelGaussian& g : states) trace += g.covariance.topLeftCorner(3, 3).inverse().trace();
    const double lambda = 0.7 * trace / (4 * 3.0);
    EXPECT_NEAR(AbsoluteSmoothingWeight(synth, options), lambda, 1e-12 * lambda);
    EXPECT_LT(RelativeError(SmoothedPositionTrajectory(synth, seq, options),
                            DenseSmoothed(states, OneHot(seq, 4), lambda)),
              1e-9);
    const MatrixXd gamma = RandomGamma(30, 4, rng);
    EXPECT_LT(RelativeError(SmoothedPositionTrajectorySoft(synth, gamma, options),
                            DenseSmoothed(states, gamma, lambda)),
              1e-9);
  }
}

TEST(SmoothedPositionTrajectory, TradesClumpingForSmoothness) {
  std::mt19937_64 rng(6);
  const auto states = RandomStates(4, 2, rng);
  const auto seq = RandomSequence(40, 4, rng);
  const TrajectorySynthesizer synth(states);
  const MatrixXd raw = PositionOnlyTrajectory(synth, seq);
  const MatrixXd none = SmoothedPositionTrajectory(synth, seq, {.lambda = 0.0});
  EXPECT_LT(RelativeError(none, raw), 1e-12);
  const MatrixXd some = SmoothedPositionTrajectory(synth, seq, {.lambda = 1.0});
  const MatrixXd lots = SmoothedPositionTrajectory(synth, seq, {.lambda = 1e3});
  EXPECT_LT(SquaredSteps(some), SquaredSteps(raw));
  EXPECT_LT(SquaredSteps(lots), SquaredSteps(some));
  // λ → ∞ flattens the path to one point: the precision-weighted mean of the visited means.
  MatrixXd p = MatrixXd::Zero(2, 2);
  VectorXd h = VectorXd::Zero(2);
  for (int s : seq) {
    p += synth.blocks(s).first_diag;
    h += synth.blocks(s).first_rhs;
  }
  const VectorXd centre = p.ldlt().solve(h);
  const MatrixXd flat = SmoothedPositionTrajectory(synth, seq, {.lambda = 1e9});
  for (Eigen::Index t = 0; t < flat.rows(); ++t)
    EXPECT_LT((flat.row(t).transpose() - centre).norm(), 1e-4);
}

TEST(SmoothedPositionTrajectory, RejectsBadInput) {
  std::mt19937_64 rng(7);
  const TrajectorySynthesizer synth(RandomStates(2, 2, rng));
  EXPECT_THROW(SmoothedPositionTrajectory(synth, std::vector<int>{0, 1}, {.lambda = -1}), Error);
  EXPECT_THROW(SmoothedPositionTrajectory(synth, std::vector<int>{}), Error);
  EXPECT_THROW(PositionOnlyTrajectory(synth, std::vector<int>{0, 5}), Error);
  EXPECT_THROW(PositionOnlyTrajectorySoft(synth, MatrixXd::Ones(2, 3)), Error);
}

}  // namespace
}  // namespace vox::synth

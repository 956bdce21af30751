// Eq. 3 over sliding windows = eq. 3 over the prefix each window ends: a frame decided in a
// window whose newest frame is n has TrajectorySynthesizer::RunSoft's position over frames
// [0, n] (checked against a dense solve in trajectory_solver_test.cpp), and one window over the
// whole input is RunSoft itself.
#include "synth/sliding_trajectory.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "synth/trajectory_test_util.h"

namespace vox::synth {
namespace {

using Eigen::MatrixXd;
using testing::OneHot;
using testing::RandomGamma;
using testing::RandomSequence;
using testing::RandomStates;
using testing::RelativeError;

TEST(SlidingTrajectory, OneWindowOverTheInputIsTheOfflineSolve) {
  for (Eigen::Index d : {1, 3, 6})
    for (int frames : {1, 2, 9, 40}) {
      std::mt19937_64 rng(d * 100 + frames);
      const auto states = RandomStates(5, d, rng);
      const TrajectorySynthesizer synth(states);
      const MatrixXd gamma = RandomGamma(frames, 5, rng);
      SlidingTrajectory s(synth);
      MatrixXd y;
      s.Solve(0, gamma, frames, y);
      EXPECT_LT(RelativeError(y, synth.RunSoft(gamma)), 1e-10) << "D " << d << " T " << frames;
      const auto seq = RandomSequence(frames, 5, rng);
      SlidingTrajectory hard(synth);
      hard.Solve(0, OneHot(seq, 5), frames, y);
      EXPECT_LT(RelativeError(y, synth.Run(seq)), 1e-10);
    }
}

TEST(SlidingTrajectory, EachFrameIsThePrefixSolveOfItsWindow) {
  std::mt19937_64 rng(42);
  const auto states = RandomStates(4, 3, rng);
  const TrajectorySynthesizer synth(states);
  const int frames = 37;
  const MatrixXd gamma = RandomGamma(frames, 4, rng);
  for (int lag : {0, 1, 3})
    for (int block : {1, 2, 5}) {
      SlidingTrajectory s(synth);
      std::int64_t first = 0;
      while (first < frames) {
        const int w = static_cast<int>(std::min<std::int64_t>(lag + block, frames - first));
        const bool end = first + w == frames;
        const Eigen::Index decided = end ? w : std::min(block, w);
        MatrixXd y;
        s.Solve(first, gamma.middleRows(first, w), decided, y);
        const MatrixXd prefix = synth.RunSoft(gamma.topRows(first + w));
        EXPECT_LT(RelativeError(y, prefix.middleRows(first, decided)), 1e-10)
            << "lag " << lag << " block " << block << " first " << first;
        first += decided;
      }
    }
}

TEST(SlidingTrajectory, WindowsOutOfOrderOrEmptyOccupanciesThrow) {
  std::mt19937_64 rng(7);
  const TrajectorySynthesizer synth(RandomStates(3, 2, rng));
  SlidingTrajectory s(synth);
  MatrixXd y;
  const MatrixXd gamma = RandomGamma(4, 3, rng);
  EXPECT_THROW(s.Solve(1, gamma, 1, y), Error);
  EXPECT_THROW(s.Solve(0, gamma, 5, y), Error);
  MatrixXd zero = gamma;
  zero.row(2).setZero();
  EXPECT_THROW(s.Solve(0, zero, 1, y), Error);
}

}  // namespace
}  // namespace vox::synth

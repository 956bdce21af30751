// Fixed-lag decoding = the offline recursions on the frames it has seen: frame t decided in a
// window whose newest frame is n has forward-backward's gamma and Viterbi's state of the prefix
// [0, n] (known answers from forward_backward.h and viterbi.h, themselves checked against brute
// force), and a lag past the input's end is the offline result itself.
#include "hmm/fixed_lag.h"

#include <gtest/gtest.h>

#include <limits>

#include "core/error.h"
#include "hmm/forward_backward.h"
#include "hmm/gaussian_hmm.h"
#include "hmm/viterbi.h"
#include "hmm_test_util.h"

namespace vox::hmm {
namespace {

Eigen::MatrixXd Emissions(const GaussianHmm& m, int frames, unsigned long long seed) {
  return EmissionModel(m).LogLikelihoods(SampleHmm(m, frames, seed).observations);
}

struct Decided {
  std::vector<Eigen::RowVectorXd> gamma;  // per frame, as decided
  std::vector<int> states;
  std::vector<std::int64_t> newest;       // the newest frame of the window that decided it
};

Decided DecodeAll(const GaussianHmm& m, const Eigen::MatrixXd& log_b, FixedLagOptions o) {
  FixedLagDecoder d(m.initial, m.transition, o);
  Decided out;
  auto take = [&] {
    const DecodedWindow& w = d.window();
    EXPECT_EQ(w.first, static_cast<std::int64_t>(out.states.size()));
    for (Eigen::Index k = 0; k < w.decided; ++k) {
      out.gamma.push_back(w.gamma.row(k));
      out.states.push_back(w.states[static_cast<std::size_t>(k)]);
      out.newest.push_back(w.first + w.gamma.rows() - 1);
    }
  };
  for (Eigen::Index t = 0; t < log_b.rows(); ++t) {
    const Eigen::RowVectorXd row = log_b.row(t);
    if (d.Push(row.data())) take();
  }
  if (d.Finish()) take();
  EXPECT_FALSE(d.Finish());
  return out;
}

TEST(FixedLagDecoder, ALagPastTheEndIsTheOfflineResult) {
  for (int n : {1, 3, 6})
    for (int frames : {1, 2, 17, 60}) {
      const GaussianHmm m = testing::RandomHmm(n, 3, 700 + n * 10 + frames);
      const Eigen::MatrixXd log_b = Emissions(m, frames, 5 + frames);
      const Decided d = DecodeAll(m, log_b, {.lag = frames, .block = 1});
      const Posteriors p = ForwardBackward(m.initial, m.transition, log_b);
      const ViterbiPath v = Viterbi(m.initial, m.transition, log_b);
      ASSERT_EQ(d.states.size(), static_cast<std::size_t>(frames));
      EXPECT_EQ(d.states, v.states) << "N " << n << " T " << frames;
      for (int t = 0; t < frames; ++t)
        EXPECT_LT((d.gamma[static_cast<std::size_t>(t)] - p.gamma.row(t)).cwiseAbs().maxCoeff(), 1e-12);
    }
}

TEST(FixedLagDecoder, EachFrameIsTheOfflineResultOfThePrefixItWasDecidedOn) {
  const GaussianHmm m = testing::RandomHmm(4, 2, 911);
  const Eigen::MatrixXd log_b = Emissions(m, 50, 3);
  for (int lag : {0, 1, 2, 5})
    for (int block : {1, 3, 8}) {
      const Decided d = DecodeAll(m, log_b, {.lag = lag, .block = block});
      ASSERT_EQ(d.states.size(), 50u);
      for (int t = 0; t < 50; ++t) {
        const std::int64_t n = d.newest[static_cast<std::size_t>(t)];
        EXPECT_GE(n, std::min<std::int64_t>(49, t + lag));  // never decided before its lag
        const Eigen::MatrixXd prefix = log_b.topRows(n + 1);
        const Posteriors p = ForwardBackward(m.initial, m.transition, prefix);
        const ViterbiPath v = Viterbi(m.initial, m.transition, prefix);
        EXPECT_LT((d.gamma[static_cast<std::size_t>(t)] - p.gamma.row(t)).cwiseAbs().maxCoeff(), 1e-12)
            << "lag " << lag << " block " << block << " frame " << t;
        EXPECT_EQ(d.states[static_cast<std::size_t>(t)], v.states[static_cast<std::size_t>(t)]);
      }
    }
}

TEST(FixedLagDecoder, FramesFarBelowTheBestStateDoNotUnderflow) {
  // State 1 is unreachable after frame 0 and carries the best density; the reachable ones are
  // e^-900 below it, where the scaled recursion's sums underflow (forward_backward.h).
  Eigen::VectorXd initial(2);
  initial << 1, 0;
  Eigen::MatrixXd t2(2, 2);
  t2 << 1, 0, 0.5, 0.5;  // from state 0 only state 0
  Eigen::MatrixXd log_b(6, 2);
  log_b << 0, 0, -900, 0, -905, 0, -900, 0, -902, 0, -901, 0;
  GaussianHmm m;
  m.initial = initial;
  m.transition = t2;
  const Decided d = DecodeAll(m, log_b, {.lag = 2, .block = 1});
  ASSERT_EQ(d.states.size(), 6u);
  for (std::size_t t = 0; t < 6; ++t) {
    EXPECT_EQ(d.states[t], 0);
    EXPECT_NEAR(d.gamma[t](0), 1.0, 1e-12);
  }
}

TEST(FixedLagDecoder, BadInputThrows) {
  const GaussianHmm m = testing::RandomHmm(2, 2, 5);
  EXPECT_THROW(FixedLagDecoder(m.initial, m.transition, {.lag = -1}), OptionError);
  EXPECT_THROW(FixedLagDecoder(m.initial, m.transition, {.lag = 1, .block = 0}), OptionError);
  FixedLagDecoder d(m.initial, m.transition, {});
  const double nan[2] = {std::numeric_limits<double>::quiet_NaN(), 0};
  EXPECT_THROW(d.Push(nan), Error);
  const double impossible[2] = {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  EXPECT_THROW(d.Push(impossible), Error);
}

}  // namespace
}  // namespace vox::hmm

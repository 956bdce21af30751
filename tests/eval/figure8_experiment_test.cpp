// The figure-eight demo (TR-98-20 Figure 4) with its default options: the entropic model is
// sparser and less ambiguous than the conventional one from the same start, and the eq. 3
// trajectory beats both position-only baselines.
#include "eval/figure8_experiment.h"

#include <gtest/gtest.h>

namespace vox::eval {
namespace {

const Figure8Result& DefaultRun() {
  static const Figure8Result result = RunFigure8Experiment(Figure8ExperimentOptions{});
  return result;
}

TEST(Figure8Experiment, EntropicIsSparserAndLessAmbiguous) {
  const auto& r = DefaultRun();
  EXPECT_LT(r.entropic.diagnostics.entropy_rate_bits, r.conventional.diagnostics.entropy_rate_bits);
  EXPECT_GT(r.entropic.diagnostics.viterbi_posterior_mass,
            r.conventional.diagnostics.viterbi_posterior_mass);
  EXPECT_LT(r.entropic.diagnostics.markov.transitions,
            r.conventional.diagnostics.markov.transitions);
  // Entropic training maximises the posterior, ML the likelihood: each wins its own objective.
  EXPECT_GE(r.conventional.diagnostics.log_likelihood + 1e-6,
            r.entropic.diagnostics.log_likelihood - 1.0);
}

TEST(Figure8Experiment, VelocityModelBeatsPositionOnlySyntheses) {
  const auto& r = DefaultRun();
  EXPECT_LT(r.pos_vel_rms, r.pos_only_rms);
  EXPECT_LT(r.pos_vel_rms, r.pos_smooth_rms);
  EXPECT_EQ(r.pos_vel.rows(), r.test.clean.rows());
}

TEST(Figure8Experiment, BothEstimatorsStartFromTheSameStateCount) {
  const auto& r = DefaultRun();
  ASSERT_FALSE(r.entropic.training.report.history.empty());
  ASSERT_FALSE(r.conventional.training.report.history.empty());
  EXPECT_EQ(r.entropic.training.report.history.front().states, 24);
  EXPECT_EQ(r.conventional.training.report.history.front().states, 24);
  EXPECT_LE(r.entropic.training.model.States(), 24);
}

// One frame per state (20 frames per lap, 32 initial states, README): the regime where a Viterbi
// path can carry most of the mass. The entropic model gets there and the conventional one does
// not; eq. 3 then returns the state means, so it only ties the position-only synthesis.
TEST(Figure8Experiment, OneFramePerStateEntropicIsNearlyDeterministic) {
  Figure8ExperimentOptions options;
  options.train.period_frames = 20;
  options.test.period_frames = 20;
  options.test.frames = 60;
  options.training.states = 32;
  const Figure8Result r = RunFigure8Experiment(options);
  const auto& e = r.entropic.diagnostics;
  const auto& c = r.conventional.diagnostics;
  EXPECT_GE(e.viterbi_posterior_mass, 0.9);
  EXPECT_LT(c.viterbi_posterior_mass, 0.9);
  EXPECT_LE(e.entropy_rate_bits, 0.1 * c.entropy_rate_bits);
  EXPECT_NEAR(r.pos_vel_rms, r.pos_only_rms, 0.05 * r.pos_only_rms);
  EXPECT_LT(r.pos_vel_rms, r.pos_smooth_rms);
}

TEST(Figure8Experiment, SameSeedSameReport) {
  Figure8ExperimentOptions options;
  options.train.frames = 240;
  options.training.states = 8;
  const auto a = Figure8Report(RunFigure8Experiment(options), options);
  const auto b = Figure8Report(RunFigure8Experiment(options), options);
  EXPECT_EQ(a.dump(), b.dump());
}

}  // namespace
}  // namespace vox::eval

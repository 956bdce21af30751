// VTLN by warping the input (runtime/warp.h): the warp's rates, a tone's frequency after it,
// the pitch rule's known answers, and animate with a warp keeping the input's frames.
#include "runtime/warp.h"

#include <cmath>
#include <numeric>

#include <gtest/gtest.h>

#include "audio/memory_source.h"
#include "core/error.h"
#include "features/video_alignment.h"
#include "pipeline/animate_test_util.h"
#include "runtime/animate.h"
#include "runtime/voice_adaptation.h"

namespace vox::runtime {
namespace {

using pipeline::testing::kRate;

std::vector<float> Tone(double hz, double seconds) {
  std::vector<float> x(static_cast<std::size_t>(seconds * kRate));
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = static_cast<float>(0.5 * std::sin(2 * M_PI * hz * i / kRate));
  return x;
}

std::vector<float> ReadAll(audio::AudioSource& s) {
  std::vector<float> out, block(777);  // an odd block: the warp's buffering is not aligned to it
  while (const std::size_t n = s.Read(block.data(), block.size())) out.insert(out.end(), block.begin(), block.begin() + n);
  return out;
}

// Frequency from the upward zero crossings between the first and the last.
double ZeroCrossingHz(const std::vector<float>& x) {
  std::vector<double> up;
  for (std::size_t i = 1; i < x.size(); ++i)
    if (x[i - 1] < 0 && x[i] >= 0) up.push_back(i - 1 + x[i - 1] / (x[i - 1] - x[i]));
  return (up.size() - 1) / ((up.back() - up.front()) / kRate);
}

TEST(Warp, RatesAndFrameRateAreExact) {
  const Warp w = Warp::Of(0.88);
  EXPECT_EQ(w.resampled_rate, 18182);
  EXPECT_NEAR(w.alpha(), 0.88, 1e-4);
  const Rational fps = w.Fps({25, 1});
  EXPECT_EQ(fps.num * 18182, 25 * 16000 * fps.den);
  EXPECT_TRUE(Warp::Of(1.0).none());
  EXPECT_THROW(Warp::Of(0.5), Error);
  EXPECT_THROW(Warp::Of(1.3), Error);
}

TEST(Warp, ScalesEveryFrequencyAndTheDuration) {
  const std::vector<float> x = Tone(200, 1.0);
  for (double alpha : {0.88, 1.12}) {
    auto inner = audio::OpenSamples(x.data(), x.size(), kRate, 1, "tone", {});
    WarpedSource warped(*inner, Warp::Of(alpha));
    const std::vector<float> y = ReadAll(warped);
    EXPECT_EQ(warped.input_samples(), static_cast<std::int64_t>(x.size()));
    EXPECT_NEAR(static_cast<double>(y.size()), x.size() / alpha, 2) << alpha;
    EXPECT_NEAR(ZeroCrossingHz(y), 200 * alpha, 0.5) << alpha;
  }
}

TEST(Warp, ReplayGivesTheHeadThenTheRest) {
  std::vector<float> x(5000);
  std::iota(x.begin(), x.end(), 0.0f);
  for (float& v : x) v /= 5000;
  auto inner = audio::OpenSamples(x.data(), x.size(), kRate, 1, "ramp", {});
  std::vector<float> head(1234);
  ASSERT_EQ(inner->Read(head.data(), head.size()), head.size());
  ReplaySource replay(head, *inner);
  EXPECT_EQ(ReadAll(replay), x);
}

TEST(Warp, PitchRuleKnownAnswers) {
  EXPECT_DOUBLE_EQ(PitchWarp(104, 104), 1.0);
  EXPECT_NEAR(PitchWarp(130, 104), 0.92, 1e-9);  // cbrt(0.8) = 0.928
  EXPECT_NEAR(PitchWarp(80, 104), 1.08, 1e-9);   // cbrt(1.3) = 1.091
  EXPECT_NEAR(PitchWarp(208, 104), 0.84, 1e-9);  // cbrt(0.5) = 0.794, kept in range
  EXPECT_NEAR(PitchWarp(30, 104), 1.16, 1e-9);
  EXPECT_DOUBLE_EQ(PitchWarp(0, 104), 1.0);  // no voiced frame: no warp
}

TEST(Warp, AnimateKeepsTheInputsFramesAndAdaptNeedsTheReferencePitch) {
  const model::VoxfaceModel& m = pipeline::testing::NormalizedTestModel();
  const std::vector<float> x = pipeline::testing::Recording({0.5, 0.8, 0.4, 0.8, 0.5}, 150);
  const std::int64_t frames = features::NumVideoFrames(static_cast<std::int64_t>(x.size()), kRate, m.frame_rate);
  for (double alpha : {0.84, 1.0, 1.16}) {
    AnimateOptions o;
    o.warp = alpha;
    auto source = pipeline::testing::MemorySource(x);
    const Animation a = Animator(m, o).Run(*source);
    EXPECT_EQ(a.frames(), frames) << alpha;
    EXPECT_EQ(a.samples, static_cast<std::int64_t>(x.size())) << alpha;
    EXPECT_TRUE(a.points.allFinite());
  }
  AnimateOptions adapt;
  adapt.adapt = true;
  model::VoxfaceModel old = m;
  old.feature_config.erase("reference_f0_hz");
  try {
    auto source = pipeline::testing::MemorySource(x);
    Animator(old, adapt).Run(*source);
    FAIL() << "adapted without a reference pitch";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--warp"), std::string::npos) << e.what();
  }
  // Tones an octave above the model's speaker: the highest warp down the range allows.
  model::VoxfaceModel with = m;
  with.feature_config["reference_f0_hz"] = 95.0;
  const Animator animator(with, adapt);
  double f0 = 0;
  EXPECT_NEAR(animator.ChooseWarp(Tone(190, 1.0), "tone", &f0), 0.84, 1e-9);
  EXPECT_NEAR(f0, 190, 2);
  EXPECT_DOUBLE_EQ(animator.ChooseWarp(std::vector<float>(kRate, 0.0f), "silence", &f0), 1.0);
  auto source = pipeline::testing::MemorySource(x);
  EXPECT_EQ(animator.Run(*source).frames(), frames);
  AnimateOptions too_far;
  too_far.warp = 0.5;
  EXPECT_THROW(too_far.Validate(), Error);
}

// animate's running normalisation (features/running_normalizer.h): the same frames; on an input
// shorter than its 5 s memory the last frame's features are the utterance form's (the running
// statistics have seen all of it), the first ones are not (they had seen only themselves).
TEST(Warp, RunningNormalizationKeepsTheFrames) {
  const model::VoxfaceModel& m = pipeline::testing::NormalizedTestModel();
  const std::vector<float> x = pipeline::testing::Recording({0.5, 0.8, 0.4, 0.8, 0.5, 0.8, 0.5}, 150);
  AnimateOptions running;
  running.running_normalization = true;
  auto a = pipeline::testing::MemorySource(x);
  auto b = pipeline::testing::MemorySource(x);
  const Eigen::MatrixXd live = Animator(m, running).Features(*a);
  const Eigen::MatrixXd whole = Animator(m, {}).Features(*b);
  ASSERT_EQ(live.rows(), whole.rows());
  ASSERT_LT(live.rows(), kRunningMemorySeconds * m.fps());
  EXPECT_LT((live.bottomRows(1) - whole.bottomRows(1)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_GT((live.topRows(10) - whole.topRows(10)).cwiseAbs().maxCoeff(), 0.1);
  auto c = pipeline::testing::MemorySource(x);
  const Animation motion = Animator(m, running).Run(*c);
  EXPECT_EQ(motion.frames(), live.rows());
  EXPECT_TRUE(motion.points.allFinite());
}

TEST(Warp, AdaptingAModelWithoutTheReferencePitchSaysToRetrain) {
  model::VoxfaceModel old = pipeline::testing::NormalizedTestModel();
  old.feature_config.erase("reference_f0_hz");
  std::vector<std::unique_ptr<audio::AudioSource>> audio;
  audio.push_back(pipeline::testing::MemorySource(Tone(150, 5.0)));
  try {
    AdaptToVoice(old, audio);
    FAIL() << "adapted without a reference pitch";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("retrain"), std::string::npos) << e.what();
  }
  model::VoxfaceModel with = old;
  with.feature_config["reference_f0_hz"] = 120.0;
  const VoiceAdaptation a = AdaptToVoice(with, audio);
  EXPECT_NEAR(a.median_f0_hz, 150, 2);
  EXPECT_NEAR(a.warp, 0.92, 1e-9);  // cbrt(120 / 150) = 0.928
  EXPECT_NEAR(a.seconds, 5.0, 1e-9);
  const model::VoxfaceModel adapted = Adapted(with, a);
  EXPECT_DOUBLE_EQ(StoredWarp(adapted), a.warp);
  EXPECT_EQ(adapted.provenance["adaptation"]["audio"][0], "memory.wav");
}

}  // namespace
}  // namespace vox::runtime

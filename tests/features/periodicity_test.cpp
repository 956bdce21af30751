// FramePeriodicity: the NSDF pitch peak per video frame (features/periodicity.h) is high for a
// voice, low for noise shaped like a breath, blind to the level, and the same for any blocks.
#include "features/periodicity.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "common/breath_util.h"
#include "feature_test_util.h"
#include "features/video_alignment.h"

namespace vox::features {
namespace {

using testing::SynthVowel;

constexpr int kRate = 16000;
const Rational kFps{25, 1};

Eigen::VectorXd Periodicity(const std::vector<float>& x, std::size_t block) {
  FramePeriodicity p(kRate, kFps);
  for (std::size_t at = 0; at < x.size(); at += block) p.Push(x.data() + at, std::min(block, x.size() - at));
  return p.Finish(NumVideoFrames(static_cast<std::int64_t>(x.size()), kRate, kFps));
}

// Breath-like aspiration (common/breath_util.h) as float samples.
std::vector<float> Aspiration(double seconds, double rms, unsigned seed) {
  const std::vector<double> y = testutil::Aspiration(seconds, rms, kRate, seed);
  return {y.begin(), y.end()};
}

TEST(FramePeriodicity, AVoiceIsPeriodicABreathIsNot) {
  const std::vector<float> vowel = SynthVowel(120, {700, 1220, 2600}, {130, 70, 160}, kRate, 1.0);
  const Eigen::VectorXd v = Periodicity(vowel, 4096);
  ASSERT_EQ(v.size(), 25);
  // Whole windows inside the vowel (the first and last frames are half zeros).
  for (Eigen::Index t = 1; t < 24; ++t) EXPECT_GT(v(t), 0.9) << "frame " << t;
  const Eigen::VectorXd b = Periodicity(Aspiration(1.0, 0.15, 7), 4096);
  for (Eigen::Index t = 1; t < 24; ++t) EXPECT_LT(b(t), 0.45) << "frame " << t;
  // A level 60 dB lower (a quiet recording) is as periodic: the NSDF has no level in it.
  std::vector<float> quiet = vowel;
  for (float& s : quiet) s *= 1e-3f;
  EXPECT_LT((Periodicity(quiet, 4096) - v).cwiseAbs().maxCoeff(), 1e-4);
  // Digital silence: 0.
  EXPECT_EQ(Periodicity(std::vector<float>(8000, 0.0f), 4096).maxCoeff(), 0.0);
}

TEST(FramePeriodicity, AnyBlockSizesGiveTheSameFrames) {
  std::vector<float> x = SynthVowel(180, {500, 1500, 2500}, {100, 100, 150}, kRate, 0.7);
  const std::vector<float> noise = Aspiration(0.5, 0.1, 3);
  x.insert(x.end(), noise.begin(), noise.end());
  const Eigen::VectorXd whole = Periodicity(x, x.size());
  ASSERT_EQ(whole.size(), NumVideoFrames(static_cast<std::int64_t>(x.size()), kRate, kFps));
  for (std::size_t block : {1u, 7u, 640u, 1000u, 16384u}) EXPECT_EQ(Periodicity(x, block), whole) << block;
  // Fewer frames than the audio holds (a table cut short): the first ones.
  FramePeriodicity p(kRate, kFps);
  p.Push(x.data(), x.size());
  EXPECT_EQ(p.Finish(10), whole.head(10));
}

}  // namespace
}  // namespace vox::features

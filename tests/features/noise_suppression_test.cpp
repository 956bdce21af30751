// The noise suppressor (features/noise_suppression.h) on known inputs: what it leaves of steady
// noise and of a burst above it, how fast it follows the noise's level, that it is causal, and
// the feature configuration that records it.
#include "features/noise_suppression.h"

#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"
#include "features/feature_config_json.h"
#include "features/feature_set.h"
#include "features/frame_sink.h"

namespace vox::features {
namespace {

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return DescribeException(e);  // the chained context too
  }
  return "";
}

constexpr double kHop = 0.01;

// One channel, one value per frame, through a fresh suppressor.
std::vector<double> Suppressed(const NoiseSuppressionOptions& o, const std::vector<double>& power) {
  NoiseSuppressor ns(o, 1, kHop);
  NoiseSuppressor::State st = ns.MakeState();
  std::vector<double> out = power;
  for (double& p : out) ns.Apply(&p, &st);
  return out;
}

NoiseSuppressionOptions On() {
  NoiseSuppressionOptions o;
  o.enabled = true;
  return o;
}

TEST(NoiseSuppression, SteadyNoiseFallsToTheFloor) {
  const std::vector<double> out = Suppressed(On(), std::vector<double>(300, 4.0));
  for (double v : out) EXPECT_DOUBLE_EQ(v, 0.1 * 4.0);  // max(4 - 1.5*4, 0.1*4)
}

TEST(NoiseSuppression, ABurstKeepsItsPowerLessTheNoise) {
  std::vector<double> power(400, 1.0);
  for (int t = 200; t < 230; ++t) power[t] = 100.0;  // 20 dB above the noise, 0.3 s
  const std::vector<double> out = Suppressed(On(), power);
  for (int t = 200; t < 230; ++t) EXPECT_NEAR(out[t], 100.0 - 1.5, 1e-9) << t;
  EXPECT_NEAR(out[150], 0.1, 1e-12);
  EXPECT_NEAR(out[399], 0.1, 1e-12);  // the burst never entered the noise estimate
}

// A minimum follows a fall at once and a rise within one window (1.5 s = 150 frames) plus one
// sub-window: then the louder noise reads as noise again, not as speech.
TEST(NoiseSuppression, FollowsTheNoiseLevelWithinAWindow) {
  NoiseSuppressor ns(On(), 1, kHop);
  EXPECT_EQ(ns.window_frames(), 152);  // 8 sub-windows of 19 frames
  std::vector<double> power(600, 1.0);
  for (int t = 200; t < 600; ++t) power[t] = 9.0;
  const std::vector<double> rise = Suppressed(On(), power);
  EXPECT_GT(rise[210], 1.0);  // at first the louder noise passes
  // The smoothed power takes ~40 frames to settle (0.7^k), then a window and a sub-window pass.
  for (int t = 200 + 40 + 152 + 19; t < 600; ++t) EXPECT_NEAR(rise[t], 0.9, 1e-5) << t;
  for (int t = 0; t < 200; ++t) power[t] = 9.0;
  for (int t = 200; t < 600; ++t) power[t] = 1.0;
  const std::vector<double> fall = Suppressed(On(), power);
  // The smoothed power reaches the new level within a few frames (0.7^k), never below it.
  for (int t = 200 + 40; t < 600; ++t) EXPECT_NEAR(fall[t], 0.1, 1e-6) << t;
}

// Causal: each output depends on that frame and earlier ones only, so a stream cut anywhere
// gives the same values as the whole utterance; and every value stays positive and finite.
TEST(NoiseSuppression, IsCausalAndPositive) {
  std::mt19937_64 rng(3);
  std::exponential_distribution<double> e(1.0);
  const int channels = 5;
  std::vector<double> power(500 * channels);
  for (std::size_t i = 0; i < power.size(); ++i) power[i] = (i / channels % 97 < 20 ? 50.0 : 1.0) * e(rng);
  NoiseSuppressor ns(On(), channels, kHop);
  NoiseSuppressor::State whole = ns.MakeState(), part = ns.MakeState();
  std::vector<double> a = power, b(power.begin(), power.begin() + 300 * channels);
  for (int t = 0; t < 500; ++t) ns.Apply(&a[t * channels], &whole);
  for (int t = 0; t < 300; ++t) ns.Apply(&b[t * channels], &part);
  for (int i = 0; i < 300 * channels; ++i) EXPECT_EQ(a[i], b[i]);
  for (double v : a) EXPECT_TRUE(v > 0.0 && std::isfinite(v));
}

TEST(NoiseSuppression, BadOptionsAreErrorsNamingThem) {
  NoiseSuppressionOptions o = On();
  o.floor = 0.0;
  EXPECT_NE(ErrorOf([&] { o.Validate(); }).find("floor"), std::string::npos);
  o = On();
  o.window_s = 0.01;
  EXPECT_NE(ErrorOf([&] { o.Validate(); }).find("window"), std::string::npos);
  o = On();
  o.smoothing = 1.0;
  EXPECT_NE(ErrorOf([&] { o.Validate(); }).find("smoothing"), std::string::npos);
}

// The model records the suppression with its constants; a configuration without the key (every
// model trained before it existed) reads as off, and keeps its bytes.
TEST(NoiseSuppression, RoundTripsThroughTheFeatureConfiguration) {
  FeaturePipelineOptions o;
  EXPECT_FALSE(FeatureConfigToJson(o).contains("noise_suppression"));
  EXPECT_FALSE(FeatureConfigFromJson(FeatureConfigToJson(o)).features.noise.enabled);
  o.features.noise = On();
  o.features.noise.floor = 0.05;
  const nlohmann::json j = FeatureConfigToJson(o);
  const FeaturePipelineOptions back = FeatureConfigFromJson(j);
  EXPECT_TRUE(back.features.noise.enabled);
  EXPECT_EQ(back.features.noise.floor, 0.05);
  EXPECT_EQ(back.features.noise.subtraction, 1.5);
  nlohmann::json bad = j;
  bad["noise_suppression"].erase("smoothing");
  EXPECT_NE(ErrorOf([&] { FeatureConfigFromJson(bad); }).find("smoothing"), std::string::npos);
  bad = j;
  bad["noise_suppression"]["floor"] = -1;
  EXPECT_NE(ErrorOf([&] { FeatureConfigFromJson(bad); }).find("floor"), std::string::npos);
}

// On sound far above the noise the suppression takes nothing that matters: bursts of a pulse
// train (a voice's harmonics, in every band) ~50 dB above a white noise give the same PLP cepstra and energy inside the bursts with it as without,
// and in the gaps between them only the noise's floor is left.
TEST(NoiseSuppression, LeavesSoundFarAboveTheNoiseAsItIs) {
  auto features_of = [](bool suppress) {
    FeatureSetOptions o;
    o.groups = ParseFeatureGroups("plp,energy");
    o.noise.enabled = suppress;
    FeatureSet set(o, 16000);
    const int window = set.layout().window, hop = set.layout().hop, frames = 400;
    std::vector<float> x(hop * frames + window);
    std::mt19937_64 rng(5);
    std::normal_distribution<double> n(0, 1);
    for (std::size_t i = 0; i < x.size(); ++i) {
      const bool on = (i / 4800) % 2 == 1;  // 0.3 s of silence, 0.3 s of sound, ...
      x[i] = static_cast<float>(
          (on && i % 160 == 0 ? 0.5 : 0.0) + 1e-4 * n(rng));  // a 100 Hz pulse train: every band
    }
    auto scratch = set.MakeScratch();
    auto state = set.MakeState();
    Eigen::MatrixXd f(frames, set.dim());
    std::vector<double> row(set.dim());
    for (int k = 0; k < frames; ++k) {
      set.Compute(&x[k * hop], nullptr, state.get(), row.data(), scratch.get());
      f.row(k) = Eigen::Map<const Eigen::RowVectorXd>(row.data(), set.dim());
    }
    return f;
  };
  const Eigen::MatrixXd without = features_of(false), with = features_of(true);
  for (int k = 35; k < 55; ++k)  // inside the first burst (frames 30-59)
    EXPECT_LT((with.row(k) - without.row(k)).cwiseAbs().maxCoeff(), 0.01) << k;
  for (int k = 70; k < 85; ++k)  // the gap after it: the noise at its floor, 10 dB down
    EXPECT_NEAR(with(k, with.cols() - 1), without(k, with.cols() - 1) - std::log(10.0), 0.3) << k;
}

}  // namespace
}  // namespace vox::features

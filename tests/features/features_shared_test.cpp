// Real recordings through OpenAudio + ExtractFeatures: every GRID s1 clip gives 75 plausible
// frames at 25 fps, JFK's pitch median is a male speaking f0, and the recordings of Debian's
// pocketsphinx-testdata give finite, plausible features. Skips when the data is absent.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <vector>

#include "audio/audio_source.h"
#include "features/feature_pipeline.h"
#include "features/feature_test_util.h"

namespace vox::features {
namespace {

namespace fs = std::filesystem;

FeaturePipelineOptions WithPitch() {
  FeaturePipelineOptions options;
  options.features.groups = {FeatureGroup::kRastaPlp, FeatureGroup::kLpcc, FeatureGroup::kEnergy,
                             FeatureGroup::kBands, FeatureGroup::kPitch};
  return options;
}

FeatureTable Extract(const std::string& path, const FeaturePipelineOptions& options) {
  auto source = audio::OpenAudio(path, audio::OpenAudioOptions{});
  FeatureTable table;
  ExtractFeatures(*source, options, &table);
  return table;
}

// Median f0 over frames the tracker calls voiced (0 when none are).
double VoicedMedian(const FeatureTable& t) {
  std::vector<double> f0;
  const int c = t.Column("f0_hz");
  for (Eigen::Index r = 0; r < t.values.rows(); ++r)
    if (t.values(r, c) > 0.0) f0.push_back(t.values(r, c));
  if (f0.empty()) return 0.0;
  std::nth_element(f0.begin(), f0.begin() + f0.size() / 2, f0.end());
  return f0[f0.size() / 2];
}

void ExpectPlausibleSpeech(const FeatureTable& t, const std::string& what) {
  ASSERT_TRUE(t.values.allFinite()) << what;
  const auto energy = t.values.col(t.Column("energy"));
  // Speech and pauses: at least a 100-fold (4.6 nats) power range within the utterance.
  EXPECT_GT(energy.maxCoeff() - energy.minCoeff(), 4.6) << what;
  EXPECT_GT(energy.maxCoeff(), 20.0) << what;  // 16-bit units: louder than the dither floor
  const double median = VoicedMedian(t);
  EXPECT_GT(median, 70.0) << what;
  EXPECT_LT(median, 300.0) << what;
  const auto voicing = t.values.col(t.Column("voicing"));
  EXPECT_GE(voicing.minCoeff(), 0.0) << what;
  EXPECT_LE(voicing.maxCoeff(), 1.0) << what;
}

TEST(FeaturesShared, GridClipsGive75FramesAt25Fps) {
  const std::string dir = testing::SharedPath("data/grid-s1/video");
  if (dir.empty()) GTEST_SKIP() << "../shared not present";
  int clips = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".mpg") continue;
    const FeatureTable t = Extract(e.path().string(), WithPitch());
    EXPECT_EQ(t.values.rows(), 75) << e.path();
    EXPECT_EQ(t.values.cols(), 9 + 12 + 1 + 3 + 2) << e.path();
    EXPECT_NEAR(t.times.back(), 74 / 25.0, 1e-12);
    ExpectPlausibleSpeech(t, e.path().string());
    ++clips;
  }
  EXPECT_EQ(clips, 100);
}

TEST(FeaturesShared, JfkPitchMedianIsMaleSpeech) {
  const std::string path = testing::SharedPath("data/speech/jfk.flac");
  if (path.empty()) GTEST_SKIP() << "../shared not present";
  const FeatureTable t = Extract(path, WithPitch());
  ExpectPlausibleSpeech(t, path);
  const double median = VoicedMedian(t);
  EXPECT_GT(median, 80.0);
  EXPECT_LT(median, 250.0);
  std::printf("jfk.flac: %lld frames, voiced f0 median %.1f Hz\n",
              static_cast<long long>(t.values.rows()), median);
}

TEST(FeaturesShared, PocketsphinxTestdataRecordings) {
  const fs::path root = "/usr/share/pocketsphinx/test/data";
  if (!fs::exists(root)) GTEST_SKIP() << "pocketsphinx-testdata not installed";
  int files = 0;
  for (const char* dir : {"librivox", "cards"}) {
    if (!fs::exists(root / dir)) continue;
    for (const auto& e : fs::directory_iterator(root / dir)) {
      if (e.path().extension() != ".wav") continue;
      auto source = audio::OpenAudio(e.path().string(), audio::OpenAudioOptions{});
      FeatureTable t;
      ExtractFeatures(*source, WithPitch(), &t);
      ExpectPlausibleSpeech(t, e.path().string());
      ++files;
    }
  }
  EXPECT_GT(files, 0);
}

}  // namespace
}  // namespace vox::features

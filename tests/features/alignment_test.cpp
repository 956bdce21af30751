// Video-frame delivery: frame counts, exact alignment of tone bursts at 25 and 29.97 fps, and
// rate parsing.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "features/feature_pipeline.h"
#include "core/error.h"
#include "features/feature_test_util.h"

namespace vox::features {
namespace {

TEST(NumVideoFrames, CountsFramesCentredInsideTheAudio) {
  EXPECT_EQ(NumVideoFrames(48000, 16000, {25, 1}), 75);      // a 3 s clip
  EXPECT_EQ(NumVideoFrames(47648, 16000, {25, 1}), 75);      // GRID audio, 2.978 s -> 74.45
  EXPECT_EQ(NumVideoFrames(160000, 16000, {30000, 1001}), 300);  // 10 s -> 299.7
  EXPECT_EQ(NumVideoFrames(8320, 16000, {25, 1}), 13);       // 13.0 exactly
  EXPECT_EQ(NumVideoFrames(8640, 16000, {50, 1}), 27);       // 27.0
  EXPECT_EQ(NumVideoFrames(8160, 16000, {25, 1}), 13);       // 12.75 -> 13
  EXPECT_EQ(NumVideoFrames(8000 + 320, 16000, {50, 1}), 26);  // 26.0
  EXPECT_EQ(NumVideoFrames(16000 * 3600, 16000, {30000, 1001}), 107893);  // an hour: 107892.1
  EXPECT_EQ(NumVideoFrames(0, 16000, {25, 1}), 0);
  EXPECT_EQ(NumVideoFrames(1, 16000, {25, 1}), 1);  // frame 0 is centred on t = 0
}

TEST(Rational, ParsesRatesAndNtscDecimals) {
  EXPECT_EQ(Rational::Parse("25").num, 25);
  const Rational ntsc = Rational::Parse("29.97");
  EXPECT_EQ(ntsc.num, 30000);
  EXPECT_EQ(ntsc.den, 1001);
  const Rational ratio = Rational::Parse("60000/1001");
  EXPECT_EQ(ratio.num, 60000);
  EXPECT_EQ(Rational::Parse("12.5").num, 25);
  EXPECT_EQ(Rational::Parse("12.5").den, 2);
  EXPECT_THROW(Rational::Parse("fast"), Error);
  EXPECT_THROW(Rational::Parse("0"), Error);
  EXPECT_THROW(Rational::Parse("25/0"), Error);
  EXPECT_THROW(Rational::Parse("1001"), Error);
  // Terms past 2^31 - 1 are refused even when the rate itself is ordinary, unless they reduce.
  EXPECT_THROW(Rational::Parse("1/70368744177664001"), Error);
  EXPECT_THROW(Rational::Parse("2147483648/2147483647"), Error);
  EXPECT_EQ(Rational::Parse("4294967296/171798691840").num, 1);
  EXPECT_EQ(Rational::Parse("4294967296/171798691840").den, 40);
}

// A 20 ms 1 kHz burst centred on video frame t's time t/fps lands its energy peak on frame t.
// check_symmetry: at 25-30 fps a frame spans 3-4 analysis cells, so the spill-over into both
// neighbours is balanced; at 60 fps (1.7 cells) the cell grid makes it lopsided.
void ExpectBurstsAligned(Rational fps, bool check_symmetry) {
  const int rate = 16000;
  const double seconds = 4.0;
  std::vector<float> x(static_cast<std::size_t>(seconds * rate), 0.0f);
  const std::vector<int> targets = {7, 23, 50, 81, 97};
  for (int t : targets) {
    const double centre = t / fps.value();
    const int first = static_cast<int>(std::lround((centre - 0.010) * rate));
    for (int i = first; i < first + 320; ++i)
      x[i] = static_cast<float>(0.5 * std::sin(2 * std::numbers::pi * 1000.0 * i / rate));
  }
  FeaturePipelineOptions options;
  options.features.groups = {FeatureGroup::kEnergy};
  options.fps = fps;
  const FeatureTable table = testing::ExtractInBlocks(x, options);
  ASSERT_EQ(table.values.rows(), NumVideoFrames(static_cast<std::int64_t>(x.size()), rate, fps));
  for (int t : targets) {
    EXPECT_NEAR(table.times[t], t / fps.value(), 1e-12);
    const double peak = table.values(t, 0);
    EXPECT_GT(peak, table.values(t - 1, 0)) << "frame " << t << " at " << fps.ToString();
    EXPECT_GT(peak, table.values(t + 1, 0)) << "frame " << t << " at " << fps.ToString();
    if (check_symmetry) {
      EXPECT_NEAR(table.values(t - 1, 0), table.values(t + 1, 0), 2.0) << "frame " << t;
    }
  }
}

TEST(VideoFrameAligner, BurstsLandOnTheirFrameAt25Fps) { ExpectBurstsAligned({25, 1}, true); }
TEST(VideoFrameAligner, BurstsLandOnTheirFrameAtNtsc) { ExpectBurstsAligned({30000, 1001}, true); }
TEST(VideoFrameAligner, BurstsLandOnTheirFrameAt60Fps) { ExpectBurstsAligned({60, 1}, false); }

TEST(VideoFrameAligner, ConstantInputStaysConstant) {
  // Weights are normalised: a constant analysis track gives the same constant at any rate,
  // including the edge frames that only part-overlap the analysis cells.
  const FrameLayout layout = FrameLayout::Make(FrameOptions{}, 16000);
  for (Rational fps : {Rational{25, 1}, Rational{30000, 1001}, Rational{240, 1}}) {
    VideoFrameAligner aligner(layout, fps, 2, -1, -1);
    std::vector<double> got;
    const double row[2] = {3.5, -1.0};
    auto emit = [&](std::int64_t, double, const double* v) {
      got.push_back(v[0]);
      EXPECT_EQ(v[1], -1.0);
    };
    for (int k = 0; k < 298; ++k) aligner.Push(row, emit);
    aligner.Finish(NumVideoFrames(48000, 16000, fps), emit);
    EXPECT_EQ(static_cast<std::int64_t>(got.size()), NumVideoFrames(48000, 16000, fps));
    for (double v : got) EXPECT_NEAR(v, 3.5, 1e-12);
  }
}

TEST(VideoFrameAligner, PitchAveragesVoicedCellsOnly) {
  // f0 alternating 0 (unvoiced) and 120 Hz in 40 ms blocks: video frames report 120 or 0,
  // never the halved 60 Hz a plain average would give.
  const FrameLayout layout = FrameLayout::Make(FrameOptions{}, 16000);
  VideoFrameAligner aligner(layout, {25, 1}, 1, 0, -1);
  std::vector<double> got;
  auto emit = [&](std::int64_t, double, const double* v) { got.push_back(v[0]); };
  for (int k = 0; k < 200; ++k) {
    const double f0 = (k / 4) % 2 == 0 ? 0.0 : 120.0;
    aligner.Push(&f0, emit);
  }
  aligner.Finish(50, emit);
  for (double v : got) EXPECT_TRUE(v == 0.0 || std::abs(v - 120.0) < 1e-9) << v;
}

TEST(VideoFrameAligner, GivenFrameCountIsExact) {
  std::vector<float> x(48000, 0.0f);
  FeaturePipelineOptions options;
  options.num_video_frames = 80;  // e.g. the video has 80 frames
  EXPECT_EQ(testing::ExtractInBlocks(x, options).values.rows(), 80);
  options.num_video_frames = 70;
  EXPECT_EQ(testing::ExtractInBlocks(x, options).values.rows(), 70);
}

}  // namespace
}  // namespace vox::features

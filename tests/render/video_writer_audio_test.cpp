// VideoWriter's AAC track beyond mono: the channel count and rate it is given are what the file
// declares and decodes back to, channel by channel.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/error.h"
#include "render/mp4_audio_probe.h"
#include "render/video_writer.h"
#include "video/media_test_util.h"

namespace vox::render {
namespace {

using vox::testing::Channel;
using vox::testing::Correlation;
using vox::testing::TempDir;

constexpr int kFrames = 25;  // one second at 25 fps

VideoWriterOptions Options(int rate, int channels) {
  VideoWriterOptions o;
  o.width = 64;
  o.height = 48;
  o.audio_rate = rate;
  o.audio_channels = channels;
  o.threads = 1;  // the test machines have two shared cores
  return o;
}

// One second of `channels` interleaved sweeps, channel c over its own band (300 + 700 c Hz,
// 500 Hz wide), so each decoded channel matches exactly one input channel. In 5.1 and 7.1 the
// fourth channel is the LFE, which AAC codes only below ~120 Hz: it sweeps 40-90 Hz.
std::vector<float> Sweeps(int rate, int channels) {
  std::vector<float> x(static_cast<std::size_t>(rate * channels));
  for (int c = 0; c < channels; ++c) {
    const bool lfe = c == 3 && channels >= 6;
    const double f0 = lfe ? 40.0 : 300.0 + 700.0 * c, width = lfe ? 50.0 : 500.0;
    for (int j = 0; j < rate; ++j) {
      const double t = static_cast<double>(j) / rate;
      x[static_cast<std::size_t>(j * channels + c)] =
          static_cast<float>(0.3 * std::sin(2 * std::numbers::pi * (f0 * t + width * t * t / 2)));
    }
  }
  return x;
}

// Writes a second of video with `audio` (at `rate`, `channels`) and reads its track back.
vox::testing::Mp4Audio WriteAndProbe(const std::string& path, const std::vector<float>& audio, int rate,
                                     int channels) {
  VideoWriter writer(path, Options(rate, channels));
  const cv::Mat grey(48, 64, CV_8UC3, cv::Scalar::all(128));
  const std::size_t per_frame = audio.size() / kFrames;  // whole frames: rate is a multiple of 25
  for (int i = 0; i < kFrames; ++i) {
    writer.WriteFrame(grey);
    const std::size_t start = static_cast<std::size_t>(i) * per_frame;
    writer.WriteAudio(std::span<const float>(audio).subspan(start, per_frame));
  }
  writer.Finish();
  return vox::testing::ProbeMp4Audio(path);
}

TEST(VideoWriterAudio, SixChannelsDecodeBackChannelByChannel) {
  TempDir dir;
  const std::vector<float> in = Sweeps(48000, 6);
  const auto got = WriteAndProbe(dir / "out.mp4", in, 48000, 6);
  EXPECT_EQ(got.codec, "aac");
  EXPECT_EQ(got.rate, 48000);
  ASSERT_EQ(got.channels, 6);
  EXPECT_NEAR(got.duration_s, 1.0, 1024.0 / 48000);
  EXPECT_LE(std::abs(got.frames() - 48000), 1024);
  for (int c = 0; c < 6; ++c) {
    const std::vector<float> out_c = Channel(got.samples, 6, c);
    const double own = Correlation(out_c, Channel(in, 6, c));
    const double next = Correlation(out_c, Channel(in, 6, (c + 1) % 6));
    std::cout << "[ measured ] channel " << c << ": corr with its input " << own << ", with the next " << next
              << "\n";
    EXPECT_GT(own, 0.9) << c;
    EXPECT_LT(std::abs(next), 0.1) << c;
  }
}

TEST(VideoWriterAudio, RateAboveAacsGoesOutAtItsHighest) {
  TempDir dir;
  const auto got = WriteAndProbe(dir / "out.mp4", Sweeps(192000, 2), 192000, 2);
  EXPECT_EQ(got.rate, 96000);  // AAC stops at 96 kHz
  EXPECT_EQ(got.channels, 2);
  EXPECT_NEAR(got.duration_s, 1.0, 1024.0 / 96000);
}

TEST(VideoWriterAudio, ChannelCountIsChecked) {
  TempDir dir;
  EXPECT_THROW(VideoWriter(dir / "a.mp4", Options(48000, 0)), vox::Error);
  EXPECT_THROW(VideoWriter(dir / "b.mp4", Options(48000, 9)), vox::Error);
  VideoWriter writer(dir / "c.mp4", Options(48000, 2));
  const std::vector<float> odd(3, 0.0f);  // a frame and a half of stereo
  try {
    writer.WriteAudio(odd);
    ADD_FAILURE() << "no error";
  } catch (const vox::Error& e) {
    EXPECT_NE(std::string(e.what()).find(dir / "c.mp4"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vox::render

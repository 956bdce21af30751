// Audio tracks of video containers through FFmpeg, made in-test with the ffmpeg CLI.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "audio/audio_source.h"
#include "audio/decode_test_util.h"

namespace vox::audio {
namespace {

struct ContainerCase {
  const char* name;
  const char* file;
  const char* audio_codec;  // ffmpeg -c:a
  int rate;
  int channels;
};

class FfmpegContainerDecode : public ::testing::TestWithParam<ContainerCase> {};

// 1.2 s of a 440 Hz tone next to a tiny test picture, as in a talking-head recording.
TEST_P(FfmpegContainerDecode, ToneDurationAndPitch) {
  if (!testing::HaveFfmpegCli()) GTEST_SKIP() << "ffmpeg CLI not installed";
  const ContainerCase& c = GetParam();
  testing::TempDir dir;
  const std::string path = dir.File(c.file);
  const std::string args = "-f lavfi -i testsrc=size=64x48:rate=25 -f lavfi -i sine=f=440:r=" +
                           std::to_string(c.rate) + " -t 1.2 -ac " +
                           std::to_string(c.channels) + " -c:a " + c.audio_codec + " " + path;
  ASSERT_TRUE(testing::RunFfmpeg(args)) << args;

  auto source = OpenAudio(path, {});
  EXPECT_EQ(source->source_rate(), c.rate);
  EXPECT_EQ(source->source_channels(), c.channels);
  const auto decoded = ReadAllSamples(*source);
  // Codec frames (1152 samples for Layer II, 1024 for AAC) and priming may round the length
  // to a frame; 30 ms covers one frame either side.
  EXPECT_NEAR(static_cast<double>(decoded.size()), 1.2 * 16000, 0.03 * 16000) << c.name;
  EXPECT_NEAR(testing::EstimateFrequency(decoded, 16000), 440.0, 0.5) << c.name;
  // lavfi's sine source has amplitude 1/8; the CLI's mono-to-stereo upmix puts it in both
  // channels at -3 dB, which our averaging keeps.
  const double amplitude = 0.125 * (c.channels == 2 ? std::sqrt(0.5) : 1.0);
  EXPECT_NEAR(testing::Rms(decoded, 3200, 16000), amplitude / std::sqrt(2.0), 0.005) << c.name;
}

INSTANTIATE_TEST_SUITE_P(
    Containers, FfmpegContainerDecode,
    ::testing::Values(ContainerCase{"MpegLayer2", "grid_like.mpg", "mp2", 44100, 2},
                      ContainerCase{"Mp4Aac", "clip.mp4", "aac", 48000, 2},
                      ContainerCase{"MkvFlac", "clip.mkv", "flac", 22050, 1},
                      ContainerCase{"MovPcm", "clip.mov", "pcm_s16le", 32000, 2}),
    [](const ::testing::TestParamInfo<ContainerCase>& info) {
      return std::string(info.param.name);
    });

// An audio file libsndfile does not read (AC-3 here) falls back to FFmpeg.
TEST(FfmpegDecode, FallbackForFormatsLibsndfileLacks) {
  if (!testing::HaveFfmpegCli()) GTEST_SKIP() << "ffmpeg CLI not installed";
  testing::TempDir dir;
  const std::string path = dir.File("tone.ac3");
  ASSERT_TRUE(testing::RunFfmpeg("-f lavfi -i sine=f=440:r=48000 -t 1 -c:a ac3 " + path));
  const auto decoded = testing::DecodeFile(path);
  EXPECT_NEAR(static_cast<double>(decoded.size()), 16000.0, 0.05 * 16000);
  EXPECT_NEAR(testing::EstimateFrequency(decoded, 16000), 440.0, 0.5);
}

}  // namespace
}  // namespace vox::audio

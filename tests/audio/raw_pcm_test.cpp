// Raw signed 16-bit little-endian PCM from a stream (standard input for "-").
#include <cstdio>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "audio/audio_source.h"
#include "audio/decode_test_util.h"
#include "core/error.h"

namespace vox::audio {
namespace {

std::vector<unsigned char> LittleEndian(const std::vector<std::int16_t>& samples) {
  std::vector<unsigned char> bytes;
  for (std::int16_t s : samples) {
    const auto u = static_cast<std::uint16_t>(s);
    bytes.push_back(static_cast<unsigned char>(u & 0xff));
    bytes.push_back(static_cast<unsigned char>(u >> 8));
  }
  return bytes;
}

std::vector<float> DecodeBytes(std::vector<unsigned char> bytes, int rate, int channels) {
  std::FILE* stream = fmemopen(bytes.data(), bytes.size(), "rb");
  EXPECT_NE(stream, nullptr);
  OpenAudioOptions options;
  options.raw_rate = rate;
  options.raw_channels = channels;
  auto source = OpenRawPcm(stream, "<test>", options);
  auto samples = ReadAllSamples(*source);
  std::fclose(stream);
  return samples;
}

TEST(RawPcm, KnownSamplesAt16k) {
  const auto decoded = DecodeBytes(LittleEndian({0, 16384, -16384, 32767, -32768, 1}), 16000, 1);
  EXPECT_EQ(decoded, (std::vector<float>{0.0f, 0.5f, -0.5f, 32767.0f / 32768, -1.0f, 1.0f / 32768}));
}

TEST(RawPcm, StereoIsAveragedAndPartialFrameDropped) {
  auto bytes = LittleEndian({16384, 0, -16384, -16384, 8192});  // 2.5 frames
  bytes.push_back(0x7f);                                        // and a stray byte
  const auto decoded = DecodeBytes(bytes, 16000, 2);
  EXPECT_EQ(decoded, (std::vector<float>{0.25f, -0.5f}));
}

TEST(RawPcm, ResampledFrom8k) {
  const auto tone = testing::Sine(500.0, 8000, 1.0, 0.5);
  std::vector<std::int16_t> ints;
  for (float x : tone) ints.push_back(static_cast<std::int16_t>(std::lround(x * 32767)));
  const auto decoded = DecodeBytes(LittleEndian(ints), 8000, 1);
  EXPECT_NEAR(static_cast<double>(decoded.size()), 16000.0, 2.0);
  EXPECT_NEAR(testing::EstimateFrequency(decoded, 16000), 500.0, 0.05);
}

TEST(RawPcm, EmptyStreamYieldsZeroSamples) {
  EXPECT_TRUE(DecodeBytes({}, 16000, 1).empty());
}

TEST(RawPcm, DashReadsStandardInput) {
  testing::TempDir dir;
  const std::string path = dir.File("pcm.raw");
  const auto bytes = LittleEndian({100, -200, 300});
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  std::fwrite(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
  ASSERT_NE(std::freopen(path.c_str(), "rb", stdin), nullptr);
  OpenAudioOptions options;
  options.raw_rate = 16000;
  auto source = OpenAudio("-", options);
  EXPECT_EQ(source->name(), "<stdin>");
  EXPECT_EQ(source->source_rate(), 16000);
  EXPECT_EQ(ReadAllSamples(*source),
            (std::vector<float>{100.0f / 32768, -200.0f / 32768, 300.0f / 32768}));
}

}  // namespace
}  // namespace vox::audio

// Signal properties through decode, downmix and resampling: silence, clipping, DC, telephone
// and high-resolution rates, six channels, durations and frequencies preserved.
#include <sndfile.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include <gtest/gtest.h>

#include "audio/audio_source.h"
#include "audio/decode_test_util.h"

namespace vox::audio {
namespace {

using testing::DecodeFile;
using testing::Sine;
using testing::TempDir;
using testing::WriteSndfile;

double Mean(const std::vector<float>& x, std::size_t begin, std::size_t end) {
  return std::accumulate(x.begin() + begin, x.begin() + end, 0.0) / static_cast<double>(end - begin);
}

TEST(DecodeSignal, DigitalSilenceStaysExactlyZero) {
  TempDir dir;
  const std::string path = dir.File("silence.wav");
  WriteSndfile(path, SF_FORMAT_WAV | SF_FORMAT_PCM_16, 44100, 2, std::vector<float>(2 * 44100));
  const auto decoded = DecodeFile(path);
  EXPECT_NEAR(static_cast<double>(decoded.size()), 16000.0, 1.0);
  EXPECT_TRUE(std::all_of(decoded.begin(), decoded.end(), [](float x) { return x == 0.0f; }));
}

TEST(DecodeSignal, FullScaleClippingStaysInRange) {
  TempDir dir;
  // A square wave at full scale: the worst case for resampler overshoot.
  auto square = Sine(200.0, 44100, 0.5, 1.0);
  for (float& x : square) x = x >= 0 ? 1.0f : -1.0f;
  for (int rate : {16000, 44100}) {
    const std::string path = dir.File("clipped" + std::to_string(rate) + ".wav");
    WriteSndfile(path, SF_FORMAT_WAV | SF_FORMAT_PCM_16, rate,
                 1, rate == 44100 ? square : std::vector<float>(8000, -1.0f));
    const auto decoded = DecodeFile(path);
    ASSERT_FALSE(decoded.empty());
    const auto [lo, hi] = std::minmax_element(decoded.begin(), decoded.end());
    EXPECT_GE(*lo, -1.0f) << rate;
    EXPECT_LE(*hi, 1.0f) << rate;
    EXPECT_EQ(*lo, -1.0f) << rate;  // -32768 is exactly -1; overshoot is clamped to it
  }
}

TEST(DecodeSignal, FloatBeyondFullScaleIsClamped) {
  TempDir dir;
  const std::string path = dir.File("hot.wav");
  WriteSndfile(path, SF_FORMAT_WAV | SF_FORMAT_FLOAT, 16000, 1, {0.5f, 2.0f, -3.0f, 0.25f});
  EXPECT_EQ(DecodeFile(path), (std::vector<float>{0.5f, 1.0f, -1.0f, 0.25f}));
}

TEST(DecodeSignal, DcOffsetIsKept) {
  TempDir dir;
  const std::string same_rate = dir.File("dc16k.wav");
  const auto written = Sine(500.0, 16000, 0.5, 0.2, 1, 0.3);
  WriteSndfile(same_rate, SF_FORMAT_WAV | SF_FORMAT_FLOAT, 16000, 1, written);
  EXPECT_EQ(DecodeFile(same_rate), written);  // no resampling: bit-exact
  const std::string resampled = dir.File("dc48k.wav");
  WriteSndfile(resampled, SF_FORMAT_WAV | SF_FORMAT_FLOAT, 48000, 1, std::vector<float>(48000, 0.3f));
  const auto decoded = DecodeFile(resampled);
  EXPECT_NEAR(Mean(decoded, 1600, 14400), 0.3, 1e-5);
}

TEST(DecodeSignal, TelephoneRate8kIsUpsampled) {
  TempDir dir;
  const std::string path = dir.File("phone.wav");
  WriteSndfile(path, SF_FORMAT_WAV | SF_FORMAT_PCM_16, 8000, 1, Sine(1000.0, 8000, 2.0, 0.5));
  auto source = OpenAudio(path, {});
  EXPECT_EQ(source->source_rate(), 8000);
  const auto decoded = ReadAllSamples(*source);
  EXPECT_NEAR(static_cast<double>(decoded.size()), 32000.0, 2.0);
  EXPECT_NEAR(testing::EstimateFrequency(decoded, 16000), 1000.0, 0.05);
  EXPECT_NEAR(testing::Rms(decoded, 3200, 28800), 0.5 / std::sqrt(2.0), 2e-3);
}

TEST(DecodeSignal, HighResolution96k24Bit) {
  TempDir dir;
  const std::string path = dir.File("hires.wav");
  WriteSndfile(path, SF_FORMAT_WAV | SF_FORMAT_PCM_24, 96000, 2, Sine(3000.0, 96000, 1.0, 0.5, 2));
  auto source = OpenAudio(path, {});
  EXPECT_EQ(source->source_rate(), 96000);
  const auto decoded = ReadAllSamples(*source);
  EXPECT_NEAR(static_cast<double>(decoded.size()), 16000.0, 2.0);
  EXPECT_NEAR(testing::EstimateFrequency(decoded, 16000), 3000.0, 0.05);
}

TEST(DecodeSignal, AboveNyquistIsRemoved) {
  // A 12 kHz tone in a 48 kHz file cannot exist at 16 kHz; soxr's anti-alias filter must
  // remove it rather than fold it to 4 kHz.
  TempDir dir;
  const std::string path = dir.File("ultrasonic.wav");
  WriteSndfile(path, SF_FORMAT_WAV | SF_FORMAT_FLOAT, 48000, 1, Sine(12000.0, 48000, 0.5, 0.5));
  const auto decoded = DecodeFile(path);
  EXPECT_LT(testing::Rms(decoded, 800, 7200), 1e-4);
}

TEST(DecodeSignal, SixChannelsAreAveraged) {
  TempDir dir;
  const std::string path = dir.File("surround.wav");
  // Channel c carries the constant 0.1 * c; channel 0 also a 440 Hz tone of amplitude 0.6.
  const auto tone = Sine(440.0, 16000, 1.0, 0.6);
  std::vector<float> interleaved(tone.size() * 6);
  for (std::size_t i = 0; i < tone.size(); ++i)
    for (int c = 0; c < 6; ++c) interleaved[i * 6 + c] = 0.1f * c + (c == 0 ? tone[i] : 0.0f);
  WriteSndfile(path, SF_FORMAT_WAVEX | SF_FORMAT_FLOAT, 16000, 6, interleaved);
  auto source = OpenAudio(path, {});
  EXPECT_EQ(source->source_channels(), 6);
  const auto decoded = ReadAllSamples(*source);
  ASSERT_EQ(decoded.size(), tone.size());
  for (std::size_t i = 0; i < tone.size(); i += 97)
    EXPECT_NEAR(decoded[i], 0.25 + tone[i] / 6.0, 1e-6) << i;
}

TEST(DecodeSignal, DurationPreservedAcrossRates) {
  TempDir dir;
  for (int rate : {11025, 22050, 32000, 44100, 48000, 88200, 192000}) {
    // Not "d" + std::to_string(rate): GCC 12 warns a false -Wrestrict on that (PR 105651).
    std::string name = std::to_string(rate);
    name += ".wav";
    const std::string path = dir.File(name);
    const double seconds = 1.3;
    WriteSndfile(path, SF_FORMAT_WAV | SF_FORMAT_PCM_16, rate, 1, Sine(440.0, rate, seconds, 0.5));
    const auto decoded = DecodeFile(path);
    EXPECT_NEAR(static_cast<double>(decoded.size()), seconds * 16000, 2.0) << rate;
    EXPECT_NEAR(testing::EstimateFrequency(decoded, 16000), 440.0, 0.05) << rate;
  }
}

TEST(DecodeSignal, OtherTargetRate) {
  TempDir dir;
  const std::string path = dir.File("t.wav");
  WriteSndfile(path, SF_FORMAT_WAV | SF_FORMAT_PCM_16, 44100, 1, Sine(440.0, 44100, 1.0, 0.5));
  OpenAudioOptions options;
  options.target_rate = 8000;
  auto source = OpenAudio(path, options);
  EXPECT_EQ(source->sample_rate(), 8000);
  const auto decoded = ReadAllSamples(*source);
  EXPECT_NEAR(static_cast<double>(decoded.size()), 8000.0, 2.0);
  EXPECT_NEAR(testing::EstimateFrequency(decoded, 8000), 440.0, 0.05);
}

}  // namespace
}  // namespace vox::audio

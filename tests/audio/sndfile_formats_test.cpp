// Decoding of every libsndfile format the issue names, written in-test with SFM_WRITE.
#include <sndfile.h>

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "audio/audio_source.h"
#include "audio/decode_test_util.h"

namespace vox::audio {
namespace {

using testing::DecodeFile;
using testing::Sine;
using testing::TempDir;
using testing::WriteSndfile;

struct FormatCase {
  const char* name;
  const char* extension;
  int format;
  double tolerance;  // max |decoded - written|; lossy codecs are checked by frequency and level
};

class SndfileFormatDecode : public ::testing::TestWithParam<FormatCase> {};

TEST_P(SndfileFormatDecode, SineAt16kRoundTrips) {
  const FormatCase& c = GetParam();
  TempDir dir;
  const std::string path = dir.File(std::string("sine") + c.extension);
  const auto written = Sine(440.0, 16000, 0.5, 0.5);
  WriteSndfile(path, c.format, 16000, 1, written);

  auto source = OpenAudio(path, {});
  EXPECT_EQ(source->source_rate(), 16000);
  EXPECT_EQ(source->source_channels(), 1);
  EXPECT_EQ(source->sample_rate(), 16000);
  EXPECT_EQ(source->name(), path);
  const auto decoded = ReadAllSamples(*source);
  if (c.tolerance > 0) {
    ASSERT_EQ(decoded.size(), written.size());
    double worst = 0;
    for (std::size_t i = 0; i < written.size(); ++i)
      worst = std::max(worst, std::abs(double{decoded[i]} - written[i]));
    EXPECT_LE(worst, c.tolerance) << c.name;
  } else {
    // Lossy: encoder padding may add up to a couple of codec frames.
    EXPECT_NEAR(static_cast<double>(decoded.size()), 8000.0, 2500.0) << c.name;
    EXPECT_NEAR(testing::EstimateFrequency(decoded, 16000), 440.0, 2.0) << c.name;
    const double rms = testing::Rms(decoded, 2000, 6000);
    EXPECT_NEAR(rms, 0.5 / std::sqrt(2.0), 0.05) << c.name;
  }
}

// Tolerances are half an LSB of the written format plus float rounding; 8-bit is unsigned
// in WAV and signed in AIFF, both 1/256 steps.
INSTANTIATE_TEST_SUITE_P(
    AllVariants, SndfileFormatDecode,
    ::testing::Values(
        FormatCase{"WavU8", ".wav", SF_FORMAT_WAV | SF_FORMAT_PCM_U8, 1.0 / 128},
        FormatCase{"Wav16", ".wav", SF_FORMAT_WAV | SF_FORMAT_PCM_16, 1.0 / 32768},
        FormatCase{"Wav24", ".wav", SF_FORMAT_WAV | SF_FORMAT_PCM_24, 1e-6},
        FormatCase{"Wav32", ".wav", SF_FORMAT_WAV | SF_FORMAT_PCM_32, 1e-7},
        FormatCase{"WavFloat", ".wav", SF_FORMAT_WAV | SF_FORMAT_FLOAT, 1e-9},
        FormatCase{"WavDouble", ".wav", SF_FORMAT_WAV | SF_FORMAT_DOUBLE, 1e-7},
        FormatCase{"WavExtensible16", ".wav", SF_FORMAT_WAVEX | SF_FORMAT_PCM_16, 1.0 / 32768},
        FormatCase{"WavExtensible24", ".wav", SF_FORMAT_WAVEX | SF_FORMAT_PCM_24, 1e-6},
        FormatCase{"WavExtensibleFloat", ".wav", SF_FORMAT_WAVEX | SF_FORMAT_FLOAT, 1e-9},
        FormatCase{"Aiff16", ".aiff", SF_FORMAT_AIFF | SF_FORMAT_PCM_16, 1.0 / 32768},
        FormatCase{"Flac16", ".flac", SF_FORMAT_FLAC | SF_FORMAT_PCM_16, 1.0 / 32768},
        FormatCase{"Flac24", ".flac", SF_FORMAT_FLAC | SF_FORMAT_PCM_24, 1e-6},
        FormatCase{"OggVorbis", ".ogg", SF_FORMAT_OGG | SF_FORMAT_VORBIS, 0},
        FormatCase{"Mp3", ".mp3", SF_FORMAT_MPEG | SF_FORMAT_MPEG_LAYER_III, 0}),
    [](const ::testing::TestParamInfo<FormatCase>& info) { return std::string(info.param.name); });

TEST(SndfileDecode, StereoFlac44kIsDownmixedAndResampled) {
  TempDir dir;
  const std::string path = dir.File("stereo.flac");
  WriteSndfile(path, SF_FORMAT_FLAC | SF_FORMAT_PCM_24, 44100, 2, Sine(1000.0, 44100, 1.0, 0.4, 2));
  auto source = OpenAudio(path, {});
  EXPECT_EQ(source->source_rate(), 44100);
  EXPECT_EQ(source->source_channels(), 2);
  const auto decoded = ReadAllSamples(*source);
  EXPECT_NEAR(static_cast<double>(decoded.size()), 16000.0, 2.0);
  EXPECT_NEAR(testing::EstimateFrequency(decoded, 16000), 1000.0, 0.05);
  EXPECT_NEAR(testing::Rms(decoded, 1600, 14400), 0.4 / std::sqrt(2.0), 1e-3);
}

TEST(SndfileDecode, SmallReadsMatchOneLargeRead) {
  TempDir dir;
  const std::string path = dir.File("chunks.wav");
  WriteSndfile(path, SF_FORMAT_WAV | SF_FORMAT_PCM_16, 22050, 1, Sine(300.0, 22050, 0.7, 0.3));
  const auto whole = DecodeFile(path);
  auto source = OpenAudio(path, {});
  std::vector<float> pieces;
  float buf[7];
  while (std::size_t n = source->Read(buf, 7)) pieces.insert(pieces.end(), buf, buf + n);
  EXPECT_EQ(pieces, whole);
}

}  // namespace
}  // namespace vox::audio

// Bad input: each case either throws one line naming the file, or has the documented result.
#include <sndfile.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "audio/audio_source.h"
#include "audio/decode_test_util.h"
#include "core/error.h"

namespace vox::audio {
namespace {

using testing::TempDir;

// Runs OpenAudio + ReadAllSamples and returns the vox::Error message ("" if none was thrown).
std::string DecodeError(const std::string& path, const OpenAudioOptions& options = {}) {
  try {
    auto source = OpenAudio(path, options);
    ReadAllSamples(*source);
  } catch (const Error& e) {
    return DescribeException(e);
  }
  return "";
}

void ExpectOneLineNaming(const std::string& message, const std::string& path,
                         const std::string& problem) {
  EXPECT_EQ(message.substr(0, path.size()), path) << message;
  EXPECT_EQ(message.substr(path.size(), 2), ": ") << message;
  EXPECT_NE(message.find(problem), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

TEST(DecodeErrors, MissingFile) {
  TempDir dir;
  const std::string path = dir.File("absent.wav");
  ExpectOneLineNaming(DecodeError(path), path, "no such file");
}

TEST(DecodeErrors, EmptyFile) {
  TempDir dir;
  const std::string path = dir.File("empty.wav");
  WriteText(path, "");
  ExpectOneLineNaming(DecodeError(path), path, "file is empty");
}

TEST(DecodeErrors, Directory) {
  TempDir dir;
  const std::string path = dir.File("folder.wav");
  std::filesystem::create_directory(path);
  ExpectOneLineNaming(DecodeError(path), path, "is a directory");
}

TEST(DecodeErrors, TruncatedWavHeader) {
  TempDir dir;
  const std::string path = dir.File("truncated.wav");
  testing::WriteSndfile(path, SF_FORMAT_WAV | SF_FORMAT_PCM_16, 16000, 1,
                        testing::Sine(440.0, 16000, 0.1, 0.5));
  std::filesystem::resize_file(path, 20);  // RIFF + WAVE + half of the fmt chunk header
  ExpectOneLineNaming(DecodeError(path), path, "not a supported audio file");
}

TEST(DecodeErrors, TextFileNamedWav) {
  TempDir dir;
  const std::string path = dir.File("notes.wav");
  WriteText(path, "These are meeting notes, not audio.\nSecond line.\n");
  // Refused before any decoder guesses (libsndfile's MP3 sniffer prints notes to stderr).
  const std::string message = DecodeError(path);
  ExpectOneLineNaming(message, path, "a text file, not audio or video");
}

TEST(DecodeErrors, VideoWithoutAudioTrack) {
  if (!testing::HaveFfmpegCli()) GTEST_SKIP() << "ffmpeg CLI not installed";
  TempDir dir;
  const std::string path = dir.File("silent_film.mp4");
  ASSERT_TRUE(testing::RunFfmpeg("-f lavfi -i testsrc=size=64x48:rate=25 -t 1 -pix_fmt yuv420p " +
                                 path));
  ExpectOneLineNaming(DecodeError(path), path, "no audio track");
}

// Documented result: a valid header with no frames is an empty recording, not an error.
TEST(DecodeErrors, ZeroLengthAudioYieldsZeroSamples) {
  TempDir dir;
  // (libsndfile writes no FLAC header without frames, so FLAC is not among these.)
  for (int format : {SF_FORMAT_WAV | SF_FORMAT_PCM_16, SF_FORMAT_AIFF | SF_FORMAT_PCM_24}) {
    const std::string path = dir.File((format & SF_FORMAT_AIFF) ? "zero.aiff" : "zero.wav");
    testing::WriteSndfile(path, format, 44100, 2, {});
    auto source = OpenAudio(path, {});
    EXPECT_EQ(source->source_rate(), 44100);
    EXPECT_EQ(source->source_channels(), 2);
    float buf[16];
    EXPECT_EQ(source->Read(buf, 16), 0u) << path;
    EXPECT_EQ(source->Read(buf, 16), 0u) << path;  // stays at the end
  }
}

TEST(DecodeErrors, NanInFloatWav) {
  TempDir dir;
  const std::string path = dir.File("nan.wav");
  auto samples = testing::Sine(440.0, 16000, 0.5, 0.5);
  samples[4000] = std::numeric_limits<float>::quiet_NaN();
  testing::WriteSndfile(path, SF_FORMAT_WAV | SF_FORMAT_FLOAT, 16000, 1, samples);
  ExpectOneLineNaming(DecodeError(path), path, "non-finite sample at 0.250 s");
}

TEST(DecodeErrors, StdinWithoutRawRate) {
  const std::string message = DecodeError("-");
  ExpectOneLineNaming(message, "<stdin>", "needs its sample rate");
}

TEST(DecodeErrors, InvalidOptions) {
  OpenAudioOptions options;
  options.target_rate = 0;
  EXPECT_THROW(options.Validate(), Error);
  options = {};
  options.raw_channels = 0;
  EXPECT_THROW(options.Validate(), Error);
  options = {};
  options.raw_rate = -8000;
  EXPECT_THROW(options.Validate(), Error);
  EXPECT_NO_THROW(OpenAudioOptions{}.Validate());
}

}  // namespace
}  // namespace vox::audio

// Decoding a file's bytes from memory (OpenAudioBytes, and each decoder's memory entry point, as
// the fuzz targets use them): the same samples as decoding the file, the same dispatch and
// errors, and the inputs the fuzz targets found kept as regression cases.
#include <sndfile.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "audio/audio_source.h"
#include "audio/decode_pipeline.h"
#include "audio/ffmpeg_source.h"
#include "audio/decode_test_util.h"
#include "core/atomic_file.h"
#include "core/error.h"

namespace vox::audio {
namespace {

using testing::TempDir;

std::shared_ptr<const std::string> Bytes(const std::string& path) {
  return std::make_shared<const std::string>(ReadFile(path));
}

std::vector<float> DecodeBytes(const std::string& path, const std::string& name) {
  auto source = OpenAudioBytes(Bytes(path), name, {});
  return ReadAllSamples(*source);
}

std::string BytesError(const std::string& bytes, const std::string& name) {
  try {
    auto source = OpenAudioBytes(std::make_shared<const std::string>(bytes), name, {});
    ReadAllSamples(*source);
  } catch (const Error& e) {
    return DescribeException(e);
  }
  return "";
}

TEST(MemoryDecode, WavFromMemoryEqualsTheFile) {
  TempDir dir;
  const std::string path = dir.File("tone.wav");
  testing::WriteSndfile(path, SF_FORMAT_WAV | SF_FORMAT_PCM_16, 44100, 2, testing::Sine(440, 44100, 0.3, 0.5, 2));
  const std::vector<float> from_file = testing::DecodeFile(path);
  ASSERT_FALSE(from_file.empty());
  EXPECT_EQ(DecodeBytes(path, "tone.wav"), from_file);
}

TEST(MemoryDecode, ContainerFromMemoryEqualsTheFile) {
  if (!testing::HaveFfmpegCli()) GTEST_SKIP() << "ffmpeg CLI not found";
  TempDir dir;
  const std::string path = dir.File("clip.mpg");  // GRID's container: MPEG-1 PS with MP2 audio
  ASSERT_TRUE(testing::RunFfmpeg("-f lavfi -i sine=frequency=300:sample_rate=32000:duration=0.5 "
                                 "-c:a mp2 -f mpeg " + path));
  const std::vector<float> from_file = testing::DecodeFile(path);
  ASSERT_GT(from_file.size(), 7000u);
  // The name's extension picks FFmpeg, as the path's does: libsndfile's MP3 sniffer must not
  // lock onto the program stream's frame syncs.
  EXPECT_EQ(DecodeBytes(path, "clip.mpg"), from_file);
  auto direct = MakeDecodedSource(OpenFfmpegDecoder(Bytes(path), "clip.mpg"), "clip.mpg", {});
  EXPECT_EQ(ReadAllSamples(*direct), from_file);
}

TEST(MemoryDecode, BadBytesAreOneLineNamingTheSource) {
  EXPECT_EQ(BytesError("", "x.wav"), "x.wav: no bytes, not an audio file");
  EXPECT_EQ(BytesError(std::string(300, 'z'), "x.txt"), "x.txt: a text file, not audio or video");
  // Binary garbage gets both decoders' verdicts.
  const std::string garbage = BytesError(std::string(300, '\x01'), "x.bin");
  EXPECT_EQ(garbage.rfind("x.bin: not a supported audio file (libsndfile: ", 0), 0u) << garbage;
  EXPECT_NE(garbage.find("; FFmpeg: "), std::string::npos) << garbage;
  EXPECT_EQ(garbage.find('\n'), std::string::npos) << garbage;
}

// fuzz_audio_sndfile: a float WAV at 44.1 kHz holding finite values near 3e38 came out of the
// 16 kHz resampler as NaN (its filter overflowed to Inf - Inf), past the clamp to [-1, 1].
TEST(MemoryDecode, HugeFiniteFloatsResampleToFullScaleNotNaN) {
  const std::string path = std::string(VOX_SOURCE_DIR) + "/tests/data/fuzz-regressions/sndfile-float-overflow-nan.wav";
  for (const std::vector<float>& samples : {testing::DecodeFile(path), DecodeBytes(path, "crash.wav")}) {
    ASSERT_FALSE(samples.empty());
    for (float s : samples) ASSERT_TRUE(std::abs(s) <= 1.0f) << s;
  }
}

}  // namespace
}  // namespace vox::audio

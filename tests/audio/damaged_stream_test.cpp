// Damaged compressed audio (bit errors in a capture): players skip the packets a decoder rejects,
// and so must we, whatever error code the decoder picks for them. FFmpeg's AAC decoder answers
// some damage with EPERM, EINVAL or its own error tags rather than AVERROR_INVALIDDATA; before
// that was handled, 5 of 40 copies of a 2 s AAC file with 20 random bytes changed stopped with
// "audio decode failed (Operation not permitted)".
#include <cstdint>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "audio/audio_source.h"
#include "audio/decode_test_util.h"
#include "core/error.h"

namespace vox::audio {
namespace {

TEST(DamagedStream, RandomByteErrorsInAacAreSkippedNotFatal) {
  if (!testing::HaveFfmpegCli()) GTEST_SKIP() << "ffmpeg CLI not installed";
  testing::TempDir dir;
  const std::string clean = dir.File("clean.aac");
  ASSERT_TRUE(testing::RunFfmpeg("-f lavfi -i sine=frequency=220:duration=2 -ar 16000 -c:a aac " + clean));
  std::ifstream in(clean, std::ios::binary);
  const std::vector<char> bytes(std::istreambuf_iterator<char>(in), {});
  ASSERT_GT(bytes.size(), 1000u);
  int decoded = 0, format_changes = 0;
  for (uint64_t seed = 0; seed < 40; ++seed) {
    std::mt19937_64 rng(seed);
    std::vector<char> damaged = bytes;
    // Past the first 100 bytes: the first ADTS headers stay intact, so the stream opens.
    std::uniform_int_distribution<std::size_t> where(100, damaged.size() - 1);
    for (int k = 0; k < 20; ++k) damaged[where(rng)] = static_cast<char>(rng() & 0xff);
    const std::string path = dir.File("damaged" + std::to_string(seed) + ".aac");
    std::ofstream(path, std::ios::binary).write(damaged.data(), static_cast<std::streamsize>(damaged.size()));
    try {
      auto source = OpenAudio(path, {});
      const std::vector<float> samples = ReadAllSamples(*source);
      // At most 20 of the ~31 packets are hit: most of the 2 s survive.
      EXPECT_GT(samples.size(), 16000u) << path;
      ++decoded;
    } catch (const Error& e) {
      // A damaged header that announces another rate or layout is refused by name, not guessed.
      const std::string what = DescribeException(e);
      EXPECT_NE(what.find("format changes mid-stream"), std::string::npos) << what;
      ++format_changes;
    }
  }
  EXPECT_GE(decoded, 36) << format_changes << " copies changed format";
}

}  // namespace
}  // namespace vox::audio

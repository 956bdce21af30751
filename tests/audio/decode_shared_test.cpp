// Decoding the shared reference data: every GRID s1 clip (MPEG-1 PS, Layer II 44.1 kHz
// stereo) and the JFK FLAC excerpt (24-bit 44.1 kHz stereo).
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "audio/audio_source.h"
#include "audio/decode_test_util.h"

namespace vox::audio {
namespace {

namespace fs = std::filesystem;

TEST(AudioDecodeShared, EveryGridClipIsAboutThreeSeconds) {
  const fs::path dir = fs::path(VOX_SHARED_DIR) / "data" / "grid-s1" / "video";
  if (!fs::is_directory(dir)) GTEST_SKIP() << "../shared not present";
  std::vector<fs::path> clips;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".mpg") clips.push_back(entry.path());
  ASSERT_FALSE(clips.empty());
  for (const auto& clip : clips) {
    auto source = OpenAudio(clip.string(), {});
    EXPECT_EQ(source->source_rate(), 44100) << clip;
    const auto samples = ReadAllSamples(*source);
    // GRID sentences are 3 s (75 frames at 25 fps); Layer II frames round to 26 ms.
    EXPECT_NEAR(static_cast<double>(samples.size()), 48000.0, 0.03 * 16000) << clip;
    EXPECT_GT(testing::Rms(samples, 0, samples.size()), 1e-3) << clip << " is silent";
  }
}

TEST(AudioDecodeShared, JfkFlacIsElevenSeconds) {
  const fs::path path = fs::path(VOX_SHARED_DIR) / "data" / "speech" / "jfk.flac";
  if (!fs::exists(path)) GTEST_SKIP() << "../shared not present";
  auto source = OpenAudio(path.string(), {});
  EXPECT_EQ(source->source_rate(), 44100);
  EXPECT_EQ(source->source_channels(), 2);
  const auto samples = ReadAllSamples(*source);
  EXPECT_NEAR(static_cast<double>(samples.size()), 11.0 * 16000, 16.0);
  EXPECT_GT(testing::Rms(samples, 0, samples.size()), 1e-3);
}

}  // namespace
}  // namespace vox::audio

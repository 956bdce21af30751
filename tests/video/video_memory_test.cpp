// The video reader from memory (OpenVideoBytes) and the limits the fuzz target needed: frames and
// times equal to reading the file, nested opens refused, absurd or changing frame sizes refused,
// and no negative frame time. The fuzz target's inputs are in tests/data/fuzz-regressions/.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <memory>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "video/media_test_util.h"
#include "video/video_reader.h"

namespace vox::video {
namespace {

using vox::testing::RunFfmpeg;
using vox::testing::TempDir;

const std::string kRegressions = std::string(VOX_SOURCE_DIR) + "/tests/data/fuzz-regressions/";

std::string ErrorOf(const std::string& path, const VideoReaderOptions& options = {}) {
  try {
    auto reader = OpenVideo(path, options);
    testing::ReadAllFrames(*reader);
  } catch (const Error& e) {
    return DescribeException(e);
  }
  return "";
}

TEST(VideoMemory, FramesFromMemoryEqualTheFile) {
  VOX_REQUIRE_FFMPEG();
  TempDir dir;
  const std::string path = dir / "clip.mp4";
  ASSERT_TRUE(RunFfmpeg("-f lavfi -i testsrc=size=64x48:rate=25 -frames:v 6 -c:v libx264 -pix_fmt yuv420p " + path));
  auto file = OpenVideo(path);
  auto memory = OpenVideoBytes(std::make_shared<const std::string>(ReadFile(path)), "clip.mp4");
  EXPECT_EQ(memory->name(), "clip.mp4");
  EXPECT_EQ(memory->info().width, 64);
  EXPECT_EQ(memory->info().fps.num, 25);
  const auto a = testing::ReadAllFrames(*file), b = testing::ReadAllFrames(*memory);
  ASSERT_EQ(a.size(), 6u);
  ASSERT_EQ(b.size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(b[i].time_s, a[i].time_s);
    EXPECT_EQ(cv::norm(a[i].bgr, b[i].bgr, cv::NORM_INF), 0) << i;
  }
}

// A concat script in memory must not make FFmpeg open the file it names.
TEST(VideoMemory, NestedOpensAreRefused) {
  VOX_REQUIRE_FFMPEG();
  TempDir dir;
  const std::string path = dir / "clip.mp4";
  ASSERT_TRUE(RunFfmpeg("-f lavfi -i testsrc=size=64x48:rate=25 -frames:v 2 -c:v libx264 " + path));
  auto script = std::make_shared<const std::string>("ffconcat version 1.0\nfile '" + path + "'\n");
  try {
    auto reader = OpenVideoBytes(script, "list.ffconcat");
    testing::ReadAllFrames(*reader);
    FAIL() << "the concat script was followed";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("list.ffconcat: ", 0), 0u) << e.what();
  }
}

TEST(VideoMemory, FrameSizeAboveTheLimitFailsBeforeDecoding) {
  VOX_REQUIRE_FFMPEG();
  TempDir dir;
  const std::string path = dir / "clip.mp4";
  ASSERT_TRUE(RunFfmpeg("-f lavfi -i testsrc=size=64x48:rate=25 -frames:v 2 -c:v libx264 " + path));
  VideoReaderOptions options;
  options.max_pixels = 64 * 48 - 1;
  EXPECT_EQ(ErrorOf(path, options),
            path + ": frame size 64x48 is above the limit (3071 pixels, 16384 a side)");
  options.max_pixels = 0;
  EXPECT_EQ(ErrorOf(path, options), "video reader: max_pixels must be in 1..2147483647, got 0");
}

// fuzz_video: VP8 keyframes that alternate between 32x24, 32x74 and 15648x24 took seconds (a
// scaler rebuilt for every frame) and handed trackers frames of another size than the first.
TEST(VideoMemory, FrameSizeChangingMidStreamIsRefused) {
  const std::string path = kRegressions + "video-frame-size-changes.webm";
  const std::string error = ErrorOf(path);
  EXPECT_EQ(error.rfind(path + ": frame size changes mid-stream at frame 1 (32x24 -> ", 0), 0u) << error;
}

// fuzz_video: a WebM whose declared start (12.288 s) is after its first frame's timestamp gave
// frame 0 the time -12.288 s.
TEST(VideoMemory, NoFrameTimeIsNegative) {
  auto reader = OpenVideo(kRegressions + "video-start-after-first-frame.webm");
  const auto frames = testing::ReadAllFrames(*reader);
  ASSERT_FALSE(frames.empty());
  EXPECT_EQ(frames[0].time_s, 0.0);
  for (std::size_t i = 1; i < frames.size(); ++i) EXPECT_GT(frames[i].time_s, frames[i - 1].time_s);
}

// fuzz_video: FFmpeg's stream probe decodes a frame of each stream before the reader sees the
// header, and one VP8 keyframe of this 2.5 KB WebM says 13618 x 9014: the probe allocated and
// cleared ~400 MB (2.5 s under ASan) and then the reader refused the size. The probe's decoders
// now carry the reader's pixel limit: that keyframe is a damaged packet, the 32 x 24 frames read.
TEST(VideoMemory, TheStreamProbeHonoursThePixelLimit) {
  const std::string path = kRegressions + "video-probe-13618x9014.webm";
  rusage before{};
  getrusage(RUSAGE_SELF, &before);
  auto reader = OpenVideo(path);
  EXPECT_EQ(reader->info().width, 32);
  EXPECT_EQ(testing::ReadAllFrames(*reader).size(), 2u);
  EXPECT_EQ(reader->errors(), 1);
  rusage after{};
  getrusage(RUSAGE_SELF, &after);
  EXPECT_LT(after.ru_maxrss - before.ru_maxrss, 100 * 1024) << "KB of peak memory added by the probe";
}

}  // namespace
}  // namespace vox::video

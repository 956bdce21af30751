#include "video/video_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "video/media_test_util.h"

namespace vox::video {
namespace {

using vox::testing::RunFfmpeg;
using vox::testing::TempDir;

// A small colour test pattern: every codec's test clip is 160x120 so the suite stays fast.
std::string Pattern(int frames, const std::string& rate = "25") {
  return "-f lavfi -i testsrc=size=160x120:rate=" + rate + " -frames:v " + std::to_string(frames);
}

// Expects `body` to throw vox::Error whose message names `path`.
template <typename Body>
void ExpectErrorNaming(const std::string& path, Body&& body) {
  try {
    body();
    ADD_FAILURE() << "no error for " << path;
  } catch (const vox::Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(VideoReader, DecodesH264Mp4WithExactTimestamps) {
  VOX_REQUIRE_FFMPEG();
  TempDir dir;
  std::string path = dir / "clip.mp4";
  // B-frames (x264 default) make decode order differ from presentation order.
  ASSERT_TRUE(RunFfmpeg(Pattern(12) + " -c:v libx264 -bf 2 -pix_fmt yuv420p " + path));
  auto reader = OpenVideo(path);
  EXPECT_EQ(reader->name(), path);
  const VideoInfo& info = reader->info();
  EXPECT_EQ(info.width, 160);
  EXPECT_EQ(info.height, 120);
  EXPECT_EQ(info.fps.num, 25);
  EXPECT_EQ(info.fps.den, 1);
  EXPECT_EQ(info.frame_count, 12);
  EXPECT_NEAR(info.duration_s, 12 / 25.0, 1e-6);
  EXPECT_FALSE(info.has_audio);
  auto frames = testing::ReadAllFrames(*reader);
  ASSERT_EQ(frames.size(), 12u);
  for (size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(frames[i].index, static_cast<int64_t>(i));
    EXPECT_NEAR(frames[i].time_s, i / 25.0, 1e-9);
    EXPECT_EQ(frames[i].bgr.type(), CV_8UC3);
    EXPECT_EQ(frames[i].gray.type(), CV_8UC1);
    EXPECT_EQ(frames[i].bgr.size(), cv::Size(160, 120));
  }
  EXPECT_EQ(reader->errors(), 0);
  VideoFrame extra;
  EXPECT_FALSE(reader->Next(&extra));  // stays at the end
}

TEST(VideoReader, ReportsNtscRateExactly) {
  VOX_REQUIRE_FFMPEG();
  TempDir dir;
  std::string path = dir / "ntsc.mp4";
  ASSERT_TRUE(RunFfmpeg(Pattern(10, "30000/1001") + " -c:v libx264 -pix_fmt yuv420p " + path));
  auto reader = OpenVideo(path);
  EXPECT_EQ(reader->info().fps.num, 30000);
  EXPECT_EQ(reader->info().fps.den, 1001);
  auto frames = testing::ReadAllFrames(*reader);
  ASSERT_EQ(frames.size(), 10u);
  for (size_t i = 0; i < frames.size(); ++i) EXPECT_NEAR(frames[i].time_s, i * 1001.0 / 30000.0, 1e-6);
}

// Pixels agree with what the ffmpeg CLI itself converts to BGR, and gray is BGR2GRAY of them.
TEST(VideoReader, PixelsMatchFfmpegConversion) {
  VOX_REQUIRE_FFMPEG();
  TempDir dir;
  std::string path = dir / "clip.mkv", raw = dir / "frame.bgr";
  ASSERT_TRUE(RunFfmpeg(Pattern(3) + " -c:v libx264 -qp 0 -pix_fmt yuv420p " + path));
  ASSERT_TRUE(RunFfmpeg("-i " + path + " -frames:v 1 -f rawvideo -pix_fmt bgr24 " + raw));
  std::string bytes = ReadFile(raw);
  ASSERT_EQ(bytes.size(), 160u * 120u * 3u);
  cv::Mat expected(120, 160, CV_8UC3, bytes.data());
  auto reader = OpenVideo(path);
  VideoFrame f;
  ASSERT_TRUE(reader->Next(&f));
  cv::Mat diff;
  cv::absdiff(f.bgr, expected, diff);
  // Swscale's chroma upsampling differs slightly between flag sets; colours must not.
  EXPECT_LT(cv::mean(diff.reshape(1))[0], 2.0);
  cv::Mat gray;
  cv::cvtColor(f.bgr, gray, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(cv::norm(gray, f.gray, cv::NORM_INF), 0.0);
}

struct ContainerCase {
  std::string extension;
  std::string codec;
};

class VideoReaderContainers : public ::testing::TestWithParam<ContainerCase> {};

TEST_P(VideoReaderContainers, GivesEveryFrameInOrder) {
  VOX_REQUIRE_FFMPEG();
  TempDir dir;
  std::string path = dir / ("clip." + GetParam().extension);
  ASSERT_TRUE(RunFfmpeg(Pattern(8) + " -c:v " + GetParam().codec + " -pix_fmt yuv420p " + path));
  auto reader = OpenVideo(path);
  EXPECT_EQ(reader->info().width, 160);
  EXPECT_NEAR(reader->info().fps.value(), 25.0, 1e-9);
  auto frames = testing::ReadAllFrames(*reader);
  ASSERT_EQ(frames.size(), 8u);
  for (size_t i = 0; i < frames.size(); ++i) EXPECT_NEAR(frames[i].time_s, i / 25.0, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Formats, VideoReaderContainers,
                         ::testing::Values(ContainerCase{"mkv", "libx264"}, ContainerCase{"mov", "libx264"},
                                           ContainerCase{"avi", "mpeg4"}, ContainerCase{"mpg", "mpeg1video"},
                                           // MPEG-TS streams start at 1.4 s: times are from the stream start
                                           ContainerCase{"ts", "libx264"}),
                         [](const auto& info) { return info.param.extension; });

TEST(VideoReader, RefillsItsOwnMatsButNeverOneTheCallerKept) {
  VOX_REQUIRE_FFMPEG();
  TempDir dir;
  std::string path = dir / "clip.mp4";
  ASSERT_TRUE(RunFfmpeg(Pattern(4) + " -c:v libx264 -pix_fmt yuv420p " + path));
  auto reader = OpenVideo(path);
  VideoFrame f;
  ASSERT_TRUE(reader->Next(&f));
  const uchar* first = f.bgr.data;
  ASSERT_TRUE(reader->Next(&f));
  EXPECT_EQ(f.bgr.data, first);  // no allocation in a plain loop
  cv::Mat kept = f.bgr, kept_copy = f.bgr.clone();
  ASSERT_TRUE(reader->Next(&f));
  EXPECT_NE(f.bgr.data, kept.data);
  EXPECT_EQ(cv::norm(kept, kept_copy, cv::NORM_INF), 0.0);
}

// swscale writes past the end of a packed BGR24 picture (24 bytes at 360x288 yuv420p, FFmpeg
// 5.1); the frame must sit in a buffer with room for that, or the heap is corrupted.
TEST(VideoReader, BgrBufferHasRoomForSwscaleOverrun) {
  VOX_REQUIRE_FFMPEG();
  TempDir dir;
  std::string path = dir / "grid_like.mpg";
  ASSERT_TRUE(RunFfmpeg("-f lavfi -i testsrc=size=360x288:rate=25 -t 0.4 -c:v mpeg1video " + path));
  auto reader = OpenVideo(path);
  VideoFrame f;
  int frames = 0;
  while (reader->Next(&f)) {
    ++frames;
    ASSERT_EQ(f.bgr.rows, 288);
    ASSERT_EQ(f.bgr.cols, 360);
    EXPECT_GE(f.bgr.datalimit - f.bgr.data, static_cast<std::ptrdiff_t>(289 * f.bgr.step[0]));
    EXPECT_TRUE(f.bgr.isContinuous());
  }
  EXPECT_EQ(frames, 10);
}

TEST(VideoReaderErrors, MissingFileNamesIt) {
  ExpectErrorNaming("/nonexistent/clip.mp4", [] { OpenVideo("/nonexistent/clip.mp4"); });
}

TEST(VideoReaderErrors, RandomBytesAreRejected) {
  TempDir dir;
  std::string path = dir / "noise.mp4";
  vox::testing::WriteBytes(path, vox::testing::RandomBytes(64 * 1024, 7));
  ExpectErrorNaming(path, [&] {
    auto reader = OpenVideo(path);
    VideoFrame f;
    while (reader->Next(&f)) {
    }
  });
}

TEST(VideoReaderErrors, TextFileIsRejected) {
  TempDir dir;
  for (std::string name : {"notes.txt", "notes.mp4"}) {
    std::string path = dir / name;
    vox::testing::WriteBytes(path, "WEBVTT? no: just a shopping list\neggs\nmilk\n");
    ExpectErrorNaming(path, [&] { OpenVideo(path); });
  }
}

TEST(VideoReaderErrors, AudioOnlyFileHasNoVideoStream) {
  VOX_REQUIRE_FFMPEG();
  TempDir dir;
  std::string path = dir / "speech.m4a";
  ASSERT_TRUE(RunFfmpeg("-f lavfi -i sine=frequency=440:duration=0.5 -c:a aac " + path));
  try {
    OpenVideo(path);
    FAIL() << "audio-only file opened as video";
  } catch (const vox::Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": has no video stream");
  }
}

// ffmpeg writes a zero-frame mp4 without any stream: the same "no video stream" error.
TEST(VideoReaderErrors, ZeroFrameFileIsAClearError) {
  VOX_REQUIRE_FFMPEG();
  TempDir dir;
  std::string path = dir / "empty.mp4";
  ASSERT_TRUE(RunFfmpeg(Pattern(0) + " -c:v libx264 " + path));
  ExpectErrorNaming(path, [&] { OpenVideo(path); });
}

// An mp4 whose index (moov) is at the end loses it when truncated: nothing can be decoded.
TEST(VideoReaderErrors, TruncatedMp4WithoutIndexIsAClearError) {
  VOX_REQUIRE_FFMPEG();
  TempDir dir;
  std::string full = dir / "full.mp4", cut = dir / "cut.mp4";
  ASSERT_TRUE(RunFfmpeg(Pattern(50) + " -c:v libx264 -pix_fmt yuv420p " + full));
  std::string bytes = ReadFile(full);
  vox::testing::WriteBytes(cut, bytes.substr(0, bytes.size() / 2));
  ExpectErrorNaming(cut, [&] { OpenVideo(cut); });
}

// With the index first (faststart), a truncated file yields the frames before the cut, then ends.
TEST(VideoReaderErrors, TruncatedFaststartMp4GivesTheFramesBeforeTheCut) {
  VOX_REQUIRE_FFMPEG();
  TempDir dir;
  std::string full = dir / "full.mp4", cut = dir / "cut.mp4";
  ASSERT_TRUE(RunFfmpeg(Pattern(50) + " -c:v libx264 -pix_fmt yuv420p -movflags +faststart " + full));
  std::string bytes = ReadFile(full);
  vox::testing::WriteBytes(cut, bytes.substr(0, bytes.size() * 6 / 10));
  auto reader = OpenVideo(cut);
  EXPECT_EQ(reader->info().frame_count, 50);  // what the index promised
  auto frames = testing::ReadAllFrames(*reader);
  EXPECT_GT(frames.size(), 5u);
  EXPECT_LT(frames.size(), 50u);
  for (size_t i = 1; i < frames.size(); ++i) EXPECT_GT(frames[i].time_s, frames[i - 1].time_s);
}

TEST(VideoReaderErrors, NegativeThreadCountIsRejected) {
  VideoReaderOptions options;
  options.threads = -1;
  EXPECT_THROW(options.Validate(), vox::Error);
}

// Every GRID clip: MPEG-1 in MPEG-PS, 360x288 at 25 fps, ~75 frames 40 ms apart from 0.
TEST(VideoReaderShared, GridClipsOpenAt25FpsWithIncreasingTimestamps) {
  std::filesystem::path dir = std::filesystem::path(VOX_SHARED_DIR) / "data/grid-s1/video";
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "../shared not present";
  int clips = 0;
  VideoFrame f;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".mpg") continue;
    ++clips;
    std::string path = entry.path().string();
    auto reader = OpenVideo(path);
    const VideoInfo& info = reader->info();
    EXPECT_EQ(info.width, 360) << path;
    EXPECT_EQ(info.height, 288) << path;
    EXPECT_EQ(info.fps.num, 25) << path;
    EXPECT_EQ(info.fps.den, 1) << path;
    EXPECT_TRUE(info.has_audio) << path;
    int n = 0;
    double last = -1;
    while (reader->Next(&f)) {
      if (n == 0)
        EXPECT_NEAR(f.time_s, 0.0, 1e-9) << path;
      else
        EXPECT_NEAR(f.time_s - last, 0.04, 1e-6) << path << " frame " << n;
      last = f.time_s;
      ++n;
    }
    EXPECT_GE(n, 70) << path;
    EXPECT_LE(n, 80) << path;
    EXPECT_NEAR(n / 25.0, info.duration_s, 0.08) << path;
    EXPECT_EQ(reader->errors(), 0) << path;
  }
  EXPECT_GT(clips, 0);
}

}  // namespace
}  // namespace vox::video

#include "render/video_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "video/media_test_util.h"
#include "video/video_reader.h"

namespace vox::render {
namespace {

using vox::testing::Capture;
using vox::testing::HaveTool;
using vox::testing::TempDir;

constexpr int kW = 160, kH = 120;

// A smooth pattern (gradients and a soft moving blob) that H.264 at CRF 18 keeps well above 30 dB.
cv::Mat SmoothFrame(int i) {
  cv::Mat f(kH, kW, CV_8UC3);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      double dx = x - (40 + 2.0 * i), dy = y - 60.0;
      double blob = 120.0 * std::exp(-(dx * dx + dy * dy) / 400.0);
      f.at<cv::Vec3b>(y, x) = cv::Vec3b(cv::saturate_cast<uchar>(40 + x),
                                        cv::saturate_cast<uchar>(60 + y + blob),
                                        cv::saturate_cast<uchar>(200 - x / 2 + blob / 2));
    }
  return f;
}

std::vector<float> Tone(int rate, double seconds, double onset_s) {
  std::vector<float> s(static_cast<size_t>(std::lround(rate * seconds)), 0.0f);
  for (size_t j = 0; j < s.size(); ++j) {
    double t = static_cast<double>(j) / rate;
    if (t >= onset_s) s[j] = static_cast<float>(0.5 * std::sin(2 * std::numbers::pi * 440.0 * t));
  }
  return s;
}

VideoWriterOptions SmallOptions(int audio_rate) {
  VideoWriterOptions o;
  o.width = kW;
  o.height = kH;
  o.audio_rate = audio_rate;
  o.threads = 1;  // the test machines have two shared cores
  return o;
}

nlohmann::json Probe(const std::string& path) {
  return nlohmann::json::parse(Capture("ffprobe -v error -show_streams -of json '" + path + "'"));
}

bool OnlyFileIs(const std::filesystem::path& dir, const std::string& name) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().filename() != name) return false;
    ++n;
  }
  return n == 1;
}

TEST(VideoWriter, WritesH264AndAacInSync) {
  TempDir dir;
  const std::string path = dir / "out.mp4";
  const int rate = 16000;
  // Silence, then a tone from 0.5 s: its onset in the decoded file shows the tracks line up.
  std::vector<float> audio = Tone(rate, 2.0, 0.5);
  {
    VideoWriter writer(path, SmallOptions(rate));
    for (int i = 0; i < 50; ++i) {
      writer.WriteFrame(SmoothFrame(i));
      writer.WriteAudio(audio.data() + i * 640, 640);  // one frame's worth at a time
    }
    EXPECT_EQ(writer.frames_written(), 50);
    writer.Finish();
  }
  EXPECT_TRUE(OnlyFileIs(dir.path(), "out.mp4")) << "temporary left behind";

  auto reader = video::OpenVideo(path);
  EXPECT_EQ(reader->info().fps.num, 25);
  EXPECT_EQ(reader->info().fps.den, 1);
  EXPECT_TRUE(reader->info().has_audio);
  video::VideoFrame f;
  int n = 0;
  double worst_psnr = 1e9;
  while (reader->Next(&f)) {
    EXPECT_NEAR(f.time_s, n / 25.0, 1e-6);
    worst_psnr = std::min(worst_psnr, cv::PSNR(f.bgr, SmoothFrame(n)));
    ++n;
  }
  EXPECT_EQ(n, 50);
  EXPECT_GT(worst_psnr, 30.0);

  if (!HaveTool("ffprobe") || !HaveTool("ffmpeg")) GTEST_SKIP() << "ffprobe/ffmpeg CLI not found";
  auto streams = Probe(path)["streams"];
  ASSERT_EQ(streams.size(), 2u);
  double video_s = -1, audio_s = -1;
  for (const auto& s : streams) {
    double duration = std::stod(s["duration"].get<std::string>());
    double start = std::stod(s["start_time"].get<std::string>());
    EXPECT_NEAR(start, 0.0, 0.04) << s["codec_name"];
    if (s["codec_type"] == "video") {
      EXPECT_EQ(s["codec_name"], "h264");
      EXPECT_EQ(s["pix_fmt"], "yuv420p");
      video_s = duration;
    } else {
      EXPECT_EQ(s["codec_name"], "aac");
      EXPECT_EQ(s["sample_rate"], "16000");
      audio_s = duration;
    }
  }
  EXPECT_NEAR(video_s, 2.0, 1e-6);
  EXPECT_NEAR(audio_s, video_s, 1.0 / 25);

  // Decoded by the ffmpeg CLI (which applies the encoder-delay edit), the tone starts at 0.5 s.
  const std::string raw = dir / "audio.f32";
  ASSERT_TRUE(vox::testing::RunFfmpeg("-i " + path + " -vn -f f32le -ac 1 -ar 16000 " + raw));
  std::string bytes = ReadFile(raw);
  std::vector<float> decoded(bytes.size() / sizeof(float));
  std::memcpy(decoded.data(), bytes.data(), decoded.size() * sizeof(float));
  size_t onset = 0;
  while (onset < decoded.size() && std::abs(decoded[onset]) < 0.1f) ++onset;
  EXPECT_NEAR(static_cast<double>(onset) / rate, 0.5, 0.01);
}

TEST(VideoWriter, ResamplesRatesAacCannotTake) {
  if (!HaveTool("ffprobe")) GTEST_SKIP() << "ffprobe CLI not found";
  TempDir dir;
  const std::string path = dir / "out.mp4";
  VideoWriter writer(path, SmallOptions(10000));  // not an AAC rate: the next one up is 11.025 kHz
  std::vector<float> audio = Tone(10000, 1.0, 0.0);
  writer.WriteAudio(audio);  // all audio first, then the frames
  for (int i = 0; i < 25; ++i) writer.WriteFrame(SmoothFrame(i));
  writer.Finish();
  auto streams = Probe(path)["streams"];
  ASSERT_EQ(streams.size(), 2u);
  for (const auto& s : streams)
    if (s["codec_type"] == "audio") {
      EXPECT_EQ(s["sample_rate"], "11025");
      EXPECT_NEAR(std::stod(s["duration"].get<std::string>()), 1.0, 1.0 / 25);
    }
}

TEST(VideoWriter, KeepsAnNtscRateExact) {
  TempDir dir;
  const std::string path = dir / "ntsc.mp4";
  VideoWriterOptions options = SmallOptions(0);
  options.fps = {30000, 1001};
  VideoWriter writer(path, options);
  for (int i = 0; i < 10; ++i) writer.WriteFrame(SmoothFrame(i));
  writer.Finish();
  auto reader = video::OpenVideo(path);
  EXPECT_EQ(reader->info().fps.num, 30000);
  EXPECT_EQ(reader->info().fps.den, 1001);
  EXPECT_FALSE(reader->info().has_audio);
  video::VideoFrame f;
  int n = 0;
  while (reader->Next(&f)) EXPECT_NEAR(f.time_s, n++ * 1001.0 / 30000.0, 1e-6);
  EXPECT_EQ(n, 10);
}

TEST(VideoWriter, LeavesNoFileWithoutFinish) {
  TempDir dir;
  {
    VideoWriter writer(dir / "out.mp4", SmallOptions(16000));
    for (int i = 0; i < 5; ++i) writer.WriteFrame(SmoothFrame(i));
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(VideoWriterErrors, BadInputNamesTheFile) {
  TempDir dir;
  const std::string path = dir / "out.mp4";
  VideoWriterOptions odd = SmallOptions(0);
  odd.width = 161;
  EXPECT_THROW(VideoWriter(path, odd), vox::Error);
  EXPECT_THROW(VideoWriter("/nonexistent-folder-xyz/out.mp4", SmallOptions(0)), vox::Error);

  VideoWriter writer(path, SmallOptions(0));
  auto expect_naming = [&](auto&& body) {
    try {
      body();
      ADD_FAILURE() << "no error";
    } catch (const vox::Error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  };
  expect_naming([&] { writer.Finish(); });  // no frames yet
  expect_naming([&] { writer.WriteFrame(cv::Mat(kH, kW + 2, CV_8UC3, cv::Scalar::all(0))); });
  expect_naming([&] { writer.WriteFrame(cv::Mat(kH, kW, CV_8UC1, cv::Scalar::all(0))); });
  float sample = 0.0f;
  expect_naming([&] { writer.WriteAudio(&sample, 1); });  // opened without audio
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(VideoWriterErrors, NonFiniteAudioIsRejected) {
  TempDir dir;
  VideoWriter writer(dir / "out.mp4", SmallOptions(16000));
  std::vector<float> audio(100, 0.0f);
  audio[42] = std::nanf("");
  EXPECT_THROW(writer.WriteAudio(audio), vox::Error);
}

}  // namespace
}  // namespace vox::render

// The MP4 preview (and the track overlay) carry the input's own audio: its rate and channels, not
// the 16 kHz mono analysis copy. Checked by reading the written file back with FFmpeg.
#include <gtest/gtest.h>
#include <sndfile.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "audio/audio_source.h"
#include "core/error.h"
#include "model/voxface_model.h"
#include "pipeline/animate_test_util.h"
#include "preview/animate_video.h"
#include "preview/track_overlay.h"
#include "render/mp4_audio_probe.h"
#include "runtime/animate.h"
#include "video/media_test_util.h"
#include "video/video_reader.h"

namespace vox::pipeline {
namespace {

using vox::testing::Channel;
using vox::testing::Correlation;
using vox::testing::Mp4Audio;
using vox::testing::ProbeMp4Audio;

constexpr double kSeconds = 2.0;  // 50 frames at the model's 25 fps
constexpr int kAacFrame = 1024;   // samples per AAC frame: the tolerance on the track's length

// A linear sweep f0 -> f1 Hz: unlike a steady tone it matches itself at one lag only, and sweeps
// in disjoint bands are uncorrelated at every lag, so left and right cannot be confused.
std::vector<float> Sweep(int rate, double f0, double f1) {
  std::vector<float> s(static_cast<std::size_t>(std::lround(rate * kSeconds)));
  for (std::size_t j = 0; j < s.size(); ++j) {
    const double t = static_cast<double>(j) / rate;
    const double phase = 2 * std::numbers::pi * (f0 * t + (f1 - f0) * t * t / (2 * kSeconds));
    s[j] = static_cast<float>(0.4 * std::sin(phase));
  }
  return s;
}

// Left sweeps 300-1500 Hz; right (when there is one) 1800-3600 Hz, below Nyquist from 8 kHz up.
std::vector<float> Input(int rate, int channels) {
  const std::vector<float> left = Sweep(rate, 300, 1500);
  const std::vector<float> right = Sweep(rate, 1800, std::min(3600.0, 0.45 * rate));
  std::vector<float> x;
  for (std::size_t j = 0; j < left.size(); ++j) {
    x.push_back(left[j]);
    if (channels == 2) x.push_back(right[j]);
  }
  return x;
}

void WriteWav(const std::string& path, const std::vector<float>& x, int rate, int channels) {
  SF_INFO info{};
  info.samplerate = rate;
  info.channels = channels;
  info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  SNDFILE* f = sf_open(path.c_str(), SFM_WRITE, &info);
  ASSERT_NE(f, nullptr) << sf_strerror(nullptr);
  sf_writef_float(f, x.data(), static_cast<sf_count_t>(x.size() / static_cast<std::size_t>(channels)));
  sf_close(f);
}

// Asserts that `mp4` carries `input` (rate, channels, length within one AAC frame) and, for
// stereo, that each decoded channel is its input channel and not the other one.
void ExpectCarries(const std::string& mp4, const std::vector<float>& input, int rate, int channels) {
  const Mp4Audio got = ProbeMp4Audio(mp4);
  EXPECT_EQ(got.codec, "aac");
  EXPECT_EQ(got.rate, rate);
  ASSERT_EQ(got.channels, channels);
  const auto in_frames = static_cast<int64_t>(input.size()) / channels;
  EXPECT_NEAR(got.duration_s, static_cast<double>(in_frames) / rate, static_cast<double>(kAacFrame) / rate);
  EXPECT_LE(std::abs(got.frames() - in_frames), kAacFrame);
  std::cout << std::fixed << std::setprecision(6) << "[ measured ] " << rate << " Hz x" << channels
            << ": stream " << got.rate << " Hz x" << got.channels << ", " << got.duration_s << " s (input "
            << static_cast<double>(in_frames) / rate << " s), decoded " << got.frames() << " frames (input "
            << in_frames << ")\n";
  if (channels != 2) return;
  const std::vector<float> in_l = Channel(input, 2, 0), in_r = Channel(input, 2, 1);
  const std::vector<float> out_l = Channel(got.samples, 2, 0), out_r = Channel(got.samples, 2, 1);
  const int lag = vox::testing::BestLag(out_l, in_l, kAacFrame + 100);
  EXPECT_LE(std::abs(lag), rate / 1000) << "the audio must start with frame 0 (within 1 ms)";
  const double ll = Correlation(out_l, in_l, lag), rr = Correlation(out_r, in_r, lag);
  const double lr = Correlation(out_l, in_r, lag), rl = Correlation(out_r, in_l, lag);
  const double in_lr = Correlation(in_l, in_r), out_lr = Correlation(out_l, out_r);
  std::cout << "[ measured ] lag " << lag << " samples; corr L/L " << ll << ", R/R " << rr << ", L/R " << lr
            << ", R/L " << rl << "; between channels: input " << in_lr << ", output " << out_lr << "\n";
  EXPECT_GT(ll, 0.95);
  EXPECT_GT(rr, 0.95);
  EXPECT_LT(std::abs(lr), 0.05);
  EXPECT_LT(std::abs(rl), 0.05);
  EXPECT_NEAR(out_lr, in_lr, 0.05);
}

class Mp4AudioTrack : public ::testing::Test {
 protected:
  // Animates `wav` as `voxface animate` does: the analysis copy for the motion, the native
  // decoder for the preview's sound.
  void Animate(const std::string& wav, const std::string& mp4) {
    const runtime::Animator animator(testing::TestModel(), {});
    const runtime::Animation a = animator.Run(*audio::OpenAudio(wav, {}));
    ASSERT_EQ(a.frames(), 50);
    auto native = audio::OpenNativeAudio(wav);
    preview::WriteAnimationVideo(testing::TestModel(), a, *native, mp4);
  }
  vox::testing::TempDir dir;
};

TEST_F(Mp4AudioTrack, CliKeeps44kStereo) {
  const std::vector<float> x = Input(44100, 2);
  WriteWav(dir / "in.wav", x, 44100, 2);
  model::SaveModel(testing::TestModel(), dir / "m.vxf");
  const std::string cmd = std::string(VOX_CLI_PATH) + " animate " + (dir / "in.wav") + " --model " +
                          (dir / "m.vxf") + " -o " + (dir / "o.mp4");
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  ExpectCarries(dir / "o.mp4", x, 44100, 2);
  auto video = video::OpenVideo(dir / "o.mp4");
  video::VideoFrame frame;
  int frames = 0;
  while (video->Next(&frame)) ++frames;
  EXPECT_EQ(frames, 50);  // the length and sync of the video are as before
}

TEST_F(Mp4AudioTrack, MonoStaysMonoAtItsRate) {
  // 16 kHz is also the analysis rate; 8 and 22.05 kHz are AAC rates too, so none is resampled.
  for (const int rate : {16000, 8000, 22050}) {
    SCOPED_TRACE(rate);
    const std::vector<float> x = Input(rate, 1);
    WriteWav(dir / "in.wav", x, rate, 1);
    Animate(dir / "in.wav", dir / "o.mp4");
    ExpectCarries(dir / "o.mp4", x, rate, 1);
  }
}

TEST_F(Mp4AudioTrack, Stereo22kStaysStereo) {
  const std::vector<float> x = Input(22050, 2);
  WriteWav(dir / "in.wav", x, 22050, 2);
  Animate(dir / "in.wav", dir / "o.mp4");
  ExpectCarries(dir / "o.mp4", x, 22050, 2);
}

TEST_F(Mp4AudioTrack, MoreChannelsThanAacTakesAreMixedToMono) {
  // Ten channels, alternately the left and right sweeps: AAC stops at 8 (7.1), so the preview
  // falls back to the average, (left + right) / 2, at the file's rate.
  const std::vector<float> stereo = Input(16000, 2);
  std::vector<float> ten, mean;
  for (std::size_t j = 0; j < stereo.size(); j += 2) {
    for (int c = 0; c < 10; ++c) ten.push_back(stereo[j + static_cast<std::size_t>(c % 2)]);
    mean.push_back(0.5f * (stereo[j] + stereo[j + 1]));
  }
  WriteWav(dir / "in.wav", ten, 16000, 10);
  model::SaveModel(testing::TestModel(), dir / "m.vxf");
  const std::string cmd = std::string(VOX_CLI_PATH) + " animate " + (dir / "in.wav") + " --model " +
                          (dir / "m.vxf") + " -o " + (dir / "o.mp4");
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  ExpectCarries(dir / "o.mp4", mean, 16000, 1);
  const double r = Correlation(ProbeMp4Audio(dir / "o.mp4").samples, mean);
  std::cout << "[ measured ] 10 channels -> mono: corr with the input's average " << r << "\n";
  EXPECT_GT(r, 0.95);
}

TEST_F(Mp4AudioTrack, DifferentRecordingIsRefused) {
  WriteWav(dir / "in.wav", Input(44100, 2), 44100, 2);
  const runtime::Animator animator(testing::TestModel(), {});
  const runtime::Animation a = animator.Run(*audio::OpenAudio(dir / "in.wav", {}));
  std::vector<float> longer = Input(44100, 2);
  longer.resize(longer.size() + 2 * 441, 0.0f);  // 10 ms more
  WriteWav(dir / "other.wav", longer, 44100, 2);
  auto native = audio::OpenNativeAudio(dir / "other.wav");
  EXPECT_THROW(preview::WriteAnimationVideo(testing::TestModel(), a, *native, dir / "o.mp4"), Error);
  EXPECT_FALSE(std::filesystem::exists(dir / "o.mp4"));
}

TEST_F(Mp4AudioTrack, NativeAudioErrorsNameTheFile) {
  const std::string missing = dir / "missing.wav";
  for (const std::string& path : {missing, std::string("-")}) {
    try {
      audio::OpenNativeAudio(path);
      ADD_FAILURE() << path << ": no error";
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path == "-" ? "<stdin>" : missing), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
}

TEST_F(Mp4AudioTrack, TrackOverlayKeepsTheVideosSound) {
  if (!vox::testing::HaveTool("ffmpeg")) GTEST_SKIP() << "ffmpeg CLI not found";
  const std::vector<float> x = Input(44100, 2);
  WriteWav(dir / "sound.wav", x, 44100, 2);
  ASSERT_TRUE(vox::testing::RunFfmpeg("-f lavfi -i testsrc=size=96x64:rate=25:duration=2 -i " +
                                      (dir / "sound.wav") + " -c:v mpeg4 -c:a pcm_s16le " + (dir / "in.mkv")));
  track::Tracks tracks;
  tracks.names = {"a", "b"};
  tracks.fps = 25;
  tracks.Resize(50, 2);
  tracks.x.setConstant(40);
  tracks.y.setConstant(30);
  tracks.conf.setOnes();
  preview::WriteTrackOverlay(dir / "in.mkv", tracks, dir / "overlay.mp4");
  ExpectCarries(dir / "overlay.mp4", x, 44100, 2);
}

}  // namespace
}  // namespace vox::pipeline

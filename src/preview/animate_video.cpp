#include "preview/animate_video.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/error.h"
#include "preview/video_frames.h"
#include "render/video_writer.h"

namespace vox::preview {
namespace {

// A mono AudioSource seen as a one-channel decoder, so both overloads share one renderer.
class MonoFrames final : public audio::FrameDecoder {
 public:
  explicit MonoFrames(audio::AudioSource& source) : source_(source) {}
  int rate() const override { return source_.sample_rate(); }
  int channels() const override { return 1; }
  std::size_t ReadFrames(float* interleaved, std::size_t max_frames) override {
    return source_.Read(interleaved, max_frames);
  }

 private:
  audio::AudioSource& source_;
};

}  // namespace

void VideoView::Validate() const {
  if (!(std::abs(yaw_degrees) <= 60)) FailOption("the head turn {} degrees is not within [-60, 60]", yaw_degrees);
  if (!(turn_period >= 1 && turn_period <= 600)) FailOption("the head turn's period {} s is not in [1, 600]", turn_period);
  if (!three_d && yaw_degrees != 0) FailOption("a head turn (yaw) needs the 3D view");
  if (width != 0 || height != 0) {
    if (!(width >= 16 && width <= 7680 && height >= 16 && height <= 7680))
      FailOption("the picture size {}x{} is not within 16x16 to 7680x7680", width, height);
    if (width % 2 != 0 || height % 2 != 0)
      FailOption("the picture size {}x{} must be even in both directions (H.264's 4:2:0 colour)", width, height);
  }
}

void WriteAnimationVideo(const model::VoxfaceModel& model, const runtime::Animation& a,
                         audio::AudioSource& audio, const std::filesystem::path& path, const VideoView& view,
                         const ProgressReporter& progress) {
  MonoFrames frames(audio);
  WriteAnimationVideo(model, a, frames, path, view, progress);
}

void WriteAnimationVideo(const model::VoxfaceModel& model, const runtime::Animation& a,
                         audio::FrameDecoder& audio, const std::filesystem::path& path, const VideoView& view,
                         const ProgressReporter& progress) {
  const std::unique_ptr<FrameRenderer> pictures = MakeFrameRenderer(model, a, view, path.string());
  if (a.frames() == 0) Fail("{}: no frames to render", path.string());
  const int rate = audio.rate();
  const auto channels = static_cast<std::size_t>(audio.channels());
  render::VideoWriterOptions options;
  options.width = pictures->width();
  options.height = pictures->height();
  options.fps = a.frame_rate;
  options.audio_rate = rate;
  options.audio_channels = audio.channels();
  render::VideoWriter writer(path, options);
  constexpr std::size_t kBlockFrames = 4096;
  std::vector<float> block(kBlockFrames * channels);
  int64_t written = 0;  // frames at the audio's own rate
  const auto write_audio_until = [&](int64_t end) {
    while (written < end) {
      const auto want = static_cast<std::size_t>(
          std::min<int64_t>(end - written, static_cast<int64_t>(kBlockFrames)));
      const std::size_t n = audio.ReadFrames(block.data(), want);
      if (n == 0) return false;
      writer.WriteAudio(block.data(), n);
      written += static_cast<int64_t>(n);
    }
    return true;
  };
  const std::string stage = "writing " + path.filename().string();
  progress.Report(stage, "frames", 0, a.frames());
  for (int t = 0; t < a.frames(); ++t) {
    writer.WriteFrame(pictures->Render(t));
    // The audio of frame t's interval, so the muxer never buffers far ahead of the video.
    write_audio_until(static_cast<int64_t>(t + 1) * rate * a.frame_rate.den / a.frame_rate.num);
    progress.Report(stage, "frames", t + 1, a.frames());
  }
  write_audio_until(INT64_MAX);
  // The analysis copy was resampled from these very frames, which gives round(n x its rate / the
  // native rate) samples within one; a wider gap means a different recording.
  if (a.samples != 0 && a.sample_rate > 0 &&
      std::abs(written * a.sample_rate - a.samples * rate) > static_cast<int64_t>(rate))
    Fail("{}: the audio gave {} frames at {} Hz for rendering, {} samples at {} Hz were animated",
         path.string(), written, rate, a.samples, a.sample_rate);
  writer.Finish();
}

}  // namespace vox::preview

#include "pipeline/animate_video.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <span>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/error.h"
#include "render/face_warp.h"
#include "render/mouth_interior.h"
#include "render/video_writer.h"
#include "track/ibug68.h"

namespace vox::pipeline {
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

void WriteAnimationVideo(const model::VoxfaceModel& model, const runtime::Animation& a,
                         audio::AudioSource& audio, const std::filesystem::path& path) {
  MonoFrames frames(audio);
  WriteAnimationVideo(model, a, frames, path);
}

void WriteAnimationVideo(const model::VoxfaceModel& model, const runtime::Animation& a,
                         audio::FrameDecoder& audio, const std::filesystem::path& path) {
  if (model.reference_png.empty())
    Fail("{}: the model has no reference face image to animate (write .json or .csv instead)",
         path.string());
  if (a.frames() == 0) Fail("{}: no frames to render", path.string());
  cv::Mat reference = cv::imdecode(model.reference_png, cv::IMREAD_COLOR);
  if (reference.empty()) Fail("{}: the model's reference image does not decode", path.string());
  // yuv420p needs even sizes; the extra row/column repeats the edge and moves no point.
  cv::copyMakeBorder(reference, reference, 0, reference.rows % 2, 0, reference.cols % 2,
                     cv::BORDER_REPLICATE);
  const auto p = static_cast<std::size_t>(model.face_space.points());
  std::vector<cv::Point2f> points(p);
  for (std::size_t i = 0; i < p; ++i)
    points[i] = cv::Point2f(static_cast<float>(model.reference_points(static_cast<Eigen::Index>(i), 0)),
                            static_cast<float>(model.reference_points(static_cast<Eigen::Index>(i), 1)));
  const render::FaceWarper warper(reference, points);
  // A 68-point model knows its inner lip contour: the opened mouth gets an inside.
  const bool inner_lips = track::ibug68::IsIbug68(model.face_space.point_names());
  std::vector<cv::Point2f> ring;
  auto inner_ring = [&](const std::vector<cv::Point2f>& pts) {
    ring.assign(pts.begin() + track::ibug68::kInnerLeft, pts.begin() + track::ibug68::kInnerLeft + 8);
    return std::span<const cv::Point2f>(ring);
  };
  std::optional<render::MouthInterior> mouth;
  if (inner_lips) mouth.emplace(reference, inner_ring(points));

  const int rate = audio.rate();
  const auto channels = static_cast<std::size_t>(audio.channels());
  render::VideoWriterOptions options;
  options.width = reference.cols;
  options.height = reference.rows;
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
  cv::Mat frame, patch, mask;
  for (int t = 0; t < a.frames(); ++t) {
    for (std::size_t i = 0; i < p; ++i)
      points[i] = cv::Point2f(static_cast<float>(a.points(t, static_cast<Eigen::Index>(2 * i))),
                              static_cast<float>(a.points(t, static_cast<Eigen::Index>(2 * i + 1))));
    warper.Warp(points, frame, patch, mask);
    if (mouth) mouth->Draw(inner_ring(points), frame, patch);
    writer.WriteFrame(frame);
    // The audio of frame t's interval, so the muxer never buffers far ahead of the video.
    write_audio_until(static_cast<int64_t>(t + 1) * rate * a.frame_rate.den / a.frame_rate.num);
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

}  // namespace vox::pipeline

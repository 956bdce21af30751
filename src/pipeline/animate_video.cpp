#include "pipeline/animate_video.h"

#include <algorithm>
#include <cstdint>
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

void WriteAnimationVideo(const model::VoxfaceModel& model, const runtime::Animation& a,
                         audio::AudioSource& audio, const std::filesystem::path& path) {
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

  render::VideoWriterOptions options;
  options.width = reference.cols;
  options.height = reference.rows;
  options.fps = a.frame_rate;
  options.audio_rate = audio.sample_rate();
  render::VideoWriter writer(path, options);
  std::vector<float> block(4096);
  int64_t written = 0;
  const auto write_audio_until = [&](int64_t end) {
    while (written < end) {
      const auto want = static_cast<std::size_t>(std::min<int64_t>(end - written,
                                                                   static_cast<int64_t>(block.size())));
      const std::size_t n = audio.Read(block.data(), want);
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
    write_audio_until(static_cast<int64_t>(t + 1) * audio.sample_rate() * a.frame_rate.den / a.frame_rate.num);
  }
  write_audio_until(INT64_MAX);
  if (a.samples != 0 && written != a.samples)
    Fail("{}: the audio gave {} samples for rendering, {} were animated", path.string(), written,
         a.samples);
  writer.Finish();
}

}  // namespace vox::pipeline

#include "preview/video_frames.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <span>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "head/head_fit.h"
#include "render/face_warp.h"
#include "render/head_view.h"
#include "render/mouth_interior.h"
#include "track/ibug68.h"
#include "video/png.h"

namespace vox::preview {
namespace {

std::vector<cv::Point2f> FramePoints(const Eigen::MatrixXd& points, Eigen::Index row) {
  std::vector<cv::Point2f> out(static_cast<std::size_t>(points.cols() / 2));
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = cv::Point2f(static_cast<float>(points(row, static_cast<Eigen::Index>(2 * i))),
                         static_cast<float>(points(row, static_cast<Eigen::Index>(2 * i + 1))));
  return out;
}

std::vector<cv::Point2f> ReferencePoints(const model::VoxfaceModel& m) {
  std::vector<cv::Point2f> out(static_cast<std::size_t>(m.reference_points.rows()));
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = cv::Point2f(static_cast<float>(m.reference_points(static_cast<Eigen::Index>(i), 0)),
                         static_cast<float>(m.reference_points(static_cast<Eigen::Index>(i), 1)));
  return out;
}

// A 68-point model knows its inner lip contour: the opened mouth gets an inside.
std::span<const cv::Point2f> InnerRing(const std::vector<cv::Point2f>& points) {
  return std::span<const cv::Point2f>(points).subspan(track::ibug68::kInnerLeft, 8);
}

// The photo and its points scaled to fit width x height, centred, the margins repeating its
// edges (GRID's plain backdrop continues). Scaling before the warp keeps the warp's edges sharp.
struct Placement {
  double scale = 1;
  cv::Point2f offset{0, 0};
  cv::Point2f Apply(cv::Point2f p) const {
    return {static_cast<float>(p.x * scale) + offset.x, static_cast<float>(p.y * scale) + offset.y};
  }
};

Placement Place(cv::Mat& reference, int width, int height) {
  Placement p;
  if (width == 0 || (width == reference.cols && height == reference.rows)) return p;
  p.scale = std::min(static_cast<double>(width) / reference.cols, static_cast<double>(height) / reference.rows);
  const int w = std::min(width, static_cast<int>(std::lround(reference.cols * p.scale)));
  const int h = std::min(height, static_cast<int>(std::lround(reference.rows * p.scale)));
  cv::Mat scaled;
  cv::resize(reference, scaled, cv::Size(w, h), 0, 0, p.scale < 1 ? cv::INTER_AREA : cv::INTER_CUBIC);
  const int left = (width - w) / 2, top = (height - h) / 2;
  cv::copyMakeBorder(scaled, reference, top, height - h - top, left, width - w - left, cv::BORDER_REPLICATE);
  // A pixel centre maps to a pixel centre: x' = (x + 0.5) s - 0.5 + left.
  p.offset = cv::Point2f(static_cast<float>(0.5 * p.scale - 0.5 + left), static_cast<float>(0.5 * p.scale - 0.5 + top));
  return p;
}

class PhotoFrames final : public FrameRenderer {
 public:
  PhotoFrames(const model::VoxfaceModel& m, const runtime::Animation& a, cv::Mat reference, const VideoView& view)
      : a_(a) {
    place_ = Place(reference, view.width, view.height);
    std::vector<cv::Point2f> points = ReferencePoints(m);
    for (cv::Point2f& q : points) q = place_.Apply(q);
    warper_.emplace(reference, points);
    if (track::ibug68::IsIbug68(m.face_space.point_names())) mouth_.emplace(reference, InnerRing(points));
  }
  int width() const override { return warper_->reference().cols; }
  int height() const override { return warper_->reference().rows; }
  const cv::Mat& Render(int t) override {
    points_ = FramePoints(a_.points, t);
    if (place_.scale != 1 || place_.offset != cv::Point2f(0, 0))
      for (cv::Point2f& q : points_) q = place_.Apply(q);
    warper_->Warp(points_, frame_, patch_, mask_);
    if (mouth_) mouth_->Draw(InnerRing(points_), frame_, patch_);
    return frame_;
  }

 private:
  const runtime::Animation& a_;
  Placement place_;
  std::optional<render::FaceWarper> warper_;
  std::optional<render::MouthInterior> mouth_;
  std::vector<cv::Point2f> points_;
  cv::Mat frame_, patch_, mask_;
};

class HeadFrames final : public FrameRenderer {
 public:
  HeadFrames(const model::VoxfaceModel& m, const runtime::Animation& a, const cv::Mat& reference,
             const VideoView& view)
      : a_(a),
        view_(view),
        head_(head::FitHead(m.face_space.point_names(), m.reference_points, reference.cols, reference.rows)),
        renderer_(head_, reference, Options(m, reference, view)) {}
  int width() const override { return renderer_.width(); }
  int height() const override { return renderer_.height(); }
  const cv::Mat& Render(int t) override {
    head_.Pose(a_.points.row(t), vertices_);
    const double yaw = view_.yaw_degrees * std::sin(2 * std::numbers::pi * a_.time(t) / view_.turn_period);
    return renderer_.Render(vertices_, yaw);
  }

 private:
  // The inside of the mouth in the reference's own colour where it shows one (MouthInterior).
  static render::HeadViewOptions Options(const model::VoxfaceModel& m, const cv::Mat& reference,
                                         const VideoView& view) {
    render::HeadViewOptions o;
    o.width = view.width;
    o.height = view.height;
    // The head alone, large: four fifths of the frame, room left for a turn.
    o.fill = 0.8;
    if (track::ibug68::IsIbug68(m.face_space.point_names())) {
      const std::vector<cv::Point2f> points = ReferencePoints(m);
      const cv::Scalar c = render::MouthInterior(reference, InnerRing(points)).colour();
      o.interior = cv::Vec3b(cv::saturate_cast<uchar>(c[0]), cv::saturate_cast<uchar>(c[1]), cv::saturate_cast<uchar>(c[2]));
    }
    return o;
  }

  const runtime::Animation& a_;
  VideoView view_;
  head::Head head_;
  render::HeadView renderer_;
  Eigen::MatrixX3d vertices_;
};

}  // namespace

std::unique_ptr<FrameRenderer> MakeFrameRenderer(const model::VoxfaceModel& m, const runtime::Animation& a,
                                                 const VideoView& view, const std::string& path) {
  view.Validate();
  if (m.reference_png.empty())
    Fail("{}: the model has no reference face image to animate (write .json or .csv instead)", path);
  cv::Mat reference = WithContext(path + ": the model's reference image", [&] { return video::DecodePng(m.reference_png); });
  cv::copyMakeBorder(reference, reference, 0, reference.rows % 2, 0, reference.cols % 2, cv::BORDER_REPLICATE);
  try {
    if (view.three_d) return std::make_unique<HeadFrames>(m, a, reference, view);
    return std::make_unique<PhotoFrames>(m, a, reference, view);
  } catch (const std::exception&) {
    std::throw_with_nested(Error(path + ": " + (view.three_d ? "the 3D head" : "the photo warp")));
  }
}

}  // namespace vox::preview

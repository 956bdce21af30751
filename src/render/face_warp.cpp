#include "render/face_warp.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace vox::render {
namespace {

double Area2(const cv::Point2f& a, const cv::Point2f& b, const cv::Point2f& c) {
  return static_cast<double>(b.x - a.x) * (c.y - a.y) - static_cast<double>(b.y - a.y) * (c.x - a.x);
}

}  // namespace

void FaceWarpOptions::Validate() const {
  if (anchors_per_side < 2) FailOption("face warp: {} anchors per side, need at least the 2 corners",
                                 anchors_per_side);
}

FaceWarper::FaceWarper(const cv::Mat& reference, std::span<const cv::Point2f> points,
                       const FaceWarpOptions& options) {
  options.Validate();
  if (reference.empty() || reference.type() != CV_8UC3)
    Fail("face warp: the reference image must be a non-empty 8-bit BGR image");
  if (points.empty()) Fail("face warp: no control points");
  reference_ = reference.clone();
  const float w = static_cast<float>(reference.cols - 1), h = static_cast<float>(reference.rows - 1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const cv::Point2f p = points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || p.x < 0 || p.y < 0 || p.x > w || p.y > h)
      Fail("face warp: reference point {} ({}, {}) is outside the {} x {} image", i, p.x, p.y,
           reference.cols, reference.rows);
    reference_points_.push_back(p);
  }
  // Border anchors, clockwise from the top-left corner, corners included once.
  const int n = options.anchors_per_side - 1;
  for (int i = 0; i < n; ++i) reference_points_.emplace_back(w * i / n, 0.f);
  for (int i = 0; i < n; ++i) reference_points_.emplace_back(w, h * i / n);
  for (int i = 0; i < n; ++i) reference_points_.emplace_back(w - w * i / n, h);
  for (int i = 0; i < n; ++i) reference_points_.emplace_back(0.f, h - h * i / n);
  anchors_ = 4 * n;

  cv::Subdiv2D subdiv(cv::Rect(0, 0, reference.cols, reference.rows));
  std::vector<int> index_of_vertex;
  const auto name = [&](std::size_t i) {
    return i < points.size() ? fmt::format("point {}", i) : std::string("a border anchor");
  };
  for (std::size_t i = 0; i < reference_points_.size(); ++i) {
    const int v = subdiv.insert(reference_points_[i]);
    if (v < static_cast<int>(index_of_vertex.size()) && index_of_vertex[static_cast<std::size_t>(v)] >= 0)
      Fail("face warp: {} coincides with {}", name(i), name(static_cast<std::size_t>(
                                                      index_of_vertex[static_cast<std::size_t>(v)])));
    if (v >= static_cast<int>(index_of_vertex.size()))
      index_of_vertex.resize(static_cast<std::size_t>(v) + 1, -1);
    index_of_vertex[static_cast<std::size_t>(v)] = static_cast<int>(i);
  }
  std::vector<cv::Vec6f> list;
  subdiv.getTriangleList(list);
  const auto find = [&](float x, float y) {
    int best = -1;
    float best_d = 1e-3f;
    for (std::size_t i = 0; i < reference_points_.size(); ++i) {
      const float d = std::abs(reference_points_[i].x - x) + std::abs(reference_points_[i].y - y);
      if (d < best_d) best_d = d, best = static_cast<int>(i);
    }
    return best;
  };
  for (const cv::Vec6f& t : list) {
    const std::array<int, 3> tri = {find(t[0], t[1]), find(t[2], t[3]), find(t[4], t[5])};
    if (tri[0] < 0 || tri[1] < 0 || tri[2] < 0) continue;  // touches Subdiv2D's outer vertices
    const auto& q = reference_points_;
    if (std::abs(Area2(q[static_cast<std::size_t>(tri[0])], q[static_cast<std::size_t>(tri[1])],
                       q[static_cast<std::size_t>(tri[2])])) < 1e-6)
      continue;  // collinear border anchors
    triangles_.push_back(tri);
  }
  VOX_ASSERT(!triangles_.empty());
}

void FaceWarper::Warp(std::span<const cv::Point2f> points, cv::Mat& out, cv::Mat& patch,
                      cv::Mat& mask) const {
  const int p = this->points();
  if (static_cast<int>(points.size()) != p)
    Fail("face warp: {} points for a mesh of {}", points.size(), p);
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!std::isfinite(points[i].x) || !std::isfinite(points[i].y))
      Fail("face warp: point {} is not finite", i);
  // Pixels no triangle covers (a fold-over) show the reference rather than garbage.
  reference_.copyTo(out);
  const cv::Rect image(0, 0, reference_.cols, reference_.rows);
  const auto target = [&](int i) {
    return i < p ? points[static_cast<std::size_t>(i)] : reference_points_[static_cast<std::size_t>(i)];
  };
  for (const std::array<int, 3>& tri : triangles_) {
    cv::Point2f src[3], dst[3];
    float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
    for (int k = 0; k < 3; ++k) {
      src[k] = reference_points_[static_cast<std::size_t>(tri[static_cast<std::size_t>(k)])];
      dst[k] = target(tri[static_cast<std::size_t>(k)]);
      x0 = std::min(x0, dst[k].x), y0 = std::min(y0, dst[k].y);
      x1 = std::max(x1, dst[k].x), y1 = std::max(y1, dst[k].y);
    }
    if (std::abs(Area2(dst[0], dst[1], dst[2])) < 1e-6) continue;  // collapsed: nothing to fill
    const cv::Rect box = cv::Rect(cv::Point(static_cast<int>(std::floor(x0)), static_cast<int>(std::floor(y0))),
                                  cv::Point(static_cast<int>(std::ceil(x1)) + 1,
                                            static_cast<int>(std::ceil(y1)) + 1)) & image;
    if (box.empty()) continue;
    cv::Point2f local[3];
    cv::Point fill[3];
    for (int k = 0; k < 3; ++k) {
      local[k] = dst[k] - cv::Point2f(static_cast<float>(box.x), static_cast<float>(box.y));
      fill[k] = cv::Point(static_cast<int>(std::lround(local[k].x * 16)),
                          static_cast<int>(std::lround(local[k].y * 16)));
    }
    // Output pixel (local) -> reference pixel: the inverse map warpAffine samples through.
    const cv::Mat m = cv::getAffineTransform(local, src);
    cv::warpAffine(reference_, patch, m, box.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                   cv::BORDER_REPLICATE);
    mask.create(box.size(), CV_8UC1);
    mask.setTo(0);
    cv::fillConvexPoly(mask, fill, 3, cv::Scalar(255), cv::LINE_8, 4);
    patch.copyTo(out(box), mask);
  }
}

cv::Mat FaceWarper::Warp(std::span<const cv::Point2f> points) const {
  cv::Mat out, patch, mask;
  Warp(points, out, patch, mask);
  return out;
}

}  // namespace vox::render

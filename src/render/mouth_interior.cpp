// Painting the opened mouth's interior over a warped photo.
#include "render/mouth_interior.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "render/subpixel.h"

namespace vox::render {

void MouthInteriorOptions::Validate() const {
  if (!(opacity >= 0 && opacity <= 1)) FailOption("mouth interior: opacity {} not in [0, 1]", opacity);
  if (!(min_sample_area >= 0)) FailOption("mouth interior: sample area must be >= 0");
}

double PolygonArea(std::span<const cv::Point2f> ring) {
  double a = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const cv::Point2f& p = ring[i];
    const cv::Point2f& q = ring[(i + 1) % ring.size()];
    a += static_cast<double>(p.x) * q.y - static_cast<double>(q.x) * p.y;
  }
  return std::abs(a) / 2;
}

namespace {

// Sub-pixel polygon vertices for cv::fillPoly.
std::vector<cv::Point> Fixed(std::span<const cv::Point2f> ring) {
  std::vector<cv::Point> out;
  for (const cv::Point2f& p : ring) out.push_back(ToSubpixel(p));
  return out;
}

}  // namespace

MouthInterior::MouthInterior(const cv::Mat& reference, std::span<const cv::Point2f> ring,
                             const MouthInteriorOptions& o)
    : colour_(o.default_colour), opacity_(o.opacity) {
  o.Validate();
  if (reference.empty() || reference.type() != CV_8UC3)
    Fail("mouth interior: the reference must be 8-bit BGR");
  if (ring.size() < 3) Fail("mouth interior: the inner lip contour needs at least 3 points");
  for (const cv::Point2f& p : ring)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) Fail("mouth interior: a contour point is not finite");
  reference_area_ = PolygonArea(ring);
  if (reference_area_ < o.min_sample_area) return;
  cv::Mat mask = cv::Mat::zeros(reference.size(), CV_8UC1);
  const std::vector<cv::Point> poly = Fixed(ring);
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(255), cv::LINE_8, kSubpixelShift);
  std::vector<std::pair<int, cv::Vec3b>> inside;
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x)
      if (mask.at<uint8_t>(y, x)) {
        const cv::Vec3b c = reference.at<cv::Vec3b>(y, x);
        inside.emplace_back(c[0] + c[1] + c[2], c);
      }
  if (inside.size() < 4) return;
  // The darker half: the shadowed inside, not the lip edge or teeth the contour grazes.
  std::sort(inside.begin(), inside.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  cv::Scalar sum(0, 0, 0);
  const std::size_t half = inside.size() / 2;
  for (std::size_t i = 0; i < half; ++i)
    for (int c = 0; c < 3; ++c) sum[c] += inside[i].second[c];
  const cv::Scalar sampled = sum / static_cast<double>(half);
  // Only a dark sample is an inside; a closed mouth's "interior" is lip.
  const double luma = 0.114 * sampled[0] + 0.587 * sampled[1] + 0.299 * sampled[2];
  if (luma < o.max_sample_luma) colour_ = sampled;
}

void MouthInterior::Draw(std::span<const cv::Point2f> ring, cv::Mat& frame, cv::Mat& scratch) const {
  VOX_ASSERT(frame.type() == CV_8UC3);
  for (const cv::Point2f& p : ring)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) Fail("mouth interior: a contour point is not finite");
  // The reference's own opening already shows its interior; paint only a wider one, fading in
  // over the first few px² so the mouth does not flicker between painted and not.
  const double extra = PolygonArea(ring) - reference_area_;
  if (extra <= 0) return;
  const double alpha = opacity_ * std::min(1.0, extra / 8.0);
  const std::vector<cv::Point> poly = Fixed(ring);
  const cv::Rect box = cv::boundingRect(poly);
  const cv::Rect px(box.x >> kSubpixelShift, box.y >> kSubpixelShift, (box.width >> kSubpixelShift) + 3,
                    (box.height >> kSubpixelShift) + 3);  // >>: floors off-frame (negative) corners
  const cv::Rect roi = px & cv::Rect(0, 0, frame.cols, frame.rows);
  if (roi.empty()) return;
  frame(roi).copyTo(scratch);
  std::vector<cv::Point> local;
  for (const cv::Point& p : poly) local.emplace_back(p.x - roi.x * kSubpixelScale, p.y - roi.y * kSubpixelScale);
  cv::fillPoly(scratch, std::vector<std::vector<cv::Point>>{local}, colour_, cv::LINE_AA, kSubpixelShift);
  cv::addWeighted(scratch, alpha, frame(roi), 1 - alpha, 0, frame(roi));
}

}  // namespace vox::render

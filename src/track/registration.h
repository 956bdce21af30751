// Head motion as a 2-D similarity transform, estimated from the points that move with the skull
// (eye corners, nose), so facial motion can be reported in a head-fixed frame (issue 4 item 4;
// TR-98-20 §2.1 asked subjects to "reduce head motions", we remove what is left).
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace vox::track {

// p' = scale * R(angle) * p + (tx, ty).
struct Similarity {
  double scale = 1;
  double angle = 0;  // radians, counter-clockwise in image axes (x right, y down)
  double tx = 0;
  double ty = 0;

  cv::Point2d Apply(const cv::Point2d& p) const;
  // Rotation and scale only: maps an offset between two points.
  cv::Point2d ApplyLinear(const cv::Point2d& d) const;
  cv::Point2d ApplyInverse(const cv::Point2d& p) const;
};

// Weighted least-squares similarity taking `from[i]` onto `to[i]` (Umeyama 1991, 2-D closed
// form). Weights <= 0 drop a point. With fewer than two usable points (or all coincident) it
// returns `fallback`, so a face whose stable points are all lost keeps its last pose.
Similarity FitSimilarity(const std::vector<cv::Point2d>& from, const std::vector<cv::Point2d>& to,
                         const std::vector<double>& weights, const Similarity& fallback);

}  // namespace vox::track

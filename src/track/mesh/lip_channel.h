// A colour channel in which the lips stand out from the skin, for the mesh's lip points only.
// In gray levels the outer lip edges nearly vanish (docs/tracking.md: skin ≈ 118, lip ≈ 123 on
// GRID bbaf2n), so gray lip patches lock onto the dark line between the lips and read about a
// tenth of the opening. Lips are redder than skin at any brightness, so a chroma channel shows
// the whole lip band, outer and inner edges alike. TR-98-20 §2.1 got its texture from the
// subjects ("we marked low-texture facial areas"); for the lips this channel plays that part.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "track/mesh/ssd_patch.h"

namespace vox::track {

enum class LipChannel {
  kGray,      // off: the lip points track gray, like every other point
  kRedGreen,  // R/G ratio (skin ≈ 1.35, lips ≈ 1.85 on GRID s1)
  kChromaR,   // normalised red r = R / (R + G + B)
  kLabA,      // CIE L*a*b* a* (red-green opponent, perceptually scaled)
};

// "gray", "rg", "r", "lab-a" (for logs and options files); throws vox::Error on other names.
const char* LipChannelName(LipChannel c);
LipChannel ParseLipChannel(const std::string& name);

// True for the points the lip channel is for: names starting "mouth_" or "lip_" (the 26-point
// template's corners and lip points, and the 68-point set's outer and inner lip contours).
bool IsLipPoint(const std::string& name);

// Writes channel `c` of 8-bit BGR `bgr` over `roi` into `out` (CV_32F, roi.size()), scaled so
// that on GRID s1 skin is about 100 and lips 160 (measured inside and around the dlib lip
// contour on 13 clips), on the 0-255 scale of gray: the lip patches' residual clip, σ and
// texture scale are in these levels (mesh_tracker.h).
void ComputeLipChannel(const cv::Mat& bgr, const cv::Rect& roi, LipChannel c, cv::Mat* out);

// One frame's lip channel around the mouth, as a pyramid like the gray one. The region keeps
// one size over a video (set by Reset), so its buffers are reused from frame to frame; it
// follows the lip points, its origin on a multiple of 2^(levels-1) so that every level's
// pixels sit where the full frame's pyramid has them.
class LipChannelPyramid {
 public:
  // Sizes the region: the lip points' bounding box grown by `margin` px on every side, at most
  // the frame.
  void Reset(cv::Size frame, const std::vector<cv::Point2d>& lip_points, double margin, int levels);
  // Centres the region on the lip points' bounding box and rebuilds the channel's pyramid.
  void Build(const cv::Mat& bgr, LipChannel c, const std::vector<cv::Point2d>& lip_points);
  // Level l's image, and where a full-resolution point lies in it.
  const cv::Mat& level(int l) const { return pyr_.levels[l]; }
  cv::Point2d ToLevel(cv::Point2d p, int l) const { return (p - origin_) / double(1 << l); }
  const cv::Rect& roi() const { return roi_; }

 private:
  cv::Size frame_;
  int levels_ = 1;
  cv::Point2d origin_;
  cv::Rect roi_;
  cv::Mat base_;
  Pyramid pyr_;
};

}  // namespace vox::track

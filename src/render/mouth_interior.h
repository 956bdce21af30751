// The mouth's interior for a warped photo (TR-98-20 §2.4's "warp a 2D face image"): a photo
// warp can only stretch what the reference frame shows, and a closed reference mouth holds no
// inside, so a lip parting would read as thicker lips. Given the inner lip contour, this paints
// the part of the mouth opened beyond the reference's with the colour of a mouth's inside.
#pragma once

#include <span>
#include <vector>

#include <opencv2/core.hpp>

namespace vox::render {

struct MouthInteriorOptions {
  // Used when the reference mouth is too closed to sample (under `min_sample_area` px²): a dark
  // red-brown, the shadowed inside of a mouth under frontal light (BGR).
  cv::Scalar default_colour{38, 30, 64};
  double min_sample_area = 12;
  // A sample brighter than this (luma, 0-255) is lip or teeth, not the inside: the default is used.
  double max_sample_luma = 70;
  // Opacity of the painted interior: a little of the stretched lip texture shows through, as the
  // tongue and teeth do.
  double opacity = 0.85;
  void Validate() const;
};

class MouthInterior {
 public:
  // `reference` 8-bit BGR; `ring` the inner lip contour in it, in order round the mouth (at
  // least 3 points). The colour is the darker half of the reference's own interior where it is
  // open enough and dark, else the default. Throws vox::Error on bad arguments.
  MouthInterior(const cv::Mat& reference, std::span<const cv::Point2f> ring, const MouthInteriorOptions& options = {});

  // Paints the interior of the warped contour `ring` into `frame` where the mouth is open beyond
  // the reference (nothing when its area is not larger). `scratch` is reused.
  void Draw(std::span<const cv::Point2f> ring, cv::Mat& frame, cv::Mat& scratch) const;

  const cv::Scalar& colour() const { return colour_; }

 private:
  cv::Scalar colour_;
  double reference_area_ = 0;
  double opacity_ = 0.85;
};

// Area of a polygon (shoelace), px².
double PolygonArea(std::span<const cv::Point2f> ring);

}  // namespace vox::render

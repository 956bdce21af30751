// The images the mesh's patches sample each frame, and each patch's SSD scales: every point on
// the gray pyramid, except the lip points (lip_channel.h), which track the lip channel's
// pyramid around the mouth when the source has colour. Internal to mesh_tracker.cpp.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "track/face_template.h"
#include "track/mesh/lip_channel.h"
#include "track/mesh/mesh_tracker.h"
#include "track/mesh/ssd_patch.h"

namespace vox::track {

// One point's patch: its image and the scales that turn its SSD into a data term.
struct PatchScales {
  bool lip = false;  // tracks the lip channel
  int radius = 8;
  double info = 0;   // 1 / (n σ²): per-pixel residual variance σ² summed over the n pixels
  double clip = 35, texture_half = 4, ncc_zero = 0.3, ncc_full = 0.8;
  // The data term's weight from the patch's NCC with its template (0 below ncc_zero, 1 above ncc_full).
  double NccWeight(double ncc) const;
};

class MeshImages {
 public:
  MeshImages(const FaceTemplate& face, const TrackOptions& o);
  // Whether Build needs the colour frame (some point can track the lip channel).
  bool wants_colour() const { return !lips_.empty(); }
  // On the template frame: sets every point's scales, the lip points on the lip channel when
  // `bgr` is non-empty, on gray otherwise (gray-only sources); sizes the mouth region.
  void Start(const std::string& name, const cv::Mat& bgr, const std::vector<cv::Point2d>& points);
  // Each frame: the gray pyramid, and the lip channel's around the lip points' `points`.
  void Build(const std::string& name, int frame, const cv::Mat& gray, const cv::Mat& bgr,
             const std::vector<cv::Point2d>& points);
  const PatchScales& scales(int i) const { return scales_[i]; }
  int max_radius() const;
  // Point i's image at level l, and where full-resolution `p` lies in it.
  const cv::Mat& Image(int i, int l) const { return scales_[i].lip ? lip_.level(l) : gray_.levels[l]; }
  cv::Point2d At(int i, cv::Point2d p, int l) const {
    return scales_[i].lip ? lip_.ToLevel(p, l) : p / double(1 << l);
  }

 private:
  const std::vector<cv::Point2d>& LipPoints(const std::vector<cv::Point2d>& p);

  const TrackOptions& o_;
  std::vector<int> lips_;  // the points the lip channel is for (none when it is off)
  bool colour_ = false;    // this source has colour: those points track the lip channel
  std::vector<PatchScales> scales_;
  std::vector<cv::Point2d> lip_points_;  // scratch
  Pyramid gray_;
  LipChannelPyramid lip_;
};

}  // namespace vox::track

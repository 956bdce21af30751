// Per-frame images of the mesh's patches: gray for all, the lip channel for the lip points.
#include "track/mesh/mesh_images.h"

#include <algorithm>

#include "core/error.h"
#include "core/log.h"

namespace vox::track {

double PatchScales::NccWeight(double ncc) const {
  return std::clamp((ncc - ncc_zero) / (ncc_full - ncc_zero), 0.0, 1.0);
}

MeshImages::MeshImages(const FaceTemplate& face, const TrackOptions& o) : o_(o), scales_(face.size()) {
  for (int i = 0; i < face.size(); ++i)
    if (o.lip_channel != LipChannel::kGray && IsLipPoint(face.points[i].name)) lips_.push_back(i);
}

int MeshImages::max_radius() const { return std::max(o_.patch_radius, o_.lip_patch_radius); }

void MeshImages::Start(const std::string& name, const cv::Mat& bgr, const std::vector<cv::Point2d>& points) {
  colour_ = !lips_.empty() && !bgr.empty();
  if (!lips_.empty() && !colour_) LogDebug("track: {}: gray frames only, the lip points track gray", name);
  const auto scales = [](bool lip, int radius, double sigma, double clip, double texture_half, double ncc_zero,
                          double ncc_full) {
    return PatchScales{lip, radius, 1.0 / ((2 * radius + 1) * (2 * radius + 1) * sigma * sigma), clip,
                       texture_half, ncc_zero, ncc_full};
  };
  for (PatchScales& s : scales_)
    s = scales(false, o_.patch_radius, o_.intensity_sigma, o_.residual_clip, o_.texture_half, o_.ncc_zero,
               o_.ncc_full);
  if (!colour_) return;
  for (int i : lips_)
    scales_[i] = scales(true, o_.lip_patch_radius, o_.lip_intensity_sigma, o_.lip_residual_clip,
                        o_.lip_texture_half, o_.lip_ncc_zero, o_.lip_ncc_full);
  // Room around the lip points for their coarsest patches (radius + a pixel for the bilinear
  // taps and one for pyrDown's border reach, 25 % for the head's rotation and scale) and for
  // 12 px of motion since the frame the region was placed on.
  const double margin = 1.25 * (o_.lip_patch_radius + 2) * double(1 << (o_.pyramid_levels - 1)) + 12;
  lip_.Reset(bgr.size(), LipPoints(points), margin, o_.pyramid_levels);
}

void MeshImages::Build(const std::string& name, int frame, const cv::Mat& gray, const cv::Mat& bgr,
                       const std::vector<cv::Point2d>& points) {
  BuildPyramid(gray, o_.pyramid_levels, &gray_);
  if (!colour_) return;
  if (bgr.size() != gray.size()) Fail("{}: frame {} has no colour image", name, frame);
  lip_.Build(bgr, o_.lip_channel, LipPoints(points));
}

const std::vector<cv::Point2d>& MeshImages::LipPoints(const std::vector<cv::Point2d>& p) {
  lip_points_.clear();
  for (int i : lips_) lip_points_.push_back(p[i]);
  return lip_points_;
}

}  // namespace vox::track

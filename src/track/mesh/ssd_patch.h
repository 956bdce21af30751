// One XVision-style SSD tracker on a square template patch (Hager & Toyama 1998; Hager &
// Belhumeur 1998; algorithms.md §7.1), translation only. The template's gradients, and with
// them the Gauss-Newton normal matrix H = Σ∇T∇Tᵀ, are computed once ("constant Jacobian",
// the inverse-compositional form), so a step per frame costs one bilinear warp of the patch.
// Coarse-to-fine: a patch model per pyramid level, like XVPyramidStepper.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace vox::track {

// Gaussian image pyramid of 32-bit float images; level 0 is the frame smoothed by a 3x3
// Gaussian (XVision smooths with Box3x3 for the same reason: derivative noise).
struct Pyramid {
  std::vector<cv::Mat> levels;
};
// Rebuilds `pyr` in place from an 8-bit gray frame, or a one-channel float image on the same
// 0-255 scale (the lip channel, lip_channel.h); reuses its buffers between frames.
void BuildPyramid(const cv::Mat& image, int levels, Pyramid* pyr);

// Template of one point at one pyramid level, mean-removed so that a brightness offset does
// not move the tracker (the role of XVision's `target` column).
struct PatchModel {
  int radius = 0;
  std::vector<float> t, gx, gy;  // (2r+1)² values, row-major
  double h11 = 0, h12 = 0, h22 = 0;  // H = Σ g gᵀ
  double t_energy = 0;               // Σ t², for normalised cross-correlation
  int n() const { return (2 * radius + 1) * (2 * radius + 1); }
  // Smallest eigenvalue of H / n: the patch's texture in (gray levels / px)².
  double MinEigenPerPixel() const;
};

// Builds the model from `img` around `centre` (that level's pixel coordinates).
PatchModel MakePatchModel(const cv::Mat& img, cv::Point2d centre, int radius);

// What one Gauss-Newton step sees at the current position.
struct PatchFit {
  double bx = 0, by = 0;  // b = Σ ∇T (T − I_w), the right-hand side of H δ = b
  double ncc = 0;         // normalised cross-correlation of the warped patch with the template
  double inside = 0;      // fraction of the patch inside the image (1 = wholly inside)
};

// Samples the image at `centre` + warp · (patch offset) (bilinear; with the identity warp a
// translation moves every sample by the same sub-pixel fraction, so the four weights are
// shared) and linearises the SSD. `warp` is the head's rotation and scale since the template
// frame, so the template turns and grows with the face; bx, by are then in template axes and
// the image-space system is A⁻ᵀ H A⁻¹ δ = A⁻ᵀ b. Residuals beyond ±clip gray levels are clipped
// (XVision's check_outliers, threshold 35). `scratch` must hold n floats.
PatchFit Linearise(const cv::Mat& img, cv::Point2d centre, const PatchModel& model, double clip,
                   const cv::Matx22d& warp, float* scratch);

}  // namespace vox::track

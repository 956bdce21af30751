// A drawn, textured face with known landmarks, and known smooth warps of any face image, so the
// tracker can be checked against ground truth (issue 4 acceptance: known motion). A test fixture,
// not library code: the track tests and bench/bench_track.cpp (which compares trackers on the
// same sequence) link it from tests/support (vox_test_support); users of vox::track never need it.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "track/face_template.h"
#include "track/registration.h"

namespace vox::track {

struct SyntheticFace {
  cv::Mat bgr;                       // 8-bit colour image
  std::vector<cv::Point2d> points;   // the template's points where they were drawn
  cv::Rect2d box;                    // the face box the template was placed in
};

// Skin-toned ellipse with fine noise texture, dark brows, eyes, nostrils and lip line drawn at
// the template's positions inside `box`, on a textured background. Deterministic in `seed`.
SyntheticFace DrawSyntheticFace(cv::Size size, const cv::Rect2d& box, uint64_t seed);

// A known deformation: first the jaw drops by `mouth_open` pixels below the lip line (a smooth
// local field), then the whole face moves by the similarity `head`.
struct FaceWarp {
  Similarity head;
  double mouth_open = 0;
};

// Where the jaw-drop field acts, from the template points of the unwarped face.
struct MouthField {
  double lip_line_y = 0;  // rows below this move down
  double centre_x = 0;
  double sigma_x = 1;     // horizontal falloff of the drop
  double edge = 2;        // transition height at the lip line, pixels
};
MouthField MouthFieldFor(const FaceTemplate& face, const std::vector<cv::Point2d>& points);

cv::Point2d WarpPoint(const FaceWarp& warp, const MouthField& field, cv::Point2d p);
// dst(x) = src(W⁻¹(x)), bilinear, border replicated.
cv::Mat WarpImage(const cv::Mat& src, const FaceWarp& warp, const MouthField& field);

// A known-motion clip: translation, rotation and scale about `centre` plus a repeated mouth
// opening, over `frames` frames starting from the identity, with Gaussian noise of `noise_sd`
// gray levels. Fills 8-bit colour frames (the warped `bgr`, each channel with its own noise of
// s.d. 1.5 noise_sd), their gray images (cv::cvtColor, which leaves noise_sd: the gray weights'
// squares sum to 0.45), and the warped ground-truth points per frame.
struct KnownMotion {
  std::vector<cv::Mat> bgr;
  std::vector<cv::Mat> gray;
  std::vector<std::vector<cv::Point2d>> truth;
  std::vector<FaceWarp> warps;
};
KnownMotion MakeKnownMotion(const cv::Mat& bgr, const std::vector<cv::Point2d>& points,
                            const FaceTemplate& face, int frames, double noise_sd, uint64_t seed);

}  // namespace vox::track

// Geometric measures of a face per frame, from its named points, that the animation controls
// (ARKit blendshapes, visemes, Rhubarb mouth shapes) are defined on. Every measure is a signed
// distance along the face's own axes, in inter-ocular distances (IOD), so it means the same on
// any face size: `lateral` runs from the image-left to the image-right outer eye corner of the
// rest face, `down` is perpendicular to it, toward the chin.
//
// Names follow the tracker's (track/ibug68.h): "_l" / "_r" are the IMAGE's left and right, i.e.
// the subject's right and left in a frontal, non-mirrored video. ARKit's "Left" is the subject's
// left, so ARKit ...Left controls read our "_r" measures (arkit.cpp).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace vox::controls {

enum class Measure {
  kOpen,           // inner-lip gap (mean of the three inner pairs; outer mid pair on 26 points)
  kWidth,          // mouth corner to corner
  kJaw,            // nose tip to chin
  kUpperLipL,      // nose base to the upper lip, image-left / right half (smaller: lip raised)
  kUpperLipR,
  kLowerLipL,      // lower lip to chin, per half (smaller: lower lip pulled down toward the chin)
  kLowerLipR,
  kUpperRoll,      // upper lip's visible thickness at the middle (smaller: rolled in)
  kLowerRoll,      // lower lip's visible thickness (smaller: rolled in, or tucked under the teeth)
  kCornerUpL,      // mouth corner above the mouth's centre (smile +, frown -)
  kCornerUpR,
  kCornerOutL,     // mouth corner out from the centre (stretch +, pucker -)
  kCornerOutR,
  kMouthShift,     // mouth centre right of the nose tip (image right)
  kJawShift,       // chin right of the nose tip
  kBrowInner,      // inner brow ends above the inner eye corners (mean of both)
  kBrowL,          // mean brow point above the eye, per side
  kBrowR,
  kBrowOuterL,     // outer brow end above the outer eye corner
  kBrowOuterR,
  kEyeOpenL,       // lid to lid
  kEyeOpenR,
  kNoseL,          // inner eye corner to nose base (smaller: sneer)
  kNoseR,
};
inline constexpr int kMeasureCount = 24;

// "open", "width", "jaw", "upper_lip_l", ... (for calibration files and messages).
const std::vector<std::string>& MeasureNames();

// Which points each measure needs, found by name once; a measure whose points are missing
// reads as 0 (undriven, available() false).
class FaceMeasurer {
 public:
  // `rest` (1 x 2P: x0, y0, x1, y1, ...) fixes the axes and the IOD: the model's mean face.
  // A point set without the outer eye corners gets the image's axes and the rest face's width
  // as its unit instead.
  FaceMeasurer(const std::vector<std::string>& point_names, const Eigen::RowVectorXd& rest);

  // T x 2P points -> T x kMeasureCount measures, IOD units.
  Eigen::MatrixXd Compute(const Eigen::MatrixXd& points) const;
  bool available(Measure m) const { return available_[static_cast<int>(m)]; }
  double iod_px() const { return iod_; }

 private:
  struct Term {
    int a, b;      // point indices: the measure adds axis . (p[b] - p[a]) * weight
    double weight;
    bool lateral;  // along `lateral` (else `down`)
  };
  std::vector<std::vector<Term>> terms_;  // per measure
  std::vector<bool> available_;
  Eigen::Vector2d lateral_, down_;
  double iod_ = 1;
};

}  // namespace vox::controls

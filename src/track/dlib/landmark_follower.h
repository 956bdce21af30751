// The per-frame state of FitLandmarks (landmark_tracker.h): the box carried from fit to fit,
// when to detect again (first frame, a cut, a lost or degraded fit, a periodic check), and the
// shape the box keeps the face in. One follower per chunk of frames.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "track/dlib/dlib_landmarks.h"
#include "track/dlib/landmark_tracker.h"
#include "track/registration.h"

namespace vox::track {

class LandmarkFollower {
 public:
  // `out` receives the counters and timings (detector runs, checks, cuts, seconds).
  LandmarkFollower(const LandmarkModel& model, const LandmarkTrackOptions& o, RawLandmarks* out)
      : model_(model), o_(o), out_(out) {}

  // The frame before the first one this follower sees (the end of the previous chunk), so a cut
  // at the chunk's first frame is still noticed.
  void SetPrevious(const cv::Mat& gray);
  // Fits frame t; false when no face was found on it.
  bool Frame(const cv::Mat& gray, std::vector<cv::Point2d>* pts, double* residual, bool* detected,
             bool* new_segment);

 private:
  bool Cut(const cv::Mat& small) const;
  bool Cut(const cv::Mat& small, const cv::Mat& prev_small) const;

  // The detection that continues the tracked face (largest overlap), else the surest one.
  const FaceBox* Nearest(const std::vector<FaceBox>& found) const;

  bool DetectFull(const cv::Mat& gray);

  void Reset(const cv::Rect2d& box);

  void FitBox(const cv::Mat& gray, std::vector<cv::Point2d>* pts);

  // The fit in its box's coordinates (box widths from its top-left corner): the shape the carried
  // boxes keep the face in, and the reference of the shape residual.
  void Normalise(const std::vector<cv::Point2d>& pts);

  Similarity ToFit(const std::vector<cv::Point2d>& pts, const std::vector<int>& idx) const;

  // RMS distance between the fit and the reference shape after the best similarity, in box widths.
  double Residual(const std::vector<cv::Point2d>& pts) const;

  // Next frame's box: the reference box moved as the head-stable points moved since the
  // detection (a similarity on eye corners and nose; rotation is left to the predictor, which
  // aligns its shape to the face itself). Unit-square coordinates are box widths on both axes,
  // so the similarity's scale is the new box width in pixels.
  void CarryBox(const std::vector<cv::Point2d>& pts);

  const LandmarkModel& model_;
  const LandmarkTrackOptions& o_;
  RawLandmarks* out_;
  cv::Rect2d box_, ref_box_;
  bool have_box_ = false, have_ref_ = false;
  std::vector<cv::Point2d> ref_;
  cv::Mat prev_small_;
  int since_check_ = 0;
  bool chunk_start_ = false;
  double face_width_ = 0;  // the last detection's box width, pixels
};

}  // namespace vox::track

// dlib's frontal-face detector and 68-point shape predictor behind one object: the measurement
// part of the `dlib` and `hybrid` tracker backends. The predictor is Kazemi & Sullivan's (2014)
// ensemble of regression trees, as trained by dlib on iBUG 300-W and shipped by Debian's
// libdlib-data; the detector is dlib's HOG + linear SVM (Dalal & Triggs 2005) frontal model.
// dlib appears only in the .cpp: this header is plain OpenCV.
#pragma once

#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

namespace vox::track {

struct LandmarkModelOptions {
  // Debian's libdlib-data installs the model here; a user may point at another copy.
  std::filesystem::path model = "/usr/share/dlib/shape_predictor_68_face_landmarks.dat";
  // Sub-pixel factor F (dlib_subpixel_view.h): the predictor sees the frame F times larger and
  // its parts are 1/F px steps. 16: known sub-pixel shifts of a GRID frame are followed within
  // 0.17 px RMS (1x: 0.64, 4x: 0.24, 64x: 0.17), at no extra cost.
  int subpixel = 16;
  // The HOG detector's window is 80x80 px: when no face is found at the frame's own size, it
  // is searched again on the frame upsampled this many times (pyramid_up), for faces down to
  // ~40 px. 0 disables the retry (cheaper on videos without faces).
  int detector_upsample = 1;
  // Load the predictor and the detector on two threads (each takes ~0.3-0.7 s to deserialise).
  bool parallel_load = true;
  void Validate() const;  // throws vox::Error
};

struct FaceBox {
  cv::Rect2d box;    // pixels, the detector's box (what the predictor was trained with)
  double score = 0;  // SVM margin; > 0 is a detection, larger is surer
};

class LandmarkModel {
 public:
  // Loads the model file and builds the detector. Throws vox::Error naming the file: missing
  // (install libdlib-data), unreadable, or not a dlib 68-point shape predictor.
  explicit LandmarkModel(const LandmarkModelOptions& options = {});
  ~LandmarkModel();
  LandmarkModel(const LandmarkModel&) = delete;
  LandmarkModel& operator=(const LandmarkModel&) = delete;

  // Frontal faces in `gray` (8-bit, 1 channel), highest score first. `roi` (empty: the whole
  // frame) restricts the search, for checking a tracked face cheaply; `upsample` false skips the
  // small-face retry (4x the cost) when the caller knows the face is large. Thread-safe.
  std::vector<FaceBox> Detect(const cv::Mat& gray, const cv::Rect& roi = {}, bool upsample = true) const;
  // The 68 iBUG points (track/ibug68.h) for the face in `box`, sub-pixel. Thread-safe.
  void Fit(const cv::Mat& gray, const cv::Rect2d& box, std::vector<cv::Point2d>* points) const;

  const LandmarkModelOptions& options() const { return options_; }
  // Seconds spent loading (predictor and detector, wall clock), for the speed report.
  double load_seconds() const { return load_seconds_; }

 private:
  struct Impl;
  LandmarkModelOptions options_;
  std::unique_ptr<Impl> impl_;
  double load_seconds_ = 0;
};

// One loaded model per distinct options, kept while any caller holds it: training and
// evaluation track many clips, and loading costs ~1 s each time.
std::shared_ptr<const LandmarkModel> SharedLandmarkModel(const LandmarkModelOptions& options);

}  // namespace vox::track

// LandmarkFollower: detection when needed, fits in the carried box.
#include "track/dlib/landmark_follower.h"

#include <chrono>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "track/ibug68.h"

namespace vox::track {

namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double Iou(const cv::Rect2d& a, const cv::Rect2d& b) {
  const double inter = (a & b).area();
  const double uni = a.area() + b.area() - inter;
  return uni > 0 ? inter / uni : 0.0;
}

}  // namespace

void LandmarkFollower::SetPrevious(const cv::Mat& gray) {
  cv::resize(gray, prev_small_, cv::Size(), 0.25, 0.25, cv::INTER_AREA);
  chunk_start_ = true;
}

bool LandmarkFollower::Frame(const cv::Mat& gray, std::vector<cv::Point2d>* pts, double* residual,
                             bool* detected, bool* new_segment) {
  cv::Mat small;
  cv::resize(gray, small, cv::Size(), 0.25, 0.25, cv::INTER_AREA);
  bool need = !have_box_;
  if (!need && Cut(small)) ++out_->cuts, need = true;
  *new_segment = need;
  const cv::Mat before = prev_small_;
  prev_small_ = small;
  if (!need && ++since_check_ >= o_.verify_interval) {
    since_check_ = 0;
    ++out_->roi_checks;
    const cv::Rect roi(
        cv::Rect2d(box_.x - 0.5 * box_.width, box_.y - 0.5 * box_.height, 2 * box_.width, 2 * box_.height));
    const auto t0 = Clock::now();
    const std::vector<FaceBox> found = model_.Detect(gray, roi);
    out_->detect_seconds += Since(t0);
    const FaceBox* best = Nearest(found);
    if (!best) {
      need = true;
    } else if (Iou(best->box, box_) < o_.verify_iou) {
      Reset(best->box);
    }
  }
  *detected = false;
  if (need) {
    if (!DetectFull(gray)) return false;
    *detected = true;
    // A chunk's first frame: a new segment only if the picture cut from the frame before.
    if (chunk_start_) *new_segment = Cut(small, before);
  }
  chunk_start_ = false;
  FitBox(gray, pts);
  *residual = Residual(*pts);
  if (!*detected && *residual > o_.max_shape_residual) {
    ++out_->degraded;
    if (!DetectFull(gray)) return false;
    *detected = true;
    FitBox(gray, pts);
    *residual = Residual(*pts);
  }
  if (*detected) Normalise(*pts);
  CarryBox(*pts);
  return true;
}

bool LandmarkFollower::Cut(const cv::Mat& small) const { return Cut(small, prev_small_); }

bool LandmarkFollower::Cut(const cv::Mat& small, const cv::Mat& prev_small) const {
  if (prev_small.empty() || prev_small.size() != small.size()) return false;
  const cv::Rect r = cv::Rect(cv::Rect2d(box_.x / 4, box_.y / 4, box_.width / 4, box_.height / 4)) &
                     cv::Rect(0, 0, small.cols, small.rows);
  if (r.area() < 4) return false;
  cv::Mat diff;
  cv::absdiff(small(r), prev_small(r), diff);
  return cv::mean(diff)[0] > o_.cut_threshold;
}

const FaceBox* LandmarkFollower::Nearest(const std::vector<FaceBox>& found) const {
  if (found.empty()) return nullptr;
  if (!have_box_) return &found.front();
  const FaceBox* best = nullptr;
  double best_iou = 0;
  for (const FaceBox& f : found)
    if (const double iou = Iou(f.box, box_); iou > best_iou) best_iou = iou, best = &f;
  return best ? best : &found.front();
}

bool LandmarkFollower::DetectFull(const cv::Mat& gray) {
  ++out_->detector_runs;
  const auto t0 = Clock::now();
  // Once the face has been seen a quarter above the detector's 80 px window, frames without a
  // face skip the upsampled retry for faces under it (4x the cost of a detection): a face
  // does not shrink by a fifth between losing and finding it again.
  const std::vector<FaceBox> found = model_.Detect(gray, {}, !(face_width_ >= 100));
  out_->detect_seconds += Since(t0);
  const FaceBox* best = Nearest(found);
  if (!best) {
    have_box_ = false;
    return false;
  }
  Reset(best->box);
  face_width_ = best->box.width;
  return true;
}

void LandmarkFollower::Reset(const cv::Rect2d& box) {
  box_ = box;
  have_box_ = true;
  have_ref_ = false;
  since_check_ = 0;
}

void LandmarkFollower::FitBox(const cv::Mat& gray, std::vector<cv::Point2d>* pts) {
  const auto t0 = Clock::now();
  model_.Fit(gray, box_, pts);
  out_->fit_seconds += Since(t0);
}

void LandmarkFollower::Normalise(const std::vector<cv::Point2d>& pts) {
  ref_.resize(pts.size());
  for (size_t k = 0; k < pts.size(); ++k)
    ref_[k] = {(pts[k].x - box_.x) / box_.width, (pts[k].y - box_.y) / box_.width};
  ref_box_ = box_;
  have_ref_ = true;
}

Similarity LandmarkFollower::ToFit(const std::vector<cv::Point2d>& pts, const std::vector<int>& idx) const {
  std::vector<cv::Point2d> from, to;
  for (int k : idx) from.push_back(ref_[k]), to.push_back(pts[k]);
  return FitSimilarity(from, to, std::vector<double>(from.size(), 1.0), {});
}

double LandmarkFollower::Residual(const std::vector<cv::Point2d>& pts) const {
  if (!have_ref_) return 0;
  std::vector<int> all(pts.size());
  for (size_t k = 0; k < all.size(); ++k) all[k] = static_cast<int>(k);
  const Similarity s = ToFit(pts, all);
  if (!(s.scale > 0)) return 1e9;
  double sq = 0;
  for (size_t k = 0; k < pts.size(); ++k) {
    const cv::Point2d d = s.ApplyInverse(pts[k]) - ref_[k];
    sq += d.dot(d);
  }
  return std::sqrt(sq / static_cast<double>(pts.size()));
}

void LandmarkFollower::CarryBox(const std::vector<cv::Point2d>& pts) {
  if (!have_ref_) return;
  const Similarity s = ToFit(pts, ibug68::StableIndices());
  if (!(s.scale > 0) || !std::isfinite(s.scale) || !std::isfinite(s.tx) || !std::isfinite(s.ty)) return;
  const double aspect = ref_box_.height / ref_box_.width;
  const cv::Point2d centre = s.Apply({0.5, 0.5 * aspect});
  const cv::Rect2d target(centre.x - 0.5 * s.scale, centre.y - 0.5 * s.scale * aspect, s.scale,
                          s.scale * aspect);
  // The fit depends on the box and the box on the fit: fed back at full gain, an ambiguous face
  // (a wide-open mouth) makes the pair alternate between two fits frame after frame. The box
  // moves only part way to where the fit puts it (o_.box_gain), which damps that loop.
  const double g = o_.box_gain;
  box_ = cv::Rect2d(box_.x + g * (target.x - box_.x), box_.y + g * (target.y - box_.y),
                    box_.width + g * (target.width - box_.width),
                    box_.height + g * (target.height - box_.height));
}

}  // namespace vox::track

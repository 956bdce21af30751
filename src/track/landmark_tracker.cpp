// Per-frame landmark fits with rare detection: box carried from fit to fit, checked by cut
// detection, shape residual and a periodic detector check around the face.
#include "track/landmark_tracker.h"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <deque>
#include <future>

#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "track/ibug68.h"
#include "track/registration.h"

namespace vox::track {

void LandmarkTrackOptions::Validate() const {
  if (verify_interval < 1) Fail("dlib tracker: verify interval must be at least 1 frame");
  if (!(verify_iou > 0 && verify_iou < 1)) Fail("dlib tracker: verify IoU must be in (0, 1)");
  if (!(max_shape_residual > 0) || !(cut_threshold > 0)) Fail("dlib tracker: thresholds must be positive");
  if (!(box_gain > 0 && box_gain <= 1)) Fail("dlib tracker: box gain must be in (0, 1]");
  if (threads < 1 || threads > 64) Fail("dlib tracker: threads {} not in [1, 64]", threads);
  if (chunk_frames < 25 || chunk_frames > 100000) Fail("dlib tracker: chunk of {} frames not in [25, 100000]", chunk_frames);
}

namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Frames per chunk: `chunk_frames`, fewer for large frames so that the chunks in flight
// (threads + 1) hold at most ~100 MB of gray images.
int ChunkFrames(const LandmarkTrackOptions& o, cv::Size size) {
  const double bytes = std::max(1.0, static_cast<double>(size.area()));
  const int by_memory = static_cast<int>(100e6 / (bytes * (o.threads + 1)));
  return std::clamp(by_memory, 25, o.chunk_frames);
}

double Iou(const cv::Rect2d& a, const cv::Rect2d& b) {
  const double inter = (a & b).area();
  const double uni = a.area() + b.area() - inter;
  return uni > 0 ? inter / uni : 0.0;
}

// The state carried from frame to frame.
class Follower {
 public:
  Follower(const LandmarkModel& model, const LandmarkTrackOptions& o, RawLandmarks* out)
      : model_(model), o_(o), out_(out) {}

  // The frame before the first one this follower sees (the end of the previous chunk), so a cut
  // at the chunk's first frame is still noticed.
  void SetPrevious(const cv::Mat& gray) {
    cv::resize(gray, prev_small_, cv::Size(), 0.25, 0.25, cv::INTER_AREA);
    chunk_start_ = true;
  }

  // Fits frame t; false when no face was found on it.
  bool Frame(const cv::Mat& gray, std::vector<cv::Point2d>* pts, double* residual, bool* detected,
             bool* new_segment) {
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
      const cv::Rect roi(cv::Rect2d(box_.x - 0.5 * box_.width, box_.y - 0.5 * box_.height, 2 * box_.width,
                                    2 * box_.height));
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

 private:
  bool Cut(const cv::Mat& small) const { return Cut(small, prev_small_); }
  bool Cut(const cv::Mat& small, const cv::Mat& prev_small) const {
    if (prev_small.empty() || prev_small.size() != small.size()) return false;
    const cv::Rect r = cv::Rect(cv::Rect2d(box_.x / 4, box_.y / 4, box_.width / 4, box_.height / 4)) &
                       cv::Rect(0, 0, small.cols, small.rows);
    if (r.area() < 4) return false;
    cv::Mat diff;
    cv::absdiff(small(r), prev_small(r), diff);
    return cv::mean(diff)[0] > o_.cut_threshold;
  }

  // The detection that continues the tracked face (largest overlap), else the surest one.
  const FaceBox* Nearest(const std::vector<FaceBox>& found) const {
    if (found.empty()) return nullptr;
    if (!have_box_) return &found.front();
    const FaceBox* best = nullptr;
    double best_iou = 0;
    for (const FaceBox& f : found)
      if (const double iou = Iou(f.box, box_); iou > best_iou) best_iou = iou, best = &f;
    return best ? best : &found.front();
  }

  bool DetectFull(const cv::Mat& gray) {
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

  void Reset(const cv::Rect2d& box) {
    box_ = box;
    have_box_ = true;
    have_ref_ = false;
    since_check_ = 0;
  }

  void FitBox(const cv::Mat& gray, std::vector<cv::Point2d>* pts) {
    const auto t0 = Clock::now();
    model_.Fit(gray, box_, pts);
    out_->fit_seconds += Since(t0);
  }

  // The fit in its box's coordinates (box widths from its top-left corner): the shape the carried
  // boxes keep the face in, and the reference of the shape residual.
  void Normalise(const std::vector<cv::Point2d>& pts) {
    ref_.resize(pts.size());
    for (size_t k = 0; k < pts.size(); ++k)
      ref_[k] = {(pts[k].x - box_.x) / box_.width, (pts[k].y - box_.y) / box_.width};
    ref_box_ = box_;
    have_ref_ = true;
  }

  Similarity ToFit(const std::vector<cv::Point2d>& pts, const std::vector<int>& idx) const {
    std::vector<cv::Point2d> from, to;
    for (int k : idx) from.push_back(ref_[k]), to.push_back(pts[k]);
    return FitSimilarity(from, to, std::vector<double>(from.size(), 1.0), {});
  }

  // RMS distance between the fit and the reference shape after the best similarity, in box widths.
  double Residual(const std::vector<cv::Point2d>& pts) const {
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

  // Next frame's box: the reference box moved as the head-stable points moved since the
  // detection (a similarity on eye corners and nose; rotation is left to the predictor, which
  // aligns its shape to the face itself). Unit-square coordinates are box widths on both axes,
  // so the similarity's scale is the new box width in pixels.
  void CarryBox(const std::vector<cv::Point2d>& pts) {
    if (!have_ref_) return;
    const Similarity s = ToFit(pts, ibug68::StableIndices());
    if (!(s.scale > 0) || !std::isfinite(s.scale) || !std::isfinite(s.tx) || !std::isfinite(s.ty)) return;
    const double aspect = ref_box_.height / ref_box_.width;
    const cv::Point2d centre = s.Apply({0.5, 0.5 * aspect});
    const cv::Rect2d target(centre.x - 0.5 * s.scale, centre.y - 0.5 * s.scale * aspect, s.scale, s.scale * aspect);
    // The fit depends on the box and the box on the fit: fed back at full gain, an ambiguous face
    // (a wide-open mouth) makes the pair alternate between two fits frame after frame. The box
    // moves only part way to where the fit puts it (o_.box_gain), which damps that loop.
    const double g = o_.box_gain;
    box_ = cv::Rect2d(box_.x + g * (target.x - box_.x), box_.y + g * (target.y - box_.y),
                      box_.width + g * (target.width - box_.width), box_.height + g * (target.height - box_.height));
  }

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


// One chunk's fits, merged in order by FitLandmarks.
struct Chunk {
  std::vector<cv::Mat> frames;
  std::vector<double> times;
  cv::Mat previous;  // the frame before the chunk (empty for the first chunk)
  std::vector<std::vector<cv::Point2d>> fits;
  std::vector<double> residual;
  std::vector<uint8_t> found, detected, segment;
  RawLandmarks counts;  // only the counters and timings are used
};

void FitChunk(const LandmarkModel& model, const LandmarkTrackOptions& o, Chunk* c) {
  Follower follow(model, o, &c->counts);
  if (!c->previous.empty()) follow.SetPrevious(c->previous);
  std::vector<cv::Point2d> pts;
  for (const cv::Mat& gray : c->frames) {
    double res = 0;
    bool detected = false, segment = false;
    const bool ok = follow.Frame(gray, &pts, &res, &detected, &segment);
    c->found.push_back(ok ? 1 : 0);
    c->detected.push_back(detected ? 1 : 0);
    c->segment.push_back(ok && segment ? 1 : 0);
    c->residual.push_back(ok ? res : 0.0);
    c->fits.push_back(ok ? pts : std::vector<cv::Point2d>{});
  }
  c->frames.clear();
  c->previous.release();
}

void Merge(Chunk& c, RawLandmarks* out, std::vector<std::vector<cv::Point2d>>* fits) {
  for (size_t i = 0; i < c.found.size(); ++i) {
    // The first frame of a chunk is detected afresh; it starts a new segment only when the
    // frame before had no face or the picture cut (Follower reports the cut).
    const bool after_gap = !out->found.empty() && !out->found.back();
    const bool first_overall = out->found.empty() || std::find(out->found.begin(), out->found.end(), 1) == out->found.end();
    uint8_t seg = c.segment[i];
    if (c.found[i] && (after_gap || first_overall)) seg = 1;
    out->segment_start.push_back(seg);
    out->found.push_back(c.found[i]);
    out->detected.push_back(c.detected[i]);
    out->time_s.push_back(c.times[i]);
    out->residual.conservativeResize(out->residual.size() + 1);
    out->residual(out->residual.size() - 1) = c.residual[i];
    fits->push_back(std::move(c.fits[i]));
  }
  out->detector_runs += c.counts.detector_runs;
  out->roi_checks += c.counts.roi_checks;
  out->cuts += c.counts.cuts;
  out->degraded += c.counts.degraded;
  out->fit_seconds += c.counts.fit_seconds;
  out->detect_seconds += c.counts.detect_seconds;
}

}  // namespace

RawLandmarks FitLandmarks(FrameSource& source, const LandmarkModel& model, const LandmarkTrackOptions& o) {
  o.Validate();
  source.Rewind();
  RawLandmarks out;
  out.fps = source.fps();
  std::vector<std::vector<cv::Point2d>> fits;
  // Chunks of frames are fitted independently (each starts with a detection), on up to
  // `threads` workers while this thread decodes the next; the chunking does not depend on the
  // thread count, so one thread and many give the same fits.
  std::deque<std::future<Chunk>> pending;
  auto finish_oldest = [&] {
    Chunk c = pending.front().get();
    pending.pop_front();
    Merge(c, &out, &fits);
  };
  auto submit = [&](Chunk&& c) {
    if (o.threads < 2) {
      FitChunk(model, o, &c);
      Merge(c, &out, &fits);
      return;
    }
    while (static_cast<int>(pending.size()) >= o.threads) finish_oldest();
    pending.push_back(std::async(std::launch::async, [&model, &o, c = std::move(c)]() mutable {
      FitChunk(model, o, &c);
      return std::move(c);
    }));
  };
  Chunk chunk;
  cv::Mat gray, last;
  double time = 0;
  int index = 0;
  int chunk_frames = 0;
  while (source.Next(&gray, &time)) {
    if (gray.type() != CV_8UC1 || gray.empty()) Fail("{}: frame {} is not an 8-bit gray image", source.name(), index);
    if (chunk_frames == 0) chunk_frames = ChunkFrames(o, gray.size());
    chunk.frames.push_back(gray.clone());
    chunk.times.push_back(time);
    ++index;
    if (static_cast<int>(chunk.frames.size()) == chunk_frames) {
      last = chunk.frames.back();
      submit(std::move(chunk));
      chunk = Chunk{};
      chunk.previous = last;
    }
  }
  if (!chunk.frames.empty()) submit(std::move(chunk));
  while (!pending.empty()) finish_oldest();
  const int t_count = out.frames();
  if (t_count == 0) Fail("{}: video has no frames", source.name());
  out.x.setZero(t_count, ibug68::kPoints);
  out.y.setZero(t_count, ibug68::kPoints);
  // Frames without a fit hold the nearest earlier fit (or the first one), so the matrices are
  // finite everywhere; found = 0 tells the smoother not to trust them.
  int last_fit = -1;
  for (int t = 0; t < t_count && last_fit < 0; ++t)
    if (out.found[t]) last_fit = t;
  for (int t = 0; t < t_count; ++t) {
    if (out.found[t]) last_fit = t;
    if (last_fit < 0) continue;
    for (int k = 0; k < ibug68::kPoints; ++k) out.x(t, k) = fits[last_fit][k].x, out.y(t, k) = fits[last_fit][k].y;
  }
  return out;
}

}  // namespace vox::track

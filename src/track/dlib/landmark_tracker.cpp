// Per-frame landmark fits with rare detection: box carried from fit to fit, checked by cut
// detection, shape residual and a periodic detector check around the face.
#include "track/dlib/landmark_tracker.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <future>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "track/ibug68.h"
#include "track/dlib/landmark_follower.h"
#include "track/registration.h"

namespace vox::track {

void LandmarkTrackOptions::Validate() const {
  if (verify_interval < 1) FailOption("dlib tracker: verify interval must be at least 1 frame");
  if (!(verify_iou > 0 && verify_iou < 1)) FailOption("dlib tracker: verify IoU must be in (0, 1)");
  if (!(max_shape_residual > 0) || !(cut_threshold > 0)) FailOption("dlib tracker: thresholds must be positive");
  if (!(box_gain > 0 && box_gain <= 1)) FailOption("dlib tracker: box gain must be in (0, 1]");
  if (threads < 1 || threads > 64) FailOption("dlib tracker: threads {} not in [1, 64]", threads);
  if (chunk_frames < 25 || chunk_frames > 100000)
    FailOption("dlib tracker: chunk of {} frames not in [25, 100000]", chunk_frames);
}

namespace {

// Frames per chunk: `chunk_frames`, fewer for large frames so that the chunks in flight
// (threads + 1) hold at most ~100 MB of gray images.
int ChunkFrames(const LandmarkTrackOptions& o, cv::Size size) {
  const double bytes = std::max(1.0, static_cast<double>(size.area()));
  const int by_memory = static_cast<int>(100e6 / (bytes * (o.threads + 1)));
  return std::clamp(by_memory, 25, o.chunk_frames);
}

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
  LandmarkFollower follow(model, o, &c->counts);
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
    const bool first_overall =
        out->found.empty() || std::find(out->found.begin(), out->found.end(), 1) == out->found.end();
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
    if (gray.type() != CV_8UC1 || gray.empty())
      Fail("{}: frame {} is not an 8-bit gray image", source.name(), index);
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
    for (int k = 0; k < ibug68::kPoints; ++k)
      out.x(t, k) = fits[last_fit][k].x, out.y(t, k) = fits[last_fit][k].y;
  }
  return out;
}

}  // namespace vox::track

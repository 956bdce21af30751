// Raw landmark fits -> smoothed, confident, registered Tracks. Head motion and facial motion
// have different dynamics (a slow rigid drift against lips that accelerate by pixels per frame),
// so they are smoothed apart: the head pose (a similarity on the skull-fixed points) as four
// series, and every point in the head-fixed frame; the image positions are their composition.
#include "track/dlib/landmark_tracks.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/error.h"
#include "core/log.h"
#include "track/ibug68.h"
#include "track/registration.h"

namespace vox::track {

double MedianIod(const RawLandmarks& raw) {
  std::vector<double> iod;
  for (int t = 0; t < raw.frames(); ++t)
    if (raw.found[t])
      iod.push_back(std::hypot(raw.x(t, ibug68::kEyeRightOuter) - raw.x(t, ibug68::kEyeLeftOuter),
                               raw.y(t, ibug68::kEyeRightOuter) - raw.y(t, ibug68::kEyeLeftOuter)));
  if (iod.empty()) return 0;
  std::nth_element(iod.begin(), iod.begin() + iod.size() / 2, iod.end());
  return iod[iod.size() / 2];
}

namespace {

// A pose as four series in pixels: where the reference centroid of the stable points went, and
// log scale and angle times the IOD (the displacement they cause one IOD away), so one grid of
// noise levels fits all four.
struct PoseSeries {
  Eigen::MatrixXd a, b;  // T x 2: (cx, cy) and (iod log s, iod angle)
};

PoseSeries ToSeries(const std::vector<Similarity>& poses, cv::Point2d centre, double iod) {
  const int n = static_cast<int>(poses.size());
  PoseSeries s{Eigen::MatrixXd(n, 2), Eigen::MatrixXd(n, 2)};
  for (int t = 0; t < n; ++t) {
    const cv::Point2d c = poses[t].Apply(centre);
    s.a(t, 0) = c.x, s.a(t, 1) = c.y;
    s.b(t, 0) = iod * std::log(poses[t].scale), s.b(t, 1) = iod * poses[t].angle;
  }
  return s;
}

Similarity FromSeries(const PoseSeries& s, int t, cv::Point2d centre, double iod) {
  Similarity p;
  p.scale = std::exp(s.b(t, 0) / iod);
  p.angle = s.b(t, 1) / iod;
  const cv::Point2d moved = p.ApplyLinear(centre);
  p.tx = s.a(t, 0) - moved.x;
  p.ty = s.a(t, 1) - moved.y;
  return p;
}

// Below this share of frames with a face, a clip is refused (see LandmarkTracks).
constexpr double kMinFaceFraction = 0.75;

}  // namespace

Tracks LandmarkTracks(const RawLandmarks& raw, const SmootherOptions& options, bool smooth,
                      const std::string& video) {
  const int t_count = raw.frames(), k_count = ibug68::kPoints;
  const int found = static_cast<int>(std::count(raw.found.begin(), raw.found.end(), 1));
  if (found == 0) Fail("{}: no face found in any of its {} frames", video, t_count);
  // A clip the face leaves for long is not a face speaking: smoothing would invent the missing
  // part, and training would learn it (docs/limits.md).
  if (found < kMinFaceFraction * t_count) {
    int gap = 0, longest = 0, longest_end = 0;
    for (int t = 0; t < t_count; ++t) {
      gap = raw.found[t] ? 0 : gap + 1;
      if (gap > longest) longest = gap, longest_end = t;
    }
    Fail("{}: no face in {} of its {} frames (the longest gap: frames {}-{}); a clip needs the face in at "
         "least {:.0f} % of its frames",
         video, t_count - found, t_count, longest_end - longest + 1, longest_end, 100 * kMinFaceFraction);
  }
  if (found < t_count)
    LogInfo("track: {}: no face in {} of {} frames; their points are carried over with confidence 0", video,
            t_count - found, t_count);
  const double iod = MedianIod(raw);
  if (!(iod > 1)) Fail("{}: the face found is under 2 px wide", video);
  const auto start = std::chrono::steady_clock::now();
  Tracks tr;
  tr.names = ibug68::Names();
  tr.edges = ibug68::Edges();
  tr.fps = raw.fps;
  tr.Resize(t_count, k_count);
  tr.time_s = raw.time_s;

  // Raw head poses: the stable points of the first frame with a face onto each frame's.
  const std::vector<int>& stable = ibug68::StableIndices();
  const int ref = static_cast<int>(std::find(raw.found.begin(), raw.found.end(), 1) - raw.found.begin());
  std::vector<cv::Point2d> from, to(stable.size());
  cv::Point2d centre(0, 0);
  for (int k : stable) from.emplace_back(raw.x(ref, k), raw.y(ref, k)), centre += from.back();
  centre /= static_cast<double>(stable.size());
  const std::vector<double> unit(stable.size(), 1.0);
  std::vector<Similarity> poses(t_count);
  Similarity last;
  for (int t = 0; t < t_count; ++t) {
    if (raw.found[t]) {
      for (size_t i = 0; i < stable.size(); ++i) to[i] = {raw.x(t, stable[i]), raw.y(t, stable[i])};
      last = FitSimilarity(from, to, unit, last);
    }
    poses[t] = last;
    for (int k = 0; k < k_count; ++k) {
      const cv::Point2d r = last.ApplyInverse({raw.x(t, k), raw.y(t, k)});
      tr.rx(t, k) = r.x, tr.ry(t, k) = r.y;
    }
  }
  if (smooth) {
    PoseSeries pose = ToSeries(poses, centre, iod);
    Eigen::MatrixXd unused;
    SmoothTracks({0, 1}, {}, raw.found, raw.segment_start, iod, options, &pose.a, &pose.b, &unused);
    for (int t = 0; t < t_count; ++t) poses[t] = FromSeries(pose, t, centre, iod);
    const std::vector<SeriesModel> models =
        SmoothTracks(ibug68::Groups(), {ibug68::kSkull}, raw.found, raw.segment_start, iod, options, &tr.rx,
                     &tr.ry, &tr.conf);
    for (size_t g = 0; g < models.size(); ++g)
      LogDebug("track: {}: group {} noise s.d. {:.3f} px, acceleration s.d. {:.3f} px/frame²", video, g,
               std::sqrt(models[g].r), std::sqrt(models[g].q));
  } else {
    for (int t = 0; t < t_count; ++t) tr.conf.row(t).setConstant(raw.found[t] ? 1.0 : 0.0);
  }
  tr.head = poses;
  for (int t = 0; t < t_count; ++t)
    for (int k = 0; k < k_count; ++k) {
      const cv::Point2d p = poses[t].Apply({tr.rx(t, k), tr.ry(t, k)});
      tr.x(t, k) = p.x, tr.y(t, k) = p.y;
    }
  const double smooth_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  LogDebug("track: {}: fits {:.2f} s, detection {:.2f} s, smoothing and registration {:.2f} s", video,
           raw.fit_seconds, raw.detect_seconds, smooth_s);
  LogInfo(
      "track: {}: {} frames ({} with a face), 68 points, {} detections, {} checks, {} cuts, "
      "mean confidence {:.2f}",
      video, t_count, found, raw.detector_runs, raw.roi_checks, raw.cuts, tr.conf.mean());
  return tr;
}

}  // namespace vox::track

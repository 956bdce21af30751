// Tracking speed and accuracy: the spring mesh of SSD trackers (TR-98-20 §2.1, algorithms.md
// §7.2) against OpenCV's pyramidal Lucas-Kanade (§7.3) on the same points, one core, decoding
// included. Target (issue 4): >= 250 frames/s for 25 points on 360x288 video.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>

#include <opencv2/core.hpp>
#include <opencv2/video/tracking.hpp>

#include "track/mesh/face_init.h"
#include "track/frame_source.h"
#include "track/mesh/mesh_tracker.h"
#include "support/synthetic_face.h"

namespace vox::track {
namespace {

const std::string kClip = std::string(VOX_SHARED_DIR) + "/data/grid-s1/video/bbaf2n.mpg";

std::vector<cv::Point2d> ClipInit() {
  VideoFileSource src(kClip);
  cv::Mat gray;
  double t = 0;
  src.Next(&gray, &t);
  return DetectFacePoints(gray, DefaultFaceTemplate(), {});
}

// LK from frame to frame with OpenCV's defaults (21x21, 3 levels, 30 iterations / 0.01).
template <typename NextFn>
int RunLk(NextFn next, std::vector<cv::Point2f> pts, std::vector<std::vector<cv::Point2f>>* out) {
  cv::Mat prev, gray;
  double t = 0;
  int frames = 0;
  std::vector<cv::Point2f> nxt;
  std::vector<uchar> status;
  std::vector<float> err;
  while (next(&gray, &t)) {
    if (frames > 0) {
      cv::calcOpticalFlowPyrLK(prev, gray, pts, nxt, status, err);
      pts = nxt;
    }
    if (out) out->push_back(pts);
    std::swap(prev, gray);
    ++frames;
  }
  return frames;
}

void BM_MeshTrackerGrid(benchmark::State& state) {
  if (!std::filesystem::exists(kClip)) return state.SkipWithError("../shared not present");
  const auto init = ClipInit();
  TrackOptions o;
  o.passes = static_cast<int>(state.range(0));
  const MeshTracker tracker(DefaultFaceTemplate(), o);
  int64_t frames = 0;
  for (auto _ : state) {
    VideoFileSource src(kClip);
    const Tracks tr = tracker.Track(src, init);
    frames += static_cast<int64_t>(tr.frames()) * o.passes;
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
  state.counters["points"] = static_cast<double>(init.size());
}
BENCHMARK(BM_MeshTrackerGrid)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_LucasKanadeGrid(benchmark::State& state) {
  if (!std::filesystem::exists(kClip)) return state.SkipWithError("../shared not present");
  const auto init = ClipInit();
  std::vector<cv::Point2f> pts(init.begin(), init.end());
  int64_t frames = 0;
  for (auto _ : state) {
    VideoFileSource src(kClip);
    frames += RunLk([&](cv::Mat* g, double* t) { return src.Next(g, t); }, pts, nullptr);
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_LucasKanadeGrid)->Unit(benchmark::kMillisecond)->UseRealTime();

// Decoding alone, to split the figures above into decode and track.
void BM_DecodeGrid(benchmark::State& state) {
  if (!std::filesystem::exists(kClip)) return state.SkipWithError("../shared not present");
  int64_t frames = 0;
  cv::Mat g;
  double t = 0;
  for (auto _ : state) {
    VideoFileSource src(kClip);
    while (src.Next(&g, &t)) ++frames;
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DecodeGrid)->Unit(benchmark::kMillisecond)->UseRealTime();

// Known-motion accuracy of both trackers on the synthetic face (the acceptance test's clip).
void BM_KnownMotionAccuracy(benchmark::State& state) {
  const FaceTemplate& face = DefaultFaceTemplate();
  const SyntheticFace sf = DrawSyntheticFace({360, 288}, {110, 50, 140, 160}, 7);
  const KnownMotion km = MakeKnownMotion(sf.bgr, sf.points, face, 100, 3.0, 11);
  const bool lk = state.range(0) == 1;
  double mean = 0, worst = 0;
  for (auto _ : state) {
    MemoryFrameSource src(km.gray, 25);
    std::vector<std::vector<cv::Point2d>> got;
    if (lk) {
      std::vector<std::vector<cv::Point2f>> f;
      RunLk([&](cv::Mat* g, double* t) { return src.Next(g, t); },
            std::vector<cv::Point2f>(sf.points.begin(), sf.points.end()), &f);
      for (const auto& v : f) got.emplace_back(v.begin(), v.end());
    } else {
      const Tracks tr = MeshTracker(face, {}).Track(src, sf.points);
      for (int t = 0; t < tr.frames(); ++t) {
        got.emplace_back();
        for (int k = 0; k < tr.points(); ++k) got.back().emplace_back(tr.x(t, k), tr.y(t, k));
      }
    }
    mean = worst = 0;
    for (size_t t = 0; t < got.size(); ++t)
      for (size_t k = 0; k < got[t].size(); ++k) {
        const double e = cv::norm(got[t][k] - km.truth[t][k]);
        mean += e / (got.size() * got[t].size());
        worst = std::max(worst, e);
      }
  }
  state.SetLabel(lk ? "calcOpticalFlowPyrLK" : "spring mesh, 3 passes");
  state.counters["mean_err_px"] = mean;
  state.counters["max_err_px"] = worst;
}
BENCHMARK(BM_KnownMotionAccuracy)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace vox::track

int main(int argc, char** argv) {
  cv::setNumThreads(1);  // one core, as the target says
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

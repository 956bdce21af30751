// Acceptance: known smooth warps of a synthetic face (translation, rotation, scale, mouth
// opening, noise) are tracked to ≤ 0.5 px mean and ≤ 2 px max; a blacked-out patch is held by
// the springs (TR-98-20 §2.1: "spring forces from its neighbors tend to push it back").
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "track/frame_source.h"
#include "track/mesh/mesh_tracker.h"
#include "support/synthetic_face.h"
#include "track/track_test_util.h"

namespace vox::track {
namespace {

using testing::Errors;

struct Scene {
  SyntheticFace face;
  KnownMotion motion;
};

const Scene& SyntheticScene() {
  static const Scene s = [] {
    Scene sc;
    sc.face = DrawSyntheticFace({360, 288}, {110, 50, 140, 160}, 7);
    sc.motion = MakeKnownMotion(sc.face.bgr, sc.face.points, DefaultFaceTemplate(), 100, 3.0, 11);
    return sc;
  }();
  return s;
}

Tracks TrackFrames(const std::vector<cv::Mat>& frames, const std::vector<cv::Point2d>& init,
                   TrackOptions options = {}) {
  MemoryFrameSource src(frames, 25);
  return MeshTracker(DefaultFaceTemplate(), options).Track(src, init);
}

TEST(KnownMotion, SyntheticFaceTrackedWithinHalfPixel) {
  const Scene& s = SyntheticScene();
  const Tracks tr = TrackFrames(s.motion.bgr, s.face.points);
  const auto e = Errors(tr, s.motion.truth);
  std::printf("known motion, synthetic face: mean %.3f px, max %.3f px\n", e.mean, e.max);
  EXPECT_LE(e.mean, 0.5);
  EXPECT_LE(e.max, 2.0);
  EXPECT_GT(tr.conf.minCoeff(), 0.2) << "every point stays trusted on a clean sequence";
}

TEST(KnownMotion, SpringsHoldBlackedOutPoint) {
  const Scene& s = SyntheticScene();
  const int k = DefaultFaceTemplate().Find("mouth_l");
  std::vector<cv::Mat> frames;
  for (int t = 0; t < 100; ++t) {
    cv::Mat f = s.motion.bgr[t].clone();
    if (t >= 40 && t < 50) {
      const cv::Point2d c = s.motion.truth[t][k];
      cv::rectangle(f, cv::Rect(static_cast<int>(c.x) - 11, static_cast<int>(c.y) - 11, 23, 23), cv::Scalar::all(0), cv::FILLED);
    }
    frames.push_back(f);
  }
  const Tracks with = TrackFrames(frames, s.face.points);
  TrackOptions off;
  off.use_springs = false;
  const Tracks without = TrackFrames(frames, s.face.points, off);
  const auto ew = Errors(with, s.motion.truth, {k}, 40, 50);
  const auto eo = Errors(without, s.motion.truth, {k}, 40, 50);
  const auto after = Errors(with, s.motion.truth, {k}, 50, 100);
  std::printf("blacked-out mouth_l, frames 40-49: springs mean %.2f max %.2f px; no springs mean %.2f max %.2f px; after: max %.2f px\n",
              ew.mean, ew.max, eo.mean, eo.max, after.max);
  EXPECT_LE(ew.max, 3.0);
  EXPECT_LE(after.max, 2.0) << "the tracker re-locks once the patch is visible again";
  for (int t = 40; t < 50; ++t) EXPECT_LT(with.conf(t, k), 0.2) << "frame " << t;
}

}  // namespace
}  // namespace vox::track

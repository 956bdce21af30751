// The dlib landmark backend on real GRID frames (Shared) and on bad input: sub-pixel fits that
// follow known sub-pixel shifts, the same tracks for any thread count, and clear errors or
// zero confidences — never a crash or NaN — for a missing or corrupt model, no face, a face lost
// and found again, two faces, grey and noise frames.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include <opencv2/imgproc.hpp>

#include "common/shell_util.h"
#include "core/error.h"
#include "core/log.h"
#include "track/dlib/dlib_backend.h"
#include "track/dlib/dlib_landmarks.h"
#include "track/frame_source.h"
#include "track/ibug68.h"
#include "track/track_test_util.h"
#include "track/tracker.h"

namespace vox::track {
namespace {

namespace fs = std::filesystem;

// The first `n` gray frames of a GRID clip.
std::vector<cv::Mat> GridFrames(const std::string& stem, int n) {
  VideoFileSource src(testing::GridClip(stem));
  std::vector<cv::Mat> out;
  cv::Mat g;
  double t = 0;
  while (static_cast<int>(out.size()) < n && src.Next(&g, &t)) out.push_back(g.clone());
  return out;
}

Tracks TrackDlib(const std::vector<cv::Mat>& frames, const TrackVideoOptions& base = testing::DefaultOptions()) {
  // Keeps the default model loaded across the tests (SharedLandmarkModel frees it when unused).
  static const std::shared_ptr<const LandmarkModel> keep = SharedLandmarkModel({});
  TrackVideoOptions o = base;
  o.tracker = "dlib";
  MemoryFrameSource src(frames, 25, "test frames");
  return MakeTracker(o)->Track(src);
}

TEST(LandmarkBadInput, MissingModelNamesTheFileAndThePackage) {
  LandmarkModelOptions o;
  o.model = "/nonexistent/shape_predictor_68_face_landmarks.dat";
  try {
    LandmarkModel model(o);
    FAIL() << "loaded a missing model";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(o.model.string()), std::string::npos) << m;
    EXPECT_NE(m.find("libdlib-data"), std::string::npos) << m;
  }
}

TEST(LandmarkBadInput, CorruptModelIsAnErrorNamingIt) {
  const fs::path p = testutil::ScratchDir("vox_landmark_test") / "corrupt.dat";
  {
    std::ofstream f(p, std::ios::binary);
    std::mt19937_64 rng(1);
    for (int i = 0; i < 4096; ++i) f.put(static_cast<char>(rng()));
  }
  LandmarkModelOptions o;
  o.model = p;
  try {
    LandmarkModel model(o);
    FAIL() << "loaded a corrupt model";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
}

TEST(LandmarkBadInput, GreyAndNoiseFramesAreNoFace) {
  // Four frames each: the detector scans every one (about 1.5 s a frame under ASan).
  std::vector<cv::Mat> grey(4, cv::Mat(288, 360, CV_8UC1, cv::Scalar(128)));
  EXPECT_THROW(TrackDlib(grey), Error);
  std::vector<cv::Mat> noise;
  std::mt19937_64 rng(2);
  for (int i = 0; i < 4; ++i) {
    cv::Mat n(288, 360, CV_8UC1);
    cv::randu(n, 0, 255);
    noise.push_back(n);
  }
  try {
    const Tracks tr = TrackDlib(noise);
    // Should dlib ever see a face in noise, the tracks must still be finite.
    EXPECT_TRUE(tr.x.allFinite() && tr.conf.allFinite());
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no face"), std::string::npos) << e.what();
  }
}

TEST(LandmarkShared, FaceLostMidClipHasZeroConfidenceAndIsFoundAgain) {
  if (testing::GridClip("bbaf2n").empty()) GTEST_SKIP() << "../shared not present";
  SetVerbosity(Verbosity::kQuiet);
  std::vector<cv::Mat> frames = GridFrames("bbaf2n", 75);
  const Tracks whole = TrackDlib(frames);
  for (int t = 30; t < 45; ++t) frames[t] = cv::Mat(frames[t].size(), CV_8UC1, cv::Scalar(90));
  const Tracks gap = TrackDlib(frames);
  ASSERT_EQ(gap.frames(), 75);
  EXPECT_TRUE(gap.x.allFinite() && gap.y.allFinite() && gap.rx.allFinite() && gap.conf.allFinite());
  for (int t = 30; t < 45; ++t) EXPECT_EQ(gap.conf.row(t).maxCoeff(), 0.0) << "frame " << t << " has no face";
  // Either side of the gap the face is tracked as without it (a restart, not a drift).
  for (int t : {10, 25, 50, 70}) {
    EXPECT_GT(gap.conf.row(t).mean(), 0.5) << t;
    EXPECT_LT((gap.x.row(t) - whole.x.row(t)).cwiseAbs().maxCoeff(), 1.5) << t;
  }
}

TEST(LandmarkShared, TwoFacesTrackTheOneFoundFirstThroughout) {
  if (testing::GridClip("bbaf2n").empty()) GTEST_SKIP() << "../shared not present";
  SetVerbosity(Verbosity::kQuiet);
  const std::vector<cv::Mat> a = GridFrames("bbaf2n", 40), b = GridFrames("swwj1a", 40);
  std::vector<cv::Mat> both;
  for (int t = 0; t < 40; ++t) {
    cv::Mat m;
    cv::hconcat(a[t], b[t], m);  // two speakers' frames side by side, 720 x 288
    both.push_back(m);
  }
  const Tracks tr = TrackDlib(both);
  const bool left = tr.x(0, ibug68::kNoseTip) < 360;
  for (int t = 0; t < tr.frames(); ++t) {
    for (int k = 0; k < tr.points(); ++k) EXPECT_EQ(tr.x(t, k) < 360, left) << "frame " << t << " point " << k;
  }
  EXPECT_GT(tr.conf.mean(), 0.5);
}

TEST(LandmarkShared, AnyThreadCountGivesTheSameTracks) {
  if (testing::GridClip("bbaf2n").empty()) GTEST_SKIP() << "../shared not present";
  SetVerbosity(Verbosity::kQuiet);
  // Two clips joined: a cut at frame 75, and chunks of 25 frames so several run in parallel.
  std::vector<cv::Mat> frames = GridFrames("bbaf2n", 75);
  for (const cv::Mat& f : GridFrames("lgbs8p", 75)) frames.push_back(f);
  TrackVideoOptions one, four;
  one.Get<DlibOptions>().follow.chunk_frames = four.Get<DlibOptions>().follow.chunk_frames = 25;
  one.Get<DlibOptions>().follow.threads = 1;
  four.Get<DlibOptions>().follow.threads = 4;
  const Tracks a = TrackDlib(frames, one), b = TrackDlib(frames, four);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.conf, b.conf);
}

TEST(LandmarkShared, SubPixelFitsFollowKnownSubPixelShifts) {
  if (testing::GridClip("bbaf2n").empty()) GTEST_SKIP() << "../shared not present";
  const cv::Mat frame = GridFrames("bbaf2n", 1)[0];
  auto follow_error = [&](int factor) {
    LandmarkModelOptions o;
    o.subpixel = factor;
    const LandmarkModel model(o);
    const std::vector<FaceBox> faces = model.Detect(frame);
    EXPECT_EQ(faces.size(), 1u);
    std::vector<cv::Point2d> rest, moved;
    model.Fit(frame, faces[0].box, &rest);
    double sq = 0;
    int n = 0;
    for (int i = 1; i <= 20; ++i) {
      // Shifts of 0.1-2 px right and half that down; the box moves with the face.
      const double dx = 0.1 * i, dy = 0.05 * i;
      cv::Mat shifted;
      const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, dx, 0, 1, dy);
      cv::warpAffine(frame, shifted, shift, frame.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
      cv::Rect2d box = faces[0].box;
      box.x += dx, box.y += dy;
      model.Fit(shifted, box, &moved);
      for (int k = 0; k < ibug68::kPoints; ++k) {
        const cv::Point2d e = moved[k] - rest[k] - cv::Point2d(dx, dy);
        sq += e.dot(e);
        ++n;
      }
    }
    return std::sqrt(sq / n);
  };
  const double whole = follow_error(1), sub = follow_error(16);
  std::printf("known sub-pixel shifts followed: integer fits %.3f px RMS, 16x sub-pixel %.3f px RMS\n", whole, sub);
  EXPECT_LT(sub, 0.6 * whole);
  EXPECT_LT(sub, 0.3);
}

}  // namespace
}  // namespace vox::track

// Bad input reaches the user as one clear line naming the file: corrupt, truncated, empty and
// audio-only files (errors from OpenVideo), no face on frame 0 (suggesting --init), and a face
// leaving the frame (low confidence, never silently wrong positions).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include <opencv2/imgproc.hpp>

#include "common/shell_util.h"
#include "core/error.h"
#include "track/mesh/face_init.h"
#include "track/frame_source.h"
#include "track/mesh/mesh_backend.h"
#include "track/mesh/mesh_tracker.h"
#include "support/synthetic_face.h"
#include "track/track_video.h"
#include "track/track_test_util.h"

namespace vox::track {
namespace {

namespace fs = std::filesystem;

fs::path Dir() { return testutil::ScratchDir("vox_track_bad_input"); }

using testutil::Shell;

using testutil::HaveFfmpeg;

// Expects the track CLI to fail with exit 1 and a message containing each of `parts`.
void ExpectCliError(const fs::path& video, const std::vector<std::string>& parts, const std::string& flags = "") {
  const auto [rc, out] = Shell(std::string(VOX_CLI_PATH) + " track " + video.string() + " -o " +
                             (Dir() / "out.csv").string() + flags);
  EXPECT_EQ(rc, 1) << out;
  EXPECT_NE(out.find("voxface: error:"), std::string::npos) << out;
  for (const auto& p : parts) EXPECT_NE(out.find(p), std::string::npos) << "'" << p << "' not in: " << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << "one line: " << out;
}

TEST(TrackBadInput, CorruptFileIsAnErrorNamingIt) {
  const fs::path p = Dir() / "corrupt.mpg";
  std::mt19937_64 rng(3);
  std::ofstream f(p, std::ios::binary);
  for (int i = 0; i < 20000; ++i) f.put(static_cast<char>(rng()));
  f.close();
  EXPECT_THROW(TrackVideo(p.string(), testing::DefaultOptions()), Error);
  ExpectCliError(p, {p.string()});
}

TEST(TrackBadInput, MissingFileIsAnErrorNamingIt) {
  ExpectCliError(Dir() / "no_such_video.mp4", {"no_such_video.mp4"});
}

TEST(TrackBadInputShared, TruncatedClipIsAnErrorOrTracksWhatDecodes) {
  const std::string clip = testing::GridClip("bbaf2n");
  if (clip.empty()) GTEST_SKIP() << "../shared not present";
  const fs::path p = Dir() / "truncated.mpg";
  const auto size = fs::file_size(clip);
  std::ifstream in(clip, std::ios::binary);
  std::string bytes(size / 3, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  std::ofstream(p, std::ios::binary) << bytes;
  TrackVideoOptions o;
  o.Get<MeshOptions>().track.passes = 1;
  try {
    const Tracks tr = TrackVideo(p.string(), o);
    EXPECT_GT(tr.frames(), 5);
    EXPECT_LT(tr.frames(), 60) << "a third of a 75-frame clip";
    EXPECT_TRUE(tr.x.allFinite() && tr.conf.allFinite());
  } catch (const Error& e) {
    EXPECT_NE(std::string(DescribeException(e)).find("truncated.mpg"), std::string::npos) << e.what();
  }
}

TEST(TrackBadInput, ContainerWithoutFramesAndAudioOnlyFile) {
  if (!HaveFfmpeg()) GTEST_SKIP() << "ffmpeg CLI not installed";
  const fs::path zero = Dir() / "zero.mp4", tone = Dir() / "tone.m4a";
  ASSERT_EQ(Shell("ffmpeg -y -loglevel error -f lavfi -i color=c=gray:s=160x120:r=25 -frames:v 0 " + zero.string()).first, 0);
  ASSERT_EQ(Shell("ffmpeg -y -loglevel error -f lavfi -i sine=f=440:d=1 " + tone.string()).first, 0);
  EXPECT_THROW(TrackVideo(zero.string(), testing::DefaultOptions()), Error);
  EXPECT_THROW(TrackVideo(tone.string(), testing::DefaultOptions()), Error);
  ExpectCliError(zero, {"zero.mp4"});
  ExpectCliError(tone, {"tone.m4a"});
}

TEST(TrackBadInput, NoFaceIsAnErrorNamingTheVideo) {
  const cv::Mat blank(288, 360, CV_8UC1, cv::Scalar(128));
  try {
    DetectFacePoints(blank, DefaultFaceTemplate(), {});
    FAIL() << "found a face in a blank image";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--init"), std::string::npos) << e.what();
  }
  if (!HaveFfmpeg()) GTEST_SKIP() << "ffmpeg CLI not installed";
  // Four frames: each is searched for a face before the error (about 1.5 s a frame under ASan).
  const fs::path blank_video = Dir() / "blank.mp4";
  ASSERT_EQ(Shell("ffmpeg -y -loglevel error -f lavfi -i color=c=gray:s=320x240:r=25 -t 0.16 -pix_fmt yuv420p " + blank_video.string()).first, 0);
  ExpectCliError(blank_video, {"blank.mp4", "no face", "--init"}, " --tracker mesh");
  // The landmark backend searches every frame itself: no --init to suggest.
  ExpectCliError(blank_video, {"blank.mp4", "no face found in any of its 4 frames"});
}

TEST(TrackBadInput, UnknownTrackerIsRefusedBeforeAnyWork) {
  const auto [rc, out] = Shell(std::string(VOX_CLI_PATH) + " track no_such.mp4 --tracker bogus -o " +
                               (Dir() / "never.csv").string());
  EXPECT_NE(rc, 0) << out;
  EXPECT_NE(out.find("bogus"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(Dir() / "never.csv"));
  TrackVideoOptions o;
  o.tracker = "bogus";
  try {
    o.Validate();
    FAIL() << "accepted tracker 'bogus'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("mesh, dlib, hybrid or import"), std::string::npos) << e.what();
  }
}

TEST(TrackCliShared, EveryBackendWritesItsPointSet) {
  const std::string clip = testing::GridClip("bbaf2n");
  if (clip.empty()) GTEST_SKIP() << "../shared not present";
  for (const auto& [tracker, points] : {std::pair{"mesh", 26}, {"dlib", 68}, {"hybrid", 68}}) {
    const fs::path out = Dir() / (std::string(tracker) + ".csv");
    // --passes is the mesh's (hybrid runs the mesh too); dlib would refuse it as changing nothing.
    const std::string passes = std::string(tracker) == "dlib" ? "" : " --passes 1";
    const auto [rc, log] = Shell(std::string(VOX_CLI_PATH) + " -q track " + clip + " --tracker " + tracker +
                                 passes + " -o " + out.string());
    ASSERT_EQ(rc, 0) << log;
    std::ifstream in(out);
    std::string header;
    std::getline(in, header);
    // frame, time, then x, y, rx, ry, conf per point.
    EXPECT_EQ(std::count(header.begin(), header.end(), ','), 1 + 5 * points) << tracker << ": " << header;
    int rows = 0;
    for (std::string line; std::getline(in, line);) ++rows;
    EXPECT_EQ(rows, 75) << tracker;
  }
}

// A --cascades folder that is not there is named as the user's (not "install opencv-data",
// which is the advice when the system's own folder lacks them).
TEST(TrackBadInput, MissingCascadeFolderIsNamed) {
  InitOptions o;
  o.cascade_dir = (Dir() / "no_cascades").string();
  try {
    FindCascade("haarcascade_frontalface_default.xml", o);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "cascade haarcascade_frontalface_default.xml not found in " + o.cascade_dir +
                                         " (--cascades): no such folder");
  }
}

TEST(TrackBadInput, FaceLeavingTheFrameIsFlaggedLowConfidence) {
  const FaceTemplate& face = DefaultFaceTemplate();
  const SyntheticFace sf = DrawSyntheticFace({360, 288}, {110, 50, 140, 160}, 5);
  cv::Mat gray;
  cv::cvtColor(sf.bgr, gray, cv::COLOR_BGR2GRAY);
  // Slides right 4 px/frame for 50 frames: the right half of the face leaves by x = 360.
  std::vector<cv::Mat> frames;
  std::vector<std::vector<cv::Point2d>> truth;
  for (int t = 0; t < 50; ++t) {
    FaceWarp w;
    w.head.tx = 4.0 * t;
    cv::Mat f = WarpImage(gray, w, MouthFieldFor(face, sf.points));
    // What slid in from the left edge is background, not a replicated face.
    frames.push_back(f);
    truth.emplace_back();
    for (const auto& p : sf.points) truth.back().push_back(p + cv::Point2d(4.0 * t, 0));
  }
  MemoryFrameSource src(frames, 25);
  TrackOptions o;
  o.passes = 1;
  const Tracks tr = MeshTracker(face, o).Track(src, sf.points);
  int flagged = 0, inside_ok = 0, inside = 0;
  for (int t = 0; t < tr.frames(); ++t)
    for (int k = 0; k < tr.points(); ++k) {
      const bool out = truth[t][k].x > 359.5;  // the point itself has left the image
      const double err = std::hypot(tr.x(t, k) - truth[t][k].x, tr.y(t, k) - truth[t][k].y);
      if (out) {
        EXPECT_LT(tr.conf(t, k), 0.2) << tr.names[k] << " off-frame at frame " << t;
        ++flagged;
      } else if (truth[t][k].x < 360 - 3 * o.patch_radius) {
        ++inside;
        if (err < 1.0) ++inside_ok;
      }
      if (tr.conf(t, k) > 0.5) {
        EXPECT_LT(err, 2.0) << "confident but wrong: " << tr.names[k] << " frame " << t;
      }
    }
  EXPECT_GT(flagged, 40);
  EXPECT_GT(inside_ok, 0.95 * inside) << "points well inside keep tracking";
}

}  // namespace
}  // namespace vox::track

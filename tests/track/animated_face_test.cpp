// The trackers' threads on a video made here rather than read from ../shared: the default model's
// face spoken by the CLI (`voxface animate -o x.mp4` warps the model's reference frame, a GRID
// face, by the motion), so that the dlib workers and every backend through the CLI run, and run
// under TSan (tests/sanitizers/tsan_tests.txt), on any machine. The Shared tests do the same on
// real GRID clips.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/shell_util.h"
#include "common/wav_util.h"
#include "core/log.h"
#include "track/dlib/dlib_backend.h"
#include "track/frame_source.h"
#include "track/track_video.h"
#include "track/tracker.h"

namespace vox::track {
namespace {

namespace fs = std::filesystem;

// 3 s of a buzz that comes and goes (the mouth opens and closes), 16-bit mono 16 kHz.
void WriteBuzz(const fs::path& path) {
  const int rate = 16000, n = 3 * rate;
  std::vector<int16_t> s(n);
  for (int i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / rate, on = std::sin(2 * M_PI * 1.5 * t) > 0 ? 1.0 : 0.0;
    double v = 0;
    for (int h = 1; h <= 5; ++h) v += 0.25 / h * std::sin(2 * M_PI * 140 * h * t);
    s[static_cast<std::size_t>(i)] = static_cast<int16_t>(std::lround(on * v * 12000));
  }
  testutil::WriteWav(path, s, rate);
}

// This test's own 75-frame video of the default model's face speaking the buzz.
fs::path AnimatedFace() {
  const fs::path dir = testutil::ScratchDir("vox_track_animated_face");
  const fs::path wav = dir / testutil::ThisTestsFile("buzz.wav"), mp4 = dir / testutil::ThisTestsFile("face.mp4");
  WriteBuzz(wav);
  fs::remove(mp4);
  const auto [rc, log] = testutil::Cli("-q animate " + wav.string() + " -o " + mp4.string());
  EXPECT_EQ(rc, 0) << log;
  return mp4;
}

std::vector<cv::Mat> GrayFrames(const fs::path& video) {
  VideoFileSource src(video.string());
  std::vector<cv::Mat> out;
  cv::Mat g;
  double t = 0;
  while (src.Next(&g, &t)) out.push_back(g.clone());
  return out;
}

TEST(LandmarkThreads, AnyThreadCountGivesTheSameTracksOnAnAnimatedFace) {
  if (!testutil::HaveFfmpeg()) GTEST_SKIP() << "ffmpeg not installed: the CLI's MP4 cannot be checked";
  SetVerbosity(Verbosity::kQuiet);
  const std::vector<cv::Mat> frames = GrayFrames(AnimatedFace());
  ASSERT_EQ(frames.size(), 75u);
  // Chunks of 25 frames, so that four workers fit three chunks at once while this thread decodes.
  TrackVideoOptions one, four;
  one.tracker = four.tracker = "dlib";
  one.Get<DlibOptions>().follow.chunk_frames = four.Get<DlibOptions>().follow.chunk_frames = 25;
  one.Get<DlibOptions>().follow.threads = 1;
  four.Get<DlibOptions>().follow.threads = 4;
  MemoryFrameSource a_src(frames, 25, "animated face"), b_src(frames, 25, "animated face");
  const Tracks a = MakeTracker(one)->Track(a_src), b = MakeTracker(four)->Track(b_src);
  ASSERT_EQ(a.frames(), 75);
  EXPECT_GT(a.conf.mean(), 0.5) << "the face is found";
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.conf, b.conf);
}

TEST(TrackCli, EveryBackendWritesItsPointSetOnAnAnimatedFace) {
  if (!testutil::HaveFfmpeg()) GTEST_SKIP() << "ffmpeg not installed: the CLI's MP4 cannot be checked";
  const fs::path video = AnimatedFace();
  for (const auto& [tracker, points] : {std::pair{"mesh", 26}, {"dlib", 68}, {"hybrid", 68}}) {
    const fs::path out = video.parent_path() / testutil::ThisTestsFile(std::string(tracker) + ".csv");
    const std::string passes = std::string(tracker) == "dlib" ? "" : " --passes 1";  // the mesh's
    const auto [rc, log] = testutil::Cli("-q track " + video.string() + " --tracker " + tracker + passes + " -o " +
                                         out.string());
    ASSERT_EQ(rc, 0) << tracker << ": " << log;
    std::ifstream in(out);
    std::string header;
    std::getline(in, header);
    // frame, time, then x, y, rx, ry, conf per point.
    EXPECT_EQ(std::count(header.begin(), header.end(), ','), 1 + 5 * points) << tracker << ": " << header;
    int rows = 0;
    double conf = 0;
    for (std::string line; std::getline(in, line); ++rows) {
      std::vector<double> cells;
      std::stringstream row(line);
      for (std::string cell; std::getline(row, cell, ',');) cells.push_back(std::stod(cell));
      ASSERT_EQ(cells.size(), 2u + 5u * static_cast<std::size_t>(points)) << line;
      for (int k = 0; k < points; ++k) conf += cells[2 + 5 * static_cast<std::size_t>(k) + 4];
    }
    EXPECT_EQ(rows, 75) << tracker;
    EXPECT_GT(conf / (rows * points), 0.5) << tracker << ": the points' mean confidence (the face is tracked)";
  }
}

}  // namespace
}  // namespace vox::track

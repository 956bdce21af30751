// voxface::Track / Train / Evaluate on real clips (../shared's GRID s1), as a library user calls
// them: the tracks are the CLI's, a model trained through the API loads back and animates, and
// errors name the file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <unistd.h>

#include "voxface/train.hpp"

namespace voxface {
namespace {

std::string Clip(const char* name) { return std::string(VOX_SHARED_DIR) + "/data/grid-s1/video/" + name + ".mpg"; }

bool HaveShared() { return std::filesystem::exists(Clip("bbaf2n")); }

std::string ReadAll(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

TEST(ApiTrack, MissingVideoIsNamed) {
  try {
    Track("/no/such/video.mpg");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/video.mpg"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Tracks::CheckOutputPath("t.txt"), Error);
  EXPECT_NO_THROW(Tracks::CheckOutputPath("T.CSV"));
  EXPECT_THROW(CheckOverlayPath("o.avi"), Error);
}

// A video made here: the default model's face spoken by the CLI (its MP4 output), so that the
// library's tracker threads run without ../shared (and under TSan, tests/sanitizers/tsan_tests.txt).
std::string AnimatedFace() {
  const std::string dir = ::testing::TempDir(), id = std::to_string(::getpid());  // one per process (CTest -j)
  const std::string wav = dir + "/api_track_tone." + id + ".wav", mp4 = dir + "/api_track_face." + id + ".mp4";
  const std::string make = "ffmpeg -nostdin -loglevel error -y -f lavfi -i 'sine=frequency=140:duration=3' -af "
                           "'volume=eval=frame:volume=0.5+0.5*sin(2*PI*1.5*t)' -ar 16000 -ac 1 '" + wav + "' && " +
                           VOX_CLI_PATH + " -q animate '" + wav + "' -o '" + mp4 + "'";
  EXPECT_EQ(std::system(make.c_str()), 0) << make;
  return mp4;
}

TEST(ApiTrack, TracksAnAnimatedFaceAsTheCliDoes) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg not installed";
  const std::string video = AnimatedFace();
  TrackOptions options;
  options.Set("threads", "2");
  const Tracks tracks = Track(video, options);
  ASSERT_EQ(tracks.frames(), 75);
  ASSERT_EQ(tracks.point_count(), 68);
  EXPECT_GT(tracks.confidence(40, 30), 0.5);
  const std::string api_csv = video + ".api.csv", cli_csv = video + ".cli.csv";
  tracks.Save(api_csv);
  const std::string cli = std::string(VOX_CLI_PATH) + " -q track --threads 2 " + video + " -o " + cli_csv;
  ASSERT_EQ(std::system(cli.c_str()), 0);
  EXPECT_TRUE(ReadAll(api_csv) == ReadAll(cli_csv));
}

TEST(ApiTrackShared, TracksAreTheClisFile) {
  if (!HaveShared()) GTEST_SKIP() << "../shared not present";
  TrackOptions options;
  options.Set("threads", "1");
  const Tracks tracks = Track(Clip("bbaf2n"), options);
  ASSERT_EQ(tracks.frames(), 75);
  ASSERT_EQ(tracks.point_count(), 68);
  EXPECT_DOUBLE_EQ(tracks.fps(), 25.0);
  EXPECT_GT(tracks.confidence(10, 30), 0.5);
  EXPECT_TRUE(std::isfinite(tracks.registered_x(74, 67)));
  EXPECT_FALSE(tracks.edges().empty());
  EXPECT_THROW(tracks.x(75, 0), Error);
  const std::string dir = ::testing::TempDir();
  tracks.Save(dir + "/api_tracks.csv");
  const std::string cli = std::string(VOX_CLI_PATH) + " -q track --threads 1 " + Clip("bbaf2n") + " -o " + dir +
                          "/cli_tracks.csv";
  ASSERT_EQ(std::system(cli.c_str()), 0);
  EXPECT_TRUE(ReadAll(dir + "/api_tracks.csv") == ReadAll(dir + "/cli_tracks.csv"));
}

TEST(ApiTrainShared, TrainedModelSavesLoadsAnimatesAndEvaluates) {
  if (!HaveShared()) GTEST_SKIP() << "../shared not present";
  TrainOptions options;
  options.Set("states", "8");
  options.Set("max_iterations", "15");
  options.Set("anneal_iterations", "5");
  int clips_seen = 0, iterations_seen = 0;
  TrainProgress progress;
  progress.on_clip = [&](const ClipProgress& c) {
    EXPECT_EQ(c.index, clips_seen++);
    EXPECT_EQ(c.count, 3);
    EXPECT_EQ(c.frames, 75);
  };
  progress.on_iteration = [&](const IterationProgress&) { ++iterations_seen; };
  const TrainResult r = Train({{Clip("bbaf2n")}, {Clip("bbas3a")}, {Clip("bbbm1s")}}, options, progress);
  EXPECT_EQ(clips_seen, 3);
  EXPECT_GT(iterations_seen, 0);
  EXPECT_EQ(r.summary.clips, 3);
  EXPECT_EQ(r.summary.frames, 225);
  EXPECT_GT(r.summary.components, 0);
  EXPECT_GE(r.summary.states, 2);
  EXPECT_LE(r.summary.states, 8);
  EXPECT_EQ(r.model.states(), r.summary.states);
  // The provenance records the options by their keys.
  EXPECT_NE(r.model.provenance_json().find("\"states\":8"), std::string::npos);
  const std::string path = ::testing::TempDir() + "/api_trained.vxf";
  r.model.Save(path);
  const Model back = Model::Load(path);
  EXPECT_EQ(back.ToBytes(), r.model.ToBytes());
  const Motion motion = Animator(back).AnimateFile(Clip("bbaf2n"));
  EXPECT_EQ(motion.frames(), 75);
  EvaluateOptions eo;
  eo.baselines = false;
  const Evaluation e = Evaluate(back, {{Clip("bbaf2n")}}, eo);
  EXPECT_NE(e.table().find("vocal"), std::string::npos);
  EXPECT_NE(e.json().find("\"rows\""), std::string::npos);
}

TEST(ApiTrain, NoClipsAndBadOptionsFailFirst) {
  EXPECT_THROW(Train({}), Error);
  TrainOptions o;
  o.Set("states", "0");
  try {
    Train({{"/no/such.mpg"}}, o);
    FAIL() << "no error";
  } catch (const Error& e) {
    // The options are checked before any clip is read.
    EXPECT_EQ(std::string(e.what()).find("/no/such.mpg"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace voxface

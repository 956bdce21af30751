// `voxface animate` end to end (VOX_CLI_PATH) and the MP4 renderer, on the in-test model.
#include <gtest/gtest.h>
#include <sndfile.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "model/voxface_model.h"
#include "runtime/animate.h"
#include "common/shell_util.h"
#include "pipeline/animate_test_util.h"
#include "preview/animate_video.h"
#include "video/video_reader.h"

namespace vox::pipeline {
namespace {

namespace fs = std::filesystem;

class AnimateCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("voxface_animate_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    model::SaveModel(testing::TestModel(), dir / "m.vxf");
    WriteWav(dir / "speech.wav", testing::Recording({0.5, 1.0, 0.5}, 180));  // 2 s, 50 frames
    WriteWav(dir / "short.wav", std::vector<float>(400, 0.1f));              // 25 ms
  }
  void TearDown() override { fs::remove_all(dir); }

  static void WriteWav(const fs::path& path, const std::vector<float>& x) {
    SF_INFO info{};
    info.samplerate = testing::kRate;
    info.channels = 1;
    info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
    SNDFILE* f = sf_open(path.c_str(), SFM_WRITE, &info);
    ASSERT_NE(f, nullptr);
    sf_writef_float(f, x.data(), static_cast<sf_count_t>(x.size()));
    sf_close(f);
  }

  int Cli(const std::string& args, std::string* err_text = nullptr) {
    const std::string err = (dir / "stderr.txt").string();
    const int rc = std::system((std::string(VOX_CLI_PATH) + " animate " + args + " 2>" + err).c_str());
    if (err_text) {
      std::ifstream in(err);
      *err_text = std::string(std::istreambuf_iterator<char>(in), {});
    }
    return WEXITSTATUS(rc);
  }

  std::string Model() const { return " --model " + (dir / "m.vxf").string(); }

  fs::path dir;
};

TEST_F(AnimateCli, WritesJsonCsvAndMp4) {
  ASSERT_EQ(Cli((dir / "speech.wav").string() + Model() + " -o " + (dir / "o.json").string()), 0);
  std::ifstream in(dir / "o.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("frames").size(), 50u);
  EXPECT_EQ(j.at("point_names")[2], "jaw");
  ASSERT_EQ(Cli((dir / "speech.wav").string() + Model() + " --soft -o " + (dir / "o.csv").string()), 0);
  ASSERT_EQ(Cli((dir / "speech.wav").string() + Model() + " -o " + (dir / "o.mp4").string()), 0);
  auto video = video::OpenVideo((dir / "o.mp4").string());
  EXPECT_TRUE(video->info().has_audio);
  EXPECT_EQ(video->info().width, 120);
  EXPECT_EQ(video->info().height, 100);
  video::VideoFrame frame;
  int frames = 0;
  while (video->Next(&frame)) ++frames;
  EXPECT_EQ(frames, 50);
  EXPECT_NEAR(video->info().duration_s, 2.0, 0.04 + 0.03);  // within a frame (+ AAC priming)
}

TEST_F(AnimateCli, ErrorsAreOneLineAndLeaveNoFile) {
  std::string err;
  const fs::path out = dir / "x.json";
  EXPECT_EQ(Cli((dir / "short.wav").string() + Model() + " -o " + out.string(), &err), 1);
  EXPECT_NE(err.find("shorter than one frame"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
  // An output name no writer has is a mistake on the command line (exit 2), found before the work.
  EXPECT_EQ(Cli((dir / "speech.wav").string() + Model() + " -o " + (dir / "x.txt").string(), &err), 2);
  EXPECT_NE(err.find("usage error: --output: " + (dir / "x.txt").string() + ": unknown output format '.txt'"),
            std::string::npos)
      << err;
  EXPECT_EQ(Cli((dir / "speech.wav").string() + " --model " + (dir / "none.vxf").string() + " -o " +
                    out.string(), &err), 1);
  EXPECT_NE(err.find("none.vxf"), std::string::npos) << err;
  {
    std::ofstream bad(dir / "bad.vxf");
    bad << "not a model";
  }
  EXPECT_EQ(Cli((dir / "speech.wav").string() + " --model " + (dir / "bad.vxf").string() +
                    " -o " + (dir / "x.mp4").string(), &err), 1);
  EXPECT_NE(err.find("not a voxface model"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(dir / "x.mp4"));
  EXPECT_FALSE(fs::exists(out));
}

// The default model carries the phonetic stream: --no-phonetic leaves it out (another motion,
// same frames), --phonetic-weight is checked against [0, 1] before any work.
TEST_F(AnimateCli, TheDefaultModelsPhoneticStreamCanBeLeftOut) {
  const std::string speech = (dir / "speech.wav").string();
  ASSERT_EQ(Cli(speech + " -o " + (dir / "with.csv").string()), 0);
  ASSERT_EQ(Cli(speech + " --no-phonetic -o " + (dir / "without.csv").string()), 0);
  const std::string with = testutil::ReadFile(dir / "with.csv"), without = testutil::ReadFile(dir / "without.csv");
  EXPECT_NE(with, without);
  EXPECT_EQ(std::count(with.begin(), with.end(), '\n'), std::count(without.begin(), without.end(), '\n'));
  std::string err;
  EXPECT_EQ(Cli(speech + " --phonetic-weight 1.5 -o " + (dir / "w.csv").string(), &err), 2);
  EXPECT_NE(err.find("--phonetic-weight"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "w.csv"));
  // A transcript: read from its file (an unreadable or empty one is a one-line error naming it).
  {
    std::ofstream(dir / "words.txt") << "bin blue at f two now\n";
    std::ofstream(dir / "blank.txt") << " \n";
  }
  ASSERT_EQ(Cli(speech + " --transcript " + (dir / "words.txt").string() + " -o " + (dir / "t.csv").string()), 0);
  EXPECT_TRUE(fs::exists(dir / "t.csv"));
  EXPECT_EQ(Cli(speech + " --transcript " + (dir / "none.txt").string() + " -o " + (dir / "n.csv").string(), &err), 1);
  EXPECT_NE(err.find("none.txt: cannot read the transcript"), std::string::npos) << err;
  EXPECT_EQ(Cli(speech + " --transcript " + (dir / "blank.txt").string() + " -o " + (dir / "n.csv").string(), &err), 1);
  EXPECT_NE(err.find("blank.txt: the transcript is empty"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "n.csv"));
  // A model without the stream ignores the options.
  ASSERT_EQ(Cli(speech + Model() + " --no-phonetic -o " + (dir / "a.csv").string()), 0);
  ASSERT_EQ(Cli(speech + Model() + " -o " + (dir / "b.csv").string()), 0);
  EXPECT_EQ(testutil::ReadFile(dir / "a.csv"), testutil::ReadFile(dir / "b.csv"));
}

// `-o` repeated: the motion once, every file as its own run writes it (the controls computed
// once and shared by the formats that read them); the .3d.mp4 is the head whatever --view says.
// The default model: its 68 points fit the 3D head (the in-test model's three do not).
TEST_F(AnimateCli, RepeatedOutputsEqualSeparateRuns) {
  const std::string in = (dir / "speech.wav").string();
  const std::vector<std::string> exts = {"json", "csv", "controls.json", "controls.csv", "visemes.csv", "tsv",
                                         "rhubarb.json", "html", "glb", "mp4"};
  std::string outs;
  for (const std::string& e : exts) outs += " -o " + (dir / ("all." + e)).string();
  ASSERT_EQ(Cli(in + outs + " -o " + (dir / "all.3d.mp4").string() + " --yaw 10"), 0);
  for (const std::string& e : exts) {
    ASSERT_EQ(Cli(in + " -o " + (dir / ("one." + e)).string()), 0) << e;
    EXPECT_EQ(ReadFile(dir / ("all." + e)), ReadFile(dir / ("one." + e))) << e;
  }
  ASSERT_EQ(Cli(in + " --view 3d --yaw 10 -o " + (dir / "one.3d.mp4").string()), 0);
  EXPECT_EQ(ReadFile(dir / "all.3d.mp4"), ReadFile(dir / "one.3d.mp4"));
  std::string err;
  EXPECT_EQ(Cli(in + " -o " + (dir / "twice.json").string() + " -o " + (dir / "twice.json").string(), &err), 1);
  EXPECT_NE(err.find("given twice"), std::string::npos) << err;
  // A bad format anywhere in the list: nothing is written, not even the outputs before it.
  EXPECT_EQ(Cli(in + " -o " + (dir / "first.json").string() + " -o " + (dir / "x.txt").string(), &err), 2);
  EXPECT_FALSE(fs::exists(dir / "first.json"));
  EXPECT_EQ(Cli(in + " -o " + (dir / "x.csv").string() + " --yaw 5", &err), 2) << "a turn needs a head";
}

// --size: both views at the size asked for; a size H.264 cannot carry is a usage error.
TEST_F(AnimateCli, SizeSetsThePreviewsPicture) {
  const std::string in = (dir / "speech.wav").string();
  ASSERT_EQ(Cli(in + " --size 320x180 -o " + (dir / "s.mp4").string() + " -o " + (dir / "s.3d.mp4").string()), 0);
  for (const char* name : {"s.mp4", "s.3d.mp4"}) {
    auto video = video::OpenVideo((dir / name).string());
    EXPECT_EQ(video->info().width, 320) << name;
    EXPECT_EQ(video->info().height, 180) << name;
  }
  // The default size stays the reference frame's, byte for byte as without --size.
  ASSERT_EQ(Cli(in + " -o " + (dir / "d.mp4").string()), 0);
  ASSERT_EQ(Cli(in + " --size 360x288 -o " + (dir / "e.mp4").string()), 0);
  EXPECT_EQ(ReadFile(dir / "d.mp4"), ReadFile(dir / "e.mp4"));
  for (const char* bad : {"641x480", "8x8", "640", "640x480x3", "-640x480"})
    EXPECT_EQ(Cli(in + " --size " + bad + " -o " + (dir / "b.mp4").string()), 2) << bad;
  EXPECT_FALSE(fs::exists(dir / "b.mp4"));
}

TEST(AnimateVideo, ModelWithoutReferenceImageIsRefused) {
  model::VoxfaceModel m = testing::TestModel();
  m.reference_png.clear();
  m.reference_points.resize(0, 0);
  const runtime::Animator animator(m, {});
  auto source = testing::MemorySource(testing::Recording({0.2, 0.2}, 150));
  const runtime::Animation a = animator.Run(*source);
  auto again = testing::MemorySource(testing::Recording({0.2, 0.2}, 150));
  const fs::path out = fs::temp_directory_path() / "voxface_noref.mp4";
  EXPECT_THROW(preview::WriteAnimationVideo(m, a, *again, out), Error);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace vox::pipeline

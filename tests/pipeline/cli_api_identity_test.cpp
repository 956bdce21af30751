// `voxface animate` is written on the public API (include/voxface/voxface.hpp); before that it
// called the runtime stage directly. Issue 11's check: the rewritten CLI gives byte-identical
// files to that direct path — the default model, make demo's sentence (espeak-ng) and three
// shared GRID clips, JSON and CSV, hard and soft.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "audio/audio_source.h"
#include "model/voxface_model.h"
#include "runtime/animate.h"
#include "export/motion_files.h"
#include "common/shell_util.h"

namespace vox::runtime {
namespace {

namespace fs = std::filesystem;

// What `voxface animate` wrote before the rewrite: the runtime Animator and the motion writer
// (with the controls the JSON has carried since).
enum class MotionFormat { kJson, kCsv };

std::string DirectPath(const std::string& audio, bool soft, MotionFormat format) {
  const model::VoxfaceModel model = model::LoadModel(fs::path(VOX_SOURCE_DIR) / "models/default.vxf");
  AnimateOptions options;
  options.soft = soft;
  const Animator animator(model, options);
  auto source = audio::OpenAudio(audio, animator.open_options());
  const Animation a = animator.Run(*source);
  std::ostringstream out;
  // The JSON carries the controls computed from the motion (controls/controls.h).
  controls::ControlOptions control_options;
  control_options.voicing.silence_energy = a.silence_energy;  // as Motion computes them
  const controls::Controls c =
      controls::ComputeControls(model, a.points, {a.energy, a.periodicity}, a.frame_rate.value(), control_options,
                                static_cast<double>(a.samples) / a.sample_rate);
  if (format == MotionFormat::kJson) exporting::WriteMotionJson(a, out, &c);
  else exporting::WriteMotionCsv(a, out);
  return out.str();
}

std::string Cli(const std::string& audio, bool soft, const fs::path& out) {
  const std::string cmd = std::string(VOX_CLI_PATH) + " -q animate '" + audio + "' -o '" + out.string() + "'" +
                          (soft ? "" : " --hard");  // soft is the default
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 0) << cmd;
  return testutil::ReadFile(out);
}

void ExpectIdentical(const std::string& audio, const fs::path& dir) {
  for (const bool soft : {false, true}) {
    EXPECT_EQ(Cli(audio, soft, dir / "m.json"), DirectPath(audio, soft, MotionFormat::kJson)) << audio << " soft " << soft;
    EXPECT_EQ(Cli(audio, soft, dir / "m.csv"), DirectPath(audio, soft, MotionFormat::kCsv)) << audio << " soft " << soft;
  }
}

TEST(CliApiIdentity, DemoSentenceGivesTheDirectPathsBytes) {
  const fs::path dir = fs::temp_directory_path() / ("voxface_cli_api_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path wav = dir / "demo.wav";
  const std::string speak = "espeak-ng -v en -s 150 -w '" + wav.string() +
                            "' 'Place blue at F two now. Set the green lamp by seven, please.' 2>/dev/null";
  if (std::system(speak.c_str()) != 0) GTEST_SKIP() << "espeak-ng not installed (scripts/install-deps)";
  ExpectIdentical(wav.string(), dir);
  fs::remove_all(dir);
}

TEST(CliApiIdentityShared, GridClipsGiveTheDirectPathsBytes) {
  const fs::path video = fs::path(VOX_SHARED_DIR) / "data/grid-s1/video";
  if (!fs::exists(video)) GTEST_SKIP() << "../shared not present";
  const fs::path dir = fs::temp_directory_path() / ("voxface_cli_api_grid_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const char* clip : {"bbaf2n", "lgbf8n", "swbo8n"}) ExpectIdentical((video / (std::string(clip) + ".mpg")).string(), dir);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vox::runtime
